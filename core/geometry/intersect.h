// Ray-shape intersection. Each test accepts the nearest t with t_min < t <= t_max and returns
// false on a miss. Parallel, tangent and grazing rays give a hit or a miss, never NaN.
#pragma once

#include <cmath>

#include "geometry/ray.h"
#include "geometry/shapes.h"

namespace rt {

// The sphere test's formula, in pieces that its three forms share so that they round alike:
// intersect_from below (one ray), the primary rays' candidate lanes (closest_hit_among in
// accel/accel.cpp) and the shadow packets (lighting/shadow_ray_packet.cpp), whose loops over lanes
// call them on doubles and stay vectorised (the pieces have no branch). For a ray along d from
// an origin at f from the centre, with a = |d|^2 and c = |f|^2 - r^2, the hits are the roots of
// a t^2 + 2 b t + c = 0 with b = f.d. Templates over the number type, for float data later.

// (x1 x2 + y1 y2) + z1 z2: glm::dot's order, for coordinates held apart.
template <class T>
inline T dot3(T x1, T y1, T z1, T x2, T y2, T z2) {
    return (x1 * x2 + y1 * y2) + z1 * z2;
}

// b^2 - a c rewritten as a (r^2 - |f - (b/a) d|^2): no cancellation for distant spheres. The same
// holds for a cylinder's side with f and d taken across its axis.
template <class T>
inline T sphere_discriminant(T fx, T fy, T fz, T dx, T dy, T dz, T a, T b, T radius_sq) {
    const T k = b / a;
    const T lx = fx - dx * k, ly = fy - dy * k, lz = fz - dz * k;
    return a * (radius_sq - dot3(lx, ly, lz, lx, ly, lz));
}

// q = -(b + sign(b) sqrt(disc)), so that the roots q / a and c / q need no subtraction of nearly
// equal terms. A negative disc (no root) counts as 0 instead of branching; callers reject it.
template <class T>
inline T half_quadratic_q(T b, T disc) {
    return -(b + std::copysign(std::sqrt(disc >= T(0) ? disc : T(0)), b));
}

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
    const Vec3& f = o.f;
    const double a = dot3(d.x, d.y, d.z, d.x, d.y, d.z);
    const double b = dot3(f.x, f.y, f.z, d.x, d.y, d.z);
    if (o.c > 0.0 && b > 0.0) return false;  // outside and moving away: the common miss
    const double disc = sphere_discriminant(f.x, f.y, f.z, d.x, d.y, d.z, a, b, s.radius_sq);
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
