#include "ui/parameter_widget.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace rt {
namespace {

// ImGui's printf format for the parameter's digits ("%.3f", "%d"-like for integers).
void format_of(const Parameter& p, char* out, std::size_t size) {
    std::snprintf(out, size, "%%.%df", p.type == ParamType::real ? p.digits : 0);
}

// Where the grab sits, 0 at the left end to 1 at the right, on the slider's scale.
double grab_fraction(const Parameter& p, double value) {
    const double lo = p.slider.low, hi = p.slider.high;
    double f = p.logarithmic && lo > 0.0 ? std::log(std::max(value, lo) / lo) / std::log(hi / lo)
                                         : (value - lo) / (hi - lo);
    return std::clamp(f, 0.0, 1.0);
}

}  // namespace

bool parameter_slider(const Parameter& p, const char* label, double& value, UiRect& rect) {
    rect = next_item_frame();
    const ImVec2 at(rect.x0, rect.y0);
    const float width = rect.x1 - rect.x0, height = rect.y1 - rect.y0;
    char format[16];
    format_of(p, format, sizeof format);
    const double lo = p.slider.low, hi = p.slider.high;
    ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp;
    if (p.logarithmic) flags |= ImGuiSliderFlags_Logarithmic;
    // ImGui centres the value, where the grab often is: draw it ourselves beside the grab, unless
    // the field is being typed into (Ctrl+click), when ImGui's own text is the input. The label
    // follows as ImGui would place it.
    const std::string id = std::string("##") + label;
    const bool typing = ImGui::TempInputIsActive(ImGui::GetID(id.c_str()));
    if (!typing) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0, 0, 0, 0));
    double edited = value;
    bool changed = ImGui::SliderScalar(id.c_str(), ImGuiDataType_Double, &edited, &lo, &hi, format, flags);
    if (!typing) ImGui::PopStyleColor();
    ImGui::SameLine(0.0f, ImGui::GetStyle().ItemInnerSpacing.x);
    ImGui::TextUnformatted(label);
    if (!typing) {
        char text[64];
        std::snprintf(text, sizeof text, format, edited);
        const ImVec2 size = ImGui::CalcTextSize(text);
        const float pad = ImGui::GetStyle().FramePadding.x + 2.0f;
        const bool grab_right = grab_fraction(p, edited) > 0.5;
        const float x = grab_right ? at.x + pad : at.x + width - pad - size.x;
        ImGui::GetWindowDrawList()->AddText(ImVec2(x, at.y + (height - size.y) * 0.5f),
                                            ImGui::GetColorU32(ImGuiCol_Text), text);
    }
    if (changed) {
        edited = std::clamp(round_to_digits(p, edited), p.hard.low, p.hard.high);
        changed = edited != value;
        value = edited;
    }
    return changed;
}

bool parameter_drag(const Parameter& p, const char* label, double* value, int components, float speed) {
    char format[16];
    format_of(p, format, sizeof format);
    const double lo = p.hard.low, hi = p.hard.high;
    double edited[3] = {value[0], components > 1 ? value[1] : 0, components > 2 ? value[2] : 0};
    if (!ImGui::DragScalarN(label, ImGuiDataType_Double, edited, components, speed, &lo, &hi, format,
                            ImGuiSliderFlags_AlwaysClamp))
        return false;
    bool changed = false;
    for (int i = 0; i < components; ++i) {
        double v = round_to_digits(p, edited[i]);
        // An open bound (a size > 0) is not a value: stay one step inside it.
        const double step = std::pow(10.0, -p.digits);
        if (p.hard.low_open && v <= lo) v = lo + step;
        if (p.hard.high_open && v >= hi) v = hi - step;
        changed |= v != value[i];
        value[i] = v;
    }
    return changed;
}

}  // namespace rt
