// rt-render --inspect X,Y: a pixel's inspection (render/inspect.h) as one JSON line.
#pragma once

#include <string>

#include "render/inspect.h"
#include "scene/parser.h"

namespace rt {

// With the parsed scene's places, the object's and each light's line in the file.
std::string inspection_json(const PixelInspection& in, const ScenePlaces& places);

}  // namespace rt
