// Checkerboard patterns, exactly as the original miniRT program computes them.
#include "texture/checker.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <numbers>

namespace rt {

namespace {

// floor(x) as an int64 without undefined behaviour: NaN counts as 0 and huge values are clamped
// (far beyond 2^53 every double is even anyway, so the parity is meaningless there).
std::int64_t floor_index(double x) {
    constexpr double limit = 4611686018427387904.0;  // 2^62: the sum of two stays in range
    if (std::isnan(x)) return 0;
    return static_cast<std::int64_t>(std::clamp(std::floor(x), -limit, limit));
}

bool is_odd(std::int64_t a, std::int64_t b) {
    return ((a + b) & 1) != 0;
}

}  // namespace

Vec3 get_tangent(const Vec3& n) {
    const Vec3 helper = std::abs(n.y) > 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0);
    return glm::normalize(glm::cross(n, helper));
}

bool checker_plane(const Vec3& point, const Vec3& plane_normal) {
    const Vec3 t = get_tangent(plane_normal);
    const Vec3 b = glm::cross(plane_normal, t);
    return is_odd(floor_index(glm::dot(point, t) / 2.0), floor_index(glm::dot(point, b) / 2.0));
}

glm::dvec2 sphere_uv(const Vec3& point, const Vec3& center) {
    const Vec3 q = glm::normalize(point - center);
    const double u = 0.5 + std::atan2(q.z, q.x) / (2.0 * std::numbers::pi);
    const double v = 0.5 - std::asin(std::clamp(q.y, -1.0, 1.0)) / std::numbers::pi;
    return {u, v};
}

bool checker_sphere(const Vec3& point, const Vec3& center) {
    const glm::dvec2 uv = sphere_uv(point, center);
    return is_odd(floor_index(8.0 * uv.x), floor_index(8.0 * uv.y));
}

bool checker_body(const Vec3& point, const Vec3& center, const Vec3& axis, double radius) {
    const Vec3 d = point - center;
    const Vec3 t = get_tangent(axis);
    const double angle = std::atan2(glm::dot(d, glm::cross(axis, t)), glm::dot(d, t));
    return is_odd(floor_index(angle * radius / 2.0), floor_index(glm::dot(d, axis) / 2.0));
}

}  // namespace rt
