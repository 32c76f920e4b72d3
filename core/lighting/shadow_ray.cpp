#include "lighting/shadow_ray.h"

namespace rt {

bool is_in_shadow(const Accel& accel, const Vec3& origin, const Vec3& target) {
    const ShadowSegment segment = shadow_segment(origin, target);
    if (segment.empty()) return false;
    const Ray ray{origin, segment.direction};
    const double t_max = segment.length;
    double t;
    ShapePart part;
    for (const PlaneShape& p : accel.planes)
        if (intersect(p, ray, 0.0, t_max, t)) return true;
    for (const SphereShape& s : accel.spheres)
        if (intersect(s, ray, 0.0, t_max, t)) return true;
    for (const CylinderShape& c : accel.cylinders)
        if (intersect(c, ray, 0.0, t_max, t, part)) return true;
    for (const ConeShape& c : accel.cones)
        if (intersect(c, ray, 0.0, t_max, t, part)) return true;
    return false;
}

}  // namespace rt
