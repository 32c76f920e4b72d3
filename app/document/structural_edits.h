// Adding and removing lights and objects: the change each makes, for the undo history, and where
// a new item goes.
#pragma once

#include <string>

#include "document/document.h"
#include "document/scene_change.h"
#include "lighting/prepared_scene.h"
#include "scene/scene.h"
#include "scene/scene_item.h"

namespace rt {

// The change that adds a new object of `kind` (sphere, plane, cylinder, cone) or light, placed
// where the view's centre ray meets the scene `lit` (the scene, prepared): off the surface along
// its normal by the new item's size, so it never lands inside or on top of another; 8 units ahead
// when the ray meets nothing. A light never lands inside a closed object. Coordinates are rounded
// to the digits the Scene panel shows. `added` gets the new item.
SceneChange adding(const Scene& scene, ItemKind kind, const Camera& view, const PreparedScene& lit,
                   SceneItem& added);
// The same, made in a state; returns the new item.
SceneItem add_item(EditState& state, ItemKind kind, const Camera& view, const PreparedScene& lit);

// Where adding puts an item of `kind` whose bounding radius is `clearance` (a light goes
// `clearance` before the first surface the centre ray meets; anything goes max(8, 2 * clearance)
// ahead when it meets nothing), before rounding.
Vec3 placement(ItemKind kind, const Camera& view, const PreparedScene& lit, double clearance);
// A position clamped to the format's range and rounded to the digits the Scene panel shows.
Vec3 rounded_position(const Vec3& p);

// The change that removes an object or light; "" on success, else why not (the format needs one
// light; a scene without objects is valid and renders the background).
std::string removing(const Scene& scene, SceneItem item, SceneChange& change);
// The same, made in a state.
std::string remove_item(EditState& state, SceneItem item);

}  // namespace rt
