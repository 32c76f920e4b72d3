// Turns a Scene back into .rt text that parse_scene reads back to an equal Scene.
#pragma once

#include <string>

#include "scene/scene.h"

namespace rt {

std::string write_scene(const Scene& scene);

}  // namespace rt
