#include "render/tile_pools.h"

#include <algorithm>

namespace rt {

void TilePools::build(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos, int cols,
                      int rows, std::span<const std::uint16_t> leaves, std::span<const Vec3* const> origins) {
    accel_ = &accel;
    config_ = &config;
    light_pos_ = light_pos;
    arena_.clear();
    ranges_.assign(1, PoolArena::Range{});
    views_.assign(1, arena_.view(ranges_[0]));
    leaves_ = leaves;
    // The box pyramid, from the smallest regions up.
    std::size_t level_count = 0;
    for (int size = kMinCells;; size *= 2) {
        if (levels_.size() == level_count) levels_.emplace_back();
        Level& level = levels_[level_count++];
        level.cols = (cols + size - 1) / size;
        level.rows = (rows + size - 1) / size;
        level.boxes.assign(std::size_t(level.cols * level.rows), Aabb{});
        if (size >= cols && size >= rows) break;
    }
    Level& smallest = levels_[0];
    leaf_pools_.assign(smallest.boxes.size(), -1);
    bool any_lit = false;
    for (std::size_t point = 0; point < origins.size(); ++point) {
        if (!origins[point]) continue;
        smallest.boxes[leaves[point]].grow(*origins[point]);
        any_lit = true;
    }
    if (!any_lit) return;  // a tile of sky, or in this light's back
    for (std::size_t l = 1; l < level_count; ++l) {
        const Level& below = levels_[l - 1];
        Level& level = levels_[l];
        for (int y = 0; y < below.rows; ++y) {
            for (int x = 0; x < below.cols; ++x) {
                const Aabb& b = below.boxes[std::size_t(y * below.cols + x)];
                if (b.empty()) continue;
                level.boxes[std::size_t(y / 2 * level.cols + x / 2)].grow(b);
            }
        }
    }
    build_region(int(level_count) - 1, 0, 0, -1);
    views_.clear();
    for (const PoolArena::Range& range : ranges_) views_.push_back(arena_.view(range));
}

void TilePools::build_region(int level, int x, int y, std::int32_t parent) {
    const Level& l = levels_[std::size_t(level)];
    const Aabb& box = l.boxes[std::size_t(y * l.cols + x)];
    if (box.empty()) return;  // no point here sees the light
    PoolArena::Range pool;
    if (parent >= 0) {
        pool = narrow_pool(*accel_, arena_, ranges_[std::size_t(parent)], box, light_pos_, *config_);
    } else if (gather_occluders_from_box(*accel_, box, light_pos_, *config_, kMaxShapes, gathered_)) {
        pool = arena_.add(gathered_);
    } else {
        if (level > 0) split(level, x, y, -1);  // else its points gather their own
        return;
    }
    if (pool.count == 0 && pool.plane_count == 0) {  // every point here sees the whole light
        assign(level, x, y, 0);
        return;
    }
    const std::int32_t index = std::int32_t(ranges_.size());
    ranges_.push_back(pool);
    if (level == 0) {
        assign(level, x, y, index);
    } else {
        split(level, x, y, index);
    }
}

void TilePools::split(int level, int x, int y, std::int32_t parent) {
    const Level& below = levels_[std::size_t(level - 1)];
    for (int q = 0; q < 4; ++q) {
        const int qx = 2 * x + (q & 1), qy = 2 * y + (q >> 1);
        if (qx < below.cols && qy < below.rows) build_region(level - 1, qx, qy, parent);
    }
}

void TilePools::assign(int level, int x, int y, std::int32_t pool) {
    const Level& smallest = levels_[0];
    const int x1 = std::min((x + 1) << level, smallest.cols), y1 = std::min((y + 1) << level, smallest.rows);
    for (int ly = y << level; ly < y1; ++ly) {
        for (int lx = x << level; lx < x1; ++lx) leaf_pools_[std::size_t(ly * smallest.cols + lx)] = pool;
    }
}

}  // namespace rt
