#include "ui/controls.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/parameter_widget.h"

namespace rt {

namespace {

// The values this panel edits, copied from the document: the whole state is copied into the
// edit only when one of them changed (a frame without an edit copies nothing: at a million
// objects a copy of the state is 70 MB).
struct PanelValues {
    RenderSettings settings;
    struct {
        Ambient ambient;
        std::vector<Light> lights;
    } scene;
};

void draw_settings(UiState& ui, const SceneDocument& doc, ControlsEdit& edit) {
    PanelValues next{doc.state.settings, {doc.state.scene.ambient, doc.state.scene.lights}};
    auto changed = [&](const std::string& name) {
        edit.edited = true;
        edit.key = "controls." + name;
    };
    if (double samples = next.settings.samples;
        parameter_slider(param::samples, "samples", samples, ui.widgets["samples"])) {
        next.settings.samples = int(samples);
        changed("samples");
    }
    if (parameter_slider(param::radius, "radius", next.settings.radius, ui.widgets["radius"]))
        changed("radius");
    if (parameter_slider(param::bias, "bias", next.settings.bias, ui.widgets["bias"])) changed("bias");
    if (parameter_slider(param::ambient, "ambient", next.scene.ambient.ratio, ui.widgets["ambient"]))
        changed("ambient");
    for (std::size_t i = 0; i < next.scene.lights.size(); ++i) {
        const std::string name = "brightness." + std::to_string(i);
        const std::string label = "light " + std::to_string(i);
        if (parameter_slider(param::light_brightness, label.c_str(), next.scene.lights[i].brightness,
                             ui.widgets[name]))
            changed(name);
    }
    const bool open =
        ImGui::BeginCombo("sampler", std::string(sampler_name(doc.state.settings.sampler)).c_str());
    note_item(ui.widgets, "sampler");
    if (open) {
        for (Sampler option : kAllSamplers) {
            const std::string name(sampler_name(option));
            const bool chosen = ImGui::Selectable(name.c_str(), option == next.settings.sampler);
            note_item(ui.widgets, "sampler." + name);
            if (chosen && option != next.settings.sampler) {
                next.settings.sampler = option;
                changed("sampler");
                edit.key.clear();  // a choice is one step, never coalesced
            }
        }
        ImGui::EndCombo();
    }
    if (ImGui::Checkbox("adaptive", &next.settings.adaptive)) {
        changed("adaptive");
        edit.key.clear();  // a toggle is one step, never coalesced
    }
    note_item(ui.widgets, "adaptive");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("more shadow samples in penumbrae only");
    if (!edit.edited) return;
    edit.change.apply = [next = std::move(next)](EditState& state) {
        state.settings = next.settings;
        state.scene.ambient = next.scene.ambient;
        state.scene.lights = next.scene.lights;
    };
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
    ImGui::Text("%dx%d, %d threads", info.width, info.height, info.threads);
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
    static constexpr const char* kKeys[][2] = {
        {"left drag", "orbit"},
        {"right/middle drag", "pan"},
        {"wheel", "dolly"},
        {"W / S", "fly forward / back"},
        {"A / D", "fly left / right"},
        {"E / Q", "fly up / down"},
        {"R", "reset the camera"},
        {"click", "select (Scene panel)"},
        {"Escape", "clear the selection"},
        {"Delete", "delete the selection"},
        {"Ctrl+Z", "undo"},
        {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
        {"Ctrl+S", "save the scene"},
        {"Ctrl+Q", "close (asks to save)"},
        {"P", "save a screenshot"},
        {"Tab", "hide / show the panels"},
    };
    if (!ImGui::BeginTable("keys", 2, ImGuiTableFlags_SizingFixedFit)) return;
    for (const auto& [key, action] : kKeys) {
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(key);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(action);
    }
    ImGui::EndTable();
}

}  // namespace

void push_frame_time(UiState& ui, float ms) {
    if (!ui.frame_ms.empty()) ui.frame_ms.erase(ui.frame_ms.begin());
    ui.frame_ms.push_back(ms);
}

ControlsEdit draw_controls(UiState& ui, const SceneDocument& doc, const RenderProgress& progress,
                           const PanelInfo& info, const std::string& status) {
    // Compact spacing: the whole panel fits a 400-pixel-high window.
    ImGui::PushStyleVar(ImGuiStyleVar_ItemSpacing, ImVec2(6.0f, 3.0f));
    ImGui::PushStyleVar(ImGuiStyleVar_FramePadding, ImVec2(4.0f, 2.0f));
    ControlsEdit edit;
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.62f);
    if (ImGui::CollapsingHeader("Lighting and shadows", ImGuiTreeNodeFlags_DefaultOpen))
        draw_settings(ui, doc, edit);
    ImGui::PopItemWidth();
    if (ImGui::CollapsingHeader("Render", ImGuiTreeNodeFlags_DefaultOpen)) {
        draw_stats(ui, progress, *doc.lit, info);
        draw_frame_plot(ui);
        edit.screenshot = ImGui::Button("Save PNG (P)");
        note_item(ui.widgets, "screenshot");
        if (!status.empty()) ImGui::TextWrapped("%s", status.c_str());
    }
    if (ImGui::CollapsingHeader("Keys")) draw_keys();
    ImGui::PopStyleVar(2);
    return edit;
}

}  // namespace rt
