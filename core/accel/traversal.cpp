#include "accel/traversal.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "geometry/lanes.h"

namespace rt {
namespace {

// Slab test data of a ray, computed once per traversal, lane by lane (x, y, z and a spare lane):
// a node's box is tested in one block of four doubles (one AVX2 register in that level's copy).
struct RaySlabs {
    Lanes4 origin, inv_dir;
    Mask4 negative;  // per axis: the direction is negative, so the box's high side is met first
    int negative_axis[3];

    explicit RaySlabs(const Ray& ray) {
        for (int i = 0; i < 3; ++i) {
            const double d = ray.direction[i];
            // A zero component would give 0 * inf = NaN on a slab plane through the origin; a
            // tiny stand-in keeps the interval conservative and finite.
            inv_dir[i] = 1.0 / (d != 0.0 ? d : 1e-300);
            origin[i] = ray.origin[i];
            negative[i] = inv_dir[i] < 0.0 ? -1 : 0;
            negative_axis[i] = inv_dir[i] < 0.0;
        }
        inv_dir[3] = origin[3] = 0.0;
        negative[3] = 0;
    }

    // Whether the ray overlaps the node's box within (t_min, t_max]. Each axis's entry and exit
    // are the scalar slab test's, bit for bit (the same operations on the same doubles), and
    // the spare lane, which holds the next field's bits, is left out of the max and min, so the
    // answer is the same in every code level.
    bool reaches(const BvhNode& n, double t_min, double t_max) const {
        using Floats4 = float __attribute__((vector_size(16)));
        Floats4 lo_f, hi_f;  // lo[0..2] and hi[0]; hi[0..2] and the node's offset
        static_assert(offsetof(BvhNode, box) == 0 && sizeof(FloatBox) == 24);
        std::memcpy(&lo_f, n.box.lo, sizeof lo_f);
        std::memcpy(&hi_f, reinterpret_cast<const char*>(&n) + offsetof(FloatBox, hi), sizeof hi_f);
        const Lanes4 lo = __builtin_convertvector(lo_f, Lanes4), hi = __builtin_convertvector(hi_f, Lanes4);
        const Lanes4 near_side = Lanes4((Mask4(hi) & negative) | (Mask4(lo) & ~negative));
        const Lanes4 far_side = Lanes4((Mask4(lo) & negative) | (Mask4(hi) & ~negative));
        const Lanes4 near = (near_side - origin) * inv_dir;
        // conservative, as in pbrt
        const Lanes4 far =
            ((far_side - origin) * inv_dir) * (1.0 + 4.0 * std::numeric_limits<double>::epsilon());
        const double t0 = std::max(std::max(near[0], near[1]), std::max(near[2], t_min));
        const double t1 = std::min(std::min(far[0], far[1]), std::min(far[2], t_max));
        return t0 <= t1;
    }
};

// Calls visit(position in bounded) for every leaf item whose node the ray reaches; visit
// returns false to stop. `t_max` is re-read after each leaf so closest-hit can shrink it.
template <class Visit>
void traverse(const Accel& accel, const Ray& ray, double t_min, const double& t_max, Visit&& visit) {
    const RaySlabs slabs(ray);
    const auto& nodes = accel.bvh.nodes;
    std::uint32_t stack[kMaxBvhDepth];
    int top = 0;
    std::uint32_t node = 0;
    if (!slabs.reaches(nodes[0], t_min, t_max)) return;
    for (;;) {
        const BvhNode& n = nodes[node];
        if (n.leaf()) {
            for (std::uint32_t i = 0; i < n.count; ++i) {
                if (!visit(n.offset + i)) return;
            }
        } else {
            std::uint32_t near = node + 1, far = n.offset;
            if (slabs.negative_axis[n.axis]) std::swap(near, far);
            const bool reach_near = slabs.reaches(nodes[near], t_min, t_max);
            const bool reach_far = slabs.reaches(nodes[far], t_min, t_max);
            if (reach_near) {
                if (reach_far) stack[top++] = far;
                node = near;
                continue;
            }
            if (reach_far) {
                node = far;
                continue;
            }
        }
        // Pop, skipping nodes that a shrunk t_max has made unreachable.
        for (;;) {
            if (top == 0) return;
            node = stack[--top];
            if (slabs.reaches(nodes[node], t_min, t_max)) break;
        }
    }
}

// The slab data of up to kPacketRays rays from one origin, lane by lane: RaySlabs for a packet.
// A node's box is tested for four rays per block of four doubles, each ray's entry and exit
// the scalar test's bit for bit (the near side is the smaller of the two slab distances, the
// far side the larger, as the ray's sign would choose them).
struct PacketSlabs {
    static constexpr int kBlocks = kPacketRays / 4;
    Vec3 origin;
    Lanes4 inv_x[kBlocks], inv_y[kBlocks], inv_z[kBlocks];
    Lanes4 t_max[kBlocks];  // each ray's nearest hit so far
    int negative_axis[3];   // of the first ray: which child comes first

