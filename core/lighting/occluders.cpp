#include "lighting/occluders.h"

#include <algorithm>
#include <cmath>

#include "geometry/lanes.h"

namespace rt {
namespace {

using glm::dot;

double max_abs(const Vec3& v) {
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// `origins` grown by the light's ball and padded for rounding: it holds every shadow ray from
// the origins to the light, and the box of any point inside `origins`.
Aabb padded_box_to_light(Aabb box, const Vec3& light_pos, double spread) {
    box.grow(light_pos - spread);
    box.grow(light_pos + spread);
    const Vec3 pad = (glm::max(glm::abs(box.lo), glm::abs(box.hi)) + (box.hi - box.lo)) * 1e-9;
    box.lo -= pad;
    box.hi += pad;
    return box;
}

// The volume shadow rays from `origin` to points within `spread` of the light fill: a box and,
// unless it would be too wide, the cone from the origin around the light's ball.
struct ShadowVolume {
    Aabb box;
    RayCone cone;
    bool has_cone = false;
    double spread;

    ShadowVolume(const Vec3& origin, const Vec3& light_pos, double spread) : spread(spread) {
        box.grow(origin);
        box = padded_box_to_light(box, light_pos, spread);
        has_cone = make_ray_cone_to_ball(origin, light_pos, spread, cone);
    }
};

// The hull that holds the shadow rays from a box of origins to points within `spread` of the
// light: of the box's ball and the light's. The pad, far above rounding, keeps the shapes whose
// rounded ray tests could find a hit.
BallHull hull_to_light(const Aabb& origins, const Vec3& light_pos, double spread) {
    const Vec3 center = origins.center();
    const double ball = 0.5 * glm::length(origins.hi - origins.lo);
    const double pad = 1e-7 * (glm::length(light_pos - center) + ball + spread + max_abs(center));
    return {{center, ball + pad}, {light_pos, spread + pad}};
}

// Whether some point within `spread` of the light lies on the plane or on its other side than
// an origin on the positive side (`origin_above`) or the negative one, up to `margin`.
bool light_may_cross(const PlaneShape& p, const Vec3& light_pos, double spread, bool origin_above,
                     double margin) {
    const double light_side = dot(light_pos - p.point, p.normal);
    const double light_reach = spread * dot(glm::abs(p.normal), Vec3(1.0));  // at least spread * |n|
    return origin_above ? light_side - light_reach <= margin : light_side + light_reach >= -margin;
}

// Whether a plane can block a ray from `origin` to a point within `spread` of the light: only if
// it separates them. The ray test finds t = term / (n.d) with term = (point - origin).n, so
// an origin on the plane (term 0) is never blocked by it, and an origin on the positive side
// (term < 0) only toward samples at or below the plane. The margin, far above rounding,
// keeps the test conservative.
bool plane_may_block(const Accel& accel, std::uint32_t plane, const Vec3& origin, const Vec3& light_pos,
                     double spread) {
    const PlaneShape& p = accel.planes[plane];
    const double term = plane_origin_term(p, origin);
    if (term == 0.0) return false;
    const double margin = 1e-9 * (max_abs(light_pos) + max_abs(origin) + accel.plane_scales[plane] + spread);
    return light_may_cross(p, light_pos, spread, term < 0.0, margin);
}

// plane_may_block for some origin in `box`, conservatively: false only when it is false for
// every point of the box (all of it strictly on one side, the light's ball too, by a margin at
// least the one plane_may_block uses).
bool plane_may_block_box(const Accel& accel, std::uint32_t plane, const Aabb& box, const Vec3& light_pos,
                         double spread) {
    const PlaneShape& p = accel.planes[plane];
    const double box_scale = std::max(max_abs(box.lo), max_abs(box.hi));
    const double margin = 1e-9 * (max_abs(light_pos) + box_scale + accel.plane_scales[plane] + spread);
    const double center_side = dot(box.center() - p.point, p.normal);
    const double reach = dot(glm::abs(p.normal), (box.hi - box.lo) * 0.5);
    if (center_side - reach > margin) return light_may_cross(p, light_pos, spread, true, margin);
    if (center_side + reach < -margin) return light_may_cross(p, light_pos, spread, false, margin);
    return true;
}

// reaches_into(cone, ball) for the cone from `origin` around the light's ball (as
// make_ray_cone_to_ball makes it), four balls at a time and without its square roots and
// divisions, whose latency showed in profiles: with the axis A = light - origin left unnormalised
// (|A| = D), v = centre - origin and s the light's radius padded for rounding, proj D = v.A,
// sin(a) D = s and cos^2(a) D^2 = D^2 - s^2, so every comparison is scaled by D or D^2.
class RaysCone {
public:
    RaysCone(const Vec3& origin, const Vec3& light_pos, double spread)
        : origin_(origin), axis_(light_pos - origin) {
        length_sq_ = glm::dot(axis_, axis_);
        // Rounding: the light's ball padded by far more than these terms' errors (an angle of
        // at least 1e-6, as widen_cone's); the length's one root is off the filter's path.
        const double length = std::sqrt(length_sq_);
        const double scale = length + spread + max_abs(origin);
        reach_ = (length + spread) * (1.0 + 1e-9);
        spread_ = spread + 1e-6 * scale;
        cos_sq_d_sq_ = length_sq_ - spread_ * spread_;
    }
    Mask4 reaches(Lanes4 x, Lanes4 y, Lanes4 z, Lanes4 r) const {
        const Lanes4 vx = x - origin_.x, vy = y - origin_.y, vz = z - origin_.z;
        const Lanes4 proj_d = (vx * axis_.x + vy * axis_.y) + vz * axis_.z;
        const Lanes4 dist_sq = (vx * vx + vy * vy) + vz * vz, r_sq = r * r;
        const Lanes4 reach = reach_ + r;
        const Lanes4 lhs_d = proj_d + spread_ * r;
        const Mask4 in_front = (proj_d >= 0.0) | (r_sq * length_sq_ >= proj_d * proj_d);  // proj >= -r
        const Mask4 in_cone =
            (dist_sq <= reach * reach) & (lhs_d >= 0.0) & (lhs_d * lhs_d >= cos_sq_d_sq_ * (dist_sq - r_sq));
        // A light ball holding the origin: every ray direction, so every ball.
        const Mask4 everywhere = Mask4{} - std::int64_t(cos_sq_d_sq_ <= 0.0);
        return (in_front & ((dist_sq <= r_sq) | in_cone)) | everywhere;
    }

private:
    Vec3 origin_, axis_;
    double length_sq_, reach_, spread_, cos_sq_d_sq_;
};

// Samples of every set lie within reach() of the light, up to rounding.
double spread_of(const ShadowConfig& config) {
    return config.reach() * (1.0 + 1e-9) + 1e-300;
}

}  // namespace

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
        if (plane_may_block(accel, i, origin, light_pos, volume.spread)) out.planes.push_back(i);
    }
}

