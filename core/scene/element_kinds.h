// The seven kinds of .rt element, their identifiers ("sp") and names in messages ("sphere"), and
// how many of each a text holds.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace rt::parsing {

enum class Kind { Ambient, Camera, Light, Sphere, Plane, Cylinder, Cone };

struct Identifier {
    std::string_view text;
    Kind kind;
    const char* name;  // message prefix
};

inline constexpr Identifier kIdentifiers[] = {
    {"A", Kind::Ambient, "ambient"}, {"C", Kind::Camera, "camera"}, {"L", Kind::Light, "light"},
    {"sp", Kind::Sphere, "sphere"},  {"pl", Kind::Plane, "plane"},  {"cy", Kind::Cylinder, "cylinder"},
    {"co", Kind::Cone, "cone"},
};

// The identifier `text` is, or null.
inline const Identifier* find_identifier(std::string_view text) {
    for (const Identifier& id : kIdentifiers) {
        if (id.text == text) return &id;
    }
    return nullptr;
}

// The elements of each kind a text holds (indexed by Kind).
struct ElementCounts {
    std::array<std::size_t, std::size_t(Kind::Cone) + 1> of{};
    std::size_t operator[](Kind k) const { return of[std::size_t(k)]; }
    ElementCounts& operator+=(const ElementCounts& o) {
        for (std::size_t k = 0; k < of.size(); ++k) of[k] += o.of[k];
        return *this;
    }
};

// Counted from the first token of each line: exactly what parsing `text` gives when it parses,
// so that arrays can be reserved before.
ElementCounts count_elements(std::string_view text);

}  // namespace rt::parsing
