#include "present/selection_overlay.h"

#include <algorithm>
#include <cstddef>

namespace rt {

SelectionOverlay make_selection_overlay(int width, int height, const std::uint8_t* mask) {
    SelectionOverlay o;
    if (width <= 0 || height <= 0 || !mask) return o;
    const std::size_t w = std::size_t(width), n = w * std::size_t(height);
    // The 5x5 square is separable: a row pass marks pixels with a selected one within 2 columns,
    // a column pass over those marks gives the square.
    std::vector<std::uint8_t> rows(n, 0);
    int x0 = width, y0 = height, x1 = -1, y1 = -1;  // the selected pixels' box
    for (int y = 0; y < height; ++y) {
        const std::uint8_t* in = mask + std::size_t(y) * w;
        std::uint8_t* out = &rows[std::size_t(y) * w];
        for (int x = 0; x < width; ++x) {
            if (in[x] < 128) continue;
            x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            const int lo = std::max(0, x - kOutlinePixels), hi = std::min(width - 1, x + kOutlinePixels);
            std::fill(out + lo, out + hi + 1, std::uint8_t(1));
        }
    }
    if (x1 < 0) return o;
    o.width = width;
    o.height = height;
    o.classes.assign(n, kOverlayNone);
    x0 = std::max(0, x0 - kOutlinePixels), y0 = std::max(0, y0 - kOutlinePixels);
    x1 = std::min(width - 1, x1 + kOutlinePixels), y1 = std::min(height - 1, y1 + kOutlinePixels);
    o.box = {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
    for (int y = o.box.y; y < o.box.y + o.box.height; ++y) {
        const int lo = std::max(0, y - kOutlinePixels), hi = std::min(height - 1, y + kOutlinePixels);
        for (int x = o.box.x; x < o.box.x + o.box.width; ++x) {
            const std::size_t i = std::size_t(y) * w + std::size_t(x);
            if (mask[i] >= 128) {
                o.classes[i] = kOverlayInside;
                continue;
            }
            for (int yy = lo; yy <= hi; ++yy) {
                if (rows[std::size_t(yy) * w + std::size_t(x)]) {
                    o.classes[i] = kOverlayOutline;
                    break;
                }
            }
        }
    }
    return o;
}

}  // namespace rt
