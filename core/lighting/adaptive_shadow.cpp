#include "lighting/adaptive_shadow.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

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

Ball inner_ball(const SphereShape& s) {
    return {s.center, s.radius};
}
Ball inner_ball(const CylinderShape& c) {
    return {c.center, std::min(c.radius, c.half_height)};
}
Ball inner_ball(const ConeShape& c) {
    const double in = c.radius * c.height / (c.radius + std::sqrt(c.radius_sq + c.height * c.height));
    return {c.center + c.axis * (in - 0.5 * c.height), in};
}
Ball inner_ball(const Accel& accel, PrimId prim) {
    return with_bounded_shape(accel, prim, [](const auto& shape) { return inner_ball(shape); });
}

// A cylinder's or cone's body along its axis: from the base (radius r_base) up `height` to the
// top (radius r_top).
struct Frustum {
    Vec3 base, axis;
    double height, r_base, r_top;
};
Frustum frustum_of(const CylinderShape& c) {
    return {c.center - c.axis * c.half_height, c.axis, 2.0 * c.half_height, c.radius, c.radius};
}
Frustum frustum_of(const ConeShape& c) {
    return {c.center - c.axis * (0.5 * c.height), c.axis, c.height, c.radius, 0.0};
}

// The angles compared in cosines, which cost two square roots instead of atan2, atan and asin
// (these proofs run at every settled pixel of a shape's neighbourhood). With `m` and `d` the
// distances to the ball's centre and the light, the ball's half-angle b has cos b = sqrt(m^2 - r^2)
// / m, sin b = r / m and the disc's a has cos a = d / e, sin a = reach / e (e = sqrt(d^2 + reach^2)),
// so cos(b -+ a) = (d sqrt(m^2 - r^2) +- r reach) / (m e). Both half-angles are below pi / 2, so
// an angle below (above) their sum or difference has the larger (smaller) cosine; the margin of
// 1e-9 in the cosine is at least 1e-9 in the angle, far above rounding, so a proof stays on the
// safe side (a missed one only costs the rim test).
struct ConeAngles {
    double cos_between;  // of the directions to the ball and to the light
    double ball_cos_m;   // sqrt(m^2 - r^2): m times cos b
    double disc_e;       // sqrt(d^2 + reach^2): the disc's edge distance
};

ConeAngles cone_angles(const Vec3& to_ball, const Vec3& to_light, double m, double d, double radius,
                       double reach) {
    return {glm::dot(to_ball, to_light) / (m * d), std::sqrt((m - radius) * (m + radius)),
            std::sqrt(d * d + reach * reach)};
}

// The ball's cone seen from `origin` holds the disc's cone, and the ball lies before the disc:
// every ray toward the disc enters the ball (at t <= |centre - origin|) before its segment ends
// (at >= |light - origin| - gap).
bool ball_hides_disc(const Ball& ball, const Vec3& origin, const Vec3& light_pos, double reach, double gap) {
    const Vec3 to_ball = ball.center - origin, to_light = light_pos - origin;
    const double m = glm::length(to_ball), d = glm::length(to_light);
    if (!(m > ball.radius) || !(m < (d - gap) * (1.0 - 1e-9))) return false;
    const ConeAngles c = cone_angles(to_ball, to_light, m, d, ball.radius, reach);
    // b > a (tan b > tan a), then the angle between below b - a.
    if (!(ball.radius * d > reach * c.ball_cos_m)) return false;
    const double cos_difference = (d * c.ball_cos_m + ball.radius * reach) / (m * c.disc_e);
    return c.cos_between > cos_difference + 1e-9;
}

