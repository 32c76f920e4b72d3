// The selection overlay the presenter draws, made once per selection mask on the CPU so that the
// shader reads one texel per pixel instead of searching a 5x5 neighbourhood every frame.
#pragma once

#include <cstdint>
#include <vector>

#include "render/display_frame.h"

namespace rt {

// What each image pixel shows: the selection's tint, its outline, or the plain image.
enum OverlayClass : std::uint8_t { kOverlayNone = 0, kOverlayOutline = 128, kOverlayInside = 255 };

constexpr int kOutlinePixels = 2;  // the outline's width, just outside the silhouette

struct SelectionOverlay {
    int width = 0, height = 0;
    std::vector<std::uint8_t> classes;  // one OverlayClass per pixel, row 0 at the top
    ImageRegion box;                    // the pixels not kOverlayNone lie inside; 0 x 0: no overlay
    bool empty() const { return box.width <= 0; }
};

// From a selection mask (one byte per pixel, selected where >= 128): inside where selected, the
// outline where an unselected pixel has a selected one within kOutlinePixels in x and y (a 5x5
// square, cut at the image's edges), none elsewhere.
SelectionOverlay make_selection_overlay(int width, int height, const std::uint8_t* mask);

}  // namespace rt
