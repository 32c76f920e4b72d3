// Ray-shape intersection: hits, misses, inside, tangent, parallel and grazing rays; no NaN.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/bounds.h"
#include "geometry/intersect.h"

namespace rt {
namespace {

Ray ray(Vec3 o, Vec3 d) {
    return Ray{o, glm::normalize(d)};
}

SphereShape unit_sphere() {
    return make_shape(Sphere{Vec3(0, 0, 0), 2.0, {}, {}});
}
CylinderShape unit_cylinder() {  // radius 1, height 2, axis y
    return make_shape(Cylinder{Vec3(0, 0, 0), Vec3(0, 1, 0), 2.0, 2.0, {}, {}});
}
ConeShape unit_cone() {  // base radius 1 at y = -1, apex at y = 1
    return make_shape(Cone{Vec3(0, 0, 0), Vec3(0, 1, 0), 2.0, 2.0, {}, {}});
}

TEST(SolveHalfQuadratic, TwoRootsAscending) {
    double r[2];
    ASSERT_EQ(solve_half_quadratic(1, -3, 2, 9 - 2, r), 2);  // t^2 - 6t + 2
    EXPECT_NEAR(r[0], 3 - std::sqrt(7.0), 1e-15);
    EXPECT_NEAR(r[1], 3 + std::sqrt(7.0), 1e-15);
}

TEST(SolveHalfQuadratic, NegativeOrNanDiscriminantGivesNoRoot) {
    double r[2];
    EXPECT_EQ(solve_half_quadratic(1, 0, 1, -1, r), 0);
    EXPECT_EQ(solve_half_quadratic(1, 0, 1, std::nan(""), r), 0);
}

TEST(SolveHalfQuadratic, LinearCase) {
    double r[2];
    ASSERT_EQ(solve_half_quadratic(0, 2, -8, 4, r), 1);  // 4t - 8 = 0
    EXPECT_EQ(r[0], 2.0);
    EXPECT_EQ(solve_half_quadratic(0, 0, 1, 0, r), 0);
}

TEST(SolveHalfQuadratic, SmallRootKeepsPrecisionWhenBDominates) {
    // t^2 - 2e8 t + 1 = 0: the small root is 5e-9; the naive formula loses it entirely.
    double r[2];
    ASSERT_EQ(solve_half_quadratic(1, -1e8, 1, 1e16 - 1, r), 2);
    EXPECT_NEAR(r[0], 5e-9, 1e-22);
}

TEST(Sphere, FrontHitAndNormal) {
    const SphereShape s = unit_sphere();
    double t;
    ASSERT_TRUE(intersect(s, ray({0, 0, -5}, {0, 0, 1}), 0, kInfinity, t));
    EXPECT_DOUBLE_EQ(t, 4.0);
    const Vec3 n = outward_normal(s, Vec3(0, 0, -1));
    EXPECT_EQ(n, Vec3(0, 0, -1));
    EXPECT_EQ(facing(n, Vec3(0, 0, 1)), Vec3(0, 0, -1));
}

TEST(Sphere, FromInsideHitsFarSideAndNormalFacesRay) {
    const SphereShape s = unit_sphere();
    double t;
    ASSERT_TRUE(intersect(s, ray({0, 0, 0}, {0, 0, 1}), 0, kInfinity, t));
    EXPECT_DOUBLE_EQ(t, 1.0);
    EXPECT_EQ(facing(outward_normal(s, Vec3(0, 0, 1)), Vec3(0, 0, 1)), Vec3(0, 0, -1));
}

TEST(Sphere, MissAndBehind) {
    const SphereShape s = unit_sphere();
    double t;
    EXPECT_FALSE(intersect(s, ray({0, 2, -5}, {0, 0, 1}), 0, kInfinity, t));
    EXPECT_FALSE(intersect(s, ray({0, 0, 5}, {0, 0, 1}), 0, kInfinity, t));
    EXPECT_FALSE(intersect(s, ray({0, 0, -5}, {0, 0, 1}), 0, 3.9, t));  // beyond t_max
}

TEST(Sphere, TangentRayHitsOnceOrMissesButNeverNan) {
    const SphereShape s = unit_sphere();
    double t = -1;
    ASSERT_TRUE(intersect(s, ray({0, 1, -5}, {0, 0, 1}), 0, kInfinity, t));  // discriminant exactly 0
    EXPECT_DOUBLE_EQ(t, 5.0);
    EXPECT_FALSE(intersect(s, ray({0, 1.0 + 1e-9, -5}, {0, 0, 1}), 0, kInfinity, t));
}

TEST(Sphere, DistantSphereIsHitPrecisely) {
    // A ray from 1e7 away: the rewritten discriminant keeps the small sphere visible.
    const SphereShape s = make_shape(Sphere{Vec3(0, 0, 0), 0.002, {}, {}});
    double t;
    ASSERT_TRUE(intersect(s, ray({0, 0.0009, -1e7}, {0, 0, 1}), 0, kInfinity, t));
    EXPECT_NEAR(t, 1e7 - std::sqrt(1e-6 - 0.0009 * 0.0009), 1e-7);
}

TEST(Plane, HitFromBothSides) {
    const PlaneShape p{Vec3(0, 0, 0), Vec3(0, 1, 0)};
    double t;
    ASSERT_TRUE(intersect(p, ray({0, 2, 0}, {0, -1, 0}), 0, kInfinity, t));
    EXPECT_DOUBLE_EQ(t, 2.0);
    ASSERT_TRUE(intersect(p, ray({0, -3, 0}, {0, 1, 0}), 0, kInfinity, t));
    EXPECT_DOUBLE_EQ(t, 3.0);
    EXPECT_EQ(facing(p.normal, Vec3(0, 1, 0)), Vec3(0, -1, 0));
}

TEST(Plane, ParallelRayMissesEvenInsideThePlane) {
    const PlaneShape p{Vec3(0, 0, 0), Vec3(0, 1, 0)};
    double t = -1;
    EXPECT_FALSE(intersect(p, ray({0, 1, 0}, {1, 0, 0}), 0, kInfinity, t));
    EXPECT_FALSE(intersect(p, ray({0, 0, 0}, {1, 0, 0}), 0, kInfinity, t));
    EXPECT_EQ(t, -1);
}

TEST(Plane, GrazingRayHitsFarAway) {
    const PlaneShape p{Vec3(0, 0, 0), Vec3(0, 1, 0)};
    double t;
    ASSERT_TRUE(intersect(p, Ray{Vec3(0, 1, 0), glm::normalize(Vec3(1, -1e-6, 0))}, 0, kInfinity, t));
    EXPECT_NEAR(t, 1e6, 1.0);
    EXPECT_TRUE(std::isfinite(t));
}

TEST(Cylinder, SideHitAndNormal) {
    const CylinderShape c = unit_cylinder();
    double t;
    ShapePart part;
    ASSERT_TRUE(intersect(c, ray({0, 0, -5}, {0, 0, 1}), 0, kInfinity, t, part));
    EXPECT_DOUBLE_EQ(t, 4.0);
    EXPECT_EQ(part, ShapePart::side);
    EXPECT_EQ(outward_normal(c, part, Vec3(0, 0.3, -1)), Vec3(0, 0, -1));
}

TEST(Cylinder, CapsFromAboveAndBelow) {
    const CylinderShape c = unit_cylinder();
    double t;
    ShapePart part;
    ASSERT_TRUE(intersect(c, ray({0.5, 5, 0}, {0, -1, 0}), 0, kInfinity, t, part));
    EXPECT_DOUBLE_EQ(t, 4.0);
    EXPECT_EQ(part, ShapePart::top_cap);
    EXPECT_EQ(outward_normal(c, part, Vec3(0.5, 1, 0)), Vec3(0, 1, 0));
    ASSERT_TRUE(intersect(c, ray({0.5, -5, 0}, {0, 1, 0}), 0, kInfinity, t, part));
    EXPECT_EQ(part, ShapePart::bottom_cap);
}

TEST(Cylinder, RayParallelToAxisOutsideMisses) {
    const CylinderShape c = unit_cylinder();
    double t;
    ShapePart part;
    EXPECT_FALSE(intersect(c, ray({2, 5, 0}, {0, -1, 0}), 0, kInfinity, t, part));
}

TEST(Cylinder, FromInsideHitsTheSideOrACapFacingTheRay) {
    const CylinderShape c = unit_cylinder();
    double t;
    ShapePart part;
    ASSERT_TRUE(intersect(c, ray({0, 0, 0}, {1, 0, 0}), 0, kInfinity, t, part));
    EXPECT_DOUBLE_EQ(t, 1.0);
    EXPECT_EQ(facing(outward_normal(c, part, Vec3(1, 0, 0)), Vec3(1, 0, 0)), Vec3(-1, 0, 0));
    ASSERT_TRUE(intersect(c, ray({0, 0, 0}, {0, 1, 0}), 0, kInfinity, t, part));
    EXPECT_EQ(part, ShapePart::top_cap);
    EXPECT_DOUBLE_EQ(t, 1.0);
}

TEST(Cylinder, CapRimIsHitNotNan) {
    const CylinderShape c = unit_cylinder();
    double t = -1;
    ShapePart part;
    // Straight down onto the rim (radius exactly 1).
    ASSERT_TRUE(intersect(c, ray({1, 5, 0}, {0, -1, 0}), 0, kInfinity, t, part));
    EXPECT_DOUBLE_EQ(t, 4.0);
    // Horizontally along the top edge plane y = 1.
    const bool hit = intersect(c, ray({-5, 1, 0}, {1, 0, 0}), 0, kInfinity, t, part);
    EXPECT_TRUE(hit);
    EXPECT_DOUBLE_EQ(t, 4.0);
    EXPECT_FALSE(std::isnan(t));
}

TEST(Cylinder, TangentToSide) {
    const CylinderShape c = unit_cylinder();
    double t = -1;
    ShapePart part;
    ASSERT_TRUE(intersect(c, ray({1, 0, -5}, {0, 0, 1}), 0, kInfinity, t, part));
    EXPECT_DOUBLE_EQ(t, 5.0);
    EXPECT_EQ(part, ShapePart::side);
    EXPECT_FALSE(intersect(c, ray({1.000001, 0, -5}, {0, 0, 1}), 0, kInfinity, t, part));
}

TEST(Cylinder, ObliqueAxis) {
    const CylinderShape c =
        make_shape(Cylinder{Vec3(0, 0, 0), glm::normalize(Vec3(1, 1, 0)), 2.0, 10.0, {}, {}});
    double t;
    ShapePart part;
    ASSERT_TRUE(intersect(c, ray({0, 0, -5}, {0, 0, 1}), 0, kInfinity, t, part));
    EXPECT_NEAR(t, 4.0, 1e-12);
    EXPECT_EQ(part, ShapePart::side);
}

TEST(Cone, SideHitAtHalfHeight) {
    const ConeShape c = unit_cone();
    double t;
    ShapePart part;
    // At y = 0 the radius is 0.5.
    ASSERT_TRUE(intersect(c, ray({0, 0, -5}, {0, 0, 1}), 0, kInfinity, t, part));
    EXPECT_NEAR(t, 4.5, 1e-12);
    EXPECT_EQ(part, ShapePart::side);
    const Vec3 n = outward_normal(c, part, Vec3(0, 0, -0.5));
    EXPECT_NEAR(glm::length(n), 1.0, 1e-15);
    EXPECT_NEAR(n.z, -2.0 / std::sqrt(5.0), 1e-12);  // slope 1/2: normal tilts up by atan(1/2)
    EXPECT_NEAR(n.y, 1.0 / std::sqrt(5.0), 1e-12);
}

TEST(Cone, BaseCapFromBelowAndApexSideIsOpen) {
    const ConeShape c = unit_cone();
    double t;
    ShapePart part;
    ASSERT_TRUE(intersect(c, ray({0.2, -5, 0}, {0, 1, 0}), 0, kInfinity, t, part));
    EXPECT_DOUBLE_EQ(t, 4.0);
    EXPECT_EQ(part, ShapePart::bottom_cap);
    EXPECT_EQ(outward_normal(c, part, Vec3(0.2, -1, 0)), Vec3(0, -1, 0));
    // From above the apex, the ray hits the side near the axis, not a cap.
    ASSERT_TRUE(intersect(c, ray({0.2, 5, 0}, {0, -1, 0}), 0, kInfinity, t, part));
    EXPECT_EQ(part, ShapePart::side);
    EXPECT_NEAR(t, 4.0 + 0.4, 1e-12);  // radius 0.2 at y = 0.6
}

TEST(Cone, DoesNotHitTheMirrorNappeAboveTheApex) {
    const ConeShape c = unit_cone();
    double t;
    ShapePart part;
    EXPECT_FALSE(intersect(c, ray({0, 2, -5}, {0, 0, 1}), 0, kInfinity, t, part));
}

TEST(Cone, RayParallelToASurfaceLine) {
    // From inside, parallel to a generator line (slope 1/2): the quadratic degenerates to a
    // linear equation whose root is behind the ray; the ray leaves through the base cap.
    const ConeShape c = unit_cone();
    double t = -1;
    ShapePart part;
    ASSERT_TRUE(intersect(c, ray({0, 0.5, 0}, {0.5, -1, 0}), 0, kInfinity, t, part));
    EXPECT_EQ(part, ShapePart::bottom_cap);
    EXPECT_NEAR(t, 1.5 * std::sqrt(1.25), 1e-12);
}

TEST(Cone, FromInsideNormalFacesRay) {
    const ConeShape c = unit_cone();
    double t;
    ShapePart part;
    ASSERT_TRUE(intersect(c, ray({0, -0.5, 0}, {1, 0, 0}), 0, kInfinity, t, part));
    EXPECT_NEAR(t, 0.75, 1e-12);
    const Vec3 n = facing(outward_normal(c, part, Vec3(0.75, -0.5, 0)), Vec3(1, 0, 0));
    EXPECT_LT(n.x, 0.0);
}

TEST(Cone, ApexRayStraightDown) {
    const ConeShape c = unit_cone();
    double t = -1;
    ShapePart part;
    ASSERT_TRUE(intersect(c, ray({0, 5, 0}, {0, -1, 0}), 0, kInfinity, t, part));
    EXPECT_NEAR(t, 4.0, 1e-9);
    EXPECT_FALSE(std::isnan(glm::length(outward_normal(c, part, Vec3(0, 1, 0)))));
}

TEST(Bounds, TightAndPadded) {
    const Aabb s = bounds_of(unit_sphere());
    EXPECT_NEAR(s.lo.x, -1.0, 1e-8);
    EXPECT_LE(s.lo.x, -1.0);
    EXPECT_GE(s.hi.z, 1.0);
    const Aabb c = bounds_of(unit_cylinder());
    EXPECT_NEAR(c.hi.y, 1.0, 1e-8);
    EXPECT_NEAR(c.hi.x, 1.0, 1e-8);
    const Aabb k = bounds_of(unit_cone());
    EXPECT_NEAR(k.lo.y, -1.0, 1e-8);
    EXPECT_NEAR(k.hi.y, 1.0, 1e-8);
    EXPECT_NEAR(k.hi.x, 1.0, 1e-8);
}

TEST(Bounds, ContainEveryHitPoint) {
    // Random rays through random tilted cylinders and cones: every hit point lies in the box.
    std::uint64_t state = 12345;
    auto next = [&] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) / double(1ull << 53) * 2.0 - 1.0;
    };
    for (int i = 0; i < 2000; ++i) {
        const Vec3 axis = glm::normalize(Vec3(next(), next(), next()) + Vec3(0, 0, 1e-3));
        const CylinderShape cy = make_shape(Cylinder{Vec3(next(), next(), next()), axis, 1.5, 2.0, {}, {}});
        const ConeShape co = make_shape(Cone{Vec3(next(), next(), next()), axis, 1.5, 2.0, {}, {}});
        const Ray r = ray(Vec3(next(), next(), next()) * 6.0, Vec3(next(), next(), next()) + Vec3(1e-3));
        double t;
        ShapePart part;
        const Aabb bc = bounds_of(cy), bk = bounds_of(co);
        if (intersect(cy, r, 0, kInfinity, t, part)) {
            const Vec3 p = r.origin + r.direction * t;
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, bc.lo)) && glm::all(glm::lessThanEqual(p, bc.hi)));
        }
        if (intersect(co, r, 0, kInfinity, t, part)) {
            const Vec3 p = r.origin + r.direction * t;
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(p, bk.lo)) && glm::all(glm::lessThanEqual(p, bk.hi)));
        }
    }
}

}  // namespace
}  // namespace rt
