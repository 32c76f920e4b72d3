#include "lighting/shadow_calc.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <vector>

#include "lighting/shadow_test.h"

namespace rt {
namespace {

using glm::dot;

double max_abs(const Vec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// A turn in [0, 2pi) hashed from the bits of a point (splitmix64 finaliser): neighbouring
// pixels get unrelated turns, and every pass of a frame the same one.
glm::dvec2 hashed_turn(const Vec3& p) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (double c : {p.x, p.y, p.z}) {
        std::uint64_t bits;
        std::memcpy(&bits, &c, sizeof bits);
        h ^= bits + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
        h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
        h ^= h >> 31;
    }
    const double angle = double(h >> 11) * 0x1p-53 * 2.0 * std::numbers::pi;
    return {std::cos(angle), std::sin(angle)};
}

// Where a LUT offset lands on the light: the seed disc lies in world XY; the others face the
// point, in an orthonormal frame around the direction to the light (Duff et al. 2017), turned
// about it per point for the rotated sampler.
struct DiscFrame {
    Vec3 t{1, 0, 0}, b{0, 1, 0};

    DiscFrame(const ShadowConfig& config, const Vec3& light_pos, const Vec3& origin) {
        const Vec3 to_light = light_pos - origin;
        const double len = glm::length(to_light);
        if (config.sampler == Sampler::seed || !(len > 0.0)) return;
        const Vec3 n = to_light / len;
        const double sign = std::copysign(1.0, n.z);
        const double a = -1.0 / (sign + n.z);
        const double c = n.x * n.y * a;
        t = Vec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
        b = Vec3(c, sign + n.y * n.y * a, -n.y);
        if (config.sampler == Sampler::rotated) {
            const glm::dvec2 turn = hashed_turn(origin);
            const Vec3 t0 = t;
            t = t0 * turn.x + b * turn.y;
            b = b * turn.x - t0 * turn.y;
        }
    }
    Vec3 place(const ShadowConfig& config, const Vec3& light_pos, int i) const {
        const glm::dvec2 off = config.lut->offsets[std::size_t(i)] * config.radius;
        return light_pos + t * off.x + b * off.y;
    }
};

// The shadow rays of one point toward one light.
struct ShadowRays {
    std::vector<Vec3> directions;  // unit
    std::vector<double> distances;
    std::vector<char> blocked;
};

// The volume shadow rays from `origin` to points within `spread` of the light fill: a box and,
// unless it would be too wide, the cone from the origin around the light's ball.
struct ShadowVolume {
    Aabb box;
    RayCone cone;
    bool has_cone = false;

