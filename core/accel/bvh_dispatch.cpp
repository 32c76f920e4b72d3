// The BVH build's entry points, outside the hot sources: they call the builder of the chosen
// code level (base/isa_level.h), whose 4-wide box arithmetic AVX2 keeps in registers where SSE2
// spills it.
#include <algorithm>

#include "accel/bvh.h"
#include "accel/bvh_check.h"
#include "base/invariants.h"
#include "base/isa_level.h"

// One builder per level (accel/builder_table.cpp); CMake defines RT_KERNELS_AVX2 when the build
// has that level's copy.
extern "C" const rt::BvhBuilder rt_bvh_builder_base;
#ifdef RT_KERNELS_AVX2
extern "C" const rt::BvhBuilder rt_bvh_builder_avx2;
#endif

namespace rt {
namespace {

const BvhBuilder& builder() {
#ifdef RT_KERNELS_AVX2
    if (isa_level() == IsaLevel::avx2) return rt_bvh_builder_avx2;
#endif
    return rt_bvh_builder_base;
}

int depth_from(const Bvh& bvh, std::uint32_t node) {
    const BvhNode& n = bvh.nodes[node];
    if (n.leaf()) return 1;
    return 1 + std::max(depth_from(bvh, node + 1), depth_from(bvh, n.offset));
}

}  // namespace

Bvh build_bvh(std::size_t count, const std::function<Aabb(std::uint32_t)>& box_of, int max_leaf_size,
              int threads) {
    Bvh bvh = builder().build(count, box_of, max_leaf_size, threads);
    RT_CHECK_INVARIANT("the BVH a build made", bvh_fault(bvh, count, box_of));
    return bvh;
}

Bvh build_bvh(const std::vector<Aabb>& boxes, int max_leaf_size, int threads) {
    return build_bvh(
        boxes.size(), [&](std::uint32_t i) { return boxes[i]; }, max_leaf_size, threads);
}

int bvh_depth(const Bvh& bvh) {
    return bvh.nodes.empty() ? 0 : depth_from(bvh, 0);
}

}  // namespace rt