// No ray toward the disc meets the ball before its segment ends: the ball's cone and the disc's
// are apart (the angle between above a + b), or the ball lies beyond every sample.
bool ball_misses_disc(const Ball& ball, const Vec3& origin, const Vec3& light_pos, double reach) {
    const Vec3 to_ball = ball.center - origin, to_light = light_pos - origin;
    const double m = glm::length(to_ball), d = glm::length(to_light);
    if (!(m > ball.radius)) return false;
    const ConeAngles c = cone_angles(to_ball, to_light, m, d, ball.radius, reach);
    if (m - ball.radius > c.disc_e * (1.0 + 1e-9)) return true;
    const double cos_sum = (d * c.ball_cos_m - ball.radius * reach) / (m * c.disc_e);
    return c.cos_between < cos_sum - 1e-9;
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

// A cylinder's or cone's slab j of `count` along its axis, from the base (y0 = 0) to the top
// (y1 = height), lies in the ball around the slab's middle that holds its widest circle.
Ball slab_ball(const Frustum& f, int j, int count) {
    const double y0 = f.height * double(j) / double(count), y1 = f.height * double(j + 1) / double(count);
    const double r0 = f.r_base + (f.r_top - f.r_base) * (y0 / f.height);
    const double r1 = f.r_base + (f.r_top - f.r_base) * (y1 / f.height);
    const double half = 0.5 * (y1 - y0), wide = std::max(r0, r1);
    return {f.base + f.axis * (0.5 * (y0 + y1)), std::sqrt(wide * wide + half * half) * (1.0 + 1e-9)};
}

bool frustum_misses_disc(const Frustum& f, const Vec3& origin, const Vec3& light_pos, double reach) {
    constexpr int kMaxSlabs = 8;
    const int slabs = std::clamp(int(std::ceil(f.height / f.r_base)), 1, kMaxSlabs);
    for (int j = 0; j < slabs; ++j)
        if (!ball_misses_disc(slab_ball(f, j, slabs), origin, light_pos, reach)) return false;
    return true;
}

// Whether the shape misses the disc: a sphere by its own cone (its own sphere is found for the
// points on it, and misses where the disc stands above their horizon), a cylinder or cone by a
// chain of balls along its axis that holds it (its bounding sphere is far wider for a long one).
bool shape_misses_disc(const Accel& accel, PrimId prim, const Vec3& origin, const Vec3& light_pos,
                       double reach) {
    return with_bounded_shape(accel, prim, [&](const auto& shape) {
        if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, SphereShape>)
            return ball_misses_disc(inner_ball(shape), origin, light_pos, reach);
        else
            return frustum_misses_disc(frustum_of(shape), origin, light_pos, reach);
    });
}

// Every occluder provably misses the disc (planes are never proven).
bool occluders_miss_disc(const Accel& accel, const OccluderSpans& occluders, const Vec3& origin,
                         const Vec3& light_pos, double reach) {
    if (!occluders.planes.empty()) return false;
    for (std::uint32_t pos : occluders.bounded)
        if (!shape_misses_disc(accel, accel.bounded[pos], origin, light_pos, reach)) return false;
    return true;
}

// The shape at position `pos` of accel.bounded hides the whole disc: its inner ball does, seen from
// outside the shape (a ray from inside a cylinder or cone crosses no surface on its way through the
// ball).
bool hides_whole_disc(const Accel& accel, std::uint32_t pos, const Vec3& origin, const Vec3& light_pos,
                      double reach, double gap) {
    const PrimId prim = accel.bounded[pos];
    return !shape_contains(accel, prim, origin) &&
           ball_hides_disc(inner_ball(accel, prim), origin, light_pos, reach, gap);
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

bool agreement_settles(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos,
                       const Vec3& origin, double gap, std::uint32_t pixel, const OccluderSpans& occluders,
                       bool all_blocked, std::uint64_t& rays) {
    const double reach = config.reach();
    if (all_blocked ? occluders_hide_disc(accel, occluders, origin, light_pos, reach, gap)
                    : occluders_miss_disc(accel, occluders, origin, light_pos, reach))
        return true;
    const ShadowQuery rim(accel, config, *config.rim, light_pos, 0, kRimSamples);
    const int rim_blocked = rim.count_blocked_among(origin, gap, pixel, occluders);
    rays += kRimSamples;
    return rim_blocked == (all_blocked ? kRimSamples : 0);
}

ShadowCount settle_shadow(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos,
                          const Vec3& origin, double gap, std::uint32_t pixel, const OccluderSpans& occluders,
                          int blocked, int n, double levels, std::uint64_t& rays, std::uint16_t* strata) {
    if ((blocked == 0 || blocked == n) &&
        agreement_settles(accel, config, light_pos, origin, gap, pixel, occluders, blocked == n, rays))
        return {blocked, n};
    const int fine = penumbra_samples(levels, n);
    const ShadowQuery penumbra(accel, config, config.penumbra_set(fine), light_pos, 0, fine);
    rays += std::uint64_t(fine);
    const int fine_blocked = strata ? penumbra.count_blocked_strata(origin, gap, pixel, occluders, strata)
                                    : penumbra.count_blocked_among(origin, gap, pixel, occluders);
    return {fine_blocked, fine, true};
}

}  // namespace rt
