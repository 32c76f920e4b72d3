// Shadow occluder pools for the points of a tile, per light: most points near one another see
// the light past the same few shapes, so a pool gathered once for a group of points lets each
// of them find its own occluders without a BVH walk (gather_occluders_among).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lighting/occluders.h"

namespace rt {

class TilePools {
public:
    // Pools for points on a cols x rows grid of cells (one point per cell at most): leaves[point]
    // is the level-0 region of the point's cell (leaf_of), origins[point] its shadow ray origin,
    // or null when it does not see the light. A pool is gathered from the BVH for the whole grid,
    // or else for its quarters, recursively, while it would hold more than kMaxShapes bounded
    // shapes. Each pool is then narrowed for the quarters of its region, down to regions of
    // kMinCells across: most of them end up empty (their points see the whole light), the others
    // with the few shapes near their points' rays. Both spans must outlive the queries.
    void build(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos, int cols, int rows,
               std::span<const std::uint16_t> leaves, std::span<const Vec3* const> origins);

    // The level-0 region of cell (x, y) of a grid `cols` wide; the same for every light's pools,
    // so the caller finds it once per point.
    static std::uint16_t leaf_of(int x, int y, int cols) {
        return std::uint16_t(y / kMinCells * ((cols + kMinCells - 1) / kMinCells) + x / kMinCells);
    }

    // The pool of a point, as the shadow query takes it (lighting/shadow_query.h): empty when the
    // point sees the whole light, null when it needs a gather of its own through the BVH.
    const PoolView* pool_of(std::size_t point) const {
        const std::int32_t p = pool_index(point);
        return p < 0 ? nullptr : &views_[std::size_t(p)];
    }

    // Callgrind on the 10k-sphere field (720x450, 2 lights): a BVH gather of up to 256 shapes
    // narrowed down needs 2% fewer instructions than one of 64 and 3% fewer than 32; leaves of
    // 4 cells across 4% fewer than of 2 (more narrowing) and 8 (more per-point filtering).
    static constexpr std::size_t kMaxShapes = 256;
    static constexpr int kMinCells = 4;

private:
    // The boxes of the points' origins, region by region: level 0 has regions of kMinCells
    // cells across, and each level above joins 2 x 2 regions of the one below. A pool found for
    // a region is noted in its level-0 regions (leaf_pools_).
    struct Level {
        int cols = 0, rows = 0;
        std::vector<Aabb> boxes;
    };
    // The pool of a region, narrowed from its parent's pool, or gathered when parent is -1.
    void build_region(int level, int x, int y, std::int32_t parent);
    void split(int level, int x, int y, std::int32_t parent);
    void assign(int level, int x, int y, std::int32_t pool);
    std::int32_t pool_index(std::size_t point) const { return leaf_pools_[leaves_[point]]; }

    const Accel* accel_ = nullptr;
    const ShadowConfig* config_ = nullptr;
    Vec3 light_pos_{0.0};
    std::vector<Level> levels_;
    std::span<const std::uint16_t> leaves_;
    std::vector<std::int32_t> leaf_pools_;  // per level-0 region: the index of its pool, or -1
    OccluderPool gathered_;                 // a BVH gather's result, before it joins the arena
    PoolArena arena_;
    std::vector<PoolArena::Range> ranges_;  // the pools; ranges_[0] is the only empty one
    std::vector<PoolView> views_;           // of ranges_, once the arena has stopped growing
};

}  // namespace rt
