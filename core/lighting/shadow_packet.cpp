#include "lighting/shadow_packet.h"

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

void block_by_prim(const Accel& accel, PrimId prim, ShadowPacket& p) {
    if (prim.kind == ShapeKind::sphere) return block_by_sphere(accel.spheres[prim.index], p);
    if (prim.kind == ShapeKind::plane) return block_by_plane(accel.planes[prim.index], p);
    double t;
    ShapePart part;
    for (int i = 0; i < p.count; ++i) {
        if (!p.blocked[i] && intersect_prim(accel, prim, Ray{p.origin, Vec3(p.dx[i], p.dy[i], p.dz[i])}, 0.0,
                                            p.dist[i], t, part))
            p.blocked[i] = 1;
    }
}

}  // namespace rt
