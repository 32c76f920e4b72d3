#include "preview/navigation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/camera.h"

namespace rt {

namespace {

constexpr double kOrbitPerPixel = 0.005;  // radians: a 628-pixel drag is half a turn
constexpr double kDollyStep = 0.85;       // distance kept per wheel step
constexpr double kMinDistance = 1e-3;
// Short of the pole, so the view basis (camera.h) never has to switch its world up mid-orbit.
constexpr double kMaxPitch = std::numbers::pi / 2 - 1e-3;

Vec3 from_angles(double yaw, double pitch) {
    return Vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

// `v` turned by `angle` about the unit `axis` (Rodrigues), so that its derivative is axis x v.
Vec3 rotate(const Vec3& v, const Vec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1.0 - c));
}

}  // namespace

double pivot_distance(const Scene& scene) {
    Vec3 lo(1e300), hi(-1e300);
    auto grow = [&](const Vec3& c, double r) {
        lo = glm::min(lo, c - Vec3(r));
        hi = glm::max(hi, c + Vec3(r));
    };
    for (const Sphere& s : scene.spheres) grow(s.center, s.diameter / 2);
    for (const Cylinder& c : scene.cylinders) grow(c.center, std::max(c.diameter / 2, c.height / 2));
    for (const Cone& c : scene.cones) grow(c.center, std::max(c.diameter / 2, c.height / 2));
    if (lo.x > hi.x) return 10.0;
    const double depth =
        glm::dot((lo + hi) * 0.5 - scene.camera.position, glm::normalize(scene.camera.direction));
    return depth > kMinDistance * 100 ? depth : 10.0;
}

Navigator::Navigator(const Camera& home, double pivot_distance)
    : home_(home),
      home_distance_(std::max(pivot_distance, kMinDistance)),
      camera_(home),
      distance_(home_distance_) {}

void Navigator::orbit(double dx, double dy) {
    const Vec3 p = pivot();
    const Vec3 d = camera_.direction;
    // atan2(0, 0) is 0, so a camera looking straight up or down still gets a yaw.
    const double yaw = std::atan2(d.x, d.z) - dx * kOrbitPerPixel;
    const double pitch =
        std::clamp(std::asin(std::clamp(d.y, -1.0, 1.0)) - dy * kOrbitPerPixel, -kMaxPitch, kMaxPitch);
    camera_.direction = glm::normalize(from_angles(yaw, pitch));
    camera_.position = p - camera_.direction * distance_;
}

void Navigator::orbit_about(const Vec3& center, double dx, double dy) {
    const Vec3 d = camera_.direction;
    const double yaw0 = std::atan2(d.x, d.z), pitch0 = std::asin(std::clamp(d.y, -1.0, 1.0));
    const double yaw = yaw0 - dx * kOrbitPerPixel;
    const double pitch = std::clamp(pitch0 - dy * kOrbitPerPixel, -kMaxPitch, kMaxPitch);
    // The camera's right at the new yaw: (-cos yaw, 0, sin yaw) = normalize(direction x world up)
    // (camera.h), which a pitch about it leaves as it is.
    const Vec3 right(-std::cos(yaw), 0.0, std::sin(yaw));
    const Vec3 offset =
        rotate(rotate(camera_.position - center, Vec3(0, 1, 0), yaw - yaw0), right, pitch - pitch0);
    camera_.direction = glm::normalize(from_angles(yaw, pitch));
    camera_.position = center + offset;
}

void Navigator::pan(double dx, double dy, int viewport_width) {
    const CameraBasis b = make_camera_basis(camera_, 2, 2);
    const double units_per_pixel = 2.0 * distance_ * b.tan_x / double(std::max(viewport_width, 1));
    camera_.position += (b.right * -dx + b.up * dy) * units_per_pixel;
}

void Navigator::dolly(double steps) {
    const Vec3 p = pivot();
    distance_ = std::max(distance_ * std::pow(kDollyStep, steps), kMinDistance);
    camera_.position = p - camera_.direction * distance_;
}

void Navigator::fly(double right, double up, double forward) {
    const CameraBasis b = make_camera_basis(camera_, 2, 2);
    camera_.position += b.right * right + b.up * up + b.forward * forward;
}

double Navigator::fly_speed(std::optional<double> ahead, bool fast, bool slow) const {
    const double base = ahead ? std::max(*ahead * 0.5, home_distance_ * 0.02) : home_distance_ * 0.5;
    return base * (fast ? 4.0 : 1.0) * (slow ? 0.25 : 1.0);
}

void Navigator::reset() {
    camera_ = home_;
    distance_ = home_distance_;
}

void Navigator::look(const Camera& view, double distance) {
    camera_ = view;
    distance_ = std::max(distance, kMinDistance);
}

}  // namespace rt
