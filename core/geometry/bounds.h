// Axis-aligned bounding boxes of the bounded shapes (planes have none).
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>

#include "geometry/lanes.h"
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
    explicit FloatBox(const Aabb& box);  // below
    Aabb aabb() const { return {Vec3(lo[0], lo[1], lo[2]), Vec3(hi[0], hi[1], hi[2])}; }
    bool operator==(const FloatBox&) const = default;
};

// The largest float at most each of four doubles, lane by lane, without a branch (a build
// rounds millions, about half of them down): beyond float's range (and NaN) as below.
using Floats4 = float __attribute__((vector_size(16)));
inline Floats4 round_down(Lanes4 v) {
    using Bits4 = std::int32_t __attribute__((vector_size(16)));
    constexpr double kMax = std::numeric_limits<float>::max();
    const Lanes4 inf = Lanes4{} + std::numeric_limits<double>::infinity();
    v = v > kMax ? Lanes4{} + kMax : v;
    v = v > -kMax ? v : -inf;  // also NaN: holds all
    const Floats4 f = __builtin_convertvector(v, Floats4);
    const Bits4 above = __builtin_convertvector(__builtin_convertvector(f, Lanes4) > v, Bits4);
    // The float below f: its bits one step toward -infinity, -0 for +0 first (-infinity stays,
    // as it never lies above v).
    const Bits4 bits = Bits4(f) | ((f == 0.0f) & std::numeric_limits<std::int32_t>::min());
    const Bits4 below = bits - ((bits >> 31) | 1);
    return Floats4(above ? below : Bits4(f));
}

// The largest float at most v, and the smallest at least v.
inline float round_down(double v) {
    return round_down(Lanes4{} + v)[0];
}
inline float round_up(double v) {
    return -round_down(-v);
}

inline FloatBox::FloatBox(const Aabb& box) {
    const Floats4 l = round_down(Lanes4{box.lo.x, box.lo.y, box.lo.z, 0.0});
    const Floats4 h = -round_down(Lanes4{-box.hi.x, -box.hi.y, -box.hi.z, 0.0});
    for (int i = 0; i < 3; ++i) lo[i] = l[i], hi[i] = h[i];
}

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
