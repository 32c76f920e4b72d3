// Where the panels and the image go in the window. The Controls panel docks at the left edge, the
// Scene panel at the right, each resizable by its inner edge or collapsed to a narrow strip; the
// render fills the rest (the viewport) at that size, so no ray is spent under a panel and no
// panel hides the image. Tab hides all of it (the render then fills the window). Pure maths here;
// ImGui drawing is in ui/side_panel.*.
#pragma once

#include <string>

#include "render/display_frame.h"

namespace rt {

// A rectangle of window pixels, from the top-left corner.
using PixelRect = ImageRegion;

struct SidePanelState {
    float width = 0;         // expanded width at content scale 1
    bool collapsed = false;  // the user's choice (kept); a narrow window may collapse it for them (not kept)
    bool operator==(const SidePanelState&) const = default;
};

struct Layout {
    SidePanelState left{280.0f, false};   // Controls
    SidePanelState right{300.0f, false};  // Scene
    bool ui_hidden = false;               // Tab: no panels at all
    bool left_last = false;  // the left panel was expanded or resized last: it keeps its width longest
    bool operator==(const Layout&) const = default;
};

// The panel sizes of a window at content scale 1 (multiplied by the scale).
constexpr float kStripWidth = 24.0f;      // a collapsed panel
constexpr float kMinPanelWidth = 200.0f;  // narrower is refused by its resize edge
constexpr float kMinViewportWidth = 240.0f;
constexpr float kMinViewportShare = 0.35f;  // of the window's width, whatever the panels ask for

// What the window shows this frame: each panel expanded (its width), collapsed (a strip) or
// absent (width 0), and the viewport between them.
struct LayoutFrame {
    float left = 0, right = 0;  // widths in window pixels
    bool left_open = false, right_open = false;
    float left_max = 0, right_max = 0;  // the widest each may be dragged to and still fit
    PixelRect viewport;
};

// The frame for a window of `width` x `height` pixels at content scale `scale`, with a right
// panel or without (rt-shot without --scene-panel). Panels never cover the viewport: when both do
// not fit, the one expanded or resized earlier shrinks to its minimum, then the other; only then
// does the earlier one collapse, then the other, and in a very narrow window the strips go too.
// The viewport is at least 1 x 1.
LayoutFrame arrange(const Layout& layout, int width, int height, float scale, bool has_right);

// The layout as the per-user state file keeps it ("left_width=280" lines), and back: lines that do
// not parse are ignored, and a width is kept within [kMinPanelWidth, kMaxPanelWidth] whatever the
// file says (arrange fits the panels into the window, whatever their widths).
constexpr float kMaxPanelWidth = 4096.0f;
std::string layout_text(const Layout& layout);
void read_layout(const std::string& text, Layout& layout);

}  // namespace rt
