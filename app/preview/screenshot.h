// Saving the displayed render (key P, the Save PNG button) as a timestamped PNG beside the scene.
#pragma once

#include <ctime>
#include <string>

#include "render/progressive.h"

namespace rt {

// "<scene stem>-YYYYmmdd-HHMMSS.png" for local time `when`.
std::string screenshot_name(const std::string& scene_path, std::time_t when);

// Where screenshots of `scene_path` go: its folder when that is writable, else the user's
// pictures folder ($XDG_PICTURES_DIR, else XDG_PICTURES_DIR of user-dirs.dirs, else ~/Pictures),
// else the home folder. Absolute.
std::string screenshot_folder(const std::string& scene_path);

// Writes the converged image if the render has converged, else the frame on screen, to
// screenshot_name(...) in screenshot_folder(...) (a "-2", "-3", ... suffix when that name is
// taken within the same second). Returns the absolute path written; throws std::runtime_error on
// failure.
std::string save_screenshot(const ProgressiveRenderer& renderer, const DisplayFrame& shown,
                            const std::string& scene_path);

}  // namespace rt
