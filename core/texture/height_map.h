// Height maps for bump mapping, loaded from XPM (the original's format) or PNG.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rt {

struct HeightMap {
    int width = 0;
    int height = 0;
    std::vector<float> heights;  // row-major, top row first, each in [0,1]

    // Texel with wrap-around in both directions (negative coordinates too).
    float at(int x, int y) const {
        int wx = x % width, wy = y % height;
        if (wx < 0) wx += width;
        if (wy < 0) wy += height;
        return heights[std::size_t(wy) * std::size_t(width) + std::size_t(wx)];
    }
};

// Height of a pixel = its luminance (0.2126 R + 0.7152 G + 0.0722 B) / 255; for the grey maps the
// original uses this equals its blue-byte rule. The format is chosen by content (PNG signature,
// else XPM). An XPM colour is #RGB, #RRGGBB, #RRRGGGBBB, #RRRRGGGGBBBB, an X11 colour name
// (texture/x11_colours.h) or None (transparent), which is height 0; a line's 'c' colour is used,
// else its 'g', 'g4' or 'm' one. Throws std::runtime_error with a message naming the path (and the
// XPM line, and column where it points at one, when the file is malformed).
HeightMap load_height_map(const std::string& path);

// Decodes a height map already in memory; `path` is used in messages only (the fuzz target's entry).
HeightMap decode_height_map(std::string_view bytes, const std::string& path);

}  // namespace rt