    PacketSlabs(const Vec3& o, const Vec3* directions, int count, double t_max_all) : origin(o) {
        for (int k = 0; k < kPacketRays; ++k) {
            const Vec3& d = directions[k < count ? k : 0];
            double inv[3];
            for (int i = 0; i < 3; ++i) inv[i] = 1.0 / (d[i] != 0.0 ? d[i] : 1e-300);
            inv_x[k / 4][k % 4] = inv[0];
            inv_y[k / 4][k % 4] = inv[1];
            inv_z[k / 4][k % 4] = inv[2];
            // Spare lanes never reach a box: their interval is empty.
            t_max[k / 4][k % 4] = k < count ? t_max_all : -kInfinity;
        }
        for (int i = 0; i < 3; ++i)
            negative_axis[i] = (directions[0][i] != 0.0 ? directions[0][i] : 1e-300) < 0.0;
    }

    // Bit k: ray k, one of `rays`, reaches the box within (t_min, its t_max]. Only the blocks of
    // four that hold one of `rays` are tested.
    unsigned reaches(const BvhNode& n, double t_min, unsigned rays) const {
        const double lo[3] = {n.box.lo[0], n.box.lo[1], n.box.lo[2]};
        const double hi[3] = {n.box.hi[0], n.box.hi[1], n.box.hi[2]};
        constexpr double kWiden = 1.0 + 4.0 * std::numeric_limits<double>::epsilon();  // as RaySlabs
        unsigned bits = 0;
        for (int b = 0; b < kBlocks; ++b) {
            if (((rays >> (4 * b)) & 0xfu) == 0) continue;
            const Lanes4 ax = (lo[0] - origin.x) * inv_x[b], bx = (hi[0] - origin.x) * inv_x[b];
            const Lanes4 ay = (lo[1] - origin.y) * inv_y[b], by = (hi[1] - origin.y) * inv_y[b];
            const Lanes4 az = (lo[2] - origin.z) * inv_z[b], bz = (hi[2] - origin.z) * inv_z[b];
            const Lanes4 near_x = ax < bx ? ax : bx, near_y = ay < by ? ay : by, near_z = az < bz ? az : bz;
            const Lanes4 far_x = (ax < bx ? bx : ax) * kWiden, far_y = (ay < by ? by : ay) * kWiden,
                         far_z = (az < bz ? bz : az) * kWiden;
            Lanes4 t0 = near_x > near_y ? near_x : near_y;
            t0 = t0 > near_z ? t0 : near_z;
            t0 = t0 > t_min ? t0 : t_min;
            Lanes4 t1 = far_x < far_y ? far_x : far_y;
            t1 = t1 < far_z ? t1 : far_z;
            t1 = t1 < t_max[b] ? t1 : t_max[b];
            bits |= lane_bits(t0 <= t1) << (4 * b);
        }
        return bits & rays;
    }
};

// Replaces the search's best hit by (t, prim, part) when that is closer (Hit::closer).
void keep_closer(Hit& hit, double t, PrimId prim, ShapePart part) {
    if (!hit.closer(t, prim)) return;
    hit.t = t;
    hit.prim = prim;
    hit.part = part;
}

void consider(const Accel& accel, PrimId prim, const Ray& ray, double t_min, Hit& hit) {
    double t;
    ShapePart part = ShapePart::side;
    if (intersect_prim(accel, prim, ray, t_min, hit.t, t, part)) keep_closer(hit, t, prim, part);
}

constexpr PrimId kNoPrim{ShapeKind::cone, 0xffffffffu};  // loses every tie

void start_search(Hit& hit, double t_max) {
    hit = Hit{};
    hit.t = t_max;
    hit.prim = kNoPrim;
}

// Whether the search found anything; a miss leaves an empty Hit.
bool end_search(Hit& hit) {
    if (hit.prim == kNoPrim) {
        hit = Hit{};
        return false;
    }
    return true;
}

bool finish_search(const Accel& accel, const Ray& ray, double t_min, Hit& hit) {
    for (std::uint32_t i = 0; i < accel.planes.size(); ++i)
        consider(accel, {ShapeKind::plane, i}, ray, t_min, hit);
    return end_search(hit);
}

}  // namespace

bool intersect_prim(const Accel& accel, PrimId prim, const Ray& ray, double t_min, double t_max, double& t,
                    ShapePart& part) {
    switch (prim.kind) {
        case ShapeKind::sphere:
            part = ShapePart::side;
            return intersect(accel.spheres[prim.index], ray, t_min, t_max, t);
        case ShapeKind::plane:
            part = ShapePart::side;
            return intersect(accel.planes[prim.index], ray, t_min, t_max, t);
        case ShapeKind::cylinder:
            return intersect(accel.cylinders[prim.index], ray, t_min, t_max, t, part);
        case ShapeKind::cone:
            return intersect(accel.cones[prim.index], ray, t_min, t_max, t, part);
    }
    return false;
}

bool closest_hit_among(const Accel& accel, const std::vector<std::uint32_t>& candidates, const Ray& ray,
                       double t_min, double t_max, Hit& hit) {
    start_search(hit, t_max);
    for (std::uint32_t pos : candidates) consider(accel, accel.bounded[pos], ray, t_min, hit);
    return finish_search(accel, ray, t_min, hit);
}

void compute_origin_terms(const Accel& accel, const std::vector<std::uint32_t>& candidates,
                          const Vec3& origin, OriginTerms& out) {
    out.spheres.clear();
    out.others.clear();
    for (std::uint32_t pos : candidates) {
        const PrimId prim = accel.bounded[pos];
        (prim.kind == ShapeKind::sphere ? out.spheres : out.others).push_back(prim);
    }
    const std::size_t lanes =
        (out.spheres.size() + OriginTerms::kLanes - 1) / OriginTerms::kLanes * OriginTerms::kLanes;
    // Spare lanes hold a sphere of radius 0 behind the origin: they never hit.
    out.fx.assign(lanes, 1.0);
    out.fy.assign(lanes, 0.0);
    out.fz.assign(lanes, 0.0);
    out.c.assign(lanes, 1.0);
    out.radius_sq.assign(lanes, 0.0);
    for (std::size_t i = 0; i < out.spheres.size(); ++i) {
        const SphereShape& sphere = accel.spheres[out.spheres[i].index];
        const SphereOriginTerms t = sphere_origin_terms(sphere, origin);
        out.fx[i] = t.f.x;
        out.fy[i] = t.f.y;
        out.fz[i] = t.f.z;
        out.c[i] = t.c;
        out.radius_sq[i] = sphere.radius_sq;
    }
    out.planes.resize(accel.planes.size());
    for (std::size_t i = 0; i < accel.planes.size(); ++i)
        out.planes[i] = plane_origin_term(accel.planes[i], origin);
}

bool closest_hit_among(const Accel& accel, const std::vector<std::uint32_t>& candidates,
                       const OriginTerms& terms, const Ray& ray, double t_min, double t_max, Hit& hit) {
    const Vec3 d = ray.direction;
    const double a = dot3(d.x, d.y, d.z, d.x, d.y, d.z);
    if (!(a > 0.0)) return closest_hit_among(accel, candidates, ray, t_min, t_max, hit);
    start_search(hit, t_max);
    // intersect_from(sphere) for every sphere lane without branches: its formula (the pieces in
    // geometry/intersect.h), with its early returns turned into masks. Each lane's nearest root in
    // (t_min, t_max] then goes through keep_closer, which picks the same hit in any order.
    static_assert(OriginTerms::kLanes == 4);
    for (std::size_t start = 0; start < terms.spheres.size(); start += OriginTerms::kLanes) {
        alignas(64) double found[OriginTerms::kLanes];
        const double *fxs = terms.fx.data() + start, *fys = terms.fy.data() + start,
                     *fzs = terms.fz.data() + start, *cs = terms.c.data() + start,
                     *rs = terms.radius_sq.data() + start;
        {
            // Most rays clearly miss most blocks: the discriminant a (r^2 - |l|^2) equals b^2 - a c,
            // and where that lies below 0 by far more than either form's rounding, no lane hits.
            // The margin's scale a (|f|^2 + r^2) = a (c + 2 r^2) bounds both forms' terms.
            const Lanes4 c = load_lanes(cs), r_sq = load_lanes(rs);
            const Lanes4 b = (load_lanes(fxs) * d.x + load_lanes(fys) * d.y) + load_lanes(fzs) * d.z;
            const Lanes4 margin = 1e-9 * (b * b + a * (c + 2.0 * r_sq));
            if (!lane_bits(b * b - a * c >= -margin)) continue;
        }
        for (std::size_t i = 0; i < OriginTerms::kLanes; ++i) {
            const double fx = fxs[i], fy = fys[i], fz = fzs[i], c = cs[i];
            const double b = dot3(fx, fy, fz, d.x, d.y, d.z);
            const double disc = sphere_discriminant(fx, fy, fz, d.x, d.y, d.z, a, b, rs[i]);
            const double q = half_quadratic_q(b, disc);
            const bool double_zero = q == 0.0;  // solve_half_quadratic's roots are then 0 and 0
            const double q_a = q / a, c_q = c / q;
            const double r0 = double_zero ? 0.0 : q_a, r1 = double_zero ? 0.0 : c_q;
            const double lo = r0 > r1 ? r1 : r0, hi = r0 > r1 ? r0 : r1;
            const bool lo_ok = (lo > t_min) & (lo <= t_max), hi_ok = (hi > t_min) & (hi <= t_max);
            const bool may_hit = (disc >= 0.0) & !((c > 0.0) & (b > 0.0));
            const double t = lo_ok ? lo : (hi_ok ? hi : kInfinity);
            found[i] = may_hit ? t : kInfinity;
        }
        const std::size_t count = std::min(OriginTerms::kLanes, terms.spheres.size() - start);
        for (std::size_t i = 0; i < count; ++i) {
            if (found[i] != kInfinity) keep_closer(hit, found[i], terms.spheres[start + i], ShapePart::side);
        }
    }
    for (PrimId prim : terms.others) consider(accel, prim, ray, t_min, hit);
    double t;
    for (std::uint32_t i = 0; i < accel.planes.size(); ++i) {
        if (intersect_from(accel.planes[i], terms.planes[i], ray.direction, t_min, hit.t, t))
            keep_closer(hit, t, {ShapeKind::plane, i}, ShapePart::side);
    }
    return end_search(hit);
}

bool closest_hit(const Accel& accel, const Ray& ray, double t_min, double t_max, Hit& hit) {
    start_search(hit, t_max);
    if (accel.use_bvh) {
        traverse(accel, ray, t_min, hit.t, [&](std::uint32_t pos) {
            consider(accel, accel.bounded[pos], ray, t_min, hit);
            return true;
        });
    } else {
        for (PrimId prim : accel.bounded) consider(accel, prim, ray, t_min, hit);
    }
    return finish_search(accel, ray, t_min, hit);
}

unsigned closest_hits(const Accel& accel, const Vec3& origin, const Vec3* directions, int count, double t_min,
                      double t_max, Hit* hits) {
    for (int k = 0; k < count; ++k) start_search(hits[k], t_max);
    if (!accel.use_bvh || accel.bvh.nodes.empty()) {
        for (int k = 0; k < count; ++k) {
            const Ray ray{origin, directions[k]};
            for (PrimId prim : accel.bounded) consider(accel, prim, ray, t_min, hits[k]);
        }
    } else {
        PacketSlabs slabs(origin, directions, count, t_max);
        const auto& nodes = accel.bvh.nodes;
        // A child's box lies in its parent's and a ray's t_max only shrinks, so a ray that missed a
        // node misses all below it: each entry keeps the rays that reached its parent.
        struct Entry {
            std::uint32_t node;
            unsigned rays;
        };
        Entry stack[kMaxBvhDepth];
        int top = 0;
        Entry at{0, count >= 32 ? ~0u : (1u << count) - 1};
        for (;;) {
            const BvhNode& n = nodes[at.node];
            const unsigned reached = slabs.reaches(n, t_min, at.rays);
            if (reached != 0 && !n.leaf()) {
                std::uint32_t near = at.node + 1, far = n.offset;
                if (slabs.negative_axis[n.axis]) std::swap(near, far);
                stack[top++] = {far, reached};
                at = {near, reached};
                continue;
            }
            for (unsigned rays = reached; rays; rays &= rays - 1) {  // a leaf: its shapes, ray by ray
                const int k = __builtin_ctz(rays);
                const Ray ray{origin, directions[k]};
                for (std::uint32_t i = 0; i < n.count; ++i)
                    consider(accel, accel.bounded[n.offset + i], ray, t_min, hits[k]);
                slabs.t_max[k / 4][k % 4] = hits[k].t;
            }
            if (top == 0) break;
            at = stack[--top];
        }
    }
    unsigned found = 0;
    for (int k = 0; k < count; ++k)
        found |= unsigned(finish_search(accel, {origin, directions[k]}, t_min, hits[k])) << k;
    return found;
}

bool any_hit(const Accel& accel, const Ray& ray, double t_min, double t_max) {
    double t;
    ShapePart part;
    for (const PlaneShape& p : accel.planes) {
        if (intersect(p, ray, t_min, t_max, t)) return true;
    }
    bool found = false;
    if (accel.use_bvh) {
        traverse(accel, ray, t_min, t_max, [&](std::uint32_t pos) {
            found = intersect_prim(accel, accel.bounded[pos], ray, t_min, t_max, t, part);
            return !found;
        });
    } else {
        for (PrimId prim : accel.bounded) {
            if (intersect_prim(accel, prim, ray, t_min, t_max, t, part)) return true;
        }
    }
    return found;
}

}  // namespace rt
