#include "error_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rtbench {

double neighbour_correlation(std::span<const float> error, std::span<const std::uint8_t> mask, int width,
                             int height) {
    double cross = 0.0, energy = 0.0;
    auto pair = [&](std::size_t p, std::size_t q) {
        for (int c = 0; c < 3; ++c) {
            const double a = error[p * 3 + std::size_t(c)], b = error[q * 3 + std::size_t(c)];
            cross += a * b;
            energy += 0.5 * (a * a + b * b);
        }
    };
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            const std::size_t p = std::size_t(y) * std::size_t(width) + std::size_t(x);
            if (!mask[p]) continue;
            if (x + 1 < width && mask[p + 1]) pair(p, p + 1);
            if (y + 1 < height && mask[p + std::size_t(width)]) pair(p, p + std::size_t(width));
        }
    }
    return energy > 0.0 ? cross / energy : 0.0;
}

ErrorStats measure_error(std::span<const float> reference, std::span<const float> test,
                         std::span<const std::uint8_t> mask, int width, int height) {
    const std::size_t pixels = std::size_t(width) * std::size_t(height);
    if (reference.size() != pixels * 3 || test.size() != pixels * 3 || mask.size() != pixels)
        throw std::invalid_argument("measure_error: sizes differ");
    ErrorStats s;
    std::vector<float> error(pixels * 3);
    double masked_sq = 0.0, all_sq = 0.0;
    for (std::size_t i = 0; i < pixels * 3; ++i) {
        const double e = double(test[i]) - double(reference[i]);
        error[i] = float(e);
        all_sq += e * e;
        if (mask[i / 3]) {
            masked_sq += e * e;
            s.max_err = std::max(s.max_err, std::abs(e));
        }
    }
    s.mask_pixels =
        std::size_t(std::count_if(mask.begin(), mask.end(), [](std::uint8_t m) { return m != 0; }));
    s.rmse = s.mask_pixels ? std::sqrt(masked_sq / double(s.mask_pixels * 3)) : 0.0;
    s.rmse_all = pixels ? std::sqrt(all_sq / double(pixels * 3)) : 0.0;
    s.banding = neighbour_correlation(error, mask, width, height);
    s.band_levels = s.rmse * std::sqrt(std::max(s.banding, 0.0));
    return s;
}

std::vector<float> to_float(std::span<const std::uint8_t> rgb) {
    return std::vector<float>(rgb.begin(), rgb.end());
}

}  // namespace rtbench
