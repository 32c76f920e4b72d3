// The image a front end shows: what the progressive renderer hands out for upload.
#pragma once

#include <cstdint>
#include <vector>

#include "image/image.h"

namespace rt {

// The displayed image: RGBA8 packed with R in the lowest byte.
struct DisplayFrame {
    int width = 0;
    int height = 0;
    std::vector<std::uint32_t> rgba;
    std::uint64_t generation = 0;
    std::uint64_t version = 0;  // grows as tiles land
    int passes_done = 0;
};

// RGB of a display frame (alpha dropped).
Image to_image(const DisplayFrame& frame);

}  // namespace rt
