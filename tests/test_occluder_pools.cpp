// Occluder pools: a pool gathered for a box of shadow ray origins (or by TilePools for a tile's
// groups of points) must hold every shape any of their shadow rays can hit, so that the blocked
// counts found through it equal is_in_shadow's, ray by ray against every shape.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <tuple>

#include "lighting/shadow_query.h"
#include "render/tile_pools.h"
#include "test_support.h"

namespace rt {
namespace {

// Spheres of radius 0.5..1 scattered over a 60 x 60 field on a plane, under a light that is
// not straight above (the capsule toward it runs diagonally through the BVH's boxes).
Scene sphere_field(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Scene s;
    s.lights.push_back(Light{Vec3(25, 30, -15), 1.0, {255, 255, 255}});
    s.planes.push_back(Plane{Vec3(0.0), Vec3(0, 1, 0), {}, {}});
    for (int i = 0; i < 1500; ++i) {
        const double r = 0.5 + 0.5 * u(rng);
        s.spheres.push_back(
            Sphere{Vec3((u(rng) - 0.5) * 60, r + u(rng), (u(rng) - 0.5) * 60), 2 * r, {}, {}});
    }
    return s;
}

// Blocked counts at `origin` through `pool` (the shadow query) and ray by ray.
void expect_pool_counts(const Accel& accel, const PoolView& pool, const Vec3& origin, const Vec3& light,
                        const ShadowConfig& c, std::uint32_t pixel) {
    Occluders own;
    const int n = c.samples_per_light();
    EXPECT_EQ(ShadowQuery(accel, c, light, 0, n).count_blocked(origin, 0.0, pixel, &pool, own),
              test::blocked_ray_by_ray(accel, origin, light, c, n, pixel))
        << origin.x << "," << origin.y << "," << origin.z;
}

TEST(OccluderPools, BoxPoolHoldsEveryShapeItsRaysHit) {
    std::mt19937 rng(7);
    const Scene s = sphere_field(rng);
    const Accel bvh = build_accel(s);
    const Vec3 light = s.lights[0].position;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int blocked_somewhere = 0;
    for (Sampler sampler : {Sampler::seed, Sampler::rotated}) {
        const ShadowConfig c = make_shadow_config(sampler, 64, 1, 2.0, 0.001);
        for (int box_index = 0; box_index < 40; ++box_index) {
            // Boxes of 0.5 to 8 units on the ground, where the points of a tile lie.
            const double size = 0.5 + 7.5 * u(rng);
            const Vec3 lo((u(rng) - 0.5) * 50, 0.0, (u(rng) - 0.5) * 50);
            Aabb box;
            box.grow(lo);
            box.grow(lo + Vec3(size, 0.01, size));
            OccluderPool pool;
            ASSERT_TRUE(gather_occluders_from_box(bvh, box, light, c, SIZE_MAX, pool));
            for (int i = 0; i < 20; ++i) {
                const Vec3 origin = box.lo + (box.hi - box.lo) * Vec3(u(rng), u(rng), u(rng));
                expect_pool_counts(bvh, pool, origin, light, c, std::uint32_t(i));
                blocked_somewhere += test::blocked_ray_by_ray(bvh, origin, light, c, 64) > 0;
            }
        }
    }
    EXPECT_GT(blocked_somewhere, 100);  // the field does cast shadows on these points
}

TEST(OccluderPools, FullPoolIsRefused) {
    std::mt19937 rng(3);
    const Scene s = sphere_field(rng);
    const Accel bvh = build_accel(s);
    const ShadowConfig c = make_shadow_config(Sampler::seed, 16, 1, 2.0, 0.001);
    Aabb whole;
    whole.grow(Vec3(-30, 0.01, -30));  // shadow ray origins, a bias above the ground
    whole.grow(Vec3(30, 0.01, 30));
    OccluderPool pool;
    EXPECT_FALSE(gather_occluders_from_box(bvh, whole, s.lights[0].position, c, 32, pool));
    EXPECT_TRUE(gather_occluders_from_box(bvh, whole, s.lights[0].position, c, SIZE_MAX, pool));
    EXPECT_GT(pool.bounded.size(), 32u);
    EXPECT_EQ(pool.planes.size(), 0u);  // the ground cannot block rays from above it to the light
}

// A 32 x 32 grid of points on the ground spread over 40 units (too wide for one pool), with
// holes and points that do not see the light: TilePools splits it into quarters, and every
// pooled point's counts match the rays' one by one; points without a pool gather their own.
TEST(OccluderPools, TilePoolsSplitUntilThePoolsAreSmall) {
    std::mt19937 rng(11);
    const Scene s = sphere_field(rng);
    const Accel bvh = build_accel(s);
    const Vec3 light = s.lights[0].position;
    const ShadowConfig c = make_shadow_config(Sampler::rotated, 16, 1, 2.0, 0.001);
    const int cols = 32, rows = 32;
    std::vector<std::uint16_t> leaves;
    std::vector<Vec3> points;
    for (int y = 0; y < rows; ++y) {
        for (int x = 0; x < cols; ++x) {
            if ((x * 7 + y * 3) % 11 == 0) continue;  // a hole: the primary ray missed
            leaves.push_back(TilePools::leaf_of(x, y, cols));
            points.push_back(Vec3(-20.0 + 40.0 * x / cols, 0.0, -20.0 + 40.0 * y / rows));
        }
    }
    std::vector<const Vec3*> origins;
    for (std::size_t i = 0; i < points.size(); ++i) origins.push_back(i % 5 == 0 ? nullptr : &points[i]);
    TilePools pools;
    pools.build(bvh, c, light, cols, rows, leaves, origins);
    int pooled = 0;
    std::set<const std::uint32_t*> distinct;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const PoolView* pool = pools.pool_of(i);
        if (!origins[i] || !pool) continue;
        ++pooled;
        if (!pool->empty()) distinct.insert(pool->bounded.data());
        EXPECT_LE(pool->bounded.size(), TilePools::kMaxShapes);
        expect_pool_counts(bvh, *pool, points[i], light, c, std::uint32_t(i));
    }
    EXPECT_GT(pooled, int(points.size()) / 2);
    EXPECT_GT(distinct.size(), 4u);  // the whole grid's pool would be too big: it was split
}

// One sphere above a 10 x 10 patch of ground: the pool gathered for the whole patch holds it, and
// narrowing it for the quarters, recursively, leaves the regions far from its shadow with empty
// pools (lit without a test) and the others with the sphere, so counts still match ray by ray.
TEST(OccluderPools, NarrowedPoolsLeaveTheOpenGroundEmpty) {
    Scene s;
    s.lights.push_back(Light{Vec3(2, 20, 1), 1.0, {255, 255, 255}});
    s.planes.push_back(Plane{Vec3(0.0), Vec3(0, 1, 0), {}, {}});
    for (int i = 0; i < 9; ++i)  // enough shapes for a BVH; all but one far from the patch
        s.spheres.push_back(Sphere{i == 0 ? Vec3(1, 3, 1) : Vec3(40.0 + 5 * i, 1, 40), 2.0, {}, {}});
    const Accel bvh = build_accel(s);
    ASSERT_TRUE(bvh.use_bvh);
    const ShadowConfig c = make_shadow_config(Sampler::seed, 16, 1, 0.6, 0.001);
    const int cols = 32, rows = 32;
    std::vector<std::uint16_t> leaves;
    std::vector<Vec3> points;
    std::vector<const Vec3*> origins;
    for (int y = 0; y < rows; ++y) {
        for (int x = 0; x < cols; ++x) {
            leaves.push_back(TilePools::leaf_of(x, y, cols));
            points.push_back(Vec3(-5.0 + 10.0 * x / cols, 0.001, -5.0 + 10.0 * y / rows));
        }
    }
    for (const Vec3& p : points) origins.push_back(&p);
    TilePools pools;
    pools.build(bvh, c, s.lights[0].position, cols, rows, leaves, origins);
    int lit = 0, shadowed = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const PoolView* pool = pools.pool_of(i);
        ASSERT_TRUE(pool);
        lit += pool->empty();
        shadowed += test::blocked_ray_by_ray(bvh, points[i], s.lights[0].position, c, 16) > 0;
        expect_pool_counts(bvh, *pool, points[i], s.lights[0].position, c, std::uint32_t(i));
    }
    EXPECT_GT(shadowed, 20);
    EXPECT_GT(lit, int(points.size()) / 2);
}

