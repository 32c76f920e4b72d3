#include "render/pass_plan.h"

#include <algorithm>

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
    std::vector<Pass> passes{Pass{8, 0, 1}};
    for (int first = 0; first < k;) {
        const int end = std::min(k, first == 0 ? 1 : 4 * first);
        passes.push_back(Pass{1, first, end});
        first = end;
    }
    return passes;
}

}  // namespace rt
