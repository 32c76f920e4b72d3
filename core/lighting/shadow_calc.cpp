#include "lighting/shadow_calc.h"

#include "lighting/shadow_test.h"

#include <cmath>
#include <limits>
#include <vector>

namespace rt {
namespace {

using glm::dot;

// An orthonormal frame around the unit vector n (Duff et al. 2017, branch-free and continuous
// except on one half-axis), so the disc faces the point that looks at it.
void frame_around(const Vec3& n, Vec3& t, Vec3& b) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double c = n.x * n.y * a;
    t = Vec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = Vec3(c, sign + n.y * n.y * a, -n.y);
}

double max_abs(const Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

struct Occluders {
    std::vector<std::uint32_t> bounded;  // positions in Accel::bounded
    std::vector<std::uint32_t> planes;
};

// Everything that can block a ray from `origin` to any of `targets`: the rays lie in the box
// around them, so only shapes whose boxes overlap it (and planes that cut it) are candidates.
void gather_occluders(const Accel& accel, const Vec3& origin, const std::vector<Vec3>& targets, Occluders& out) {
    Aabb box;
    box.grow(origin);
    for (const Vec3& t : targets) box.grow(t);
    const Vec3 pad = (glm::max(glm::abs(box.lo), glm::abs(box.hi)) + (box.hi - box.lo)) * 1e-9;
    box.lo -= pad;
    box.hi += pad;
    out.bounded.clear();
    out.planes.clear();
    gather_overlapping(accel, box, out.bounded);
    const Vec3 center = box.center(), half = (box.hi - box.lo) * 0.5;
    for (std::uint32_t i = 0; i < accel.planes.size(); ++i) {
        const PlaneShape& p = accel.planes[i];
        const double reach = dot(glm::abs(p.normal), half);
        if (std::abs(dot(p.normal, center - p.point)) <= reach * (1.0 + 1e-9)) out.planes.push_back(i);
    }
}

bool blocked_by(const Accel& accel, const Occluders& occ, const Ray& ray, double distance) {
    double t;
    ShapePart part;
    for (std::uint32_t i : occ.planes) {
        if (intersect(accel.planes[i], ray, 0.0, distance, t)) return true;
    }
    for (std::uint32_t pos : occ.bounded) {
        if (intersect_prim(accel, accel.bounded[pos], ray, 0.0, distance, t, part)) return true;
    }
    return false;
}

}  // namespace

Vec3 shadow_ray_origin(const Vec3& point, const Vec3& normal, double bias) {
    const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * max_abs(point);
    return point + normal * std::max(bias, rounding);
}

Vec3 shadow_sample_position(const ShadowConfig& config, const Vec3& light_pos, const Vec3& origin, int i) {
    const glm::dvec2 off = config.lut->offsets[std::size_t(i)] * config.radius;
    if (config.sampler == Sampler::seed) return light_pos + Vec3(off.x, off.y, 0.0);  // world XY disc
    const Vec3 to_light = light_pos - origin;
    const double len = glm::length(to_light);
    if (!(len > 0.0)) return light_pos;
    Vec3 t, b;
    frame_around(to_light / len, t, b);
    return light_pos + t * off.x + b * off.y;
}

int count_blocked_samples(const Accel& accel, const Vec3& origin, const Vec3& light_pos, const ShadowConfig& config,
                          int first, int end) {
    if (end <= first) return 0;
    if (!accel.use_bvh) {  // few shapes: test each ray against all of them
        int blocked = 0;
        for (int i = first; i < end; ++i) {
            blocked += is_in_shadow(accel, origin, shadow_sample_position(config, light_pos, origin, i));
        }
        return blocked;
    }
    thread_local std::vector<Vec3> targets;
    thread_local Occluders occluders;
    targets.clear();
    for (int i = first; i < end; ++i) targets.push_back(shadow_sample_position(config, light_pos, origin, i));
    gather_occluders(accel, origin, targets, occluders);
    if (occluders.bounded.empty() && occluders.planes.empty()) return 0;
    int blocked = 0;
    for (const Vec3& target : targets) {
        const Vec3 to = target - origin;
        const double distance = glm::length(to);
        if (distance > 0.0) blocked += blocked_by(accel, occluders, Ray{origin, to / distance}, distance);
    }
    return blocked;
}

double calculate_shadow_factor(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                               const ShadowConfig& config, std::uint64_t& shadow_rays) {
    const int n = config.samples_per_light();
    shadow_rays += std::uint64_t(n);
    return double(count_blocked_samples(accel, origin, light_pos, config, 0, n)) / double(n);
}

}  // namespace rt
