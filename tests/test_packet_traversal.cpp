// Packets of rays through the BVH (accel/traversal.h, closest_hits): every ray's hit is the one
// closest_hit finds for it alone, bit for bit, whatever the other rays of its packet do.
#include <gtest/gtest.h>

#include <random>

#include "accel/traversal.h"

namespace rt {
namespace {

// A field of spheres, cylinders and cones with duplicates (hits tied at equal t) and a plane.
Scene mixed_field(int spheres) {
    Scene s;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-40.0, 40.0);
    for (int i = 0; i < spheres; ++i) s.spheres.push_back({Vec3(u(rng), u(rng) * 0.1, u(rng)), 1.2, {}, {}});
    for (int i = 0; i < 50; ++i) s.spheres.push_back(s.spheres[std::size_t(i)]);  // exact ties
    for (int i = 0; i < 200; ++i)
        s.cylinders.push_back({Vec3(u(rng), 0.0, u(rng)), glm::normalize(Vec3(1, 2, 3)), 1, 2, {}, {}});
    for (int i = 0; i < 200; ++i)
        s.cones.push_back({Vec3(u(rng), 0.0, u(rng)), glm::normalize(Vec3(-1, 2, 0)), 1, 3, {}, {}});
    s.planes.push_back({Vec3(0.0, -3.0, 0.0), Vec3(0, 1, 0), {}, {}});
    return s;
}

void expect_same_as_closest_hit(const Accel& accel, const Vec3& origin, const Vec3* dirs, int count) {
    Hit hits[kPacketRays];
    const unsigned found = closest_hits(accel, origin, dirs, count, 0.0, kInfinity, hits);
    for (int k = 0; k < count; ++k) {
        Hit one;
        const bool alone = closest_hit(accel, {origin, dirs[k]}, 0.0, kInfinity, one);
        ASSERT_EQ(bool((found >> k) & 1), alone) << k;
        ASSERT_EQ(hits[k].t, one.t) << k;  // exact: the same tests in the same arithmetic
        ASSERT_EQ(hits[k].prim, one.prim) << k;
        ASSERT_EQ(hits[k].part, one.part) << k;
    }
    EXPECT_EQ(found >> count, 0u);
}

TEST(PacketTraversal, EveryRayGetsItsOwnClosestHit) {
    const Accel accel = build_accel(mixed_field(20000));
    ASSERT_TRUE(accel.use_bvh);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int hits = 0;
    for (int packet = 0; packet < 3000; ++packet) {
        // A coherent block (as a tile's camera rays) or, one packet in four, rays every which way.
        const Vec3 origin(u(rng) * 30.0, 15.0 + u(rng) * 5.0, -60.0 + u(rng) * 10.0);
        const Vec3 axis = glm::normalize(Vec3(u(rng) * 0.5, -0.3 + u(rng) * 0.2, 1.0));
        const double spread = packet % 4 == 3 ? 2.0 : 0.01;
        Vec3 dirs[kPacketRays];
        for (Vec3& d : dirs) {
            d = glm::normalize(axis + spread * Vec3(u(rng), u(rng), u(rng)));
            if (packet % 7 == 0) d.x = 0.0;  // zero components: the slab test's stand-in
            if (packet % 11 == 0) d = Vec3(0.0, -1.0, 0.0);
            d = glm::normalize(d);
        }
        const int count = packet % 5 == 0 ? 1 + packet % kPacketRays : kPacketRays;  // short packets too
        expect_same_as_closest_hit(accel, origin, dirs, count);
        Hit h;
        hits += closest_hit(accel, {origin, dirs[0]}, 0.0, kInfinity, h) && h.prim.kind != ShapeKind::plane;
    }
    EXPECT_GT(hits, 300);  // the rays do meet the shapes, not only the plane
}

TEST(PacketTraversal, TiesGoToTheLowestPrimitiveAsAlone) {
    // Two spheres at the same place: every ray that hits one hits both at the same t.
    Scene s;
    for (int i = 0; i < 40; ++i)
        s.spheres.push_back({Vec3(double(i % 8) * 3.0, 0.0, double(i / 8) * 3.0), 2.0, {}, {}});
    for (int i = 0; i < 40; ++i) s.spheres.push_back(s.spheres[std::size_t(i)]);
    const Accel accel = build_accel(s);
    ASSERT_TRUE(accel.use_bvh);
    Vec3 dirs[kPacketRays];
    for (int k = 0; k < kPacketRays; ++k)
        dirs[k] = glm::normalize(Vec3(double(k % 4) * 0.1, -1.0, double(k / 4) * 0.1));
    const Vec3 origin(1.0, 20.0, 1.0);
    expect_same_as_closest_hit(accel, origin, dirs, kPacketRays);
    Hit hits[kPacketRays];
    closest_hits(accel, origin, dirs, kPacketRays, 0.0, kInfinity, hits);
    EXPECT_LT(hits[0].prim.index, 40u);  // the first of the two copies
}

TEST(PacketTraversal, TinyScenesScanLinearly) {
    Scene s;
    s.spheres.push_back({Vec3(0.0, 0.0, 5.0), 2.0, {}, {}});
    const Accel accel = build_accel(s);
    EXPECT_FALSE(accel.use_bvh);
    const Vec3 dirs[2] = {Vec3(0, 0, 1), Vec3(0, 1, 0)};
    Hit hits[kPacketRays];
    EXPECT_EQ(closest_hits(accel, Vec3(0.0), dirs, 2, 0.0, kInfinity, hits), 1u);
    EXPECT_DOUBLE_EQ(hits[0].t, 4.0);
    expect_same_as_closest_hit(accel, Vec3(0.0), dirs, 2);
}

}  // namespace
}  // namespace rt
