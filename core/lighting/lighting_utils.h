// Small helpers of the lighting module (the original's lighting_utils).
#pragma once

#include <algorithm>

#include "scene/scene.h"

namespace rt {

// x^32 by five squarings: the original's specular exponent. T is double, or Lanes4 for four
// hits at once (geometry/lanes.h).
template <class T>
inline T fast_pow32(T x) {
    x *= x;
    x *= x;
    x *= x;
    x *= x;
    return x * x;
}

// Clamps each channel of a unit colour to [0,1].
inline Vec3 clamp_color(const Vec3& c) {
    return glm::clamp(c, Vec3(0.0), Vec3(1.0));
}

// 8-bit output rounds to nearest: (int)(clamp(c,0,1) * 255 + 0.5).
inline int to_byte(double c) {
    return int(std::clamp(c, 0.0, 1.0) * 255.0 + 0.5);
}

// A colour of the file (0..255 integers) as a unit colour: each channel / 255, 0..1, with no transfer
// function (no sRGB decoding: the file's numbers are intensities, as the original program took them).
inline Vec3 to_unit(const Color8& c) {
    return Vec3(c.r, c.g, c.b) / 255.0;
}

}  // namespace rt
