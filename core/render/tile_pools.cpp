#include "render/tile_pools.h"

#include <algorithm>

namespace rt {

void TilePools::build(const Accel& accel, const ShadowConfig& config, const Vec3& light_pos, int cols,
                      int rows, std::span<const std::int32_t> cells, std::span<const Vec3* const> origins) {
    accel_ = &accel;
    config_ = &config;
    light_pos_ = light_pos;
    cols_ = cols;
    rows_ = rows;
    cells_ = cells;
    pool_of_.assign(origins.size(), -1);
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
    for (int ly = 0; ly < smallest.rows; ++ly) {
        for (int lx = 0; lx < smallest.cols; ++lx) {
            Aabb box;
            const int x0 = lx * kMinCells, y0 = ly * kMinCells;
            for (int y = y0; y < std::min(y0 + kMinCells, rows); ++y) {
                for (int x = x0; x < std::min(x0 + kMinCells, cols); ++x) {
                    const std::int32_t point = cells[std::size_t(y * cols + x)];
                    if (point >= 0 && origins[std::size_t(point)]) box.grow(*origins[std::size_t(point)]);
                }
            }
            smallest.boxes[std::size_t(ly * smallest.cols + lx)] = box;
        }
    }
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
    arena_.clear();
    ranges_.assign(1, PoolArena::Range{});
    build_region(int(level_count) - 1, 0, 0, -1);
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
    const int size = kMinCells << level;
    const int x1 = std::min((x + 1) * size, cols_), y1 = std::min((y + 1) * size, rows_);
    for (int cy = y * size; cy < y1; ++cy) {
        for (int cx = x * size; cx < x1; ++cx) {
            const std::int32_t point = cells_[std::size_t(cy * cols_ + cx)];
            if (point >= 0) pool_of_[std::size_t(point)] = pool;
        }
    }
}

}  // namespace rt
