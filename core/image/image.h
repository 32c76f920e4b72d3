// 8-bit RGB images: PNG read/write (stb) and the metrics that golden tests use.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rt {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  // row-major, top row first, 3 bytes per pixel

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgb(std::size_t(w) * std::size_t(h) * 3, 0) {}
    std::uint8_t* pixel(int x, int y) {
        return &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
    }
    const std::uint8_t* pixel(int x, int y) const {
        return &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
    }
    bool operator==(const Image&) const = default;
};

// Reads a PNG (any channel count; converted to RGB). Throws std::runtime_error naming the path.
Image read_png(const std::string& path);

// Writes a PNG atomically: to a temporary file in the same folder, then rename(). On failure no
// file is left at `path` or at the temporary name. Throws std::runtime_error naming the path.
void write_png_atomic(const std::string& path, const Image& image);

// The image files the programs write, by extension.
enum class ImageFormat { png, bmp, tga, jpg, ppm };

// The format a path's extension names (.png, .bmp, .tga, .jpg/.jpeg, .ppm; any case); "-" means
// PNG on standard output. None for any other extension.
std::optional<ImageFormat> image_format_for(const std::string& path);

// Writes the image in the format of the path's extension, atomically as write_png_atomic does;
// "-" writes PNG to standard output. Throws std::runtime_error naming the path (also for an
// extension image_format_for does not know).
void write_image(const std::string& path, const Image& image);

// Differences of two images of equal size, per channel value in 0..255.
struct ImageDiff {
    double rmse = 0.0;          // root mean square difference over all channels
    double psnr = 0.0;          // 20 log10(255 / rmse); +inf when identical
    int max_diff = 0;           // largest absolute channel difference
    double mean_diff = 0.0;     // mean absolute channel difference
    long differing_pixels = 0;  // pixels with any channel different
};

// Throws std::invalid_argument when the sizes differ.
ImageDiff compare_images(const Image& a, const Image& b);

}  // namespace rt
