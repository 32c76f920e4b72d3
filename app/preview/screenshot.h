// Saving the displayed render (key P, the Screenshot button) as a timestamped PNG.
#pragma once

#include <ctime>
#include <string>

#include "render/progressive.h"

namespace rt {

// "<scene stem>-YYYYmmdd-HHMMSS.png" for local time `when`.
std::string screenshot_name(const std::string& scene_path, std::time_t when);

// Writes the converged image if the render has converged, else the frame on screen, to
// screenshot_name(...) in the working directory (a "-2", "-3", ... suffix when that name is
// taken within the same second). Returns the path written; throws std::runtime_error on failure.
std::string save_screenshot(const ProgressiveRenderer& renderer, const DisplayFrame& shown,
                            const std::string& scene_path);

}  // namespace rt
