// The speed-against-error sweep of one scene: every sampler of rt::kAllSamplers, and the default
// one with adaptive penumbra sampling, at each sample count, timed and compared with the reference
// (reference.h) at a reduced size.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/progressive.h"
#include "report.h"
#include "scenes.h"

namespace rtbench {

// Every sampler's name and kAdaptiveRow, in the sweep's order.
std::vector<std::string> sweep_sampler_names();

struct SweepOptions {
    int width = 480, height = 300;
    std::vector<int> counts{1, 4, 9, 16, 25, 64, 256};
    std::vector<std::string> samplers = sweep_sampler_names();
    int repeats = 3;
    std::string cache_dir;      // where reference images are cached; empty = no cache
    int reference_samples = 0;  // per light; 0 = kReferenceSamples
};

// Rows in the order sampler, then count. `reference_ms`, when given, receives the time spent on
// the reference (0 when it came from the cache).
std::vector<ErrorRow> sweep_scene(rt::ProgressiveRenderer& renderer, const BenchScene& scene,
                                  const std::shared_ptr<const rt::PreparedScene>& lit,
                                  const SweepOptions& options, double* reference_ms = nullptr);

}  // namespace rtbench
