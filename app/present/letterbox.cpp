#include "present/letterbox.h"

#include <algorithm>
#include <cmath>

namespace rt {

ViewRect letterbox(int image_width, int image_height, int fb_width, int fb_height) {
    if (image_width <= 0 || image_height <= 0) return {0, 0, fb_width, fb_height};
    const double scale = std::min(double(fb_width) / image_width, double(fb_height) / image_height);
    const int w = std::clamp(int(std::lround(image_width * scale)), 1, std::max(fb_width, 1));
    const int h = std::clamp(int(std::lround(image_height * scale)), 1, std::max(fb_height, 1));
    return {(fb_width - w) / 2, (fb_height - h) / 2, w, h};
}

}  // namespace rt
