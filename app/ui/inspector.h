// The pixel inspector's tooltip (I toggles it, held Alt shows it): at the cursor, why the pixel
// under it looks as it does, from render/inspect.h (the renderer's own numbers for that pixel)
// with the lines of the object and lights in the file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "document/document.h"
#include "render/inspect.h"
#include "scene/parser.h"

namespace rt {

// The tooltip's lines. `places` (the document's text parsed) gives the file lines; null: none.
std::vector<std::string> inspection_lines(const PixelInspection& in, const ScenePlaces* places);

// The last inspection and the document's places, kept while the cursor and the image stay.
struct InspectorCache {
    std::uint64_t generation = 0;  // of the frame job inspected
    int x = -1, y = -1;
    PixelInspection inspection;
    std::uint64_t places_revision = ~0ull;
    ScenePlaces places;
    bool places_known = false;
};

// Draws the tooltip for pixel (x, y) of `job`'s image; call inside an ImGui frame.
void draw_inspector(InspectorCache& cache, const SceneDocument& doc, const FrameJob& job, int x, int y);

}  // namespace rt
