// The Controls panel (ImGui), shared by rt-preview and rt-shot: the lighting and shadow sliders
// (made from the parameter table, scene/parameters.h), the renderer's stats, a frame-time plot and
// the keyboard help. The panel edits nothing itself: it returns the edited document state for
// apply_edit, like the Scene panel, so the ambient and light sliders edit the same scene values
// that the Scene panel shows and Save writes.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "document/document.h"
#include "render/progressive.h"
#include "render/views.h"
#include "ui/widget_rects.h"

namespace rt {

constexpr int kFrameHistory = 120;

struct UiState {
    // rt-shot: no wall-clock numbers (timings print as "-") so golden frames are reproducible;
    // the frame-time plot shows whatever the caller pushed (rt-shot pushes its fixed 1/60 s).
    bool deterministic = false;
    std::vector<float> frame_ms = std::vector<float>(kFrameHistory, 0.0f);  // oldest first
    // Filled while drawing: every named widget's frame (ui/widget_rects.h).
    WidgetRects widgets;
    ViewChoice view;                   // what the viewport shows (render/views.h)
    bool inspector = false;            // the pixel inspector's tooltip (I toggles it; held Alt shows it too)
    bool reference_requested = false;  // "Compute reference" was pressed: the caller renders one
};

// Appends a frame time to the plot's history, dropping the oldest.
void push_frame_time(UiState& ui, float ms);

// What the panel shows besides the document and the renderer's progress.
struct PanelInfo {
    int threads = 0;                                          // the renderer's worker count
    int width = 0, height = 0;                                // of the render
    ViewScale scale;                                          // of the view shown, when it is a heat map
    bool reference_ready = false, reference_running = false;  // for the difference view
};

// An edit of the panel: the change to apply, and the coalescing key of the widget.
struct ControlsEdit {
    bool edited = false;
    SmallEdit change;  // of the settings, the ambient light and the lights
    std::string key;
    bool screenshot = false;  // the Save PNG button was pressed
};

// Draws the Controls panel's contents into the current ImGui window; `status` is the editor's
// last status line.
ControlsEdit draw_controls(UiState& ui, const SceneDocument& doc, const RenderProgress& progress,
                           const PanelInfo& info, const std::string& status);

}  // namespace rt
