// A ray and the record of the nearest hit found along it.
#pragma once

#include <cstdint>
#include <limits>

#include "scene/scene.h"
#include "scene/scene_item.h"

namespace rt {

struct Ray {
    Vec3 origin{0.0};
    Vec3 direction{0.0, 0.0, 1.0};  // unit length
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Two plane hits whose distances along a ray differ by less than this fraction tie (Hit::closer).
constexpr double kPlaneTie = 1e-9;

enum class ShapeKind : std::uint8_t { sphere, plane, cylinder, cone };

// Which part of a capped shape was hit: its side, the cap at +axis or the cap at -axis.
enum class ShapePart : std::uint8_t { side, top_cap, bottom_cap };

// A primitive reference: its kind and index into that kind's array.
struct PrimId {
    ShapeKind kind = ShapeKind::sphere;
    std::uint32_t index = 0;
    // A total order used to break ties between hits at exactly the same distance, so that every
    // traversal (BVH, candidate list or linear scan) picks the same primitive.
    std::uint64_t order() const { return (std::uint64_t(kind) << 32) | index; }
    bool operator==(const PrimId&) const = default;
};

// A primitive's kind in the scene model and back: the object kinds stand in the same order in
// both enums, so each way is one addition.
static_assert(int(ItemKind::plane) - int(ItemKind::sphere) == int(ShapeKind::plane) &&
              int(ItemKind::cylinder) - int(ItemKind::sphere) == int(ShapeKind::cylinder) &&
              int(ItemKind::cone) - int(ItemKind::sphere) == int(ShapeKind::cone));
inline constexpr ItemKind item_kind(ShapeKind kind) {
    return ItemKind(int(ItemKind::sphere) + int(kind));
}
inline constexpr ShapeKind shape_kind(ItemKind object) {  // object: is_object(object)
    return ShapeKind(int(object) - int(ItemKind::sphere));
}
inline constexpr SceneItem item_of(PrimId prim) {
    return {item_kind(prim.kind), prim.index};
}
inline constexpr PrimId prim_of(SceneItem object) {
    return {shape_kind(object.kind), std::uint32_t(object.index)};
}

struct Hit {
    double t = kInfinity;
    PrimId prim;
    ShapePart part = ShapePart::side;

    bool found() const { return t < kInfinity; }
    // True when a hit at `t2` on `prim2` should replace this one. Two planes within a relative 1e-9
    // of each other count as a tie: coincident planes (the same plane written through other points,
    // or with its normal flipped) differ only by rounding, and the lower one must win at every pixel
    // rather than whichever rounding favours. Planes are tested in index order, so it is the incumbent.
    bool closer(double t2, PrimId prim2) const {
        if (t2 < t) {
            const bool plane_tie = prim.kind == ShapeKind::plane && prim2.kind == ShapeKind::plane &&
                                   prim.order() < prim2.order() && t2 >= t * (1.0 - kPlaneTie);
            return !plane_tie;
        }
        return t2 == t && prim2.order() < prim.order();
    }
};

}  // namespace rt