void set_pool_balls(const Accel& accel, OccluderPool& pool) {
    const std::size_t n = pool.bounded.size();
    for (auto* v : {&pool.ball_x, &pool.ball_y, &pool.ball_z, &pool.ball_r})
        v->assign(PoolView::padded(n), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const BoundingSphere ball = accel.bounded_balls[pool.bounded[i]].ball();
        pool.ball_x[i] = ball.center.x;
        pool.ball_y[i] = ball.center.y;
        pool.ball_z[i] = ball.center.z;
        pool.ball_r[i] = ball.radius;
    }
}

PoolArena::Range PoolArena::add(const OccluderPool& pool) {
    const Range range{std::uint32_t(used), std::uint32_t(pool.bounded.size()), std::uint32_t(planes.size()),
                      std::uint32_t(pool.planes.size())};
    const std::size_t lanes = pool.ball_x.size();
    make_room(lanes);
    std::copy(pool.bounded.begin(), pool.bounded.end(), bounded.begin() + std::ptrdiff_t(used));
    std::copy(pool.ball_x.begin(), pool.ball_x.end(), x.begin() + std::ptrdiff_t(used));
    std::copy(pool.ball_y.begin(), pool.ball_y.end(), y.begin() + std::ptrdiff_t(used));
    std::copy(pool.ball_z.begin(), pool.ball_z.end(), z.begin() + std::ptrdiff_t(used));
    std::copy(pool.ball_r.begin(), pool.ball_r.end(), r.begin() + std::ptrdiff_t(used));
    used += lanes;
    planes.insert(planes.end(), pool.planes.begin(), pool.planes.end());
    return range;
}

void PoolArena::clear() {
    used = 0;
    planes.clear();
}

void PoolArena::make_room(std::size_t lanes) {
    if (used + lanes <= x.size()) return;
    const std::size_t size = std::max(used + lanes, 2 * x.size());
    bounded.resize(size);
    for (auto* v : {&x, &y, &z, &r}) v->resize(size);
}

void gather_occluders_among(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                            const ShadowConfig& config, const PoolView& pool, Occluders& out) {
    const double spread = spread_of(config);
    out.bounded.clear();
    out.planes.clear();
    const std::size_t n = pool.bounded.size();
    Aabb box;
    auto rays_box = [&]() -> const Aabb& {  // built on first use: sphere-only pools never need it
        if (box.empty()) {
            box.grow(origin);
            box = padded_box_to_light(box, light_pos, spread);
        }
        return box;
    };
    // The pool holds every shape a ray can hit, and the cone from the point around the light's
    // ball every ray.
    const RaysCone cone(origin, light_pos, spread);
    static_assert(PoolView::kLanes == 4);
    for (std::size_t start = 0; start < n; start += 4) {
        unsigned reaches = lane_bits(cone.reaches(load_lanes(pool.x + start), load_lanes(pool.y + start),
                                                  load_lanes(pool.z + start), load_lanes(pool.r + start)),
                                     n - start);
        for (; reaches; reaches &= reaches - 1) {
            // A cylinder or cone also needs its box to overlap the rays' (its ball is loose,
            // and its ray test runs lane by lane).
            const std::uint32_t pos = pool.bounded[start + unsigned(__builtin_ctz(reaches))];
            if (PrimId(accel.bounded[pos]).kind == ShapeKind::sphere ||
                bounded_box_overlaps(accel, pos, rays_box()))
                out.bounded.push_back(pos);
        }
    }
    for (std::uint32_t i : pool.planes) {
        if (plane_may_block(accel, i, origin, light_pos, spread)) out.planes.push_back(i);
    }
}

