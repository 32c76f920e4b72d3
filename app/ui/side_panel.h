// The two side panels as ImGui windows: docked at an edge at full height, resizable by the inner
// edge only, collapsed (by the title bar's arrow or a double-click on it) to a narrow strip of our
// own with an arrow that opens it again. ImGui 1.86 has no docking, and its own collapse leaves a
// title bar floating over the image.
#pragma once

#include "ui/layout.h"

namespace rt {

enum class Edge { left, right };

// Begins the expanded panel's window, `width` pixels wide at the `edge` of a `window_height`-pixel
// window; its inner edge drags it up to `max_width` (what still leaves the image its column).
// After it, `state` holds the width the user resized it to (at content scale 1) and is collapsed
// if the user collapsed it. Returns whether to draw its contents; call end_side_panel either way.
bool begin_side_panel(const char* title, Edge edge, float width, float max_width, int window_width,
                      int window_height, float scale, SidePanelState& state);
void end_side_panel();

// The strip of a collapsed panel; clicking it expands the panel (state.collapsed = false).
// Returns whether it was clicked.
bool draw_panel_strip(const char* title, Edge edge, float width, int window_width, int window_height,
                      SidePanelState& state);

}  // namespace rt
