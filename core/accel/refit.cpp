#include "accel/refit.h"

#include <algorithm>

namespace rt {
namespace {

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

// Refits the boxes of the nodes from the root down to the leaf holding position `pos`, as
// build_accel makes them: a leaf's rounds its items' double boxes, and an interior node's, the box
// around its children's, equals the rounded box around its items'.
void refit_path(Accel& accel, std::uint32_t pos) {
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

bool holds(const Aabb& outer, const Aabb& inner) {
    return glm::all(glm::lessThanEqual(outer.lo, inner.lo)) &&
           glm::all(glm::lessThanEqual(inner.hi, outer.hi));
}

// The leaf a box would enlarge least, going down from the root to the child it enlarges less.
std::uint32_t best_leaf(const Bvh& bvh, const Aabb& box) {
    auto growth = [&](std::uint32_t node) {
        Aabb grown = bvh.nodes[node].box.aabb();
        const double before = grown.surface_area();
        grown.grow(box);
        return grown.surface_area() - before;
    };
    std::uint32_t node = 0;
    while (!bvh.nodes[node].leaf()) {
        const std::uint32_t right = bvh.nodes[node].offset;
        node = growth(right) < growth(node + 1) ? right : node + 1;
    }
    return node;
}

// Moves the item at leaf-order position `pos` from leaf `from` to the end of leaf `to`: the items
// between shift by one place, and so do the ranges of the leaves between. Returns its new position.
std::uint32_t move_item(Accel& accel, std::uint32_t pos, std::uint32_t from, std::uint32_t to) {
    std::vector<BvhNode>& nodes = accel.bvh.nodes;
    const std::uint32_t first = nodes[from].offset, target = nodes[to].offset;
    const std::uint32_t end = target + nodes[to].count;
    auto rotate = [&](std::uint32_t a, std::uint32_t middle, std::uint32_t b) {
        std::rotate(accel.bounded.begin() + a, accel.bounded.begin() + middle, accel.bounded.begin() + b);
        std::rotate(accel.bounded_balls.begin() + a, accel.bounded_balls.begin() + middle,
                    accel.bounded_balls.begin() + b);
    };
    const bool later = target > first;
    if (later) {
        rotate(pos, pos + 1, end);  // the item ends last in `to`
    } else {
        rotate(end, pos, pos + 1);  // the item follows `to`'s last
    }
    for (BvhNode& n : nodes) {
        if (!n.leaf()) continue;
        if (later && n.offset > first && n.offset <= target) --n.offset;
        if (!later && n.offset > target && n.offset <= first) ++n.offset;
    }
    --nodes[from].count;
    ++nodes[to].count;
    return later ? end - 1 : end;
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

    // An object moved out of its leaf's box joins the leaf it enlarges least, so that a drag across
    // the scene leaves no long boxes behind; its old leaf keeps at least one item.
    std::uint32_t path[kMaxBvhDepth];
    const std::uint32_t from = path[path_to(accel.bvh, pos, path) - 1];
    const Aabb box = bounds_of(accel, prim);
    const BvhNode& leaf = accel.bvh.nodes[from];
    if (leaf.count > 1 && !holds(leaf.box.aabb(), box)) {
        const std::uint32_t to = best_leaf(accel.bvh, box);
        if (to != from && accel.bvh.nodes[to].count < UINT16_MAX) {
            const std::uint32_t moved = move_item(accel, pos, from, to);
            refit_path(accel, accel.bvh.nodes[from].offset);
            refit_path(accel, moved);
            return;
        }
    }
    refit_path(accel, pos);
}

}  // namespace rt
