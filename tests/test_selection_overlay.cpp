// The selection overlay's classes against the definition the presenter's shader used to apply
// per pixel: inside where selected, outline where a selected pixel lies within 2 pixels in x and
// y (the neighbourhood clamped to the image), none elsewhere; and the box around them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "present/selection_overlay.h"

namespace rt {
namespace {

std::uint8_t expected_class(const std::vector<std::uint8_t>& mask, int w, int h, int x, int y) {
    auto selected = [&](int px, int py) {
        return mask[std::size_t(std::clamp(py, 0, h - 1)) * w + std::clamp(px, 0, w - 1)] >= 128;
    };
    if (selected(x, y)) return kOverlayInside;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx)
            if (selected(x + dx, y + dy)) return kOverlayOutline;
    return kOverlayNone;
}

TEST(SelectionOverlay, ClassesFollowTheFiveByFiveNeighbourhood) {
    std::mt19937 random(7);
    // Blobs of different density, touching the edges too; 127/128 is the selection threshold.
    for (const int percent : {1, 5, 30}) {
        const int w = 37, h = 23;
        std::vector<std::uint8_t> mask(std::size_t(w) * h, 0);
        for (std::uint8_t& m : mask) m = int(random() % 100) < percent ? (random() % 2 ? 255 : 128) : 127;
        const SelectionOverlay o = make_selection_overlay(w, h, mask.data());
        ASSERT_EQ(o.width, w);
        ASSERT_EQ(o.height, h);
        int x0 = w, y0 = h, x1 = -1, y1 = -1;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const std::uint8_t c = expected_class(mask, w, h, x, y);
                EXPECT_EQ(o.classes[std::size_t(y) * w + x], c) << x << "," << y << " at " << percent << "%";
                if (c != kOverlayNone)
                    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
            }
        }
        EXPECT_EQ(o.box, (ImageRegion{x0, y0, x1 - x0 + 1, y1 - y0 + 1})) << percent << "%";
    }
}

TEST(SelectionOverlay, OnePixelGivesAFiveByFiveBoxCutAtTheEdges) {
    std::vector<std::uint8_t> mask(10 * 8, 0);
    mask[3 * 10 + 4] = 255;
    SelectionOverlay o = make_selection_overlay(10, 8, mask.data());
    EXPECT_EQ(o.box, (ImageRegion{2, 1, 5, 5}));
    EXPECT_EQ(o.classes[3 * 10 + 4], kOverlayInside);
    EXPECT_EQ(o.classes[1 * 10 + 2], kOverlayOutline);
    EXPECT_EQ(o.classes[0 * 10 + 4], kOverlayNone);
    mask.assign(mask.size(), 0);
    mask[0] = 255;  // the top-left corner
    o = make_selection_overlay(10, 8, mask.data());
    EXPECT_EQ(o.box, (ImageRegion{0, 0, 3, 3}));
}

TEST(SelectionOverlay, NothingSelectedIsEmpty) {
    const std::vector<std::uint8_t> mask(16, 127);
    EXPECT_TRUE(make_selection_overlay(4, 4, mask.data()).empty());
    EXPECT_TRUE(make_selection_overlay(4, 4, nullptr).empty());
    EXPECT_TRUE(make_selection_overlay(0, 4, mask.data()).empty());
}

}  // namespace
}  // namespace rt
