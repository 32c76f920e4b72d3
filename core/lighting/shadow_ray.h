// One shadow ray (the original's is_in_shadow): the segment from a shadow ray origin to a sample
// point on a light, and whether anything lies on it.
#pragma once

#include "accel/traversal.h"

namespace rt {

// The segment a shadow ray tests: from the origin along a unit direction, up to `length`.
// Objects beyond the sample point (behind the light) do not count.
struct ShadowSegment {
    Vec3 direction{0.0};
    double length = 0.0;
    // A sample at the origin itself (length 0, or NaN) counts as lit: there is nothing between.
    bool empty() const { return !(length > 0.0); }
};

// Every shadow ray is made here: the reference's one by one and the renderer's packets. The
// segment ends `gap` before the target (the origin's shadow offset, lighting/shadow_calc.h): a
// surface through the light's sample point does not block it, as the surface under the origin
// does not, and a sample within the gap of the origin counts as lit.
inline ShadowSegment shadow_segment(const Vec3& origin, const Vec3& target, double gap) {
    const Vec3 to = target - origin;
    const double length = glm::length(to);
    return {to / length, length - gap};
}

// True when something lies on the shadow segment from `origin` to `target` ending `gap` before it
// (any-hit with t in (0, length]), tested against every shape in turn: the plain form the
// renderer's packets must reproduce ray for ray.
bool is_in_shadow(const Accel& accel, const Vec3& origin, const Vec3& target, double gap);

}  // namespace rt
