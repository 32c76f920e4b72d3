// The Scene panel's list without ImGui: its rows (the ambient light, the camera, then the lights
// and objects in the file's order) and the filter that keeps the rows matching typed text.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "scene/scene.h"
#include "scene/scene_item.h"

namespace rt {

struct ListRows {
    const Scene& s;
    std::size_t count() const;
    std::array<std::pair<ItemKind, std::size_t>, 5> groups() const;  // the lights and objects
    SceneItem item(std::size_t row) const;
    std::size_t row_of(SceneItem item) const;
    std::string detail(SceneItem item) const;  // its colour as the file writes it ("255,0,0")
};

// The rows (ascending) whose item `text` names, ignoring case and the spaces around it: it is the
// start of the item's label ("sphere 12", "light 0", "camera") or of its kind's word in the file
// with the index ("sp 12", "l 0", "c"), of its index ("12") or of its colour as the file writes it
// ("255,0,0"). Empty text keeps every row. At a million objects this takes some milliseconds:
// call it when the text or the scene changed, not every frame.
std::vector<std::size_t> filter_rows(const Scene& scene, std::string_view text);

}  // namespace rt
