#include "ui/controls.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/enum_names.h"
#include "ui/parameter_widget.h"
#include "ui/render_status.h"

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
    if (parameter_slider(param::error_target, "error target", next.settings.error_target,
                         ui.widgets["error-target"]))
        changed("error-target");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "after the samples, refine while idle until every pixel's estimated shadow error is "
            "at most this many levels (0: off)");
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

void draw_stats(const UiState& ui, const RenderProgress& p, const SceneDocument& doc, const PanelInfo& info) {
    const PreparedScene& scene = *doc.lit;
    ImGui::TextWrapped("%s", render_status(p).c_str());
    ImGui::ProgressBar(float(p.converged_fraction), ImVec2(-1.0f, 0.0f));
    if (const std::string hint = render_hint(p, doc.state.settings, int(scene.lights.size()));
        !hint.empty()) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.35f, 1.0f));
        ImGui::TextWrapped("%s", hint.c_str());
        ImGui::PopStyleColor();
    }
    ImGui::Text("ms/pass %s, converged in %s ms", timing(ui, "%.1f", p.last_pass_ms).c_str(),
                timing(ui, "%.0f", p.elapsed_ms, p.converged).c_str());
    ImGui::Text("Mrays/s %s primary, %s shadow", timing(ui, "%.2f", p.primary_rays_per_s * 1e-6).c_str(),
                timing(ui, "%.1f", p.shadow_rays_per_s * 1e-6).c_str());
    ImGui::Text("%dx%d, %d threads, BVH %zu nodes%s, LUT %llu", info.width, info.height, info.threads,
                scene.accel.bvh.nodes.size(), scene.accel.use_bvh ? "" : " (off)",
                static_cast<unsigned long long>(p.lut_version));
}

// The name of a view in the selector.
std::string view_label(const ViewChoice& v) {
    constexpr std::string_view kLabels[] = {"image",           "surface normals",
                                            "blocked",         "shadow rays per pixel",
                                            "estimated error", "difference from the reference"};
    if (v.kind == ViewKind::blocked) return "light " + std::to_string(v.light) + " blocked";
    return std::string(enum_name(kLabels, v.kind));
}

// A heat map's scale: the colours from 0 to its top, and the numbers.
void draw_heat_scale(const ViewScale& scale) {
    const float width = ImGui::GetContentRegionAvail().x, height = ImGui::GetTextLineHeight() * 0.6f;
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImDrawList* draw = ImGui::GetWindowDrawList();
    constexpr int kSteps = 32;
    for (int i = 0; i < kSteps; ++i) {
        const float x0 = at.x + width * float(i) / kSteps, x1 = at.x + width * float(i + 1) / kSteps;
        draw->AddRectFilled(ImVec2(x0, at.y), ImVec2(x1, at.y + height), heat_color((i + 0.5) / kSteps));
    }
    ImGui::Dummy(ImVec2(width, height));
    ImGui::Text("0 .. %.4g %s", scale.top, scale.unit.c_str());
}

// The view selector: the image or one of the numbers behind it (render/views.h), the reference for
// the difference view, and the pixel inspector.
void draw_views(UiState& ui, const RenderProgress& p, const PreparedScene& scene, const PanelInfo& info) {
    const bool open = ImGui::BeginCombo("view", view_label(ui.view).c_str());
    note_item(ui.widgets, "view");
    if (open) {
        std::vector<std::pair<ViewChoice, std::string>> choices = {{{ViewKind::image, 0}, "view.image"},
                                                                   {{ViewKind::normals, 0}, "view.normals"}};
        for (std::size_t i = 0; i < scene.lights.size(); ++i)
            choices.push_back({{ViewKind::blocked, int(i)}, "view.blocked." + std::to_string(i)});
        choices.push_back({{ViewKind::rays, 0}, "view.rays"});
        choices.push_back({{ViewKind::error, 0}, "view.error"});
        choices.push_back({{ViewKind::difference, 0}, "view.difference"});
        for (const auto& [choice, name] : choices) {
            const bool unavailable = (choice.kind == ViewKind::difference && !info.reference_ready) ||
                                     (choice.kind == ViewKind::error && !(p.error_target > 0.0));
            if (unavailable) ImGui::BeginDisabled();
            if (ImGui::Selectable(view_label(choice).c_str(), choice == ui.view)) ui.view = choice;
            note_item(ui.widgets, name);
            if (unavailable) ImGui::EndDisabled();
        }
        ImGui::EndCombo();
    }
    if (ui.view.kind == ViewKind::rays || ui.view.kind == ViewKind::error ||
        (ui.view.kind == ViewKind::difference && info.reference_ready))
        draw_heat_scale(info.scale);
    ImGui::Checkbox("inspect (I, Alt)", &ui.inspector);
    note_item(ui.widgets, "inspector");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the pixel inspector: why the pixel under the cursor looks so");
    ImGui::SameLine();
    if (info.reference_running) {
        ImGui::TextUnformatted("reference ...");
    } else {
        if (ImGui::SmallButton(info.reference_ready ? "reference again" : "reference"))
            ui.reference_requested = true;
        note_item(ui.widgets, "view.reference");
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("render a reference of 4096 Hammersley samples for the difference view");
    }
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
        {"left drag", "orbit (about the selection, if any)"},
        {"right/middle drag", "pan"},
        {"wheel", "dolly"},
        {"W / S", "fly forward / back"},
        {"A / D", "fly left / right"},
        {"E / Q", "fly up / down"},
        {"R", "reset the camera"},
        {"F", "frame the selection (or the scene)"},
        {"Ctrl+1..9; 1..9", "store the view; recall it"},
        {"click", "select (Scene panel)"},
        {"drag the selection", "move it in the image's plane"},
        {"  X, Y, Z (in a drag)", "along that world axis (again: free)"},
        {"  Shift (in a drag)", "in the horizontal plane"},
        {"  Escape, right click", "cancel the drag"},
        {"drag an arrow / the ring", "move along it / turn the direction"},
        {"Ctrl+wheel", "diameter of the selection"},
        {"Ctrl+Shift+wheel", "height of the selection"},
        {"Escape", "clear the selection"},
        {"Delete", "delete the selection"},
        {"Ctrl+D", "duplicate the selection"},
        {"Ctrl+C / Ctrl+V", "copy / paste .rt lines"},
        {"Ctrl+Z", "undo"},
        {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
        {"Ctrl+S", "save the scene"},
        {"Ctrl+Q", "close (asks to save)"},
        {"P", "save a screenshot"},
        {"I, hold Alt", "inspect the pixel under the cursor"},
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
        draw_stats(ui, progress, doc, info);
        draw_views(ui, progress, *doc.lit, info);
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
