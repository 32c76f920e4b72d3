#include "ui/controls.h"

#include "ui/settings_edit.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace rt {

namespace {

// Remembers where the next widget's frame will be, before it is drawn.
void note_rect(UiState& ui, const std::string& name) {
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ui.slider_rects[name] = {p.x, p.y, p.x + ImGui::CalcItemWidth(), p.y + ImGui::GetFrameHeight()};
}

bool draw_settings(UiState& ui, const LitScene& scene) {
    RenderSettings& s = ui.settings;
    bool edited = false;

    note_rect(ui, "samples");
    edited |= ImGui::SliderInt("samples", &s.samples, 1, 256, "%d", ImGuiSliderFlags_AlwaysClamp);

    note_rect(ui, "radius");
    const double radius_min = 0.0, radius_max = 5.0;
    edited |= ImGui::SliderScalar("radius", ImGuiDataType_Double, &s.radius, &radius_min, &radius_max, "%.2f",
                                  ImGuiSliderFlags_AlwaysClamp);

    // Logarithmic: useful biases span four decades.
    note_rect(ui, "bias");
    const double bias_min = 1e-5, bias_max = 1e-1;
    edited |= ImGui::SliderScalar("bias", ImGuiDataType_Double, &s.bias, &bias_min, &bias_max, "%.5f",
                                  ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);

    note_rect(ui, "ambient");
    float ambient = float(s.ambient_ratio.value_or(scene.ambient_ratio));
    if (ImGui::SliderFloat("ambient", &ambient, 0.0f, 1.0f, "%.3f", ImGuiSliderFlags_AlwaysClamp)) {
        s.ambient_ratio = double(ambient);
        edited = true;
    }

    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const std::string name = "brightness." + std::to_string(i);
        char label[32];
        std::snprintf(label, sizeof label, "light %zu", i);
        note_rect(ui, name);
        float value = float(light_brightness(s, scene, i));
        if (ImGui::SliderFloat(label, &value, 0.0f, 1.0f, "%.3f", ImGuiSliderFlags_AlwaysClamp)) {
            set_light_brightness(s, scene, i, double(value));
            edited = true;
        }
    }

    if (ImGui::BeginCombo("sampler", std::string(sampler_name(s.sampler)).c_str())) {
        for (Sampler option : kAllSamplers) {
            if (ImGui::Selectable(std::string(sampler_name(option)).c_str(), option == s.sampler)) {
                edited |= option != s.sampler;
                s.sampler = option;
            }
        }
        ImGui::EndCombo();
    }
    return edited;
}

// A wall-clock number, or "-" in deterministic mode where it would break goldens.
std::string timing(const UiState& ui, const char* format, double value, bool known = true) {
    if (ui.deterministic || !known) return "-";
    char text[32];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

void draw_stats(const UiState& ui, const RenderProgress& p, const LitScene& scene, const PanelInfo& info) {
    ImGui::Text("pass %d of %d%s", p.passes_done, p.pass_count, p.converged ? " (converged)" : "");
    ImGui::ProgressBar(float(p.converged_fraction), ImVec2(-1.0f, 0.0f));
    ImGui::Text("ms/pass %s, converged in %s ms", timing(ui, "%.1f", p.last_pass_ms).c_str(),
                timing(ui, "%.0f", p.elapsed_ms, p.converged).c_str());
    ImGui::Text("Mrays/s %s primary, %s shadow", timing(ui, "%.2f", p.primary_rays_per_s * 1e-6).c_str(),
                timing(ui, "%.1f", p.shadow_rays_per_s * 1e-6).c_str());
    ImGui::Text("%dx%d, %d threads", ui.settings.width, ui.settings.height, info.threads);
    ImGui::Text("BVH %zu nodes%s, LUT version %llu", scene.accel.bvh.nodes.size(),
                scene.accel.use_bvh ? "" : " (off)", static_cast<unsigned long long>(p.lut_version));
}

void draw_frame_plot(const UiState& ui) {
    const auto hi = std::max_element(ui.frame_ms.begin(), ui.frame_ms.end());
    const float top = std::max(33.4f, hi == ui.frame_ms.end() ? 0.0f : *hi);  // fixed scale unless slower
    char overlay[48];
    if (ui.frame_ms.empty()) {
        overlay[0] = '\0';
    } else {
        std::snprintf(overlay, sizeof overlay, "frame %.1f ms", double(ui.frame_ms.back()));
    }
    ImGui::PlotLines("##frame", ui.frame_ms.data(), int(ui.frame_ms.size()), 0, overlay, 0.0f, top,
                     ImVec2(ImGui::GetContentRegionAvail().x, 36.0f));
}

void draw_keys() {
    ImGui::TextUnformatted("left drag     orbit");
    ImGui::TextUnformatted("right/middle  pan");
    ImGui::TextUnformatted("wheel         dolly");
    ImGui::TextUnformatted("W A S D Q E   fly");
    ImGui::TextUnformatted("R             reset camera");
    ImGui::TextUnformatted("P             save screenshot");
    ImGui::TextUnformatted("click         select (Scene panel)");
    ImGui::TextUnformatted("Ctrl+Z        undo; Ctrl+Shift+Z redo");
    ImGui::TextUnformatted("Ctrl+S        save the scene");
    ImGui::TextUnformatted("Delete        delete the selection");
}

}  // namespace

void push_frame_time(UiState& ui, float ms) {
    if (!ui.frame_ms.empty()) ui.frame_ms.erase(ui.frame_ms.begin());
    ui.frame_ms.push_back(ms);
}

bool draw_controls(UiState& ui, const RenderProgress& progress, const LitScene& scene, const PanelInfo& info) {
    const ImGuiIO& io = ImGui::GetIO();
    const float bottom = info.max_height > 0 ? info.y + info.max_height : io.DisplaySize.y - info.y;
    // Fixed placement: the same layout on every run, nothing to save or restore in rt-shot.
    ImGui::SetNextWindowPos(ImVec2(info.x, info.y), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(info.width, std::max(100.0f, bottom - info.y)), ImGuiCond_Always);
    // Compact spacing: the whole panel fits a 400-pixel-high window.
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(6.0f, 3.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(4.0f, 2.0f));
    bool edited = false;
    if (ImGui::Begin("Controls", nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse)) {
        ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.62f);
        if (ImGui::CollapsingHeader("Lighting and shadows", ImGuiTreeNodeFlags_DefaultOpen)) {
            edited = draw_settings(ui, scene);
        }
        ImGui::PopItemWidth();
        if (ImGui::CollapsingHeader("Render", ImGuiTreeNodeFlags_DefaultOpen)) {
            draw_stats(ui, progress, scene, info);
            draw_frame_plot(ui);
        }
        if (ImGui::CollapsingHeader("Keys")) draw_keys();
    }
    ImGui::End();
    ImGui::PopStyleVar(2);
    return edited;
}

}  // namespace rt
