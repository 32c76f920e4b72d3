#include "geometry/bounds.h"

#include <cmath>

namespace rt {
namespace {

Aabb padded(Aabb b) {
    const Vec3 scale = glm::max(glm::abs(b.lo), glm::abs(b.hi)) + (b.hi - b.lo);
    const Vec3 pad = scale * 1e-9 + 1e-300;
    b.lo -= pad;
    b.hi += pad;
    return b;
}

// Half-extent of a disc of radius r perpendicular to the unit vector a, per axis.
Vec3 disc_extent(const Vec3& a, double r) {
    return r * glm::sqrt(glm::max(Vec3(0.0), Vec3(1.0) - a * a));
}

}  // namespace

Aabb bounds_of(const SphereShape& s) {
    return padded({s.center - s.radius, s.center + s.radius});
}

Aabb bounds_of(const CylinderShape& c) {
    const Vec3 e = glm::abs(c.axis) * c.half_height + disc_extent(c.axis, c.radius);
    return padded({c.center - e, c.center + e});
}

Aabb bounds_of(const ConeShape& c) {
    const Vec3 base = c.center - c.axis * (c.height * 0.5);
    const Vec3 e = disc_extent(c.axis, c.radius);
    Aabb b{base - e, base + e};
    b.grow(c.apex);
    return padded(b);
}

}  // namespace rt
