#include "render/pass_plan.h"

#include <algorithm>

#include "lighting/shadow_packet.h"

namespace rt {

std::vector<Pass> plan_passes(int samples_per_light, RenderMode mode) {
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
    std::vector<Pass> passes{Pass{8, 0, 1}};
    for (int first = 0; first < k;) {
        const int end = std::min(k, first == 0 ? ShadowPacket::kLanes : 4 * first);
        passes.push_back(Pass{1, first, end});
        first = end;
    }
    return passes;
}

}  // namespace rt
