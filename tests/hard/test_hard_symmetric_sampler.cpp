// Soft-shadow truths for the samplers: a plane cutting the light's disc
// through its centre hides exactly half of it, and spheres off the axis and far off it hide a
// fraction integrated numerically here. The point-symmetric sampler counts the first exactly at
// every even sample count; every disc sampler is within 0.01 of each truth at 1024 samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "hard_support.h"
#include "lighting/shadow_calc.h"

namespace rt {
namespace {

constexpr Sampler kDiscSamplers[] = {Sampler::fibonacci, Sampler::rotated, Sampler::hammersley,
                                     Sampler::symmetric};

TEST(SymmetricSampler, EveryOffsetIsPairedWithItsNegation) {
    for (int n : {1, 2, 3, 5, 8, 16, 17, 33, 64, 1024, 1025}) {
        const std::vector<glm::dvec2> o = make_disc_offsets(Sampler::symmetric, n);
        ASSERT_EQ(o.size(), std::size_t(n));
        const int centre = n % 2;
        if (centre) {
            EXPECT_EQ(o[0], glm::dvec2(0.0)) << n;
        }
        for (int i = centre; i < n; i += 2) {
            EXPECT_EQ(o[std::size_t(i + 1)], -o[std::size_t(i)]) << n << " " << i;
            EXPECT_GT(glm::length(o[std::size_t(i)]), 0.0) << n << " " << i;
        }
        for (const glm::dvec2& p : o) EXPECT_LE(glm::length(p), 1.0) << n;
    }
}

const Vec3 kLight(0, 8, 0);
constexpr double kRadius = 1.0;

// The fraction of `config`'s samples blocked from `origin` (no surface there: no gap), over a few
// pixels' turns.
double blocked_fraction(const Scene& scene, const Vec3& origin, const ShadowConfig& config,
                        std::uint32_t pixel) {
    const auto lit = hard::lit(scene);
    std::uint64_t rays = 0;
    return calculate_shadow_factor(lit->accel, origin, 0.0, kLight, config, rays, pixel);
}

// A plane through the light's centre, tilted so that it cuts the disc (which faces the origin)
// along a line through the centre: half the disc lies beyond it, for any origin off the plane.
Scene plane_through_the_light() {
    Scene s = hard::parse("A 0 255,255,255\nC 0,-5,0 0,1,0 60\nL 0,8,0 1 255,255,255\n");
    s.planes.push_back(Plane{kLight, glm::normalize(Vec3(1, 0.5, 0.2)), {}, {}});
    return s;
}

TEST(SymmetricSampler, PlaneThroughTheDiscCentreHidesExactlyHalf) {
    const Scene scene = plane_through_the_light();
    for (const Vec3& origin : {Vec3(0), Vec3(5, 0, 2), Vec3(-7, 1, -3)}) {
        for (int n : {2, 4, 16, 64, 256, 1024}) {
            const ShadowConfig c = make_shadow_config(Sampler::symmetric, n, 1, kRadius, 0.001);
            for (std::uint32_t pixel : {0u, 1u, 77u, 123456u})
                EXPECT_EQ(blocked_fraction(scene, origin, c, pixel), 0.5) << n << " samples, pixel " << pixel;
        }
        for (Sampler sampler : kDiscSamplers) {
            const ShadowConfig c = make_shadow_config(sampler, 1024, 1, kRadius, 0.001);
            EXPECT_NEAR(blocked_fraction(scene, origin, c, 7), 0.5, 0.01) << sampler_name(sampler);
        }
    }
}

// Whether the segment from o to q meets the sphere (centre c, radius r).
bool segment_meets(const Vec3& o, const Vec3& q, const Vec3& c, double r) {
    const Vec3 d = q - o;
    const double t = std::clamp(glm::dot(c - o, d) / glm::dot(d, d), 0.0, 1.0);
    const Vec3 p = o + d * t;
    return glm::dot(p - c, p - c) < r * r;
}

// The hidden fraction of the disc facing `origin`, by the midpoint rule on a 1500 x 1500 grid.
double hidden_fraction(const Vec3& origin, const Vec3& centre, double r) {
    const Vec3 w = glm::normalize(kLight - origin);
    const Vec3 t = glm::normalize(glm::cross(w, std::abs(w.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    const Vec3 b = glm::cross(w, t);
    constexpr int kSteps = 1500;
    long inside = 0, hidden = 0;
    for (int i = 0; i < kSteps; ++i)
        for (int j = 0; j < kSteps; ++j) {
            const double u = (i + 0.5) / kSteps * 2 - 1, v = (j + 0.5) / kSteps * 2 - 1;
            if (u * u + v * v > 1) continue;
            ++inside;
            hidden += segment_meets(origin, kLight + (t * u + b * v) * kRadius, centre, r);
        }
    return double(hidden) / double(inside);
}

TEST(SymmetricSampler, OffAxisSpheresWithin001OfTheTruthAt1024Samples) {
    struct Case {
        const char* name;
        Vec3 origin, centre;
        double r;
    };
    const Case cases[] = {
        // Under the light, a sphere whose shadow covers the disc's rim on one side.
        {"off axis", Vec3(0), Vec3(0.4, 4, 0.2), 0.35},
        // Far to the side of the light, a small sphere beside the line to the light's centre.
        {"far off axis", Vec3(6, 0, 0), Vec3(3.6, 3.2, 0.12), 0.2},
    };
    for (const Case& c : cases) {
        const double truth = hidden_fraction(c.origin, c.centre, c.r);
        EXPECT_GT(truth, 0.1) << c.name;  // a partial shadow
        EXPECT_LT(truth, 0.9) << c.name;
        Scene scene = hard::parse("A 0 255,255,255\nC 0,-5,0 0,1,0 60\nL 0,8,0 1 255,255,255\n");
        scene.spheres.push_back(Sphere{c.centre, 2 * c.r, {}, {}});
        for (Sampler sampler : kDiscSamplers) {
            const ShadowConfig config = make_shadow_config(sampler, 1024, 1, kRadius, 0.001);
            EXPECT_NEAR(blocked_fraction(scene, c.origin, config, 3), truth, 0.01)
                << c.name << ", " << sampler_name(sampler) << ", truth " << truth;
        }
    }
}

}  // namespace
}  // namespace rt
