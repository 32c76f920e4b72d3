// Edits without a rebuild: one object's shape is replaced in place and the BVH boxes on its path
// are refitted (or it moves to another leaf). A refitted tree may be looser than a fresh build's
// and so slower to traverse, but it answers every query exactly as a fresh one does: hits are
// found by exact shape tests and ties go to the lowest PrimId (accel.h), so what a tree looks like
// never shows in an image.
#pragma once

#include "accel/accel.h"
#include "scene/scene_item.h"

namespace rt {

// Rewrites the object `item` (a sphere, plane, cylinder or cone of `scene`, which has as many
// objects of each kind as the scene `accel` was built from) and refits the boxes of the BVH nodes
// above it: afterwards `accel` is what build_accel(scene) would be but for the tree's shape.
// A shape that left its leaf's box joins the leaf its box enlarges least (its old leaf keeps at
// least one shape), so that dragging it across the scene leaves no long boxes behind. Costs a scan
// of the bounded list for the shape's leaf position plus the squared tree depth, and after a move
// to another leaf a shift of the leaf-order lists between the two leaves and a pass over the nodes
// (at 1M spheres 0.2 ms for a refit, up to 14 ms for a move across the field).
void refit_object(Accel& accel, const Scene& scene, SceneItem item);

}  // namespace rt