    ShadowVolume(const Vec3& origin, const Vec3& light_pos, double spread) {
        box.grow(origin);
        box.grow(light_pos - spread);
        box.grow(light_pos + spread);
        const Vec3 pad = (glm::max(glm::abs(box.lo), glm::abs(box.hi)) + (box.hi - box.lo)) * 1e-9;
        box.lo -= pad;
        box.hi += pad;
        has_cone = make_ray_cone_to_ball(origin, light_pos, spread, cone);
    }
    // Planes that cut the box.
    bool cut_by(const PlaneShape& p) const {
        const Vec3 center = box.center(), half = (box.hi - box.lo) * 0.5;
        return std::abs(dot(p.normal, center - p.point)) <= dot(glm::abs(p.normal), half) * (1.0 + 1e-9);
    }
};

// Marks the rays that `test(direction, distance)` finds blocked; returns how many are left open.
template <class Test>
int mark_blocked(ShadowRays& rays, int open, Test&& test) {
    for (std::size_t i = 0; i < rays.blocked.size() && open > 0; ++i) {
        if (!rays.blocked[i] && test(rays.directions[i], rays.distances[i])) {
            rays.blocked[i] = 1;
            --open;
        }
    }
    return open;
}

// Tests every ray against every occluder, occluder by occluder, so that the terms of a sphere
// or plane that depend only on the shared origin are computed once. Each test is the same
// arithmetic as intersect(), so the answer equals is_in_shadow ray by ray.
int count_blocked(const Accel& accel, std::span<const std::uint32_t> planes,
                  std::span<const std::uint32_t> bounded, const Vec3& origin, ShadowRays& rays) {
    const int total = int(rays.directions.size());
    int open = total;
    double t;
    for (std::uint32_t i : planes) {
        const PlaneShape& p = accel.planes[i];
        const double term = plane_origin_term(p, origin);
        open = mark_blocked(
            rays, open, [&](const Vec3& d, double dist) { return intersect_from(p, term, d, 0.0, dist, t); });
    }
    for (std::uint32_t pos : bounded) {
        if (open == 0) break;
        const PrimId prim = accel.bounded[pos];
        if (prim.kind == ShapeKind::sphere) {
            const SphereShape& s = accel.spheres[prim.index];
            const SphereOriginTerms terms = sphere_origin_terms(s, origin);
            open = mark_blocked(rays, open, [&](const Vec3& d, double dist) {
                return intersect_from(s, terms, d, 0.0, dist, t);
            });
        } else {
            ShapePart part;
            open = mark_blocked(rays, open, [&](const Vec3& d, double dist) {
                return intersect_prim(accel, prim, Ray{origin, d}, 0.0, dist, t, part);
            });
        }
    }
    return total - open;
}

// Samples lie within radius * max_radius of the light, up to rounding.
double spread_of(const ShadowConfig& config) {
    return config.radius * config.lut->max_radius * (1.0 + 1e-9) + 1e-300;
}

}  // namespace

Vec3 shadow_ray_origin(const Vec3& point, const Vec3& normal, double bias) {
    const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * max_abs(point);
    return point + normal * std::max(bias, rounding);
}

Vec3 shadow_sample_position(const ShadowConfig& config, const Vec3& light_pos, const Vec3& origin, int i) {
    return DiscFrame(config, light_pos, origin).place(config, light_pos, i);
}

void gather_occluders(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                      const ShadowConfig& config, Occluders& out) {
    const ShadowVolume volume(origin, light_pos, spread_of(config));
    out.bounded.clear();
    out.planes.clear();
    if (volume.has_cone) {
        gather_in_cone(accel, volume.cone, volume.box, out.bounded);
    } else {
        gather_overlapping(accel, volume.box, out.bounded);
    }
    for (std::uint32_t i = 0; i < accel.planes.size(); ++i) {
        if (volume.cut_by(accel.planes[i])) out.planes.push_back(i);
    }
}

void gather_occluders_among(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                            const ShadowConfig& config, const Occluders& pool, Occluders& out) {
    const ShadowVolume volume(origin, light_pos, spread_of(config));
    out.bounded.clear();
    out.planes.clear();
    for (std::uint32_t pos : pool.bounded) {
        if (bounded_reaches(accel, pos, volume.has_cone ? &volume.cone : nullptr, volume.box))
            out.bounded.push_back(pos);
    }
    for (std::uint32_t i : pool.planes) {
        if (volume.cut_by(accel.planes[i])) out.planes.push_back(i);
    }
}

int count_blocked_by(const Accel& accel, std::span<const std::uint32_t> planes,
                     std::span<const std::uint32_t> bounded, const Vec3& origin, const Vec3& light_pos,
                     const ShadowConfig& config, int first, int end) {
    if (end <= first || (planes.empty() && bounded.empty())) return 0;
    const DiscFrame frame(config, light_pos, origin);
    thread_local ShadowRays rays;
    rays.directions.clear();
    rays.distances.clear();
    for (int i = first; i < end; ++i) {
        const Vec3 to = frame.place(config, light_pos, i) - origin;
        const double distance = glm::length(to);
        if (!(distance > 0.0)) continue;  // a sample at the origin is lit, as in is_in_shadow
        rays.directions.push_back(to / distance);
        rays.distances.push_back(distance);
    }
    rays.blocked.assign(rays.directions.size(), 0);
    return count_blocked(accel, planes, bounded, origin, rays);
}

int count_blocked_samples(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                          const ShadowConfig& config, int first, int end) {
    if (end <= first) return 0;
    if (accel.brute_force) {  // the reference: each ray against every shape
        const DiscFrame frame(config, light_pos, origin);
        int blocked = 0;
        for (int i = first; i < end; ++i)
            blocked += is_in_shadow(accel, origin, frame.place(config, light_pos, i));
        return blocked;
    }
    thread_local Occluders occluders;
    gather_occluders(accel, origin, light_pos, config, occluders);
    return count_blocked_by(accel, occluders.planes, occluders.bounded, origin, light_pos, config, first,
                            end);
}

double calculate_shadow_factor(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                               const ShadowConfig& config, std::uint64_t& shadow_rays) {
    const int n = config.samples_per_light();
    shadow_rays += std::uint64_t(n);
    return double(count_blocked_samples(accel, origin, light_pos, config, 0, n)) / double(n);
}

}  // namespace rt
