// How many elements of each kind (scene/scene_item.h has their identifiers and names) a text holds.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "scene/scene_item.h"

namespace rt::parsing {

using Identifier = ElementKind;  // the table of scene/scene_item.h

// The elements of each kind a text holds (indexed by ItemKind).
struct ElementCounts {
    std::array<std::size_t, std::size_t(ItemKind::cone) + 1> of{};
    std::size_t operator[](ItemKind k) const { return of[std::size_t(k)]; }
    ElementCounts& operator+=(const ElementCounts& o) {
        for (std::size_t k = 0; k < of.size(); ++k) of[k] += o.of[k];
        return *this;
    }
};

// Counted from the first token of each line: exactly what parsing `text` gives when it parses,
// so that arrays can be reserved before.
ElementCounts count_elements(std::string_view text);

}  // namespace rt::parsing
