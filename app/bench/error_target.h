// rt-bench's check of refinement to an error target (lighting/shadow_error_estimate.h) against the
// sweep's reference (reference.h, 16384 samples per light): per scene, the true penumbra RMSE and
// the renderer's own estimate of it, at the default 16 samples and refined to the target, with the
// times (docs/error-estimate.md).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "reference.h"
#include "render/progressive.h"
#include "scenes.h"

namespace rtbench {

struct TargetRow {
    std::string scene;
    std::size_t penumbra_px = 0;
    // The default 16 samples: its frame time, its true RMSE and the estimate, settled as
    // refinement's first step settles them (estimated RMSE against the true one: their ratio).
    double ms_16 = 0.0, rmse_16 = 0.0, est_16 = 0.0;
    // Refined to the target: frame time (one-shot), true and estimated RMSE, shadow rays per
    // penumbra pixel, pixels left over the target (at the cap).
    double ms_target = 0.0, rmse_target = 0.0, est_target = 0.0, rays_per_penumbra_px = 0.0;
    std::size_t above_target = 0;
};

// The estimated RMSE over the mask's channels: the estimate of each channel's sampling error (views'
// channel_error) with its own 8-bit rounding (views' rounding) added in square, as the true RMSE
// against an unrounded reference holds both.
double estimated_rmse(const rt::ViewBuffers& views, const std::vector<std::uint8_t>& mask);

TargetRow measure_error_target(rt::ProgressiveRenderer& renderer, const BenchScene& scene,
                               const std::shared_ptr<const rt::PreparedScene>& lit, const Reference& ref,
                               double target, int repeats);

std::string error_target_table(const std::vector<TargetRow>& rows, double target);

}  // namespace rtbench
