// The handles drawn on the selection in the image: three axis arrows and a centre handle that
// move it (object_drag.h), and a ring that turns its direction (planes, cylinders and cones; the
// scene camera has the ring alone, around the image's centre).
// Drawn with ImGui's background draw list, over the image and under the panels, with a dark
// outline under every stroke so they read on light and dark backgrounds; sized by the content
// scale. Coordinates are the window's (ImGui's), origin top-left.
#pragma once

#include <optional>

#include "preview/object_drag.h"
#include "ui/widget_rects.h"

namespace rt {

enum class GizmoPart { none, centre, x, y, z, ring };

struct Gizmo {
    float x = 0, y = 0;    // the anchor on screen
    float tip[3][2] = {};  // the X, Y and Z arrows' tips
    bool arrow[3] = {};    // an arrow pointing at the viewer is too short to grab: not drawn
    bool ring = false;     // the item has a direction to turn
    float handle = 0, ring_radius = 0, width = 0;  // sizes in window pixels
};

// Where the image is in the window: window = origin + render pixel * scale.
struct ImageOnScreen {
    float x = 0, y = 0, scale = 1;
};

// The gizmo of an item whose anchor is `anchor`, seen by `camera` (the render's pixels); none
// when the anchor is behind the camera.
std::optional<Gizmo> make_gizmo(const CameraBasis& camera, const Vec3& anchor, bool turns,
                                const ImageOnScreen& image, float content_scale);

// The part under window point (x, y): the centre handle first, then the arrows, then the ring.
GizmoPart gizmo_part_at(const Gizmo& gizmo, float x, float y);

// Draws it, `hot` (hovered or dragged) brighter; notes "gizmo.centre", "gizmo.x" (the arrow's
// tip), ..., "gizmo.ring" (its rightmost point) in `rects` for scripts.
void draw_gizmo(const Gizmo& gizmo, GizmoPart hot, WidgetRects& rects);

// The drag constraint of a part: an arrow is its axis, the rest free.
DragAxis axis_of(GizmoPart part);

}  // namespace rt
