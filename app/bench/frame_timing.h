// Timings of whole frames with the renderer's own clock: restart() to convergence, and an edit
// (move an object, update the prepared scene in place, restart) to the first coarse pass on screen.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "render/progressive.h"
#include "scenes.h"

namespace rtbench {

struct Spread {
    double median = 0.0, min = 0.0, max = 0.0;
};

// Median (mean of the middle two for an even count), min and max; zeros for no values.
Spread spread_of(std::vector<double> values);

struct FrameTimes {
    Spread ms;
    std::uint64_t primary_rays = 0;  // per frame
    std::uint64_t shadow_rays = 0;
    double primary_per_s = 0.0;  // at the median frame time
    double shadow_per_s = 0.0;
};

// `repeats` converged frames (after one warm-up frame when `warm_up`) on `renderer`.
FrameTimes time_frames(rt::ProgressiveRenderer& renderer,
                       const std::shared_ptr<const rt::PreparedScene>& scene, const rt::Camera& camera,
                       const rt::RenderSettings& settings, int repeats,
                       rt::RenderMode mode = rt::RenderMode::one_shot, bool warm_up = true);

struct EditTimes {
    Spread update_ms;         // pause the renderer, update the prepared scene in place (or rebuild it)
    Spread coarse_ms;         // restart() to the complete coarse pass
    Spread total_ms;          // the two together: edit to first picture
    bool refitted = false;    // update_prepared_scene did it (else prepare_scene rebuilt the scene)
    int fresh_max_diff = -1;  // the converged edited frame against a fresh build's, max channel difference
};

// Moves the first sphere (or the first bounded object) a little, `repeats` times: each time the
// renderer pauses, the prepared scene is updated in place (update_prepared_scene: the shape replaced, the
// BVH refitted) and the renderer restarted progressively. Then the converged frame is compared
// with that of a fresh prepare_scene of the edited scene. (rt-preview's document does not take
// this path yet: its undo steps share the prepared scene, so an edit there still prepares it anew.)
EditTimes time_edits(rt::ProgressiveRenderer& renderer, const BenchScene& scene,
                     const rt::RenderSettings& settings, int repeats);

// Median time of `repeats` builds of the acceleration structure alone.
Spread time_accel_builds(const rt::Scene& scene, int repeats);

}  // namespace rtbench
