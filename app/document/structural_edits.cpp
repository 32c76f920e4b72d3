#include "document/structural_edits.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "accel/traversal.h"
#include "geometry/bounds.h"
#include "lighting/lighting.h"
#include "scene/parameters.h"
#include "scene/scene_visit.h"

namespace rt {

Vec3 rounded_position(const Vec3& p) {
    const double m = param::coordinate.hard.high;
    const Vec3 c = glm::clamp(p, Vec3(-m), Vec3(m));
    return {round_to_digits(param::coordinate, c.x), round_to_digits(param::coordinate, c.y),
            round_to_digits(param::coordinate, c.z)};
}

namespace {

// The size a new item of `kind` keeps from the surface it is put on (its bounding radius; a
// plane and a light a unit).
double clearance(ItemKind kind) {
    const bool body = kind == ItemKind::cylinder || kind == ItemKind::cone;  // diameter 1, height 2
    return body ? std::sqrt(0.5 * 0.5 + 1.0 * 1.0) : 1.0;
}

}  // namespace

Vec3 placement(ItemKind kind, const Camera& view, const PreparedScene& lit, double clearance) {
    const Ray ray{view.position, view.direction};
    Hit hit;
    if (!closest_hit(lit.accel, ray, 0.0, kInfinity, hit))
        return view.position + view.direction * std::max(8.0, 2.0 * clearance);
    // A light goes back along the ray toward the camera: nothing lies between the camera and the
    // first hit, so it is never inside an object or on a surface (unless the camera itself is).
    if (kind == ItemKind::light)
        return view.position + view.direction * (hit.t > 2.0 * clearance ? hit.t - clearance : hit.t / 2.0);
    const SurfaceHit surface = make_surface_hit(lit.accel, ray, hit);
    return surface.point + surface.normal * clearance;
}

SceneChange adding(const Scene& scene, ItemKind kind, const Camera& view, const PreparedScene& lit,
                   SceneItem& added) {
    const Vec3 at = rounded_position(placement(kind, view, lit, clearance(kind)));
    const Color8 grey{200, 200, 200};
    SceneChange c;
    auto add = [&](const auto& element) {
        using T = std::decay_t<decltype(element)>;
        added = {kind, elements<T>(scene).size()};
        c.hunks.push_back(make_hunk<T>(added.index, {}, {element}));
    };
    switch (kind) {
        case ItemKind::light:
            add(Light{at, 0.5, {255, 255, 255}});
            break;
        case ItemKind::sphere:
            add(Sphere{at, 2.0, grey, {}});
            break;
        case ItemKind::plane:  // facing the view
            add(Plane{at, -view.direction, grey, {}});
            break;
        case ItemKind::cylinder:
            add(Cylinder{at, Vec3(0, 1, 0), 1.0, 2.0, grey, {}});
            break;
        case ItemKind::cone:
            add(Cone{at, Vec3(0, 1, 0), 1.0, 2.0, grey, {}});
            break;
        default:
            added = {};
            break;
    }
    return c;
}

SceneItem add_item(EditState& state, ItemKind kind, const Camera& view, const PreparedScene& lit) {
    SceneItem added;
    apply_change(state.scene, adding(state.scene, kind, view, lit, added), Direction::forward);
    return added;
}

std::string removing(const Scene& scene, SceneItem item, SceneChange& change) {
    if (!item_exists(scene, item)) return "nothing to delete";
    if (item.kind == ItemKind::ambient || item.kind == ItemKind::camera)
        return "the ambient light and the camera cannot be deleted";
    if (item.kind == ItemKind::light && scene.lights.size() <= 1) return "a scene needs at least one light";
    with_type(item.kind, [&](auto t) {
        using T = decltype(t);
        if constexpr (kIsList<T>)
            change.hunks.push_back(make_hunk<T>(item.index, {elements<T>(scene)[item.index]}, {}));
    });
    return {};
}

std::string remove_item(EditState& state, SceneItem item) {
    SceneChange change;
    std::string why = removing(state.scene, item, change);
    if (why.empty()) apply_change(state.scene, change, Direction::forward);
    return why;
}

}  // namespace rt