bool gather_occluders_from_box(const Accel& accel, const Aabb& origins, const Vec3& light_pos,
                               const ShadowConfig& config, std::size_t limit, OccluderPool& out) {
    out.bounded.clear();
    out.planes.clear();
    if (!origins.empty()) {
        const double spread = spread_of(config);
        if (!gather_in_hull(accel, hull_to_light(origins, light_pos, spread),
                            padded_box_to_light(origins, light_pos, spread), out.bounded, limit))
            return false;
        for (std::uint32_t i = 0; i < accel.planes.size(); ++i) {
            if (plane_may_block_box(accel, i, origins, light_pos, spread)) out.planes.push_back(i);
        }
    }
    set_pool_balls(accel, out);
    return true;
}

PoolArena::Range narrow_pool(const Accel& accel, PoolArena& arena, const PoolArena::Range& pool,
                             const Aabb& origins, const Vec3& light_pos, const ShadowConfig& config) {
    const double spread = spread_of(config);
    PoolArena::Range out{std::uint32_t(arena.used), 0, std::uint32_t(arena.planes.size()), 0};
    for (std::uint32_t i = 0; i < pool.plane_count; ++i) {
        const std::uint32_t plane = arena.planes[pool.plane_offset + i];
        if (plane_may_block_box(accel, plane, origins, light_pos, spread)) {
            arena.planes.push_back(plane);
            ++out.plane_count;
        }
    }
    // Room for every shape; the pointers are taken after the arrays grow.
    const std::size_t n = pool.count, lanes = PoolView::padded(n);
    arena.make_room(lanes);
    std::uint32_t* ids = arena.bounded.data();
    double *x = arena.x.data(), *y = arena.y.data(), *z = arena.z.data(), *r = arena.r.data();
    const HullTest hull(hull_to_light(origins, light_pos, spread));
    std::size_t kept = out.offset;
    for (std::size_t start = 0; start < n; start += PoolView::kLanes) {
        const std::size_t k = pool.offset + start;
        unsigned reaches = lane_bits(
            hull.reaches(load_lanes(x + k), load_lanes(y + k), load_lanes(z + k), load_lanes(r + k)),
            n - start);
        for (; reaches; reaches &= reaches - 1) {
            const std::size_t from = k + unsigned(__builtin_ctz(reaches));
            ids[kept] = ids[from];
            x[kept] = x[from];
            y[kept] = y[from];
            z[kept] = z[from];
            r[kept] = r[from];
            ++kept;
        }
    }
    out.count = std::uint32_t(kept - out.offset);
    arena.used = out.offset + PoolView::padded(out.count);  // the spare lanes keep finite leftovers
    return out;
}

namespace {

bool contains(const SphereShape& s, const Vec3& p) {
    const Vec3 v = p - s.center;
    return dot(v, v) <= s.radius_sq;
}
bool contains(const CylinderShape& c, const Vec3& p) {
    const Vec3 v = p - c.center;
    const double axial = dot(v, c.axis);
    const Vec3 radial = v - c.axis * axial;
    return std::abs(axial) <= c.half_height && dot(radial, radial) <= c.radius_sq;
}
bool contains(const ConeShape& c, const Vec3& p) {
    const Vec3 v = p - c.apex;
    const double below = -dot(v, c.axis);  // from the apex toward the base
    const Vec3 radial = v + c.axis * below;
    return below >= 0.0 && below <= c.height && dot(radial, radial) <= c.slope_sq * below * below;
}

}  // namespace

// Not inlined: inlined into drop_own_shape it took 0.1% more instructions (callgrind,
// stress_200_objects).
[[gnu::noinline]] bool shape_contains(const Accel& accel, PrimId prim, const Vec3& p) {
    return with_bounded_shape(accel, prim, [&](const auto& shape) { return contains(shape, p); });
}

void drop_own_shape(const Accel& accel, PrimId prim, const Vec3& point, const Vec3& normal,
                    const Vec3& origin, double gap, const Vec3& light_pos, double reach, Occluders& found) {
    if (prim.kind == ShapeKind::plane || found.bounded.empty()) return;
    const double above = dot(normal, light_pos - point),
                 margin = 1e-9 * (max_abs(light_pos) + max_abs(point) + reach);
    if (!(above > reach + 2.0 * gap + margin) || shape_contains(accel, prim, origin)) return;
    std::erase_if(found.bounded, [&](std::uint32_t pos) { return accel.bounded[pos] == prim; });
}

}  // namespace rt
