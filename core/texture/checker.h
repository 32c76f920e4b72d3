// Checkerboard patterns of the original miniRT program: true selects the checker colour.
#pragma once

#include <glm/vec2.hpp>

#include "scene/scene.h"

namespace rt {

// The original's tangent: normalize(n x (1,0,0)) if |n.y| > 0.9, else normalize(n x (0,1,0)).
Vec3 get_tangent(const Vec3& n);

// Plane: world-anchored squares of 2 units in the (T, n x T) frame of the plane normal.
bool checker_plane(const Vec3& point, const Vec3& plane_normal);

// The sphere's (u, v) = (0.5 + atan2(q.z, q.x) / 2pi, 0.5 - asin(q.y) / pi), q = unit(P - C), both in
// [0,1]; shared by the sphere checker and the sphere bump map.
glm::dvec2 sphere_uv(const Vec3& point, const Vec3& center);

// Sphere: 8 x 8 cells in (u, v) = (0.5 + atan2(q.z, q.x) / 2pi, 0.5 - asin(q.y) / pi), q = unit(P - C).
bool checker_sphere(const Vec3& point, const Vec3& center);

// Cylinder and cone (body and caps alike): arc-length cells of 2 units around the axis times
// 2 units along it; `radius` is the (base) radius.
bool checker_body(const Vec3& point, const Vec3& center, const Vec3& axis, double radius);

}  // namespace rt
