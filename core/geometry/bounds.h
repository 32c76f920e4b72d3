// Axis-aligned bounding boxes of the bounded shapes (planes have none).
#pragma once

#include <algorithm>
#include <limits>

#include "geometry/shapes.h"

namespace rt {

struct Aabb {
    Vec3 lo{kEmptyLo};
    Vec3 hi{kEmptyHi};

    static constexpr double kEmptyLo = 1e300;
    static constexpr double kEmptyHi = -1e300;

    void grow(const Vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Aabb& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return lo.x > hi.x; }
    Vec3 center() const { return (lo + hi) * 0.5; }
    double surface_area() const {
        if (empty()) return 0.0;
        const Vec3 e = hi - lo;
        return 2.0 * (e.x * e.y + e.y * e.z + e.z * e.x);
    }
    bool overlaps(const Aabb& b) const {
        return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y && lo.z <= b.hi.z &&
               b.lo.z <= hi.z;
    }
};

// A box in floats rounded outward, in half the bytes of an Aabb: it holds the box it was made
// from, and the culling tests convert it back to double exactly, so they stay conservative. Values
// beyond float's range (and NaN) become infinite. Rounding outward commutes with Aabb::grow: the
// box around two rounded boxes is the rounded box around the two.
struct FloatBox {
    float lo[3] = {kEmptyLo, kEmptyLo, kEmptyLo};
    float hi[3] = {kEmptyHi, kEmptyHi, kEmptyHi};

    // FloatBox(Aabb{}): Aabb's empty bounds rounded outward.
    static constexpr float kEmptyLo = std::numeric_limits<float>::max(), kEmptyHi = -kEmptyLo;

    FloatBox() = default;
    explicit FloatBox(const Aabb& box);
    Aabb aabb() const { return {Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])}; }
    bool operator==(const FloatBox&) const = default;
};

// The largest float at most v, and the smallest at least v.
float round_down(double v);
float round_up(double v);

// Tight boxes, padded by a relative epsilon so that rounding in the slab test never culls a
// hit that the exact shape test accepts.
Aabb bounds_of(const SphereShape& s);
Aabb bounds_of(const CylinderShape& c);
Aabb bounds_of(const ConeShape& c);

// The box around every object, planes by their points. Lights are left out (a distant sun says
// nothing about the size of the geometry), and so is the camera, so moving it never changes shading.
Aabb scene_bounds(const Scene& scene);

// The largest coordinate magnitude of the objects' box and the camera: hit points computed from
// primary rays carry rounding errors of a few ulps of this.
double coordinate_scale(const Scene& scene);

}  // namespace rt
