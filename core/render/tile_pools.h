// Shadow occluder pools for the points of a tile, per light: most points near one another see
// the light past the same few shapes, so a pool gathered once for a group of points lets each
// of them find its own occluders without a BVH walk (gather_occluders_among).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lighting/shadow_calc.h"

namespace rt {

class TilePools {
public:
    // Pools for the points of a cols x rows grid of cells: cells[y * cols + x] is the point's
    // index, or -1 for none; origins[point] its shadow ray origin, or null when it does not see
    // the light. A pool is first tried for the whole grid, then for its quarters, down to
    // regions of kMinCells across, keeping each pool within kMaxShapes bounded shapes.
    void build(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos, int cols, int rows,
               std::span<const std::int32_t> cells, std::span<const Vec3* const> origins);

    // The pool of a point, or null when it needs its own gather_occluders.
    const OccluderPool* pool_of(std::size_t point) const {
        const std::int32_t p = pool_of_[point];
        return p < 0 ? nullptr : &pools_[std::size_t(p)];
    }

    // Filtering a pool costs each point a test per shape, and a smaller pool serves fewer points.
    // Callgrind on 1k- and 10k-sphere fields: 16 needs 2-4% fewer instructions than 8 or 32.
    static constexpr std::size_t kMaxShapes = 16;
    static constexpr int kMinCells = 2;

private:
    struct Region {
        int x0, y0, size;
    };
    void build_region(const Region& r);

    const Accel* accel_ = nullptr;
    const ShadowConfig* config_ = nullptr;
    Vec3 light_pos_{0.0};
    int cols_ = 0, rows_ = 0;
    std::span<const std::int32_t> cells_;
    std::span<const Vec3* const> origins_;
    std::vector<OccluderPool> pools_;  // reused: only the first pool_count_ are current
    std::size_t pool_count_ = 0;
    std::vector<std::int32_t> pool_of_;
};

}  // namespace rt
