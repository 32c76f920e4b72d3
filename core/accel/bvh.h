// A bounding volume hierarchy built with the binned surface-area heuristic, stored as a flat
// array in depth-first order: an interior node's left child follows it directly.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "geometry/bounds.h"

namespace rt {

// 32 bytes: two nodes a cache line.
struct BvhNode {
    FloatBox box;
    std::uint32_t offset = 0;  // leaf: first item in Bvh::items; interior: index of the right child
    std::uint16_t count = 0;   // items in a leaf; 0 for an interior node
    std::uint8_t axis = 0;     // split axis of an interior node (near child first by ray sign)
    bool leaf() const { return count > 0; }
};
static_assert(sizeof(BvhNode) == 32);

// Traversal stacks hold this many entries; the builder keeps every tree shallower.
constexpr int kMaxBvhDepth = 128;

struct Bvh {
    std::vector<BvhNode> nodes;        // nodes[0] is the root; empty when there is nothing to bound
    std::vector<std::uint32_t> items;  // indices into the boxes given to build_bvh, in leaf order
};

// Builds over `count` items whose boxes box_of(i) gives (called once per item, from several
// threads) on `threads` threads (0: every CPU this process may use); leaves hold at most
// `max_leaf_size` items. The tree does not depend on the thread count. A node's box is the
// FloatBox of the items' boxes.
Bvh build_bvh(std::size_t count, const std::function<Aabb(std::uint32_t)>& box_of, int max_leaf_size = 4,
              int threads = 0);
// The builder of the code level it is compiled for: build_bvh (accel/bvh_dispatch.cpp) calls the
// copy of the chosen level (base/isa_level.h). Every level builds the same tree: the same
// arithmetic, without FMA.
Bvh build_bvh_here(std::size_t count, const std::function<Aabb(std::uint32_t)>& box_of, int max_leaf_size,
                   int threads);
// One level's builder (accel/builder_table.cpp).
struct BvhBuilder {
    decltype(&build_bvh_here) build = nullptr;
};
Bvh build_bvh(const std::vector<Aabb>& boxes, int max_leaf_size = 4, int threads = 0);

// Depth of the tree (1 for a single leaf), for stats and tests.
int bvh_depth(const Bvh& bvh);

}  // namespace rt
