// X11 colour names as XPM files use them: "LightGray", "light gray", "gray20", "DarkSlateGray4".
#pragma once

#include <optional>
#include <string_view>

#include "scene/scene.h"

namespace rt {

// The colour the X11 colour database gives `name`, or nullopt for a name it does not have. Case and
// spaces are ignored and "grey" is the same as "gray" (X11 spells its greys both ways), so
// "Light Grey" and "LIGHTGRAY" are one colour. Besides the database's names: gray0..gray100 (and
// grey0..grey100) and the two names ImageMagick's XPM writer emits that X11 no longer has.
std::optional<Color8> find_x11_colour(std::string_view name);

}  // namespace rt
