// The culling data in floats (geometry/bounds.h FloatBox, accel/accel.h FloatBall): each holds
// the double volume it was made from, is at most a float step or two larger, and maps what float
// cannot hold (beyond its range, NaN) to the volume around everything.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "accel/culling.h"
#include "accel/traversal.h"

namespace rt {
namespace {

constexpr float kFloatMax = std::numeric_limits<float>::max();
constexpr float kFloatInf = std::numeric_limits<float>::infinity();

// Doubles spread over float's range and beyond its precision: sign, exponent and digits random.
double random_value(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> digits(1.0, 2.0), exponent(-40.0, 38.0);
    const double v = digits(rng) * std::pow(10.0, exponent(rng));
    return (rng() & 1) ? -v : v;
}

TEST(FloatCulling, RoundingIsOutwardAndTight) {
    std::mt19937_64 rng(1);
    for (int i = 0; i < 100000; ++i) {
        const double v = random_value(rng);
        const float down = round_down(v), up = round_up(v);
        ASSERT_LE(double(down), v) << v;
        ASSERT_GE(double(up), v) << v;
        // No float lies between them and v: the next one up from `down` is above v.
        ASSERT_GT(double(std::nextafter(down, kFloatInf)), v) << v;
        ASSERT_LT(double(std::nextafter(up, -kFloatInf)), v) << v;
    }
    EXPECT_EQ(round_down(0.5), 0.5f);  // floats stay as they are
    EXPECT_EQ(round_up(-3.25), -3.25f);
    EXPECT_EQ(round_down(1e-300), 0.0f);
    EXPECT_GT(round_up(1e-300), 0.0f);  // the smallest denormal
    EXPECT_EQ(round_down(1e300), kFloatMax);
    EXPECT_EQ(round_up(1e300), kFloatInf);
    EXPECT_EQ(round_down(-1e300), -kFloatInf);
    EXPECT_EQ(round_down(std::nan("")), -kFloatInf);
    EXPECT_EQ(round_up(std::nan("")), kFloatInf);
}

TEST(FloatCulling, BoxesHoldTheirDoubleBoxAndGrowAlike) {
    std::mt19937_64 rng(2);
    for (int i = 0; i < 20000; ++i) {
        Aabb a, b;
        for (Aabb* box : {&a, &b}) {
            box->grow(Vec3(random_value(rng), random_value(rng), random_value(rng)));
            box->grow(Vec3(random_value(rng), random_value(rng), random_value(rng)));
        }
        const Aabb fa = FloatBox(a).aabb();
        ASSERT_TRUE(glm::all(glm::lessThanEqual(fa.lo, a.lo)) && glm::all(glm::lessThanEqual(a.hi, fa.hi)));
        // refit.cpp relies on this: the box around two rounded boxes is the rounded box around both.
        Aabb both = a, rounded = fa;
        both.grow(b);
        rounded.grow(FloatBox(b).aabb());
        ASSERT_EQ(FloatBox(both), FloatBox(rounded));
    }
    EXPECT_EQ(FloatBox(Aabb{}), FloatBox());  // the empty box stays empty
    EXPECT_TRUE(FloatBox().aabb().empty());
}

// The farthest point of the double ball from the float centre, in long double (x86: 64-bit digits).
long double reach(const BoundingSphere& b, const FloatBall& f) {
    const long double dx = (long double)b.center.x - f.x, dy = (long double)b.center.y - f.y,
                      dz = (long double)b.center.z - f.z;
    return std::sqrt(dx * dx + dy * dy + dz * dz) + (long double)b.radius;
}

TEST(FloatCulling, BallsHoldTheirDoubleBall) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 100000; ++i) {
        // Centres up to the scene format's 1e7 with radii from 1e-9 to 1e7, and beyond.
        const double scale = std::pow(10.0, 16.0 * unit(rng) - 8.0);
        const BoundingSphere b{Vec3(random_value(rng), random_value(rng), random_value(rng)) * 1e-30 * scale,
                               std::pow(10.0, 16.0 * unit(rng) - 9.0)};
        const FloatBall f(b);
        ASSERT_GE((long double)f.radius, reach(b, f)) << i;
        // Loose by at most a few float steps of the radius and the centre's shift.
        const double shift =
            std::abs(b.center.x - f.x) + std::abs(b.center.y - f.y) + std::abs(b.center.z - f.z);
        ASSERT_LE(double(f.radius), (b.radius + shift) * (1.0 + 4.0 * 0x1p-24)) << i;
        // Its box holds the double ball's box.
        const Aabb box = f.box();
        ASSERT_TRUE(glm::all(glm::lessThanEqual(box.lo, b.center - b.radius)) &&
                    glm::all(glm::lessThanEqual(b.center + b.radius, box.hi)));
    }
}

TEST(FloatCulling, BallsBeyondFloatsRangeHoldEverything) {
    for (const BoundingSphere& b :
         {BoundingSphere{Vec3(1e39, 0, 0), 1.0}, BoundingSphere{Vec3(0, -1e300, 5), 2.0},
          BoundingSphere{Vec3(0, std::nan(""), 0), 1.0}}) {
        const FloatBall f(b);
        EXPECT_EQ(f.radius, kFloatInf);
        EXPECT_EQ(Vec3(f.x, f.y, f.z), Vec3(0.0));
        const Aabb box = f.box();
        EXPECT_EQ(box.lo, Vec3(-kInfinity));
        EXPECT_EQ(box.hi, Vec3(kInfinity));
    }
    EXPECT_EQ(FloatBall(BoundingSphere{Vec3(1, 2, 3), 1e39}).radius, kFloatInf);
    EXPECT_EQ(FloatBall(BoundingSphere{Vec3(1, 2, 3), std::nan("")}).radius, kFloatInf);
    // A ball around everything reaches into every cone and hull.
    RayCone cone;
    cone.apex = Vec3(5, 5, 5);
    EXPECT_TRUE(reaches_into(cone, FloatBall(BoundingSphere{Vec3(1e39), 1.0}).ball()));
    const HullTest hull(BallHull{{Vec3(0.0), 1.0}, {Vec3(10, 0, 0), 2.0}});
    EXPECT_TRUE(hull.reaches(FloatBall(BoundingSphere{Vec3(-1e39), 1.0}).ball()));
}

}  // namespace
}  // namespace rt
