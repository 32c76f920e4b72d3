// rt-bench's Embree 3 backend (built only when CMake finds Embree): the same scenes rendered with
// the same model through Embree's BVH and traversal instead of ours, so that rt-bench can time
// both in one run. Spheres are Embree user geometry with callbacks of their own (the sphere test
// written out on the exact double rays, so the images equal ours) or, as a configuration,
// Embree's built-in RTC_GEOMETRY_TYPE_SPHERE_POINT; cylinders and cones are user geometry that
// runs our intersection routines; planes are tested linearly beside Embree, as we do. The camera
// rays of 4 x 4 pixels and each lit light's shadow samples of a pixel go through packets of
// 4, 8 or 16 rays, single rays or streams (EmbreeConfig); the colour comes from our lighting
// functions. Or, as "Embree at its best", the float renderer of embree_float.h.
#pragma once

#include <memory>
#include <string>

#include "image/image.h"
#include "lighting/lit_scene.h"
#include "render/settings.h"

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

class EmbreeScene {
public:
    // Builds Embree's BVH over the bounded shapes of `scene` (prepared with
    // AccelMode::shapes_only: Embree replaces our BVH) with `threads` threads; build_ms() times
    // it. Throws std::runtime_error when Embree fails.
    EmbreeScene(std::shared_ptr<const rt::LitScene> scene, int threads, const EmbreeConfig& config = {});
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    double build_ms() const;

    // Renders one frame of `settings` seen from `camera` into `image` (resized when it has another
    // size: a frame of the same size reuses its pixels, as our renderer's buffers are reused) on
    // the threads given above; returns its time in ms. The process keeps one Embree device, made
    // for the first scene's thread count.
    double render(const rt::Camera& camera, const rt::RenderSettings& settings, rt::Image& image) const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace rtbench
