// The Controls panel (ImGui), shared by rt-preview and rt-shot: the lighting and shadow sliders,
// the renderer's stats, a frame-time plot and the keyboard help. The panel only edits UiState;
// the caller restarts the renderer when draw_controls reports an edit.
#pragma once

#include "lighting/lit_scene.h"
#include "render/progressive.h"
#include "render/render.h"

#include <map>
#include <string>
#include <vector>

namespace rt {

// A widget's frame in ImGui screen coordinates (origin top-left), without its label.
struct UiRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

constexpr int kFrameHistory = 120;

struct UiState {
    RenderSettings settings;
    // rt-shot: no wall-clock numbers (timings print as "-") so golden frames are reproducible;
    // the frame-time plot shows whatever the caller pushed (rt-shot pushes its fixed 1/60 s).
    bool deterministic = false;
    std::vector<float> frame_ms = std::vector<float>(kFrameHistory, 0.0f);  // oldest first
    // Filled while drawing: each slider's frame by its --set name ("samples", "brightness.0", ...),
    // so scripted input (rt-shot --drag-slider) and tests can find it.
    std::map<std::string, UiRect> slider_rects;
};

// Appends a frame time to the plot's history, dropping the oldest.
void push_frame_time(UiState& ui, float ms);

// What the panel shows besides the renderer's progress.
struct PanelInfo {
    int threads = 0;        // the renderer's worker count
    float x = 10, y = 10;   // top-left corner of the panel
    float width = 280;
    float max_height = 0;   // 0: up to the bottom of the display
};

// Draws the Controls window between ImGui::NewFrame() and ImGui::Render(). Returns true when the
// user changed a setting in ui.settings (restart the renderer with them).
bool draw_controls(UiState& ui, const RenderProgress& progress, const LitScene& scene, const PanelInfo& info);

}  // namespace rt
