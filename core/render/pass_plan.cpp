#include "render/pass_plan.h"

#include <algorithm>

#include "lighting/shadow_ray_packet.h"

namespace rt {

std::vector<Pass> plan_passes(int samples_per_light, RenderMode mode, int coarse_block, bool refine) {
    const int k = std::max(samples_per_light, 1);
    switch (mode) {
        case RenderMode::one_shot:
            return {Pass{1, 0, k}};
        case RenderMode::interactive:
            return {Pass{8, 0, 1}, Pass{4, 0, 1}, Pass{2, 0, 1}};
        case RenderMode::progressive:
            break;
    }
    // The first full-resolution pass takes a whole packet of samples (the default count), so
    // that it is the one-shot pass itself. Slices of fewer samples test each pixel's occluders
    // with a mostly empty packet, then again for the next slice, and keep the open pixels' state
    // in between: callgrind, 1440x900, 16 samples, slices [0,1), [1,4), [4,16) cost 1.25x the
    // one-shot's instructions on perf_all_objects and 2.06x on stress_200_objects, [0,1), [1,16)
    // still 1.21x and 2.06x; this plan 1.03x and 1.02x (the coarse pass).
    std::vector<Pass> passes;
    if (coarse_block > 1) passes.push_back(Pass{coarse_block, 0, 1});
    for (int first = 0; first < k;) {
        const int end = std::min(k, first == 0 ? ShadowPacket::kLanes : 4 * first);
        passes.push_back(Pass{1, first, end});
        first = end;
    }
    for (int step = 1; refine && step <= kMaxRefineSteps; ++step) passes.push_back(Pass{1, k, k, step});
    return passes;
}

int choose_coarse_block(const PassTimings& last) {
    if (last.full_ms < 0.0) return kCoarseBlock;
    if (last.full_ms < kNoCoarseBelowMs) return 0;
    if (last.coarse_ms < 0.0 || last.coarse_block < 2) return kCoarseBlock;
    // Its rays go with the number of blocks, 1 / block^2. Back from 16 to 8 only when 8 is well
    // within the share, so that a coarse pass near the limit does not alternate job by job.
    const double at_8 =
        last.coarse_ms * double(last.coarse_block * last.coarse_block) / double(kCoarseBlock * kCoarseBlock);
    const double share = last.coarse_block > kCoarseBlock ? 0.5 * kCoarseShare : kCoarseShare;
    return at_8 <= share * last.full_ms ? kCoarseBlock : 2 * kCoarseBlock;
}

}  // namespace rt
