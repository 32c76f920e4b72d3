// The BVH builder: a valid tree (every item once, each node's box the union of what it holds,
// bounded leaves and depth) that does not depend on the thread count or the code level, and
// build_accel's arrays in leaf order.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "accel/accel.h"
#include "accel/bvh.h"
#include "accel/bvh_check.h"
#include "render/kernel_dispatch.h"

namespace rt {
namespace {

// Boxes of a sphere field: `n` unit-ish balls spread over a square of side sqrt(9 n).
std::vector<Aabb> field_boxes(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double side = 3.0 * std::sqrt(double(n));
    std::vector<Aabb> boxes;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = 0.5 + 0.5 * u(rng);
        const Vec3 c((u(rng) - 0.5) * side, r + 2.0 * u(rng) * u(rng), (u(rng) - 0.5) * side);
        boxes.push_back({c - r, c + r});
    }
    return boxes;
}

void expect_valid(const Bvh& bvh, const std::vector<Aabb>& boxes) {
    ASSERT_FALSE(bvh.nodes.empty());
    EXPECT_EQ(bvh_fault(bvh, boxes.size(), [&](std::uint32_t i) { return boxes[i]; }), "");
    for (const BvhNode& n : bvh.nodes) EXPECT_LE(n.count, 16u);
    EXPECT_LT(bvh_depth(bvh), kMaxBvhDepth);
}

// The check itself finds a broken tree.
TEST(BvhBuild, TheCheckFindsABrokenTree) {
    const std::vector<Aabb> boxes = field_boxes(1000, 3);
    auto box_of = [&](std::uint32_t i) { return boxes[i]; };
    const Bvh good = build_bvh(boxes, 4, 1);
    ASSERT_EQ(bvh_fault(good, boxes.size(), box_of), "");
    Bvh shrunk = good;
    shrunk.nodes[0].box.hi[0] -= 1.0f;
    EXPECT_EQ(bvh_fault(shrunk, boxes.size(), box_of), "a box not its items' bounds (node 0)");
    EXPECT_EQ(bvh_fault(shrunk, boxes.size(), box_of, BoxFit::containing),
              "a box that misses an item (node 0)");
    Bvh looser = good;
    looser.nodes[0].box.hi[0] += 1.0f;  // what a refit may leave
    EXPECT_EQ(bvh_fault(looser, boxes.size(), box_of, BoxFit::containing), "");
    Bvh twice = good;
    twice.items[1] = twice.items[0];
    EXPECT_NE(bvh_fault(twice, boxes.size(), box_of).find("an item in two leaves"), std::string::npos);
}

void expect_same_tree(const Bvh& a, const Bvh& b) {
    ASSERT_EQ(a.nodes.size(), b.nodes.size());
    for (std::size_t i = 0; i < a.nodes.size(); ++i) {
        ASSERT_EQ(a.nodes[i].box, b.nodes[i].box) << i;
        ASSERT_EQ(a.nodes[i].offset, b.nodes[i].offset) << i;
        ASSERT_EQ(a.nodes[i].count, b.nodes[i].count) << i;
        ASSERT_EQ(a.nodes[i].axis, b.nodes[i].axis) << i;
    }
    EXPECT_EQ(a.items, b.items);
}

// 100k boxes: the top of the tree is split with passes cut among the threads, then subtrees
// are built on them; any thread count gives the tree one thread gives.
TEST(BvhBuild, TheTreeDoesNotDependOnTheThreadCount) {
    const std::vector<Aabb> boxes = field_boxes(100000, 7);
    const Bvh one = build_bvh(boxes, 4, 1);
    expect_valid(one, boxes);
    for (int threads : {2, 3, 8}) {
        SCOPED_TRACE(threads);
        expect_same_tree(build_bvh(boxes, 4, threads), one);
    }
}

// The builder is compiled once per code level (render/kernel_dispatch.h) and every level builds
// the same tree: the same arithmetic, without FMA.
TEST(BvhBuild, TheTreeDoesNotDependOnTheCodeLevel) {
    const std::vector<IsaLevel> levels = available_isa_levels();
    if (levels.size() < 2)
        GTEST_SKIP() << "this build and CPU run one code level (" << isa_name(levels.front())
                     << "): no other tree to compare with";
    const std::vector<Aabb> boxes = field_boxes(100000, 11);
    ASSERT_TRUE(use_isa_level(levels.front()));
    const Bvh first = build_bvh(boxes, 4, 2);
    expect_valid(first, boxes);
    for (IsaLevel level : levels) {
        SCOPED_TRACE(isa_name(level));
        ASSERT_TRUE(use_isa_level(level));
        EXPECT_EQ(tile_kernels().level, level);
        expect_same_tree(build_bvh(boxes, 4, 2), first);
    }
    use_isa_level(levels.back());
}

TEST(BvhBuild, SmallAndDegenerateInputs) {
    EXPECT_TRUE(build_bvh({}, 4, 2).nodes.empty());
    const std::vector<Aabb> one{{Vec3(0.0), Vec3(1.0)}};
    const Bvh single = build_bvh(one, 4, 2);
    ASSERT_EQ(single.nodes.size(), 1u);
    EXPECT_EQ(single.nodes[0].count, 1u);
    // 100k boxes with one centre: no SAH split, median splits keep the depth bounded.
    const std::vector<Aabb> same(100000, Aabb{Vec3(-1.0), Vec3(1.0)});
    const Bvh stacked = build_bvh(same, 4, 2);
    expect_valid(stacked, same);
    expect_same_tree(stacked, build_bvh(same, 4, 1));
    // Centres on a line, most of them equal: SAH and median splits mixed.
    std::vector<Aabb> line;
    for (int i = 0; i < 70000; ++i) {
        const double x = i % 7 == 0 ? double(i) : 0.0;
        line.push_back({Vec3(x, 0, 0), Vec3(x + 1, 1, 1)});
    }
    const Bvh mixed = build_bvh(line, 4, 3);
    expect_valid(mixed, line);
    expect_same_tree(mixed, build_bvh(line, 4, 1));
}

// Whether `outer` holds `inner`, and a ball the box.
bool holds(const Aabb& outer, const Aabb& inner) {
    return glm::all(glm::lessThanEqual(outer.lo, inner.lo)) &&
           glm::all(glm::lessThanEqual(inner.hi, outer.hi));
}
bool holds(const BoundingSphere& ball, const Aabb& box) {
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                     (corner & 4) ? box.hi.z : box.lo.z);
        if (glm::length(p - ball.center) > ball.radius) return false;
    }
    return true;
}

