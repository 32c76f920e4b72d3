// Visiting a scene by kind, so that code over every kind is written once: the element type of a
// kind, the list of a type, the element an item names.
#pragma once

#include <type_traits>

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

// Calls f(T{}) with the element type of `kind`.
template <class F>
void with_type(ItemKind kind, F&& f) {
    switch (kind) {
        case ItemKind::ambient:
            return f(Ambient{});
        case ItemKind::camera:
            return f(Camera{});
        case ItemKind::light:
            return f(Light{});
        case ItemKind::sphere:
            return f(Sphere{});
        case ItemKind::plane:
            return f(Plane{});
        case ItemKind::cylinder:
            return f(Cylinder{});
        case ItemKind::cone:
            return f(Cone{});
        case ItemKind::none:
            return;
    }
}

// Whether elements of T form a list (lights and objects) rather than one (ambient, camera).
template <class T>
constexpr bool kIsList = !std::is_same_v<T, Ambient> && !std::is_same_v<T, Camera>;

// Calls f(element) with the scene's element `item`, which exists.
template <class S, class F>  // S: Scene or const Scene
void with_element(S& scene, SceneItem item, F&& f) {
    switch (item.kind) {
        case ItemKind::ambient:
            return f(scene.ambient);
        case ItemKind::camera:
            return f(scene.camera);
        case ItemKind::light:
            return f(scene.lights[item.index]);
        case ItemKind::sphere:
            return f(scene.spheres[item.index]);
        case ItemKind::plane:
            return f(scene.planes[item.index]);
        case ItemKind::cylinder:
            return f(scene.cylinders[item.index]);
        case ItemKind::cone:
            return f(scene.cones[item.index]);
        case ItemKind::none:
            return;
    }
}

}  // namespace rt
