// The reference the speed-against-error sweep measures against: every light sampled with 16384
// Hammersley points on the disc facing the point (area-uniform, every point inside), and the
// penumbra mask (pixels where some light is neither fully lit nor fully blocked).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lighting/prepared_scene.h"
#include "render/render.h"

namespace rtbench {

constexpr int kReferenceSamples = 16384;  // per light

struct Reference {
    int width = 0, height = 0;
    std::vector<float> rgb;          // 0..255, not rounded, 3 per pixel
    std::vector<std::uint8_t> mask;  // 1 = penumbra
    rt::Image check;                 // a 1-sample render, to tell a stale cache from a good one
    double build_ms = 0.0;           // time it took to compute (0 when read from the cache)
};

// Renders the reference with `settings`' size, radius, bias and brightness; the sampler and sample
// count are the reference's own (`samples_per_light` per light). Uses every hardware thread.
Reference render_converged_reference(const std::shared_ptr<const rt::PreparedScene>& scene,
                                     const rt::Camera& camera, const rt::RenderSettings& settings,
                                     int samples_per_light = kReferenceSamples);

// render_converged_reference through a cache file in `dir`, keyed by scene name, size, radius and sample
// count; a cached file whose 1-sample check image no longer matches the renderer is recomputed.
Reference cached_converged_reference(const std::string& dir, const std::string& scene_name,
                                     const std::shared_ptr<const rt::PreparedScene>& scene,
                                     const rt::Camera& camera, const rt::RenderSettings& settings,
                                     int samples_per_light = kReferenceSamples);

}  // namespace rtbench
