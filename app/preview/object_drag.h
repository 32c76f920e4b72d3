// Moving and sizing the selection in the image, in pure maths (no window, no GL) so tests can check
// that the dragged point follows the cursor. Pixel coordinates are continuous, as project_point
// (render/pick.h) gives them: pixel (x, y) spans [x, x + 1) x [y, y + 1), y down.
#pragma once

#include <optional>

#include "geometry/ray.h"
#include "render/camera.h"
#include "scene/scene.h"
#include "scene/scene_item.h"

namespace rt {

// What a drag may change: the plane through the item's anchor parallel to the image (free), one
// world axis (X, Y or Z held or tapped), or the horizontal plane through it (Shift).
enum class DragAxis { free, x, y, z, horizontal };

// The point a drag moves: a sphere's, cylinder's or cone's centre, a plane's point, a light's
// position; none for the camera and the ambient light.
std::optional<Vec3> item_anchor(const Scene& scene, SceneItem item);
// Moves the item so its anchor is `anchor` (nothing for an item without one).
void set_item_anchor(Scene& scene, SceneItem item, const Vec3& anchor);

// `p` clamped to the parser's range and rounded to the digits the Scene panel shows.
Vec3 rounded_anchor(const Vec3& p);

// The ray from the camera through continuous pixel (px, py): project_point's inverse.
Ray pixel_ray(const CameraBasis& camera, double px, double py);

// Where a drag from pixel `press` to pixel `now` puts an anchor that was at `start` when the
// button went down: the anchor moves by what the cursor's ray moved on the drag's plane (or, for
// an axis, on the line through `start`), so on the free plane `start`'s projection follows the
// cursor exactly. Coordinates stay in the parser's range and are rounded to the digits the Scene
// panel shows. None when the cursor's ray does not meet the plane in front of the camera (a
// horizontal plane seen edge-on): the caller keeps the last position.
std::optional<Vec3> dragged_anchor(const CameraBasis& camera, const Vec3& start, DragAxis axis,
                                   double press_x, double press_y, double now_x, double now_y);

// The direction a ring drag turns: a plane's normal, a cylinder's or cone's axis, the camera's
// direction; none for others.
std::optional<Vec3> item_direction(const Scene& scene, SceneItem item);
void set_item_direction(Scene& scene, SceneItem item, const Vec3& direction);

// A ring drag around the anchor's pixel (`centre_x`, `centre_y`) from `press` to `now` turns
// `start` by the angle the cursor swept around it: about the view axis (free; clockwise on
// screen turns clockwise) or about the world axis given. The result is unit length.
Vec3 turned_direction(const CameraBasis& camera, const Vec3& start, DragAxis axis, double centre_x,
                      double centre_y, double press_x, double press_y, double now_x, double now_y);

// Ctrl+wheel and Ctrl+Shift+wheel: the diameter (or the height, `height`) of a sphere, cylinder or
// cone scaled by kSizeStep per wheel step, within the parser's range and rounded to the field's
// digits; false for other items.
constexpr double kSizeStep = 1.1;
bool resize_item(Scene& scene, SceneItem item, double steps, bool height);

}  // namespace rt
