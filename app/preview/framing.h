// "Frame the selection" (F): the sphere that stands for the selected items (or the whole scene)
// and the camera that shows it at the image's centre filling about half the view. Pure maths, no
// window, so tests can check it.
#pragma once

#include <optional>
#include <vector>

#include "accel/accel.h"  // BoundingSphere
#include "scene/scene.h"
#include "scene/scene_item.h"

namespace rt {

// A light is a point and a plane has no bounds (it is framed by its point): either stands as a
// sphere this fraction of the size of the scene's bounded objects (1 unit without any).
constexpr double kPointFraction = 0.05;

// The sphere around `items` (objects and lights; the ambient and the camera add nothing): a
// sphere object is its own, a cylinder or cone the sphere through its caps' rims, a light or a
// plane's point one of kPointFraction of the scene. Several items: the sphere around their
// spheres' box. No items: the whole scene's bounded objects and lights (the planes' points when it
// has nothing else). None when there is nothing to frame.
std::optional<BoundingSphere> framing_sphere(const Scene& scene, const std::vector<SceneItem>& items);

// What orbiting turns about while `items` are selected: the centre of the box of their centres
// (a light's position, a plane's point); none when none of them is an object or a light. Costs
// what the items do, at any scene size.
std::optional<Vec3> selection_center(const Scene& scene, const std::vector<SceneItem>& items);

// `camera` moved, its direction and field of view kept, so that the sphere's centre lies on the
// view axis ahead of it and its outline spans half the smaller of the width x height image's two
// extents.
Camera framing_camera(const Camera& camera, const BoundingSphere& sphere, int width, int height);

}  // namespace rt
