// Soft shadows: how much of a disc light a point sees (the original's shadow_calc): the shadow
// bias, the shadow rays' origin, where each LUT sample lies on the light, and the shadow factor.
// The bias and origin formulas are templates over the number type, so that the renderer's
// four-hits-at-once shading (lighting.cpp) runs these very lines on Lanes4.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include "accel/accel.h"
#include "geometry/lanes.h"
#include "lighting/shadow_config.h"

namespace rt {

// bias = base_bias * unit * (1 + 2 * (1 - |n.l|)): grazing light needs a larger offset. `unit` is
// the scene's bias unit (LitScene::bias_unit, 1 at ordinary sizes), so the slider keeps its meaning
// when a scene is scaled. The result is never below the rounding error of a hit point found by a
// ray from a point of magnitude `coordinates` (LitScene::coordinate_scale: o + t d is off by a few
// ulps of |o| + t); shadow_ray_origin adds the same floor for the hit point's own magnitude.
// T is double, or Lanes4 for four hits.
template <class T>
inline T calculate_shadow_bias(double base_bias, T n_dot_l, double unit = 1.0, double coordinates = 0.0) {
    const T a = n_dot_l < 0.0 ? -n_dot_l : n_dot_l;
    const T bias = base_bias * unit * (1.0 + 2.0 * (1.0 - a));
    const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * coordinates;
    return bias > rounding ? bias : rounding;
}

// The point a shadow ray starts from: `point` moved off the surface along `normal` by the bias,
// and never by less than the rounding error of the coordinates (large scenes stay acne-free).
// V is Vec3 with T double, or Lanes3 with T Lanes4 for four hits.
template <class V, class T>
inline V shadow_ray_origin(const V& point, const V& normal, T bias) {
    const T ax = abs_lanes(point.x), ay = abs_lanes(point.y), az = abs_lanes(point.z);
    T scale = ax < ay ? ay : ax;  // std::max({|x|, |y|, |z|}), which keeps the first of equals
    scale = scale < az ? az : scale;
    const T rounding = 64.0 * std::numeric_limits<double>::epsilon() * scale;
    const T offset = bias < rounding ? rounding : bias;  // std::max(bias, rounding)
    return V{point.x + normal.x * offset, point.y + normal.y * offset, point.z + normal.z * offset};
}

// A turn in [0, 2pi) hashed from a pixel's index, as (cos, sin): see DiscFrame.
glm::dvec2 hashed_turn(std::uint32_t pixel);

// Where the LUT's unit offsets land on a light, seen from a shadow ray origin. The seed disc lies
// in world XY. The others face the origin, in an orthonormal frame (t, b) around the direction to
// the light (Duff et al. 2017, "Building an Orthonormal Basis, Revisited"); the rotated sampler
// also turns the frame about that direction by an angle hashed from the pixel's index
// (hashed_turn), so neighbouring pixels see unrelated turns while every pass of a frame, and a
// scaled or moved scene, sees the same ones.
struct DiscFrame {
    Vec3 t{1, 0, 0}, b{0, 1, 0};

    DiscFrame(const ShadowConfig& config, const Vec3& light_pos, const Vec3& origin, std::uint32_t pixel) {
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
            const glm::dvec2 turn = hashed_turn(pixel);
            const Vec3 t0 = t;
            t = t0 * turn.x + b * turn.y;
            b = b * turn.x - t0 * turn.y;
        }
    }
    // Sample i of the LUT: light_pos + (t, b) * offset * radius.
    Vec3 place(const ShadowConfig& config, const Vec3& light_pos, int i) const {
        const glm::dvec2 off = config.lut->offsets[std::size_t(i)] * config.radius;
        return light_pos + t * off.x + b * off.y;
    }
};

// Where shadow sample `i` of `config`'s LUT lies on the light disc, seen from `origin` in
// `pixel` (the rotated sampler turns the disc by an angle hashed from it; the functions below
// take it for the same reason, and ignore it with the other samplers).
Vec3 shadow_sample_position(const ShadowConfig& config, const Vec3& light_pos, const Vec3& origin, int i,
                            std::uint32_t pixel = 0);

// Fraction of the light's samples (samples_per_light) that are blocked: 0 lit, 1 in shadow. The
// original's form, one ray at a time: is_in_shadow toward each sample, against every shape. It is
// the reference (core/render/reference.h); the renderer counts the same rays through occluder
// pools and packets (lighting/shadow_query.h). Adds the number of shadow rays cast to `shadow_rays`.
double calculate_shadow_factor(const Accel& accel, const Vec3& origin, const Vec3& light_pos,
                               const ShadowConfig& config, std::uint64_t& shadow_rays,
                               std::uint32_t pixel = 0);

}  // namespace rt
