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
    origins_ = origins;
    pool_count_ = 0;
    pool_of_.assign(origins.size(), -1);
    int size = 1;
    while (size < std::max(cols, rows)) size *= 2;
    build_region({0, 0, size});
}

void TilePools::build_region(const Region& r) {
    Aabb box;
    const int x1 = std::min(r.x0 + r.size, cols_), y1 = std::min(r.y0 + r.size, rows_);
    for (int y = r.y0; y < y1; ++y) {
        for (int x = r.x0; x < x1; ++x) {
            const std::int32_t point = cells_[std::size_t(y * cols_ + x)];
            if (point >= 0 && origins_[std::size_t(point)]) box.grow(*origins_[std::size_t(point)]);
        }
    }
    if (box.empty()) return;  // no point here sees the light
    if (pools_.size() == pool_count_) pools_.emplace_back();
    if (gather_occluders_from_box(*accel_, box, light_pos_, *config_, kMaxShapes, pools_[pool_count_])) {
        for (int y = r.y0; y < y1; ++y) {
            for (int x = r.x0; x < x1; ++x) {
                const std::int32_t point = cells_[std::size_t(y * cols_ + x)];
                if (point >= 0) pool_of_[std::size_t(point)] = std::int32_t(pool_count_);
            }
        }
        ++pool_count_;
        return;
    }
    if (r.size <= kMinCells) return;  // its points gather their own
    const int half = r.size / 2;
    for (int q = 0; q < 4; ++q) {
        const Region quarter{r.x0 + (q & 1) * half, r.y0 + (q >> 1) * half, half};
        if (quarter.x0 < cols_ && quarter.y0 < rows_) build_region(quarter);
    }
}

}  // namespace rt
