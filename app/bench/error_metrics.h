// Error of a render against a reference, in 8-bit levels, over the penumbra pixels.
//
// Definitions (docs/performance.md, "Speed against error"):
// - reference: RGB in 0..255, not rounded (so a perfect 8-bit render scores about 0.29, its rounding);
// - penumbra mask: pixels where, in the reference, some light's shadow factor is strictly between
//   0 (lit) and 1 (unlit): the only pixels a sampler can get wrong inside the disc's shadow;
// - rmse and max_err: over every channel of the masked pixels, test minus reference;
// - banding: correlation of the signed error between neighbouring masked pixels (horizontal and
//   vertical pairs, per channel, not centred): sum(e_p e_q) / (sum(e_p^2 + e_q^2) / 2). White
//   noise gives 0, a smooth or stepped error (bands, spokes, a constant bias) gives close to 1;
// - band_levels = rmse * sqrt(max(banding, 0)): the structured part of the error in levels; above
//   about one level it shows as bands.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace rtbench {

struct ErrorStats {
    double rmse = 0.0;
    double max_err = 0.0;
    double banding = 0.0;
    double band_levels = 0.0;
    double rmse_all = 0.0;  // over every pixel of the image, masked or not
    std::size_t mask_pixels = 0;
};

// `reference` and `test` hold 3 values per pixel (0..255), `mask` one byte per pixel (non-zero =
// penumbra), all width x height, row-major. Throws std::invalid_argument on mismatched sizes.
ErrorStats measure_error(std::span<const float> reference, std::span<const float> test,
                         std::span<const std::uint8_t> mask, int width, int height);

// The banding measure alone, for a signed error of 3 values per pixel.
double neighbour_correlation(std::span<const float> error, std::span<const std::uint8_t> mask, int width,
                             int height);

// An 8-bit image's channels as floats.
std::vector<float> to_float(std::span<const std::uint8_t> rgb);

}  // namespace rtbench
