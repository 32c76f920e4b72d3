#include "lighting/shadow_ray_packet.h"

#include <cmath>

namespace rt {

int ShadowPacket::blocked_count() const {
    std::int64_t n = 0;
    for (int i = 0; i < kLanes; ++i) n += blocked[i];
    return int(n) - (kLanes - count);
}

// intersect_from(sphere) for every lane (its formula, geometry/intersect.h), without branches:
// outside-and-receding rays, negative discriminants and NaN fail the final comparisons instead of
// returning early, and the roots q / a and c / q need no sorting since either one in (0, dist]
// blocks. a = |d|^2 is never 0 (the directions are unit), so the linear case of
// solve_half_quadratic cannot arise.
void block_by_sphere(const SphereShape& s, ShadowPacket& p) {
    const SphereOriginTerms o = sphere_origin_terms(s, p.origin);
    const double fx = o.f.x, fy = o.f.y, fz = o.f.z, c = o.c;
    const bool outside = c > 0.0;
    for (int i = 0; i < ShadowPacket::kLanes; ++i) {
        const double x = p.dx[i], y = p.dy[i], z = p.dz[i];
        const double a = dot3(x, y, z, x, y, z);
        const double b = dot3(fx, fy, fz, x, y, z);
        const double disc = sphere_discriminant(fx, fy, fz, x, y, z, a, b, s.radius_sq);
        const double q = half_quadratic_q(b, disc);
        const double r0 = q / a, r1 = c / q;
        // Bitwise operators: every lane computes everything, so the loop has no branches.
        const bool hit = (disc >= 0.0) & !(outside & (b > 0.0)) &
                         (((r0 > 0.0) & (r0 <= p.dist[i])) | ((r1 > 0.0) & (r1 <= p.dist[i])));
        p.blocked[i] |= std::int64_t(hit);
    }
}

void block_by_plane(const PlaneShape& plane, ShadowPacket& p) {
    const Vec3 to = plane.point - p.origin;
    const double term = (to.x * plane.normal.x + to.y * plane.normal.y) + to.z * plane.normal.z;
    for (int i = 0; i < ShadowPacket::kLanes; ++i) {
        const double denom = (plane.normal.x * p.dx[i] + plane.normal.y * p.dy[i]) + plane.normal.z * p.dz[i];
        const double t = term / denom;
        p.blocked[i] |= std::int64_t((denom != 0.0) & (t > 0.0) & (t <= p.dist[i]));
    }
}

namespace {

// The cap at axial offset `offset` (intersect_cap in geometry/intersect.cpp) blocks the lane. The
// scalar test counts a cap only where it moves its nearest hit, so a cap exactly at t = dist (with
// no side hit) does not block: t < dist here.
inline bool cap_blocks(double offset, double f_axial, double d_axial, double fx, double fy, double fz,
                       double dx, double dy, double dz, double radius_sq, double dist) {
    const double t = (offset - f_axial) / d_axial;
    const double qx = fx + dx * t, qy = fy + dy * t, qz = fz + dz * t;
    return (d_axial != 0.0) & (t > 0.0) & (t < dist) & (dot3(qx, qy, qz, qx, qy, qz) <= radius_sq);
}

}  // namespace

// intersect(cylinder) with t in (0, dist] for every lane, without branches: the test only asks
// whether some candidate (a side root within the height, or a cap) lies in the segment, which is
// what the scalar test's nearest hit exists for, and every candidate is computed with the scalar
// test's operations in its order (geometry/intersect.cpp), so a lane blocks exactly when
// is_in_shadow's ray does.
void block_by_cylinder(const CylinderShape& c, ShadowPacket& p) {
    const double ax = c.axis.x, ay = c.axis.y, az = c.axis.z, hh = c.half_height, r2 = c.radius_sq;
    const Vec3 f = p.origin - c.center;
    const double f_axial = dot3(f.x, f.y, f.z, ax, ay, az);
    const double fx = f.x - ax * f_axial, fy = f.y - ay * f_axial, fz = f.z - az * f_axial;
    const double cc = dot3(fx, fy, fz, fx, fy, fz) - r2;
    for (int i = 0; i < ShadowPacket::kLanes; ++i) {
        const double x = p.dx[i], y = p.dy[i], z = p.dz[i], dist = p.dist[i];
        const double d_axial = dot3(x, y, z, ax, ay, az);
        const double dx = x - ax * d_axial, dy = y - ay * d_axial, dz = z - az * d_axial;
        const double a = dot3(dx, dy, dz, dx, dy, dz);
        const double b = dot3(fx, fy, fz, dx, dy, dz);
        const double disc = sphere_discriminant(fx, fy, fz, dx, dy, dz, a, b, r2);
        const double q = half_quadratic_q(b, disc);
        const double r0 = q / a, r1 = cc / q;
        const bool side =
            (a > 0.0) & (disc >= 0.0) &
            (((r0 > 0.0) & (r0 <= dist) & (std::abs(f_axial + r0 * d_axial) <= hh)) |
             ((q != 0.0) & (r1 > 0.0) & (r1 <= dist) & (std::abs(f_axial + r1 * d_axial) <= hh)));
        const bool caps = cap_blocks(hh, f_axial, d_axial, fx, fy, fz, dx, dy, dz, r2, dist) |
                          cap_blocks(-hh, f_axial, d_axial, fx, fy, fz, dx, dy, dz, r2, dist);
        p.blocked[i] |= std::int64_t(side | caps);
    }
}

// intersect(cone) with t in (0, dist] for every lane, as block_by_cylinder. The quadratic's a may
// be 0 (a ray along the side's slope): solve_half_quadratic's linear root -c / (2 b) then stands in.
void block_by_cone(const ConeShape& c, ShadowPacket& p) {
    const double ax = c.axis.x, ay = c.axis.y, az = c.axis.z, k2 = 1.0 + c.slope_sq, h = c.height;
    const Vec3 o = p.origin - c.apex;
    const double x_axial = dot3(o.x, o.y, o.z, ax, ay, az);
    const double cc = dot3(o.x, o.y, o.z, o.x, o.y, o.z) - k2 * x_axial * x_axial;
    const double fx = o.x - ax * x_axial, fy = o.y - ay * x_axial, fz = o.z - az * x_axial;
    for (int i = 0; i < ShadowPacket::kLanes; ++i) {
        const double x = p.dx[i], y = p.dy[i], z = p.dz[i], dist = p.dist[i];
        const double d_axial = dot3(x, y, z, ax, ay, az);
        const double a = dot3(x, y, z, x, y, z) - k2 * d_axial * d_axial;
        const double b = dot3(x, y, z, o.x, o.y, o.z) - k2 * d_axial * x_axial;
        const double disc = b * b - a * cc;
        const double q = half_quadratic_q(b, disc);
        const double linear = -cc / (2.0 * b);
        const double r0 = q / a, r1 = a == 0.0 ? linear : cc / q;
        const double m0 = x_axial + r0 * d_axial, m1 = x_axial + r1 * d_axial;
        const bool side =
            (disc >= 0.0) & (((a != 0.0) & (r0 > 0.0) & (r0 <= dist) & (m0 >= -h) & (m0 <= 0.0)) |
                             ((q != 0.0) & (r1 > 0.0) & (r1 <= dist) & (m1 >= -h) & (m1 <= 0.0)));
        const double dx = x - ax * d_axial, dy = y - ay * d_axial, dz = z - az * d_axial;
        const bool base = cap_blocks(-h, x_axial, d_axial, fx, fy, fz, dx, dy, dz, c.radius_sq, dist);
        p.blocked[i] |= std::int64_t(side | base);
    }
}

void block_by_prim(const Accel& accel, PrimId prim, ShadowPacket& p) {
    switch (prim.kind) {
        case ShapeKind::sphere:
            return block_by_sphere(accel.spheres[prim.index], p);
        case ShapeKind::plane:
            return block_by_plane(accel.planes[prim.index], p);
        case ShapeKind::cylinder:
            return block_by_cylinder(accel.cylinders[prim.index], p);
        case ShapeKind::cone:
            return block_by_cone(accel.cones[prim.index], p);
    }
}

}  // namespace rt
