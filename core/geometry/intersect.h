// Ray-shape intersection. Each test accepts the nearest t with t_min < t <= t_max and returns
// false on a miss. Parallel, tangent and grazing rays give a hit or a miss, never NaN.
#pragma once

#include "geometry/ray.h"
#include "geometry/shapes.h"

namespace rt {

// Roots of a t^2 + 2 b t + c = 0 given disc = b^2 - a c, computed without cancellation
// between b and sqrt(disc). Returns the number of roots written to `roots`, ascending.
int solve_half_quadratic(double a, double b, double c, double disc, double roots[2]);

inline bool accept(double candidate, double t_min, double t_max) {
    return candidate > t_min && candidate <= t_max;
}

// Sphere and plane tests split into the part that depends only on the ray origin and the part
// per direction, so many shadow rays from one point share the first. intersect() runs exactly
// the same arithmetic, so both give bit-identical answers.
struct SphereOriginTerms {
    Vec3 f;    // origin - centre
    double c;  // |f|^2 - r^2
};

inline SphereOriginTerms sphere_origin_terms(const SphereShape& s, const Vec3& origin) {
    const Vec3 f = origin - s.center;
    return {f, glm::dot(f, f) - s.radius_sq};
}

inline bool intersect_from(const SphereShape& s, const SphereOriginTerms& o, const Vec3& d, double t_min,
                           double t_max, double& t) {
    const double a = glm::dot(d, d);
    const double b = glm::dot(o.f, d);
    if (o.c > 0.0 && b > 0.0) return false;  // outside and moving away: the common miss
    // b^2 - a c rewritten as a (r^2 - |f - (b/a) d|^2): no cancellation for distant spheres.
    const Vec3 l = o.f - d * (b / a);
    const double disc = a * (s.radius_sq - glm::dot(l, l));
    if (disc < 0.0) return false;
    double roots[2];
    const int n = solve_half_quadratic(a, b, o.c, disc, roots);
    for (int i = 0; i < n; ++i) {
        if (accept(roots[i], t_min, t_max)) {
            t = roots[i];
            return true;
        }
    }
    return false;
}

inline double plane_origin_term(const PlaneShape& p, const Vec3& origin) {
    return glm::dot(p.point - origin, p.normal);
}

inline bool intersect_from(const PlaneShape& p, double origin_term, const Vec3& d, double t_min, double t_max,
                           double& t) {
    const double denom = glm::dot(p.normal, d);
    if (denom == 0.0) return false;
    const double candidate = origin_term / denom;
    if (!accept(candidate, t_min, t_max)) return false;
    t = candidate;
    return true;
}

bool intersect(const SphereShape& s, const Ray& ray, double t_min, double t_max, double& t);
// Planes are two-sided infinite sheets; a ray lying in the plane misses it.
bool intersect(const PlaneShape& p, const Ray& ray, double t_min, double t_max, double& t);
bool intersect(const CylinderShape& c, const Ray& ray, double t_min, double t_max, double& t,
               ShapePart& part);
bool intersect(const ConeShape& c, const Ray& ray, double t_min, double t_max, double& t, ShapePart& part);

// Outward unit normals at a point on the surface (the caller turns them toward the ray).
Vec3 outward_normal(const SphereShape& s, const Vec3& p);
Vec3 outward_normal(const CylinderShape& c, ShapePart part, const Vec3& p);
Vec3 outward_normal(const ConeShape& c, ShapePart part, const Vec3& p);

// The normal turned to face a ray travelling along `direction` (also from inside an object).
inline Vec3 facing(const Vec3& normal, const Vec3& direction) {
    return glm::dot(normal, direction) > 0.0 ? -normal : normal;
}

}  // namespace rt
