// An element of a scene by kind and index: what the scene panel lists and selects, what a pick
// returns and what a scene warning is about.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace rt {

// An object by kind and index into its array, a light, the camera or the ambient light.
enum class ItemKind : std::uint8_t { none, ambient, camera, light, sphere, plane, cylinder, cone };

// The words of each kind of element, in ItemKind order: its .rt identifier and its name, which
// labels ("sphere 2"), widget keys ("sphere.2"), --select and every message use. The parser,
// the writer, the document, the doctor and the panels all read this one table.
struct ElementKind {
    ItemKind kind;
    std::string_view text;  // the .rt identifier: "sp"
    const char* name;       // "sphere"
};

inline constexpr ElementKind kElementKinds[] = {
    {ItemKind::ambient, "A", "ambient"}, {ItemKind::camera, "C", "camera"},
    {ItemKind::light, "L", "light"},     {ItemKind::sphere, "sp", "sphere"},
    {ItemKind::plane, "pl", "plane"},    {ItemKind::cylinder, "cy", "cylinder"},
    {ItemKind::cone, "co", "cone"},
};

// The kind's words; `none` has the name "none" and no identifier.
inline constexpr ElementKind element_kind(ItemKind kind) {
    return kind == ItemKind::none ? ElementKind{ItemKind::none, "", "none"} : kElementKinds[int(kind) - 1];
}
inline constexpr const char* kind_name(ItemKind kind) {
    return element_kind(kind).name;
}

// The kind whose identifier is `text`, or null.
inline const ElementKind* find_identifier(std::string_view text) {
    for (const ElementKind& k : kElementKinds) {
        if (k.text == text) return &k;
    }
    return nullptr;
}

// Whether the kind has one element per scene (the ambient light, the camera) rather than a list.
inline constexpr bool is_single(ItemKind kind) {
    return kind == ItemKind::ambient || kind == ItemKind::camera;
}

// Lights and objects: the kinds that form lists, that a drag moves and a multi-selection gathers.
inline constexpr bool is_light_or_object(ItemKind kind) {
    return kind != ItemKind::none && !is_single(kind);
}

// The kinds that the renderer traces (sphere, plane, cylinder, cone).
inline constexpr bool is_object(ItemKind kind) {
    return kind >= ItemKind::sphere;
}

struct SceneItem {
    ItemKind kind = ItemKind::none;
    std::size_t index = 0;
    bool operator==(const SceneItem&) const = default;
};

}  // namespace rt
