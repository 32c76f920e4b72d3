#include "geometry/bounds.h"

#include <cmath>
#include <limits>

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

Aabb scene_bounds(const Scene& scene) {
    Aabb box;
    for (const auto& s : scene.spheres) box.grow(bounds_of(make_shape(s)));
    for (const auto& c : scene.cylinders) box.grow(bounds_of(make_shape(c)));
    for (const auto& c : scene.cones) box.grow(bounds_of(make_shape(c)));
    for (const auto& p : scene.planes) box.grow(p.point);
    return box;
}

double coordinate_scale(const Scene& scene) {
    const Aabb box = scene_bounds(scene);
    Vec3 m = glm::abs(scene.camera.position);
    if (!box.empty()) m = glm::max(m, glm::max(glm::abs(box.lo), glm::abs(box.hi)));
    return std::max({m.x, m.y, m.z});
}

}  // namespace rt
