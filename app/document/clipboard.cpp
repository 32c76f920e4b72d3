#include "document/clipboard.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "document/document.h"
#include "geometry/bounds.h"
#include "render/camera.h"
#include "scene/parser.h"
#include "scene/scene_visit.h"
#include "scene/writer.h"

namespace rt {

namespace {

// Calls f(list, kind) for each list of lights and objects of the scene, in ItemKind order.
template <class S, class F>
void for_each_list(S& scene, F&& f) {
    f(scene.lights, ItemKind::light);
    f(scene.spheres, ItemKind::sphere);
    f(scene.planes, ItemKind::plane);
    f(scene.cylinders, ItemKind::cylinder);
    f(scene.cones, ItemKind::cone);
}

template <class T>  // T: an element type of a list, or a const one
auto& position_of(T& e) {
    if constexpr (std::is_same_v<std::remove_const_t<T>, Light>) {
        return e.position;
    } else if constexpr (std::is_same_v<std::remove_const_t<T>, Plane>) {
        return e.point;
    } else {
        return e.center;
    }
}

// The radius of a ball about the element's centre that holds it (a light and a plane: 0).
template <class T>
double bounding_radius(const T& e) {
    if constexpr (std::is_same_v<T, Sphere>) {
        return e.diameter / 2.0;
    } else if constexpr (std::is_same_v<T, Cylinder> || std::is_same_v<T, Cone>) {
        return std::hypot(e.diameter / 2.0, e.height / 2.0);
    } else {
        return 0.0;
    }
}

// Moves every light and object of `part` by `delta` (already rounded: elements on the panel's
// digits stay on them, and keep their distances), rounding each position.
void translate(Scene& part, const Vec3& delta) {
    for_each_list(part, [&](auto& list, ItemKind) {
        for (auto& e : list) position_of(e) = rounded_position(position_of(e) + delta);
    });
}

// The change that appends `part`'s lights and objects to the scene's lists; their items go to `out`.
void append_part(const Scene& scene, Scene& part, Addition& out) {
    for_each_list(part, [&](auto& list, ItemKind kind) {
        if (list.empty()) return;
        using T = typename std::decay_t<decltype(list)>::value_type;
        const std::size_t first = elements<T>(scene).size();
        for (std::size_t i = 0; i < list.size(); ++i) out.items.push_back({kind, first + i});
        out.change.hunks.push_back(make_hunk<T>(first, {}, std::move(list)));
    });
}

// The objects of `part` (lights left out): the box around them and the radius of a ball about the
// box's centre that holds them all.
Aabb object_bounds(const Scene& part, double& radius) {
    Scene objects = part;
    objects.lights.clear();
    const Aabb box = scene_bounds(objects);
    radius = 0.0;
    for_each_list(objects, [&](const auto& list, ItemKind) {
        for (const auto& e : list)
            radius = std::max(radius, glm::length(position_of(e) - box.center()) + bounding_radius(e));
    });
    return box;
}

}  // namespace

std::string copied_text(const Scene& scene, const std::vector<SceneItem>& items) {
    std::string text;
    for (const SceneItem& item : items) {
        if (item_exists(scene, item))
            with_element(scene, item, [&](const auto& e) { write_element(text, e); });
    }
    return text;
}

Addition pasting(const Scene& scene, std::string_view text, const std::optional<PasteTarget>& target) {
    ParseOptions options;
    options.fragment = true;
    ParsedScene parsed = parse_scene(text, kClipboardName, options);
    Scene& part = parsed.scene;
    const bool ambient = parsed.places.ambient.line != 0, camera = parsed.places.camera.line != 0;
    if (!ambient && !camera && part.lights.empty() && part.object_count() == 0)
        throw SceneError(kClipboardName, 0, 0, kEmptyClipboard);
    Addition out;
    if (ambient) {
        out.change.hunks.push_back(make_hunk<Ambient>(0, {scene.ambient}, {part.ambient}));
        out.items.push_back({ItemKind::ambient, 0});
    }
    if (camera) {
        out.change.hunks.push_back(make_hunk<Camera>(0, {scene.camera}, {part.camera}));
        out.items.push_back({ItemKind::camera, 0});
    }
    if (target && target->lit && part.object_count() > 0) {
        double radius = 0.0;
        const Aabb box = object_bounds(part, radius);
        // Planes alone have no size: they keep a unit from the surface, as a new plane does.
        const Vec3 at = placement(ItemKind::sphere, target->view, *target->lit, radius > 0.0 ? radius : 1.0);
        translate(part, rounded_position(at - box.center()));
    }
    append_part(scene, part, out);
    return out;
}

std::string duplicating(const Scene& scene, const std::vector<SceneItem>& items, const Camera& view,
                        Addition& out) {
    out = {};
    std::vector<SceneItem> sorted;
    for (const SceneItem& item : items) {
        const bool copyable = item.kind != ItemKind::ambient && item.kind != ItemKind::camera;
        if (copyable && item_exists(scene, item)) sorted.push_back(item);
    }
    if (sorted.empty()) {
        const bool single = !items.empty() && std::all_of(items.begin(), items.end(), [](SceneItem i) {
            return i.kind == ItemKind::ambient || i.kind == ItemKind::camera;
        });
        return single ? "the ambient light and the camera cannot be duplicated"
                      : "select a light or an object to duplicate";
    }
    // The copies keep their lists' order, each element copied once.
    std::sort(sorted.begin(), sorted.end(), [](SceneItem a, SceneItem b) {
        return a.kind != b.kind ? a.kind < b.kind : a.index < b.index;
    });
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    Scene part;
    for (const SceneItem& item : sorted) {
        with_element(scene, item, [&](const auto& e) {
            using T = std::decay_t<decltype(e)>;
            if constexpr (kIsList<T>) elements<T>(part).push_back(e);
        });
    }
    Aabb box = scene_bounds(part);
    for (const Light& light : part.lights) box.grow(light.position);
    const Vec3 right = make_camera_basis(view, 1, 1).right;
    const double extent = box.empty() ? 0.0 : glm::dot(glm::abs(right), box.hi - box.lo);
    translate(part, rounded_position(right * (extent > 0.0 ? extent : 1.0)));
    append_part(scene, part, out);
    return {};
}

}  // namespace rt
