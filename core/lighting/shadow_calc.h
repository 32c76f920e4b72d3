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
#include "lighting/shadow_sampling.h"

namespace rt {

// The length the shadow bias is measured in at a hit `distance` from the camera (the primary ray's
// t): the offset is a fixed fraction of that distance, so it covers the same angle in the image
// whatever the size of the scene, where it lies, and how large the objects around are (a 1e6
// ground sphere does not inflate the offset of the unit spheres on it). kBiasReferenceDistance is
// a typical camera distance of the seed scenes, where the slider's bias keeps its world units.
constexpr double kBiasReferenceDistance = 30.0;

template <class T>
inline T bias_unit_at(T distance) {
    return distance * (1.0 / kBiasReferenceDistance);
}

// bias = base_bias * unit * (1 + 2 * (1 - |n.l|)): grazing light needs a larger offset. `unit` is
// bias_unit_at of the hit's distance from the camera. The result is never below the rounding error
// of a hit point found by a ray from a point of magnitude `coordinates` (PreparedScene::coordinate_scale:
// o + t d is off by a few ulps of |o| + t); shadow_offset adds the same floor for the hit point's
// own magnitude. T is double, or Lanes4 for four hits.
template <class T, class U = double>
inline T calculate_shadow_bias(double base_bias, T n_dot_l, U unit = 1.0, double coordinates = 0.0) {
    const T a = n_dot_l < 0.0 ? -n_dot_l : n_dot_l;
    const T bias = base_bias * unit * (1.0 + 2.0 * (1.0 - a));
    const double rounding = 64.0 * std::numeric_limits<double>::epsilon() * coordinates;
    return bias > rounding ? bias : rounding;
}

// How far a shadow ray's origin moves off the surface at `point`: the bias, and never less than
// the rounding error of the point's coordinates (large scenes stay acne-free). The shadow segment
// also ends this far before the light's sample (shadow_segment), so that a light lying on a
// surface is not blocked by it. V is Vec3 with T double, or Lanes3 with T Lanes4 for four hits.
template <class V, class T>
inline T shadow_offset(const V& point, T bias) {
    const T ax = abs_lanes(point.x), ay = abs_lanes(point.y), az = abs_lanes(point.z);
    T scale = ax < ay ? ay : ax;  // std::max({|x|, |y|, |z|}), which keeps the first of equals
    scale = scale < az ? az : scale;
    const T rounding = 64.0 * std::numeric_limits<double>::epsilon() * scale;
    return bias < rounding ? rounding : bias;  // std::max(bias, rounding)
}

// `point` moved along `normal` by `offset`.
template <class V, class T>
inline V moved_along(const V& point, const V& normal, T offset) {
    return V{point.x + normal.x * offset, point.y + normal.y * offset, point.z + normal.z * offset};
}

// The point a shadow ray starts from: `point` moved along `normal` by shadow_offset.
template <class V, class T>
inline V shadow_ray_origin(const V& point, const V& normal, T bias) {
    return moved_along(point, normal, shadow_offset(point, bias));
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

    DiscFrame(Sampler sampler, const Vec3& light_pos, const Vec3& origin, std::uint32_t pixel) {
        const Vec3 to_light = light_pos - origin;
        const double len = glm::length(to_light);
        if (sampler == Sampler::seed || !(len > 0.0)) return;
        const Vec3 n = to_light / len;
        const double sign = std::copysign(1.0, n.z);
        const double a = -1.0 / (sign + n.z);
        const double c = n.x * n.y * a;
        t = Vec3(1.0 + sign * n.x * n.x * a, sign * c, -sign * n.x);
        b = Vec3(c, sign + n.y * n.y * a, -n.y);
        if (turns_per_pixel(sampler)) {
            const glm::dvec2 turn = hashed_turn(pixel);
            const Vec3 t0 = t;
            t = t0 * turn.x + b * turn.y;
            b = b * turn.x - t0 * turn.y;
        }
    }
    DiscFrame(const ShadowConfig& config, const Vec3& light_pos, const Vec3& origin, std::uint32_t pixel)
        : DiscFrame(config.sampler, light_pos, origin, pixel) {}
    // Sample i of `lut`: light_pos + (t, b) * offset * radius.
    Vec3 place(double radius, const ShadowLut& lut, const Vec3& light_pos, int i) const {
        const glm::dvec2 off = lut.offsets[std::size_t(i)] * radius;
        return light_pos + t * off.x + b * off.y;
    }
    Vec3 place(const ShadowConfig& config, const Vec3& light_pos, int i) const {
        return place(config.radius, *config.lut, light_pos, i);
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
// `gap` is the origin's shadow_offset: each segment ends that far before its sample.
// With adaptive sampling the rim and a penumbra set follow (lighting/adaptive_shadow.h; `levels`:
// its shadow_levels).
double calculate_shadow_factor(const Accel& accel, const Vec3& origin, double gap, const Vec3& light_pos,
                               const ShadowConfig& config, std::uint64_t& shadow_rays,
                               std::uint32_t pixel = 0, double levels = 255.0);

}  // namespace rt
