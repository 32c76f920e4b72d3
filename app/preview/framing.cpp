#include "preview/framing.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "document/document.h"
#include "geometry/bounds.h"
#include "render/camera.h"
#include "scene/scene_visit.h"

namespace rt {

namespace {

// The sphere through a cylinder's or cone's cap rims (`center` is the middle of its height).
template <class Body>
BoundingSphere body_sphere(const Body& b) {
    return {b.center, std::hypot(b.diameter / 2, b.height / 2)};
}

void grow(Aabb& box, const BoundingSphere& s) {
    box.grow(s.center - Vec3(s.radius));
    box.grow(s.center + Vec3(s.radius));
}

BoundingSphere around(const Aabb& box) {
    return {box.center(), glm::length(box.hi - box.lo) / 2};
}

// The box of the scene's bounded objects' spheres.
Aabb objects_box(const Scene& scene) {
    Aabb box;
    for (const Sphere& s : scene.spheres) grow(box, {s.center, s.diameter / 2});
    for (const Cylinder& c : scene.cylinders) grow(box, body_sphere(c));
    for (const Cone& c : scene.cones) grow(box, body_sphere(c));
    return box;
}

// The radius that stands for a point (a light, a plane's point): a fraction of the objects' size.
double point_radius(const Aabb& objects) {
    const double size = objects.empty() ? 0.0 : around(objects).radius;
    return size > 0.0 ? kPointFraction * size : 1.0;
}

std::optional<BoundingSphere> item_sphere(const Scene& scene, SceneItem item, double& point) {
    auto point_sphere = [&](const Vec3& p) {
        if (point <= 0.0) point = point_radius(objects_box(scene));
        return BoundingSphere{p, point};
    };
    std::optional<BoundingSphere> sphere;  // none for the ambient light and the camera
    with_element(scene, item, [&](const auto& element) {
        using T = std::remove_cvref_t<decltype(element)>;
        if constexpr (std::is_same_v<T, Light>) {
            sphere = point_sphere(element.position);
        } else if constexpr (std::is_same_v<T, Plane>) {
            sphere = point_sphere(element.point);
        } else if constexpr (std::is_same_v<T, Sphere>) {
            sphere = BoundingSphere{element.center, element.diameter / 2};
        } else if constexpr (kIsList<T>) {
            sphere = body_sphere(element);
        }
    });
    return sphere;
}

}  // namespace

std::optional<BoundingSphere> framing_sphere(const Scene& scene, const std::vector<SceneItem>& items) {
    double point = 0.0;  // found on first need: it costs a pass over the objects
    std::vector<BoundingSphere> spheres;
    for (const SceneItem& item : items) {
        if (!item_exists(scene, item)) continue;
        if (const auto s = item_sphere(scene, item, point)) spheres.push_back(*s);
    }
    if (spheres.size() == 1) return spheres.front();
    Aabb box;
    for (const BoundingSphere& s : spheres) grow(box, s);
    if (items.empty()) {  // the whole scene
        box = objects_box(scene);
        point = point_radius(box);
        for (const Light& l : scene.lights) grow(box, {l.position, point});
        if (box.empty()) {
            for (const Plane& p : scene.planes) grow(box, {p.point, point});
        }
    }
    if (box.empty()) return std::nullopt;
    return around(box);
}

std::optional<Vec3> selection_center(const Scene& scene, const std::vector<SceneItem>& items) {
    double point = 1.0;  // the radius is not wanted: never look for it
    Aabb box;
    for (const SceneItem& item : items) {
        if (!item_exists(scene, item)) continue;
        if (const auto s = item_sphere(scene, item, point)) box.grow(s->center);
    }
    if (box.empty()) return std::nullopt;
    return box.center();
}

Camera framing_camera(const Camera& camera, const BoundingSphere& sphere, int width, int height) {
    const CameraBasis b = make_camera_basis(camera, std::max(width, 1), std::max(height, 1));
    const double t = std::min(b.tan_x, b.tan_y);  // the smaller half-extent at unit distance
    // A sphere of radius r seen from d along the axis has an outline of radius r / sqrt(d^2 - r^2)
    // at unit distance; half the extent wants t / 2.
    const double r = std::max(sphere.radius, 1e-9);
    Camera c = camera;
    c.position = sphere.center - b.forward * (r * std::sqrt(1.0 + 4.0 / (t * t)));
    return c;
}

}  // namespace rt
