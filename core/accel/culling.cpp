#include "accel/culling.h"

#include <cmath>
#include <cstdint>

namespace rt {
namespace {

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

}  // namespace rt
