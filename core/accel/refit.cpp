#include "accel/refit.h"

#include <algorithm>

namespace rt {
namespace {

PrimId prim_of(SceneItem item) {
    const auto index = std::uint32_t(item.index);
    switch (item.kind) {
        case ItemKind::sphere:
            return {ShapeKind::sphere, index};
        case ItemKind::cylinder:
            return {ShapeKind::cylinder, index};
        case ItemKind::cone:
            return {ShapeKind::cone, index};
        default:
            return {ShapeKind::plane, index};
    }
}

// The first leaf-order position under `node`: that of its leftmost leaf (nodes are stored depth
// first, an interior node's left child right after it).
std::uint32_t first_position(const Bvh& bvh, std::uint32_t node) {
    while (!bvh.nodes[node].leaf()) ++node;
    return bvh.nodes[node].offset;
}

// The nodes from the root down to the leaf holding leaf-order position `pos`.
int path_to(const Bvh& bvh, std::uint32_t pos, std::uint32_t (&path)[kMaxBvhDepth]) {
    int depth = 0;
    std::uint32_t node = 0;
    for (;;) {
        path[depth++] = node;
        const BvhNode& n = bvh.nodes[node];
        if (n.leaf()) return depth;
        node = pos >= first_position(bvh, n.offset) ? n.offset : node + 1;
    }
}

}  // namespace

void refit_object(Accel& accel, const Scene& scene, SceneItem item) {
    const PrimId prim = prim_of(item);
    switch (item.kind) {
        case ItemKind::sphere:
            accel.spheres[item.index] = make_shape(scene.spheres[item.index]);
            break;
        case ItemKind::cylinder:
            accel.cylinders[item.index] = make_shape(scene.cylinders[item.index]);
            break;
        case ItemKind::cone:
            accel.cones[item.index] = make_shape(scene.cones[item.index]);
            break;
        case ItemKind::plane:  // unbounded: not in the tree
            accel.planes[item.index] = make_shape(scene.planes[item.index]);
            accel.plane_scales[item.index] = plane_scale(scene.planes[item.index]);
            return;
        default:
            return;
    }
    const auto found = std::find(accel.bounded.begin(), accel.bounded.end(), prim);
    const auto pos = std::uint32_t(found - accel.bounded.begin());
    accel.bounded_balls[pos] = FloatBall(bounding_sphere(accel, prim));
    if (prim.kind == ShapeKind::cylinder) accel.cylinder_boxes[prim.index] = FloatBox(bounds_of(accel, prim));
    if (prim.kind == ShapeKind::cone) accel.cone_boxes[prim.index] = FloatBox(bounds_of(accel, prim));
    if (accel.bvh.nodes.empty()) return;

    // The nodes' boxes as build_accel makes them: a leaf's rounds its items' double boxes, and
    // an interior node's, the box around its children's, equals the rounded box around its items'.
    std::uint32_t path[kMaxBvhDepth];
    Bvh& bvh = accel.bvh;
    for (int i = path_to(bvh, pos, path) - 1; i >= 0; --i) {
        const std::uint32_t node = path[i];
        BvhNode& n = bvh.nodes[node];
        Aabb box;
        if (n.leaf()) {
            for (std::uint32_t k = n.offset; k < n.offset + n.count; ++k)
                box.grow(bounds_of(accel, accel.bounded[k]));
        } else {
            box = bvh.nodes[node + 1].box.aabb();
            box.grow(bvh.nodes[n.offset].box.aabb());
        }
        n.box = FloatBox(box);
        accel.node_balls[node] = FloatBall(node_sphere(n.box.aabb()));
    }
}

}  // namespace rt
