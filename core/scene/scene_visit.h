// Visiting a scene by kind, so that code over every kind is written once: the element type of a
// kind, the list of a type, the element an item names.
#pragma once

#include <cstddef>
#include <iterator>
#include <tuple>
#include <type_traits>
#include <utility>

#include "scene/scene.h"
#include "scene/scene_item.h"

namespace rt {

// The kind's list of a scene (lights and objects): elements<Sphere>(scene) is scene.spheres.
template <class T, class S>  // S: Scene or const Scene
auto& elements(S& s) {
    if constexpr (std::is_same_v<T, Light>) {
        return s.lights;
    } else if constexpr (std::is_same_v<T, Sphere>) {
        return s.spheres;
    } else if constexpr (std::is_same_v<T, Plane>) {
        return s.planes;
    } else if constexpr (std::is_same_v<T, Cylinder>) {
        return s.cylinders;
    } else {
        static_assert(std::is_same_v<T, Cone>);
        return s.cones;
    }
}

// The element of type T at `index` of its list; the ambient light and the camera, which are one
// per scene, ignore the index.
template <class T, class S>  // S: Scene or const Scene
auto& element(S& s, std::size_t index) {
    if constexpr (std::is_same_v<T, Ambient>) {
        return s.ambient;
    } else if constexpr (std::is_same_v<T, Camera>) {
        return s.camera;
    } else {
        return elements<T>(s)[index];
    }
}

// The element types in ItemKind order (after `none`).
using ElementTypes = std::tuple<Ambient, Camera, Light, Sphere, Plane, Cylinder, Cone>;
static_assert(std::tuple_size_v<ElementTypes> == std::size(kElementKinds));

// Calls f(T{}) with the element type of `kind` (nothing for `none`).
template <class F>
void with_type(ItemKind kind, F&& f) {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
        ((std::size_t(kind) == I + 1 ? void(f(std::tuple_element_t<I, ElementTypes>{})) : void()), ...);
    }
    (std::make_index_sequence<std::tuple_size_v<ElementTypes>>{});
}

// Whether elements of T form a list (lights and objects) rather than one (ambient, camera).
template <class T>
constexpr bool kIsList = !std::is_same_v<T, Ambient> && !std::is_same_v<T, Camera>;

// Whether `item` names an existing element of `scene` (the ambient light and the camera always
// exist).
inline bool item_exists(const Scene& scene, SceneItem item) {
    bool exists = false;
    with_type(item.kind, [&](auto t) {
        using T = decltype(t);
        if constexpr (kIsList<T>) {
            exists = item.index < elements<T>(scene).size();
        } else {
            exists = true;
        }
    });
    return exists;
}

// Calls f(element) with the scene's element `item`, which exists.
template <class S, class F>  // S: Scene or const Scene
void with_element(S& scene, SceneItem item, F&& f) {
    with_type(item.kind, [&](auto t) { f(element<decltype(t)>(scene, item.index)); });
}

}  // namespace rt
