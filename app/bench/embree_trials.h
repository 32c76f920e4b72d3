// rt-bench --embree-trials: the Embree backend's configurations (embree_backend.h) side by side on
// the same scenes, each frame's time and its image against ours, to choose the fastest one whose
// images equal ours (docs/performance.md, "Embree at its best").
#pragma once

#include <string>
#include <vector>

#include "embree_backend.h"

namespace rtbench {

struct EmbreeTrial {
    std::string scene;
    EmbreeConfig config;
    bool ours = false;          // the row of our renderer (seed), timed in turn with the configurations
    double build_ms = 0.0;      // median of the builds
    double frame_ms = 0.0;      // median of the frames (seed sampler, 1440x900, 16 samples)
    double frame_cpu_ms = 0.0;  // their process CPU time, median: steadier on a shared machine
    double rmse = 0.0;          // the image against ours, 8-bit levels
    int max_diff = 0, differing_pixels = 0;
};

// Every configuration on every scene, the configurations' frames and ours taking turns (repeats
// rounds) so that all see the same load; with `threads` threads. Each scene's first row is ours.
std::vector<EmbreeTrial> run_embree_trials(const std::vector<std::string>& scenes,
                                           const std::vector<EmbreeConfig>& configs, int repeats,
                                           int threads);

std::string embree_trials_table(const std::vector<EmbreeTrial>& trials);

// The configurations rt-bench tries by default: the chosen one, and each of its choices changed.
std::vector<EmbreeConfig> default_embree_trials();

}  // namespace rtbench
