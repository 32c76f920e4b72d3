// Ray-shape intersection. Each test accepts the nearest t with t_min < t <= t_max and returns
// false on a miss. Parallel, tangent and grazing rays give a hit or a miss, never NaN.
#pragma once

#include "geometry/ray.h"
#include "geometry/shapes.h"

namespace rt {

bool intersect(const SphereShape& s, const Ray& ray, double t_min, double t_max, double& t);
// Planes are two-sided infinite sheets; a ray lying in the plane misses it.
bool intersect(const PlaneShape& p, const Ray& ray, double t_min, double t_max, double& t);
bool intersect(const CylinderShape& c, const Ray& ray, double t_min, double t_max, double& t, ShapePart& part);
bool intersect(const ConeShape& c, const Ray& ray, double t_min, double t_max, double& t, ShapePart& part);

// Outward unit normals at a point on the surface (the caller turns them toward the ray).
Vec3 outward_normal(const SphereShape& s, const Vec3& p);
Vec3 outward_normal(const CylinderShape& c, ShapePart part, const Vec3& p);
Vec3 outward_normal(const ConeShape& c, ShapePart part, const Vec3& p);

// The normal turned to face a ray travelling along `direction` (also from inside an object).
inline Vec3 facing(const Vec3& normal, const Vec3& direction) {
    return glm::dot(normal, direction) > 0.0 ? -normal : normal;
}

// Roots of a t^2 + 2 b t + c = 0 given disc = b^2 - a c, computed without cancellation
// between b and sqrt(disc). Returns the number of roots written to `roots`, ascending.
int solve_half_quadratic(double a, double b, double c, double disc, double roots[2]);

}  // namespace rt
