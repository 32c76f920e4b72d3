#include "lighting/adaptive_shadow.h"

#include <cmath>

#include "lighting/shadow_query.h"

namespace rt {
namespace {

// A ball inside the shape: the sphere itself, a cylinder's ball of radius min(r, h / 2) at its
// centre, a cone's insphere (of its axial triangle) above the base. What hides the disc from a
// ball inside a convex shape also hides it from the shape.
struct Ball {
    Vec3 center;
    double radius;
};

Ball inner_ball(const Accel& accel, PrimId prim) {
    switch (prim.kind) {
        case ShapeKind::sphere:
            return {accel.spheres[prim.index].center, accel.spheres[prim.index].radius};
        case ShapeKind::cylinder: {
            const CylinderShape& c = accel.cylinders[prim.index];
            return {c.center, std::min(c.radius, c.half_height)};
        }
        case ShapeKind::cone:
        case ShapeKind::plane:
            break;
    }
    const ConeShape& c = accel.cones[prim.index];
    const double in = c.radius * c.height / (c.radius + std::sqrt(c.radius_sq + c.height * c.height));
    return {c.center + c.axis * (in - 0.5 * c.height), in};
}

// The ball's cone seen from `origin` holds the disc's cone, and the ball lies before the disc:
// every ray toward the disc enters the ball (at t <= |centre - origin|) before its segment ends
// (at >= |light - origin| - gap). The margins, far above rounding, keep the test on the safe side.
bool ball_hides_disc(const Ball& ball, const Vec3& origin, const Vec3& light_pos, double reach, double gap) {
    const Vec3 to_ball = ball.center - origin, to_light = light_pos - origin;
    const double m = glm::length(to_ball), d = glm::length(to_light);
    if (!(m > ball.radius) || !(m < (d - gap) * (1.0 - 1e-9))) return false;
    const double between =
        std::atan2(glm::length(glm::cross(to_ball, to_light)), glm::dot(to_ball, to_light));
    const double disc = std::atan(reach / d), ball_angle = std::asin(ball.radius / m);
    return between + disc < ball_angle - 1e-9;
}

// No ray toward the disc meets the ball before its segment ends: the ball's cone and the disc's
// are apart, or the ball lies beyond every sample.
bool ball_misses_disc(const Ball& ball, const Vec3& origin, const Vec3& light_pos, double reach) {
    const Vec3 to_ball = ball.center - origin, to_light = light_pos - origin;
    const double m = glm::length(to_ball), d = glm::length(to_light);
    if (!(m > ball.radius)) return false;
    if (m - ball.radius > std::sqrt(d * d + reach * reach) * (1.0 + 1e-9)) return true;
    const double between =
        std::atan2(glm::length(glm::cross(to_ball, to_light)), glm::dot(to_ball, to_light));
    return between > std::atan(reach / d) + std::asin(ball.radius / m) + 1e-9;
}

// The plane lies between the origin and every point of the light's ball (of radius `reach`),
// farther than `gap` from all of them: every segment crosses it.
bool plane_hides_disc(const PlaneShape& p, const Vec3& origin, const Vec3& light_pos, double reach,
                      double gap) {
    const double origin_side = glm::dot(origin - p.point, p.normal);
    const double light_side = glm::dot(light_pos - p.point, p.normal);
    const double margin = 1e-9 * (std::abs(origin_side) + std::abs(light_side) + reach);
    return origin_side != 0.0 && (origin_side < 0.0) != (light_side < 0.0) &&
           std::abs(light_side) > reach + gap + margin;
}

// Every occluder provably misses the disc: a sphere by its own cone, a cylinder or cone by its
// bounding sphere's (a shape's own sphere is found for the points on it, and misses where the
// disc stands above its horizon); planes are never proven.
bool occluders_miss_disc(const Accel& accel, const OccluderSpans& occluders, const Vec3& origin,
                         const Vec3& light_pos, double reach) {
    if (!occluders.planes.empty()) return false;
    for (std::uint32_t pos : occluders.bounded) {
        const PrimId prim = accel.bounded[pos];
        const BoundingSphere& b = accel.bounded_spheres[pos];
        const Ball ball = prim.kind == ShapeKind::sphere ? inner_ball(accel, prim) : Ball{b.center, b.radius};
        if (!ball_misses_disc(ball, origin, light_pos, reach)) return false;
    }
    return true;
}

bool occluders_hide_disc(const Accel& accel, const OccluderSpans& occluders, const Vec3& origin,
                         const Vec3& light_pos, double reach, double gap) {
    for (std::uint32_t i : occluders.planes)
        if (plane_hides_disc(accel.planes[i], origin, light_pos, reach, gap)) return true;
    for (std::uint32_t pos : occluders.bounded)
        if (hides_whole_disc(accel, pos, origin, light_pos, reach, gap)) return true;
    return false;
}

}  // namespace

bool hides_whole_disc(const Accel& accel, std::uint32_t pos, const Vec3& origin, const Vec3& light_pos,
                      double reach, double gap) {
    const PrimId prim = accel.bounded[pos];
    // A ray from inside a cylinder or cone crosses no surface on its way through the inner ball:
    // only an origin outside the shape (outside its bounding sphere, to keep it simple) counts.
    const BoundingSphere& bound = accel.bounded_spheres[pos];
    if (prim.kind != ShapeKind::sphere && !(glm::length(origin - bound.center) > bound.radius)) return false;
    return ball_hides_disc(inner_ball(accel, prim), origin, light_pos, reach, gap);
}

ShadowCount settle_shadow(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos,
                          const Vec3& origin, double gap, std::uint32_t pixel, const OccluderSpans& occluders,
                          int blocked, int n, std::uint64_t& rays) {
    const bool agree = blocked == 0 || blocked == n;
    if (agree) {
        const double reach = config.reach();
        if (blocked == n ? occluders_hide_disc(accel, occluders, origin, light_pos, reach, gap)
                         : occluders_miss_disc(accel, occluders, origin, light_pos, reach))
            return {blocked, n};
        const ShadowQuery rim(accel, config, *config.rim, light_pos, 0, kRimSamples);
        const int rim_blocked = rim.count_blocked_among(origin, gap, pixel, occluders);
        rays += kRimSamples;
        if (rim_blocked == (blocked == 0 ? 0 : kRimSamples)) return {blocked, n};
    }
    const int fine = int(config.penumbra->offsets.size());
    const ShadowQuery penumbra(accel, config, *config.penumbra, light_pos, 0, fine);
    rays += std::uint64_t(fine);
    return {penumbra.count_blocked_among(origin, gap, pixel, occluders), fine};
}

}  // namespace rt
