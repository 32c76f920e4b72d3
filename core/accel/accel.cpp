#include "accel/accel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "base/fork_join.h"
#include "base/fresh_memory.h"

namespace rt {
namespace {

// Slab test data of a ray, computed once per traversal.
struct RaySlabs {
    Vec3 origin;
    Vec3 inv_dir;
    int negative[3];

    explicit RaySlabs(const Ray& ray) : origin(ray.origin) {
        for (int i = 0; i < 3; ++i) {
            const double d = ray.direction[i];
            // A zero component would give 0 * inf = NaN on a slab plane through the origin; a
            // tiny stand-in keeps the interval conservative and finite.
            inv_dir[i] = 1.0 / (d != 0.0 ? d : 1e-300);
            negative[i] = inv_dir[i] < 0.0;
        }
    }

    // Entry distance of the box if the ray overlaps it within (t_min, t_max], else +inf.
    double enter(const FloatBox& b, double t_min, double t_max) const {
        double t0 = t_min, t1 = t_max;
        for (int i = 0; i < 3; ++i) {
            const double lo = b.lo[i], hi = b.hi[i];
            double near = ((negative[i] ? hi : lo) - origin[i]) * inv_dir[i];
            double far = ((negative[i] ? lo : hi) - origin[i]) * inv_dir[i];
            far *= 1.0 + 4.0 * std::numeric_limits<double>::epsilon();  // conservative, as in pbrt
            t0 = near > t0 ? near : t0;
            t1 = far < t1 ? far : t1;
        }
        return t0 <= t1 ? t0 : kInfinity;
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
    if (slabs.enter(nodes[0].box, t_min, t_max) == kInfinity) return;
    for (;;) {
        const BvhNode& n = nodes[node];
        if (n.leaf()) {
            for (std::uint32_t i = 0; i < n.count; ++i) {
                if (!visit(n.offset + i)) return;
            }
        } else {
            std::uint32_t near = node + 1, far = n.offset;
            if (slabs.negative[n.axis]) std::swap(near, far);
            const double t_near = slabs.enter(nodes[near].box, t_min, t_max);
            const double t_far = slabs.enter(nodes[far].box, t_min, t_max);
            if (t_near != kInfinity) {
                if (t_far != kInfinity) stack[top++] = far;
                node = near;
                continue;
            }
            if (t_far != kInfinity) {
                node = far;
                continue;
            }
        }
        // Pop, skipping nodes that a shrunk t_max has made unreachable.
        for (;;) {
            if (top == 0) return;
            node = stack[--top];
            if (slabs.enter(nodes[node].box, t_min, t_max) != kInfinity) break;
        }
    }
}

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

template <class Object, class Shape>
void make_shapes(const std::vector<Object>& objects, std::vector<Shape>& shapes, int threads) {
    reserve_fresh(shapes, objects.size());
    shapes.resize(objects.size());
    for_each_slice(objects.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) shapes[i] = make_shape(objects[i]);
    });
}

}  // namespace

namespace {

// Spheres enclosing each shape, padded like the boxes (relative 1e-9).
BoundingSphere padded(Vec3 center, double radius) {
    const double scale = std::max({std::abs(center.x), std::abs(center.y), std::abs(center.z)}) + radius;
    return {center, radius + scale * 1e-9};
}

}  // namespace

Aabb bounds_of(const Accel& accel, PrimId prim) {
    switch (prim.kind) {
        case ShapeKind::sphere:
            return bounds_of(accel.spheres[prim.index]);
        case ShapeKind::cylinder:
            return bounds_of(accel.cylinders[prim.index]);
        default:
            return bounds_of(accel.cones[prim.index]);
    }
}

BoundingSphere bounding_sphere(const Accel& accel, PrimId prim) {
    switch (prim.kind) {
        case ShapeKind::sphere: {
            const SphereShape& s = accel.spheres[prim.index];
            return padded(s.center, s.radius);
        }
        case ShapeKind::cylinder: {
            const CylinderShape& c = accel.cylinders[prim.index];
            return padded(c.center, std::sqrt(c.half_height * c.half_height + c.radius_sq));
        }
        default: {
            const ConeShape& c = accel.cones[prim.index];
            const double h = c.height * 0.5;
            return padded(c.center, std::sqrt(h * h + c.radius_sq));
        }
    }
}

