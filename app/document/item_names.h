// The names of scene items: the labels the panels and messages show, the widget keys, and
// rt-shot's --select spelling.
#pragma once

#include <string>

#include "scene/scene_item.h"

namespace rt {

// "sphere 2", "light 0", "camera", ...
std::string item_label(SceneItem item);
// "sphere.2", "light.0", "camera", ...: the prefix of its widgets' names in the Scene panel.
std::string item_key(SceneItem item);

// Reads "sphere:2", "light:0", "camera" or "ambient" (rt-shot's --select); none when malformed.
SceneItem parse_item(const std::string& text);

}  // namespace rt