// A ball that touches the hull of two balls must pass HullTest: for random hulls (one ball may
// hold the other) and balls, points of the hull (on segments between the two balls) that lie in
// a ball mean it passes. The test is also tighter than the capsule of the larger radius.
TEST(OccluderPools, HullTestKeepsEveryBallThatTouchesTheHull) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto in_ball = [&](const BoundingSphere& b) {
        for (;;) {
            const Vec3 v(u(rng), u(rng), u(rng));
            if (glm::dot(v, v) <= 1.0) return b.center + v * b.radius;
        }
    };
    int touching = 0;
    for (int h = 0; h < 200; ++h) {
        const BallHull hull{{Vec3(u(rng), u(rng), u(rng)) * 3.0, 0.05 + std::abs(u(rng))},
                            {Vec3(u(rng), u(rng), u(rng)) * 3.0, 0.05 + 2.0 * std::abs(u(rng))}};
        const HullTest test(hull);
        for (int b = 0; b < 40; ++b) {
            const BoundingSphere ball{Vec3(u(rng), u(rng), u(rng)) * 4.0, 0.05 + 0.5 * std::abs(u(rng))};
            bool touches = false;
            for (int k = 0; k < 400 && !touches; ++k) {
                const double s = 0.5 + 0.5 * u(rng);
                const Vec3 p = in_ball(hull.a) * (1.0 - s) + in_ball(hull.b) * s;
                touches = glm::length(p - ball.center) <= ball.radius;
            }
            touching += touches;
            if (touches) {
                EXPECT_TRUE(test.reaches(ball)) << h << " " << b;
            }
        }
    }
    EXPECT_GT(touching, 100);
    // Beside the thin end of a long hull, within the thick end's radius of the axis: outside.
    const HullTest thin({{Vec3(0.0), 0.1}, {Vec3(0, 0, 100), 1.0}});
    EXPECT_FALSE(thin.reaches({Vec3(0.5, 0, 1), 0.1}));
    EXPECT_TRUE(thin.reaches({Vec3(0.5, 0, 90), 0.1}));
}

