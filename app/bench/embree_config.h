// How rt-bench's Embree backend (embree_backend.h) uses Embree, and the words of --embree that
// choose it. Built with or without Embree, so that a wrong word is a usage error everywhere.
#pragma once

#include <string>

namespace rtbench {

enum class EmbreeQuality { low, medium, high };  // RTC_BUILD_QUALITY_*

// How the backend uses Embree. The default is the fastest configuration whose images equal ours
// (docs/performance.md, "Embree at its best").
struct EmbreeConfig {
    bool robust = false;  // RTC_SCENE_FLAG_ROBUST
    EmbreeQuality quality = EmbreeQuality::medium;
    bool builtin_spheres = false;  // RTC_GEOMETRY_TYPE_SPHERE_POINT instead of user spheres
    // Rays per call: 1 (rtcIntersect1, rtcOccluded1), 4, 8 or 16 (rtcIntersect16, ...), or 0 for
    // streams (rtcIntersect1M and rtcOccluded1M over a block's camera rays and a pixel's samples).
    int width = 16;
    // The renderer a user of Embree would write (app/bench/embree_float.h): float shapes,
    // callbacks and shading of its own, packets of 16; its images differ from ours by rounding.
    // The other fields but the flags and the build quality then do not apply.
    bool float_shading = false;
    bool operator==(const EmbreeConfig&) const = default;
};

// "default flags, medium build, user spheres, packets of 16", as the reports name it; "float
// renderer, default flags, medium build" for float_shading.
std::string describe(const EmbreeConfig& config);
// From comma-separated words: robust, low, medium, high, builtin, user, 1, 4, 8, 16, stream,
// float (unnamed fields keep the default's). Throws std::invalid_argument naming a word it does not know.
EmbreeConfig parse_embree_config(const std::string& words);

}  // namespace rtbench
