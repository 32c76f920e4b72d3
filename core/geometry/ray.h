// A ray and the record of the nearest hit found along it.
#pragma once

#include <cstdint>
#include <limits>

#include "scene/scene.h"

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