// build_accel keeps each bounded shape's ball in leaf order (and its box, a sphere's the ball's),
// and each node's ball holds its box.
TEST(BvhBuild, AccelArraysAreInLeafOrder) {
    Scene s;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    for (int i = 0; i < 3000; ++i) s.spheres.push_back({Vec3(u(rng), u(rng), u(rng)), 1.5, {}, {}});
    for (int i = 0; i < 500; ++i)
        s.cylinders.push_back({Vec3(u(rng), u(rng), u(rng)), glm::normalize(Vec3(1, 2, 3)), 1, 2, {}, {}});
    for (int i = 0; i < 500; ++i)
        s.cones.push_back({Vec3(u(rng), u(rng), u(rng)), glm::normalize(Vec3(-1, 2, 0)), 1, 3, {}, {}});
    s.planes.push_back({Vec3(0.0), Vec3(0, 1, 0), {}, {}});
    const Accel a = build_accel(s);
    ASSERT_EQ(a.bounded.size(), 4000u);
    ASSERT_EQ(a.bounded_balls.size(), 4000u);
    ASSERT_EQ(a.cylinder_boxes.size(), 500u);
    ASSERT_EQ(a.cone_boxes.size(), 500u);
    ASSERT_EQ(a.node_balls.size(), a.bvh.nodes.size());
    std::vector<int> seen(4000, 0);
    for (std::size_t pos = 0; pos < a.bounded.size(); ++pos) {
        const PrimId p = a.bounded[pos];
        const std::size_t flat = p.kind == ShapeKind::sphere     ? p.index
                                 : p.kind == ShapeKind::cylinder ? 3000 + p.index
                                                                 : 3500 + p.index;
        ++seen[flat];
        const Aabb box = p.kind == ShapeKind::sphere     ? bounds_of(a.spheres[p.index])
                         : p.kind == ShapeKind::cylinder ? bounds_of(a.cylinders[p.index])
                                                         : bounds_of(a.cones[p.index]);
        EXPECT_EQ(a.bounded_balls[pos], FloatBall(bounding_sphere(a, p))) << pos;
        if (p.kind == ShapeKind::sphere) {
            EXPECT_TRUE(holds(a.bounded_balls[pos].box(), box)) << pos;
        } else {
            const auto& boxes = p.kind == ShapeKind::cylinder ? a.cylinder_boxes : a.cone_boxes;
            EXPECT_EQ(boxes[p.index], FloatBox(box)) << pos;
        }
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 4000);
    EXPECT_TRUE(a.bvh.items.empty());  // leaves index `bounded` directly
    for (std::size_t i = 0; i < a.bvh.nodes.size(); ++i) {
        EXPECT_TRUE(holds(a.node_balls[i].ball(), a.bvh.nodes[i].box.aabb())) << i;
    }
}

}  // namespace
}  // namespace rt
