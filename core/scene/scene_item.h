// An element of a scene by kind and index: what the scene panel lists and selects, what a pick
// returns and what a scene warning is about.
#pragma once

#include <cstddef>
#include <cstdint>

namespace rt {

// An object by kind and index into its array, a light, the camera or the ambient light.
enum class ItemKind : std::uint8_t { none, ambient, camera, light, sphere, plane, cylinder, cone };

struct SceneItem {
    ItemKind kind = ItemKind::none;
    std::size_t index = 0;
    bool operator==(const SceneItem&) const = default;
};

}  // namespace rt
