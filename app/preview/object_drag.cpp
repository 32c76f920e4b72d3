#include "preview/object_drag.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "scene/parameters.h"
#include "scene/scene_visit.h"

namespace rt {

namespace {

double rounded_coordinate(double v) {
    return round_to_digits(param::coordinate,
                           std::clamp(v, param::coordinate.hard.low, param::coordinate.hard.high));
}

// Where the ray meets the plane through `point` with normal `normal`, in front of the camera.
std::optional<Vec3> on_plane(const Ray& ray, const Vec3& point, const Vec3& normal) {
    const double along = glm::dot(ray.direction, normal);
    if (std::abs(along) < 1e-9) return std::nullopt;
    const double t = glm::dot(point - ray.origin, normal) / along;
    if (!(t > 0.0) || !std::isfinite(t)) return std::nullopt;
    return ray.origin + ray.direction * t;
}

// The parameter along the line through `point` with unit direction `axis` of its point closest
// to the ray.
std::optional<double> on_line(const Ray& ray, const Vec3& point, const Vec3& axis) {
    const Vec3 w = point - ray.origin;
    const double b = glm::dot(axis, ray.direction), d = glm::dot(axis, w), e = glm::dot(ray.direction, w);
    const double denom = 1.0 - b * b;       // both unit: a·a = c·c = 1
    if (denom < 1e-9) return std::nullopt;  // the axis points along the ray
    return (b * e - d) / denom;
}

// The anchor's place in the scene (a light's position, a plane's point, an object's centre), or
// null for the ambient light, the camera and an item that does not exist.
template <class S>  // Scene or const Scene
auto anchor_of(S& scene, SceneItem item) -> decltype(&scene.lights[0].position) {
    decltype(&scene.lights[0].position) anchor = nullptr;
    if (!is_light_or_object(item.kind) || !item_exists(scene, item)) return anchor;
    with_element(scene, item, [&](auto& element) {
        using T = std::remove_cvref_t<decltype(element)>;
        if constexpr (std::is_same_v<T, Light>) {
            anchor = &element.position;
        } else if constexpr (std::is_same_v<T, Plane>) {
            anchor = &element.point;
        } else if constexpr (kIsList<T>) {
            anchor = &element.center;
        }
    });
    return anchor;
}

}  // namespace

std::optional<Vec3> item_anchor(const Scene& scene, SceneItem item) {
    const Vec3* p = anchor_of(scene, item);
    return p ? std::optional<Vec3>(*p) : std::nullopt;
}

void set_item_anchor(Scene& scene, SceneItem item, const Vec3& anchor) {
    if (Vec3* p = anchor_of(scene, item)) *p = anchor;
}

Ray pixel_ray(const CameraBasis& camera, double px, double py) {
    const double sx = (2.0 * px / double(camera.width) - 1.0) * camera.tan_x;
    const double sy = (1.0 - 2.0 * py / double(camera.height)) * camera.tan_y;
    return {camera.position, glm::normalize(camera.forward + camera.right * sx + camera.up * sy)};
}

std::optional<Vec3> dragged_anchor(const CameraBasis& camera, const Vec3& start, DragAxis axis,
                                   double press_x, double press_y, double now_x, double now_y) {
    const Ray press = pixel_ray(camera, press_x, press_y), now = pixel_ray(camera, now_x, now_y);
    Vec3 moved = start;
    if (axis == DragAxis::free || axis == DragAxis::horizontal) {
        const Vec3 normal = axis == DragAxis::free ? camera.forward : Vec3(0, 1, 0);
        const std::optional<Vec3> a = on_plane(press, start, normal), b = on_plane(now, start, normal);
        if (!a || !b) return std::nullopt;
        moved = start + (*b - *a);
    } else {
        const Vec3 dir = axis == DragAxis::x   ? Vec3(1, 0, 0)
                         : axis == DragAxis::y ? Vec3(0, 1, 0)
                                               : Vec3(0, 0, 1);
        const std::optional<double> a = on_line(press, start, dir), b = on_line(now, start, dir);
        if (!a || !b) return std::nullopt;
        moved = start + dir * (*b - *a);
    }
    return rounded_anchor(moved);
}

Vec3 rounded_anchor(const Vec3& p) {
    return {rounded_coordinate(p.x), rounded_coordinate(p.y), rounded_coordinate(p.z)};
}

std::optional<Vec3> item_direction(const Scene& scene, SceneItem item) {
    const std::size_t i = item.index;
    if (item.kind == ItemKind::camera) return scene.camera.direction;
    if (item.kind == ItemKind::plane && i < scene.planes.size()) return scene.planes[i].normal;
    if (item.kind == ItemKind::cylinder && i < scene.cylinders.size()) return scene.cylinders[i].axis;
    if (item.kind == ItemKind::cone && i < scene.cones.size()) return scene.cones[i].axis;
    return std::nullopt;
}

void set_item_direction(Scene& scene, SceneItem item, const Vec3& direction) {
    if (!item_direction(scene, item)) return;
    if (item.kind == ItemKind::camera) scene.camera.direction = direction;
    if (item.kind == ItemKind::plane) scene.planes[item.index].normal = direction;
    if (item.kind == ItemKind::cylinder) scene.cylinders[item.index].axis = direction;
    if (item.kind == ItemKind::cone) scene.cones[item.index].axis = direction;
}

Vec3 turned_direction(const CameraBasis& camera, const Vec3& start, DragAxis axis, double centre_x,
                      double centre_y, double press_x, double press_y, double now_x, double now_y) {
    const double angle =
        std::atan2(now_y - centre_y, now_x - centre_x) - std::atan2(press_y - centre_y, press_x - centre_x);
    // The view basis is left-handed (right = forward x up): turning about +forward by a positive
    // angle takes screen right to screen down, clockwise as y grows downwards.
    const Vec3 about = axis == DragAxis::x   ? Vec3(1, 0, 0)
                       : axis == DragAxis::y ? Vec3(0, 1, 0)
                       : axis == DragAxis::z ? Vec3(0, 0, 1)
                                             : camera.forward;
    // Rodrigues' rotation of `start` about the unit `about`.
    const double c = std::cos(angle), s = std::sin(angle);
    const Vec3 v = glm::normalize(start);
    return glm::normalize(v * c + glm::cross(about, v) * s + about * (glm::dot(about, v) * (1.0 - c)));
}

bool resize_item(Scene& scene, SceneItem item, double steps, bool height) {
    double* value = nullptr;
    if (item.kind == ItemKind::sphere && !height && item.index < scene.spheres.size())
        value = &scene.spheres[item.index].diameter;
    if (item.kind == ItemKind::cylinder && item.index < scene.cylinders.size())
        value = height ? &scene.cylinders[item.index].height : &scene.cylinders[item.index].diameter;
    if (item.kind == ItemKind::cone && item.index < scene.cones.size())
        value = height ? &scene.cones[item.index].height : &scene.cones[item.index].diameter;
    if (!value) return false;
    const double smallest = std::pow(10.0, -param::size.digits);  // the least the field shows
    const double scaled = std::clamp(*value * std::pow(kSizeStep, steps), smallest, param::size.hard.high);
    *value = std::max(round_to_digits(param::size, scaled), smallest);
    return true;
}

}  // namespace rt
