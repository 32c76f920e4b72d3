// The image a front end shows: what the progressive renderer hands out for upload.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace rt {

// A rectangle of image pixels, from the top-left corner.
struct ImageRegion {
    int x = 0, y = 0, width = 0, height = 0;
    bool operator==(const ImageRegion&) const = default;
};

// The displayed image: RGBA8 packed with R in the lowest byte.
struct DisplayFrame {
    int width = 0;
    int height = 0;
    std::vector<std::uint32_t> rgba;
    std::uint64_t generation = 0;
    std::uint64_t version = 0;  // grows as tiles land
    int passes_done = 0;
    // What the last fetch changed (the whole image after a restart, else the tiles that landed),
    // so a presenter uploads only those; and each tile's version when it was copied.
    std::vector<ImageRegion> changed;
    std::vector<std::uint32_t> tile_versions;
};

// RGB of a display frame (alpha dropped).
Image to_image(const DisplayFrame& frame);

}  // namespace rt
