// What a valid BVH is, checked: every item in exactly one leaf, each node's box the FloatBox of
// the items below it (at least containing them after a refit, which may leave a box looser), the
// left child right after its parent, and no deeper than traversal stacks hold. The builder checks
// its trees with it when invariant checks are on (base/invariants.h); the tests check with it too.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "accel/bvh.h"

namespace rt {

enum class BoxFit { exact, containing };

// "" for a valid tree over `count` items with boxes box_of(i), else the first fault found.
std::string bvh_fault(const Bvh& bvh, std::size_t count, const std::function<Aabb(std::uint32_t)>& box_of,
                      BoxFit fit = BoxFit::exact);

}  // namespace rt
