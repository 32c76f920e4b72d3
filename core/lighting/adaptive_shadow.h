// Adaptive penumbra sampling: a light's first samples at a point decide whether its shadow is
// settled or a penumbra that earns a denser set of samples (docs/lighting.md, "Adaptive
// penumbrae"). The decision reads only integer counts of deterministic rays, so the progressive
// renderer, which adds the first samples slice by slice, settles every pixel exactly as a
// one-shot frame does, and the plain reference renderer (render/reference.h) agrees with both.
#pragma once

#include <algorithm>
#include <cstdint>

#include "lighting/occluders.h"

namespace rt {

// A shadow as a count: `blocked` of `samples` rays.
struct ShadowCount {
    int blocked = 0;
    int samples = 1;
    bool penumbra = false;  // counted with a penumbra set
    double factor() const { return double(blocked) / double(samples); }
};

// The shadow of one light at a shadow ray origin whose `n` first samples (the LUT) found
// `blocked` blocked among `occluders` (not empty: the shapes that may reach the light's disc,
// lighting/occluders.h), with the config's adaptive sets (ShadowConfig::adaptive):
// - some but not all blocked: a penumbra, counted again with a penumbra set;
// - all blocked and a sphere, plane, or the ball inside a cylinder or cone provably hides the
//   whole disc (seen from outside the shape): settled in shadow without another ray;
// - none blocked, no plane among the occluders and every shape provably misses the disc (a
//   sphere by its cone, a cylinder or cone by a chain of balls along its axis): settled lit
//   without another ray;
// - otherwise the rim set (kRimSamples points on the disc's edge) is tested: if it agrees with
//   the first samples the shadow is settled, else it is a penumbra after all (an edge that the
//   first samples missed passes near the rim).
// Adds the rays it casts to `rays`.
// A penumbra's set has penumbra_samples(levels, n) samples: `levels` is shadow_levels of the light
// at the point. With `strata` (kStrata counts, zero), a penumbra's count is also added to them by
// stratum (ShadowQuery::count_blocked_strata); a settled shadow leaves them.
ShadowCount settle_shadow(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos,
                          const Vec3& origin, double gap, std::uint32_t pixel, const OccluderSpans& occluders,
                          int blocked, int n, double levels, std::uint64_t& rays,
                          std::uint16_t* strata = nullptr);

// The second step of settle_shadow alone: whether first samples that agree (`all_blocked`, or none
// blocked) settle the shadow, by a proof or by the rim set. Adds the rim's rays to `rays`.
bool agreement_settles(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos,
                       const Vec3& origin, double gap, std::uint32_t pixel, const OccluderSpans& occluders,
                       bool all_blocked, std::uint64_t& rays);

// How many 8-bit levels the light's whole shadow takes from the pixel, in its largest channel
// (before clamping): the object's colour times the light's weight, brightness and colour.
inline double shadow_levels(const Vec3& object_color, double weight, double brightness,
                            const Vec3& light_color) {
    const Vec3 c = object_color * light_color;
    return 255.0 * weight * brightness * std::max({c.r, c.g, c.b});
}

}  // namespace rt
