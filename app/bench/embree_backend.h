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

#include "embree_config.h"
#include "image/image.h"
#include "lighting/prepared_scene.h"
#include "render/settings.h"

namespace rtbench {

class EmbreeScene {
public:
    // Builds Embree's BVH over the bounded shapes of `scene` (prepared with
    // AccelMode::shapes_only: Embree replaces our BVH) with `threads` threads; build_ms() times
    // it. Throws std::runtime_error when Embree fails.
    EmbreeScene(std::shared_ptr<const rt::PreparedScene> scene, int threads, const EmbreeConfig& config = {});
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
