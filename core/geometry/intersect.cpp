#include "geometry/intersect.h"

#include <cmath>

namespace rt {
namespace {

using glm::dot;

// Any vector perpendicular to the unit vector a (fallback for degenerate normals).
Vec3 perpendicular(const Vec3& a) {
    const Vec3 helper = std::abs(a.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    return glm::normalize(glm::cross(a, helper));
}

// Tests both caps of a cylinder (or the base of a cone) at axial offsets `s * half_height`.
// f_perp / d_perp are the origin offset and direction with their axial parts removed.
void intersect_cap(double offset, ShapePart cap_part, double f_axial, double d_axial, const Vec3& f_perp,
                   const Vec3& d_perp, double radius_sq, double t_min, double& best, ShapePart& part) {
    if (d_axial == 0.0) return;
    const double t = (offset - f_axial) / d_axial;
    if (!accept(t, t_min, best)) return;
    const Vec3 q = f_perp + d_perp * t;
    if (dot(q, q) <= radius_sq) {
        best = t;
        part = cap_part;
    }
}

}  // namespace

int solve_half_quadratic(double a, double b, double c, double disc, double roots[2]) {
    if (!(disc >= 0.0)) return 0;  // also rejects NaN
    if (a == 0.0) {                // linear: 2 b t + c = 0
        if (b == 0.0) return 0;
        roots[0] = -c / (2.0 * b);
        return std::isfinite(roots[0]) ? 1 : 0;
    }
    const double q = half_quadratic_q(b, disc);
    if (q == 0.0) {  // b == 0 and disc == 0: a double root at 0
        roots[0] = roots[1] = 0.0;
        return 2;
    }
    double r0 = q / a, r1 = c / q;
    if (r0 > r1) std::swap(r0, r1);
    roots[0] = r0;
    roots[1] = r1;
    return 2;
}

bool intersect(const SphereShape& s, const Ray& ray, double t_min, double t_max, double& t) {
    return intersect_from(s, sphere_origin_terms(s, ray.origin), ray.direction, t_min, t_max, t);
}

bool intersect(const PlaneShape& p, const Ray& ray, double t_min, double t_max, double& t) {
    return intersect_from(p, plane_origin_term(p, ray.origin), ray.direction, t_min, t_max, t);
}

bool intersect(const CylinderShape& c, const Ray& ray, double t_min, double t_max, double& t,
               ShapePart& part) {
    const Vec3& d = ray.direction;
    const Vec3 f = ray.origin - c.center;
    const double d_axial = dot(d, c.axis);
    const double f_axial = dot(f, c.axis);
    const Vec3 d_perp = d - c.axis * d_axial;
    const Vec3 f_perp = f - c.axis * f_axial;

    double best = t_max;
    bool found = false;
    const double a = dot(d_perp, d_perp);
    if (a > 0.0) {  // a ray parallel to the axis never crosses the side
        const double b = dot(f_perp, d_perp);
        const double cc = dot(f_perp, f_perp) - c.radius_sq;
        const double disc = sphere_discriminant(f_perp.x, f_perp.y, f_perp.z, d_perp.x, d_perp.y, d_perp.z, a,
                                                b, c.radius_sq);
        double roots[2];
        const int n = solve_half_quadratic(a, b, cc, disc, roots);
        for (int i = 0; i < n; ++i) {
            const double m = f_axial + roots[i] * d_axial;
            if (accept(roots[i], t_min, best) && std::abs(m) <= c.half_height) {
                best = roots[i];
                part = ShapePart::side;
                found = true;
                break;
            }
        }
    }
    const double before = best;
    intersect_cap(c.half_height, ShapePart::top_cap, f_axial, d_axial, f_perp, d_perp, c.radius_sq, t_min,
                  best, part);
    intersect_cap(-c.half_height, ShapePart::bottom_cap, f_axial, d_axial, f_perp, d_perp, c.radius_sq, t_min,
                  best, part);
    found = found || best != before;
    if (found) t = best;
    return found;
}

bool intersect(const ConeShape& c, const Ray& ray, double t_min, double t_max, double& t, ShapePart& part) {
    const Vec3& d = ray.direction;
    const Vec3 x = ray.origin - c.apex;
    const double d_axial = dot(d, c.axis);
    const double x_axial = dot(x, c.axis);
    const double k2 = 1.0 + c.slope_sq;

    double best = t_max;
    bool found = false;
    // |x + t d|^2 = k2 (axial part)^2 on the double cone; keep the nappe below the apex.
    const double a = dot(d, d) - k2 * d_axial * d_axial;
    const double b = dot(d, x) - k2 * d_axial * x_axial;
    const double cc = dot(x, x) - k2 * x_axial * x_axial;
    double roots[2];
    const int n = solve_half_quadratic(a, b, cc, b * b - a * cc, roots);
    for (int i = 0; i < n; ++i) {
        const double m = x_axial + roots[i] * d_axial;
        if (accept(roots[i], t_min, best) && m >= -c.height && m <= 0.0) {
            best = roots[i];
            part = ShapePart::side;
            found = true;
            break;
        }
    }
    // Base cap at axial offset -height from the apex, in the apex frame.
    const double before = best;
    const Vec3 x_perp = x - c.axis * x_axial;
    const Vec3 d_perp = d - c.axis * d_axial;
    intersect_cap(-c.height, ShapePart::bottom_cap, x_axial, d_axial, x_perp, d_perp, c.radius_sq, t_min,
                  best, part);
    found = found || best != before;
    if (found) t = best;
    return found;
}

Vec3 outward_normal(const SphereShape& s, const Vec3& p) {
    const Vec3 n = p - s.center;
    const double len = glm::length(n);
    return len > 0.0 ? n / len : Vec3(0, 1, 0);
}

Vec3 outward_normal(const CylinderShape& c, ShapePart part, const Vec3& p) {
    if (part == ShapePart::top_cap) return c.axis;
    if (part == ShapePart::bottom_cap) return -c.axis;
    const Vec3 w = p - c.center;
    const Vec3 radial = w - c.axis * dot(w, c.axis);
    const double len = glm::length(radial);
    return len > 0.0 ? radial / len : perpendicular(c.axis);
}

Vec3 outward_normal(const ConeShape& c, ShapePart part, const Vec3& p) {
    if (part == ShapePart::bottom_cap) return -c.axis;
    const Vec3 w = p - c.apex;
    const Vec3 n = w - c.axis * (dot(w, c.axis) * (1.0 + c.slope_sq));
    const double len = glm::length(n);
    return len > 0.0 ? n / len : c.axis;  // at the apex itself
}

}  // namespace rt