FloatBall::FloatBall(const BoundingSphere& b) {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    const double limit = std::numeric_limits<float>::max();
    const Vec3& c = b.center;
    if (!(std::abs(c.x) <= limit && std::abs(c.y) <= limit && std::abs(c.z) <= limit)) {
        radius = kInf;  // centred at 0
        return;
    }
    x = float(c.x), y = float(c.y), z = float(c.z);
    // The rounded centre moved by at most the sum of its components' shifts (each exact in double);
    // the factor covers the three roundings of the sum and its own.
    const double shift = (std::abs(c.x - double(x)) + std::abs(c.y - double(y))) + std::abs(c.z - double(z));
    radius = round_up((b.radius + shift) * (1.0 + 0x1p-50));
}

BoundingSphere node_sphere(const Aabb& box) {
    return {box.center(), 0.5 * glm::length(box.hi - box.lo)};
}

double plane_scale(const Plane& plane) {
    return std::max({std::abs(plane.point.x), std::abs(plane.point.y), std::abs(plane.point.z)});
}

Accel build_accel(const Scene& scene, AccelMode mode) {
    Accel a;
    // Every loop over the objects runs on all threads.
    const int threads = available_threads();
    make_shapes(scene.spheres, a.spheres, threads);
    make_shapes(scene.planes, a.planes, threads);
    make_shapes(scene.cylinders, a.cylinders, threads);
    make_shapes(scene.cones, a.cones, threads);
    reserve_fresh(a.plane_scales, scene.planes.size());
    for (const auto& p : scene.planes) a.plane_scales.push_back(plane_scale(p));
    if (mode == AccelMode::shapes_only) return a;

    // The bounded shapes numbered spheres first, then cylinders, then cones.
    const std::size_t n_spheres = a.spheres.size(), n_cylinders = a.cylinders.size();
    const std::size_t count = n_spheres + n_cylinders + a.cones.size();
    auto prim_of = [&](std::size_t i) -> PrimId {
        if (i < n_spheres) return {ShapeKind::sphere, std::uint32_t(i)};
        if (i < n_spheres + n_cylinders) return {ShapeKind::cylinder, std::uint32_t(i - n_spheres)};
        return {ShapeKind::cone, std::uint32_t(i - n_spheres - n_cylinders)};
    };
    Bvh bvh = build_bvh(
        count, [&](std::uint32_t i) { return bounds_of(a, prim_of(i)); }, 4, threads);
    // Store shapes in leaf order so that a leaf's items are contiguous in memory.
    reserve_fresh(a.bounded, count);
    reserve_fresh(a.bounded_balls, count);
    a.bounded.resize(count);
    a.bounded_balls.resize(count);
    // The shapes are read in leaf order, all over memory, so each is fetched 16 items ahead
    // (perf, a million spheres: this loop took 20% of build_accel's samples, now 4%).
    constexpr std::size_t kAhead = 16;
    auto shape_address = [&](PrimId prim) -> const void* {
        switch (prim.kind) {
            case ShapeKind::sphere:
                return &a.spheres[prim.index];
            case ShapeKind::cylinder:
                return &a.cylinders[prim.index];
            default:
                return &a.cones[prim.index];
        }
    };
    for_each_slice(count, threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            if (i + kAhead < end) __builtin_prefetch(shape_address(prim_of(bvh.items[i + kAhead])));
            a.bounded[i] = BoundedRef(prim_of(bvh.items[i]));
            a.bounded_balls[i] = FloatBall(bounding_sphere(a, a.bounded[i]));
        }
    });
    std::vector<std::uint32_t>().swap(bvh.items);  // a leaf's items are now positions in `bounded`
    reserve_fresh(a.node_balls, bvh.nodes.size());
    a.node_balls.resize(bvh.nodes.size());
    for_each_slice(bvh.nodes.size(), threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            a.node_balls[i] = FloatBall(node_sphere(bvh.nodes[i].box.aabb()));
    });
    for (const CylinderShape& c : a.cylinders) a.cylinder_boxes.push_back(FloatBox(bounds_of(c)));
    for (const ConeShape& c : a.cones) a.cone_boxes.push_back(FloatBox(bounds_of(c)));
    a.bvh = std::move(bvh);
    a.use_bvh = a.bounded.size() > kBvhThreshold;
    return a;
}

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

