// The shadow-ray test (the original's is_in_shadow / shadow_is_occluded).
#pragma once

#include "accel/accel.h"

namespace rt {

// True when something lies on the segment from `origin` to `target` (any-hit, bounded by the
// distance to the target: objects behind the light do not count). A target closer than 1e-12
// relative to the coordinates counts as lit.
bool is_in_shadow(const Accel& accel, const Vec3& origin, const Vec3& target);

}  // namespace rt