// A point on a cylinder's side (and one on a cone's) facing a light above its horizon: the shape
// is among its occluders, and drop_own_shape takes it out; seen from inside, or with the light's
// disc dipping below the tangent plane, it stays. Either way the counts are is_in_shadow's.
TEST(OccluderPools, OwnShapeLeavesWhereItCannotBlock) {
    for (const bool cone : {false, true}) {
        Scene s;
        if (cone)
            s.cones.push_back(
                Cone{Vec3(0, 0, 0), Vec3(0, 1, 0), 4.0, 2.0, {}, {}});  // side slopes 45 degrees
        else
            s.cylinders.push_back(Cylinder{Vec3(0, 0, 0), Vec3(0, 1, 0), 4.0, 6.0, {}, {}});
        ParsedScene parsed;
        parsed.scene = s;
        const PreparedScene lit = prepare_scene(parsed, "test.rt");
        // On the side, inside the shape's box (where the gather keeps it).
        const Vec3 n = glm::normalize(cone ? Vec3(1, 1, 0) : Vec3(1, 0, 1));
        const Vec3 point = cone ? Vec3(1, 0, 0) : n * 2.0;
        const double gap = 1e-4;
        const ShadowConfig c = make_shadow_config(kDefaultSampler, 16, 1, 1.0, 0.001);
        for (const auto& [light, inside, dropped] :
             {std::tuple{point + n * 10.0, false, true}, std::tuple{point + n * 10.0, true, false},
              std::tuple{point + glm::normalize(glm::cross(n, Vec3(0, 1, 0))) * 10.0 + n * 0.5, false,
                         false}}) {
            const Vec3 normal = inside ? -n : n;
            const Vec3 origin = point + normal * gap;
            Occluders found;
            gather_occluders(lit.accel, origin, light, c, found);
            ASSERT_EQ(found.bounded.size(), 1u) << cone << inside;
            drop_own_shape(lit.accel, lit.accel.bounded[0], point, normal, origin, gap, light, c.reach(),
                           found);
            EXPECT_EQ(found.bounded.empty(), dropped) << cone << inside;
            EXPECT_EQ(ShadowQuery(lit.accel, c, light, 0, 16).count_blocked_among(origin, gap, 0, found),
                      test::blocked_ray_by_ray(lit.accel, origin, light, c, 16))
                << cone << inside;
        }
    }
}

}  // namespace
}  // namespace rt