namespace {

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

// Sets the cone's angle from the cosine of its half angle, widened by kMargin radians for the
// rounding of the rays inside it: cos(a + m), sin(a + m).
bool widen_cone(double cos_a, double max_distance, RayCone& cone) {
    if (!(cos_a > 0.08)) return false;  // wider than about 85 degrees
    constexpr double kMargin = 1e-6;
    const double sin_a = std::sqrt(std::max(0.0, 1.0 - cos_a * cos_a));
    cone.cos_angle = cos_a * std::cos(kMargin) - sin_a * std::sin(kMargin);
    cone.sin_angle = sin_a * std::cos(kMargin) + cos_a * std::sin(kMargin);
    cone.max_distance = max_distance * (1.0 + 1e-9);
    return true;
}

}  // namespace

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

bool make_ray_cone(const Vec3& apex, const Vec3* directions, int count, double max_distance, RayCone& cone) {
    Vec3 sum(0.0);
    for (int i = 0; i < count; ++i) sum += directions[i];
    const double len = glm::length(sum);
    if (!(len > 0.0)) return false;
    cone.apex = apex;
    cone.axis = sum / len;
    double min_cos = 1.0;
    for (int i = 0; i < count; ++i) min_cos = std::min(min_cos, glm::dot(directions[i], cone.axis));
    return widen_cone(min_cos, max_distance, cone);
}

bool make_ray_cone_to_ball(const Vec3& apex, const Vec3& center, double radius, RayCone& cone) {
    const Vec3 to = center - apex;
    const double dist = glm::length(to);
    if (!(dist > radius)) return false;
    cone.apex = apex;
    cone.axis = to / dist;
    const double sin_a = radius / dist;
    return widen_cone(std::sqrt(1.0 - sin_a * sin_a), dist + radius, cone);
}

// The angle between the axis and the ball's centre is at most the cone's half angle a plus the
// angle b the ball subtends. With proj = v . axis and d = |v|, that is
// proj >= d cos(a + b) = cos a sqrt(d^2 - r^2) - sin a r, compared squared.
bool reaches_into(const RayCone& cone, const BoundingSphere& ball) {
    const Vec3 v = ball.center - cone.apex;
    const double radius = ball.radius;
    const double proj = glm::dot(v, cone.axis);
    if (proj < -radius) return false;  // wholly behind the apex
    const double dist_sq = glm::dot(v, v), r_sq = radius * radius;
    if (dist_sq <= r_sq) return true;  // holds the apex
    const double reach = cone.max_distance + radius;
    if (dist_sq > reach * reach) return false;  // beyond the rays' length
    const double lhs = proj + cone.sin_angle * radius;
    return lhs >= 0.0 && lhs * lhs >= cone.cos_angle * cone.cos_angle * (dist_sq - r_sq);
}

HullTest::HullTest(const BallHull& hull)
    : a_(hull.a.center),
      ab_(hull.b.center - hull.a.center),
      ra_(hull.a.radius),
      delta_(hull.b.radius - hull.a.radius),
      wide_(std::max(hull.a.radius, hull.b.radius)) {
    const double length_sq = glm::dot(ab_, ab_);
    to_fraction_ = length_sq > 0.0 ? ab_ / length_sq : Vec3(0.0);
    if (delta_ * delta_ < length_sq) {
        cos_sq_ = 1.0 - delta_ * delta_ / length_sq;
    } else {  // one ball holds the other: the capsule is tight, and the cone term passes every ball
        ra_ = wide_;
        delta_ = 0.0;
        cos_sq_ = 0.0;
    }
}

bool bounded_box_overlaps(const Accel& accel, std::uint32_t pos, const Aabb& box) {
    const PrimId prim = accel.bounded[pos];
    switch (prim.kind) {
        case ShapeKind::cylinder:
            return accel.cylinder_boxes[prim.index].aabb().overlaps(box);
        case ShapeKind::cone:
            return accel.cone_boxes[prim.index].aabb().overlaps(box);
        default:
            return accel.bounded_balls[pos].box().overlaps(box);
    }
}

