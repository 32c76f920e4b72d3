// Adaptive penumbra sampling: a light's first samples at a point decide whether its shadow is
// settled or a penumbra that earns a denser set of samples (docs/lighting.md, "Adaptive
// penumbrae"). The decision reads only integer counts of deterministic rays, so the progressive
// renderer, which adds the first samples slice by slice, settles every pixel exactly as a
// one-shot frame does, and the plain reference renderer (render/reference.h) agrees with both.
#pragma once

#include <cstdint>

#include "lighting/occluders.h"

namespace rt {

// A shadow as a count: `blocked` of `samples` rays.
struct ShadowCount {
    int blocked = 0;
    int samples = 1;
    double factor() const { return double(blocked) / double(samples); }
};

// The shadow of one light at a shadow ray origin whose `n` first samples (the LUT) found
// `blocked` blocked among `occluders` (not empty: the shapes that may reach the light's disc,
// lighting/occluders.h), with the config's adaptive sets (ShadowConfig::adaptive):
// - some but not all blocked: a penumbra, counted again with the penumbra set;
// - all blocked and a sphere, plane, or the ball inside a cylinder or cone provably hides the
//   whole disc: settled in shadow without another ray;
// - none blocked and every occluder provably misses the disc (spheres by their cones, cylinders
//   and cones by their bounding spheres'): settled lit without another ray;
// - otherwise the rim set (kRimSamples points on the disc's edge) is tested: if it agrees with
//   the first samples the shadow is settled, else it is a penumbra after all (an edge that the
//   first samples missed passes near the rim).
// Adds the rays it casts to `rays`.
ShadowCount settle_shadow(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos,
                          const Vec3& origin, double gap, std::uint32_t pixel, const OccluderSpans& occluders,
                          int blocked, int n, std::uint64_t& rays);

// Whether the shape at position `pos` of accel.bounded hides the whole disc of radius `reach`
// around `light_pos`, facing `origin`, from every segment ending `gap` before it (its sphere, or
// the ball inside a cylinder or cone, covers the disc's cone before the disc).
bool hides_whole_disc(const Accel& accel, std::uint32_t pos, const Vec3& origin, const Vec3& light_pos,
                      double reach, double gap);

}  // namespace rt
