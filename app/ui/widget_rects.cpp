#include "ui/widget_rects.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace rt {
namespace {

// ImGui's split of a width into `n` fields with inner spacing (PushMultiItemsWidths).
void note_fields(WidgetRects& rects, const std::string& name, float x, float y0, float y1, float width, int n,
                 const char* const* suffixes) {
    const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
    const float one = std::max(1.0f, std::floor((width - spacing * float(n - 1)) / float(n)));
    for (int i = 0; i < n; ++i) {
        const float w = i + 1 < n ? one : std::max(1.0f, std::floor(width - (one + spacing) * float(n - 1)));
        rects[name + "." + suffixes[i]] = {x, y0, x + w, y1};
        x += one + spacing;
    }
}

}  // namespace

UiRect next_item_frame() {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    return {p.x, p.y, p.x + ImGui::CalcItemWidth(), p.y + ImGui::GetFrameHeight()};
}

void note_item(WidgetRects& rects, const std::string& name) {
    const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
    rects[name] = {lo.x, lo.y, hi.x, hi.y};
}

void note_vector(WidgetRects& rects, const std::string& name, const UiRect& frame, int components) {
    static const char* const kAxes[] = {"x", "y", "z"};
    note_fields(rects, name, frame.x0, frame.y0, frame.y1, frame.x1 - frame.x0, components, kAxes);
}

void note_colour(WidgetRects& rects, const std::string& name, const UiRect& frame) {
    static const char* const kChannels[] = {"r", "g", "b"};
    const ImGuiStyle& style = ImGui::GetStyle();
    const float swatch = ImGui::GetFrameHeight() + style.ItemInnerSpacing.x;
    note_fields(rects, name, frame.x0, frame.y0, frame.y1, frame.x1 - frame.x0 - swatch, 3, kChannels);
}

}  // namespace rt