namespace {

// Whether the shape at position `pos` of `accel.bounded` may lie in `box` with its ball passing
// `ball_test`: the box of its ball (a sphere's box) first, then the ball, and a cylinder's or
// cone's own box last, so that a shape culled reads its ball alone.
template <class BallTest>
bool bounded_passes(const Accel& accel, std::uint32_t pos, const Aabb& box, BallTest&& ball_test) {
    const FloatBall& ball = accel.bounded_balls[pos];
    if (!ball.box().overlaps(box) || !ball_test(ball.ball())) return false;
    return PrimId(accel.bounded[pos]).kind == ShapeKind::sphere || bounded_box_overlaps(accel, pos, box);
}

// Appends the positions of the bounded shapes that pass `item_test`, visiting only the BVH
// nodes (by index) that pass `node_test`; a linear scan when the BVH is not in use. Stops and
// returns false once `out` holds more than `limit` positions.
template <class NodeTest, class ItemTest>
bool gather(const Accel& accel, NodeTest&& node_test, ItemTest&& item_test, std::vector<std::uint32_t>& out,
            std::size_t limit = SIZE_MAX) {
    if (!accel.use_bvh) {
        for (std::uint32_t i = 0; i < accel.bounded.size(); ++i) {
            if (item_test(i)) out.push_back(i);
        }
        return out.size() <= limit;
    }
    std::uint32_t stack[kMaxBvhDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const std::uint32_t index = stack[--top];
        if (!node_test(index)) continue;
        const BvhNode& n = accel.bvh.nodes[index];
        if (n.leaf()) {
            for (std::uint32_t i = 0; i < n.count; ++i) {
                const std::uint32_t pos = n.offset + i;
                if (item_test(pos)) out.push_back(pos);
            }
            if (out.size() > limit) return false;
        } else {
            stack[top++] = n.offset;
            stack[top++] = index + 1;
        }
    }
    return true;
}

// gather() of the shapes whose boxes overlap `box` and whose bounding balls pass `ball_test`,
// visiting only the nodes whose boxes and balls pass the same tests.
template <class BallTest>
bool gather_in_box(const Accel& accel, const Aabb& box, BallTest&& ball_test, std::vector<std::uint32_t>& out,
                   std::size_t limit) {
    return gather(
        accel,
        [&](std::uint32_t node) {
            return accel.bvh.nodes[node].box.aabb().overlaps(box) && ball_test(accel.node_balls[node].ball());
        },
        [&](std::uint32_t pos) { return bounded_passes(accel, pos, box, ball_test); }, out, limit);
}

}  // namespace

bool gather_in_cone(const Accel& accel, const RayCone& cone, const Aabb& within,
                    std::vector<std::uint32_t>& out, std::size_t limit) {
    auto in_cone = [&](const BoundingSphere& ball) { return reaches_into(cone, ball); };
    const bool everywhere =
        glm::all(glm::equal(within.lo, Vec3(-kInfinity))) && glm::all(glm::equal(within.hi, Vec3(kInfinity)));
    if (!everywhere) return gather_in_box(accel, within, in_cone, out, limit);
    // The primary rays' gathers: every box overlaps everywhere (no stored box or ball is NaN).
    return gather(
        accel, [&](std::uint32_t node) { return in_cone(accel.node_balls[node].ball()); },
        [&](std::uint32_t pos) { return in_cone(accel.bounded_balls[pos].ball()); }, out, limit);
}

bool gather_overlapping(const Accel& accel, const Aabb& box, std::vector<std::uint32_t>& out,
                        std::size_t limit) {
    return gather_in_box(
        accel, box, [](const BoundingSphere&) { return true; }, out, limit);
}

bool gather_in_hull(const Accel& accel, const BallHull& hull, const Aabb& box,
                    std::vector<std::uint32_t>& out, std::size_t limit) {
    const HullTest test(hull);
    return gather_in_box(
        accel, box, [&](const BoundingSphere& ball) { return test.reaches(ball); }, out, limit);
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
