#include "ui/doctor_panel.h"

#include <imgui.h>

#include <cstdio>
#include <optional>

namespace rt {

namespace {

bool same_settings(const DiagnoseSettings& a, const DiagnoseSettings& b) {
    return a.width == b.width && a.height == b.height && a.radius == b.radius && a.bias == b.bias &&
           a.sampler == b.sampler && a.samples == b.samples;
}

bool in_background(const Scene& s, bool deterministic) {
    return !deterministic && s.spheres.size() + s.planes.size() + s.cylinders.size() + s.cones.size() >
                                 kBackgroundDoctorObjects;
}

// The background run's findings for the newest request, when they arrived.
bool take_background_findings(DoctorPanel& panel) {
    if (!panel.thread) return false;
    std::optional<DoctorResult> r = panel.thread->take();
    if (!r || r->tag != panel.tag) return false;
    panel.findings = std::move(r->findings);
    // Said on stdout as the window's other background events are (a test waits for it).
    std::printf("doctor: %zu warnings, %zu items\n", panel.findings.size(), warned_items(panel.findings));
    return true;
}

// A selectable as tall as the wrapped text, the text drawn over it; widgets "warning.0",
// "warning.1", ... in the order shown.
bool draw_entry(const std::string& text, std::size_t line, bool selected, WidgetRects& rects) {
    const ImVec2 at = ImGui::GetCursorPos();
    const float wrap = ImGui::GetContentRegionAvail().x;
    const float height = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap).y;
    const std::string id = "##warning" + std::to_string(line);
    const bool clicked = ImGui::Selectable(id.c_str(), selected, 0, ImVec2(0.0f, height));
    note_item(rects, "warning." + std::to_string(line));
    ImGui::SetCursorPos(at);
    ImGui::PushTextWrapPos(at.x + wrap);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    return clicked;
}

}  // namespace

// The doctor runs again when the document or the render's size or shadow settings changed: on
// every edit and reload. Its checks are linear in the scene except for a few bounded pair scans.
bool update_doctor_panel(DoctorPanel& panel, const SceneDocument& doc, int width, int height,
                         bool deterministic, const std::function<void()>& wake) {
    bool changed = take_background_findings(panel);
    const RenderSettings& s = doc.state.settings;
    const DiagnoseSettings now{width, height, s.radius, s.bias, s.sampler, s.samples};
    const bool background = in_background(doc.state.scene, deterministic);
    if (panel.computed_revision != doc.revision || !same_settings(now, panel.computed_for)) {
        panel.computed_revision = doc.revision;
        panel.computed_for = now;
        if (!background) {
            // The places of the text a save would write, so line and column match the saved file.
            panel.findings = run_doctor(doctor_request(doc, now, 0));
            return true;
        }
        panel.requested = false;  // a drag's every frame is a new state: wait for it to end
        panel.due = std::chrono::steady_clock::now() + kDoctorDelay;
    }
    // One request at a time: each holds a copy of the scene (100 MB at a million spheres).
    if (background && !panel.requested && std::chrono::steady_clock::now() >= panel.due &&
        !(panel.thread && panel.thread->busy())) {
        if (!panel.thread) panel.thread = std::make_unique<DoctorThread>(wake);
        panel.thread->request(doctor_request(doc, panel.computed_for, ++panel.tag));
        panel.requested = true;
    }
    return changed;
}

std::string scene_panel_title(const std::vector<FindingGroup>& findings) {
    std::string title = "Scene";
    if (!findings.empty()) {
        const std::size_t items = warned_items(findings);
        title += " (" + with_thousands(findings.size()) + (findings.size() == 1 ? " warning" : " warnings");
        if (items > findings.size()) title += ", " + with_thousands(items) + " items";
        title += ")";
    }
    return title + "###Scene";
}

bool draw_warnings(const std::vector<FindingGroup>& findings, SceneItem& selected, WidgetRects& rects) {
    if (findings.empty()) return false;
    if (!ImGui::CollapsingHeader("Warnings", ImGuiTreeNodeFlags_DefaultOpen)) return false;
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.8f, 0.35f, 1.0f));
    bool clicked = false;
    std::size_t line = 0;
    auto entry = [&](const std::string& text, SceneItem item) {
        if (draw_entry(text, line++, selected == item, rects)) {
            selected = item;
            clicked = true;
        }
    };
    // Each kind's first examples, then one line for all of that kind (it selects the first).
    for (const FindingGroup& g : findings) {
        for (const Finding& f : g.examples)
            entry(std::to_string(f.place.line) + ":" + std::to_string(f.place.column) + ": " + f.message,
                  f.item);
        if (!g.summary.empty()) entry(g.summary, g.examples.front().item);
    }
    ImGui::PopStyleColor();
    return clicked;
}

}  // namespace rt
