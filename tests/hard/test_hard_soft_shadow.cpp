// Soft-shadow accuracy: a disc light of radius 1 at height 8 over a white plane,
// a sphere on the axis at height 4. The visible fraction of the disc (facing the point, uniform by
// area) at the point under the centre is integrated numerically here, checked against the issue's
// values, and the renderer's lit/unoccluded ratio at 1024 samples must match it within 0.01.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hard_support.h"
#include "lighting/shadow_calc.h"

namespace rt {
namespace {

constexpr double kLightHeight = 8.0, kSphereHeight = 4.0, kDiscRadius = 1.0;

// Whether the segment from (0,h,0) to the disc point at radius rho meets the sphere of radius r
// at (0,4,0): the closest point of the segment to the centre lies within r.
bool blocked(double h, double rho, double r) {
    const Vec3 o(0, h, 0), q(rho, kLightHeight, 0), c(0, kSphereHeight, 0);
    const Vec3 d = q - o;
    const double t = std::clamp(glm::dot(c - o, d) / glm::dot(d, d), 0.0, 1.0);
    const Vec3 p = o + d * t;
    return glm::dot(p - c, p - c) < r * r;
}

// Visible fraction of the disc seen from height h: a midpoint rule over the radius (the shadow
// is symmetric about the axis), area element 2 rho d rho.
double visible_fraction(double h, double diameter) {
    constexpr int kSteps = 2'000'000;
    double hidden = 0.0;
    for (int i = 0; i < kSteps; ++i) {
        const double rho = (i + 0.5) / kSteps * kDiscRadius;
        if (blocked(h, rho, diameter / 2)) hidden += 2.0 * rho / kSteps;
    }
    return 1.0 - hidden;
}

struct Case {
    double diameter;
    double expected;  // the issue's value
};
const Case kCases[] = {{0.2, 0.959975}, {0.5, 0.749020}, {0.7, 0.506219}, {0.9, 0.179617}, {1.2, 0.0}};

Scene disc_scene(double diameter) {
    std::string text =
        "A 0 255,255,255\nC 0,2,0 0,-1,0 60\nL 0,8,0 0.6 255,255,255\npl 0,0,0 0,1,0 255,255,255\n";
    if (diameter > 0) text += "sp 0,4,0 " + std::to_string(diameter) + " 255,255,255\n";
    return hard::parse(text);
}

TEST(HardSoftShadow, NumericIntegrationGivesTheIssuesValues) {
    for (const Case& c : kCases) {
        EXPECT_NEAR(visible_fraction(0.0, c.diameter), c.expected, 2e-6) << c.diameter;
        // Closed form for the record: the silhouette cone meets the disc plane in radius 8 tan(asin(r/4)).
        const double s = kLightHeight * std::tan(std::asin(c.diameter / 2 / kSphereHeight));
        EXPECT_NEAR(std::max(0.0, 1.0 - s * s), c.expected, 1e-6) << c.diameter;
    }
}

TEST(HardSoftShadow, RenderedRatioMatchesAt1024Samples) {
    RenderSettings s;
    s.width = s.height = 1;  // the pixel centre looks straight down at the point under the light
    s.samples = 1024;
    s.radius = kDiscRadius;
    const int open = hard::render(disc_scene(0), s).pixel(0, 0)[0];
    ASSERT_GT(open, 200);  // unoccluded: 0.6 * (n.l + specular 0.5) = 0.9
    for (const Case& c : kCases) {
        const int lit = hard::render(disc_scene(c.diameter), s).pixel(0, 0)[0];
        EXPECT_NEAR(double(lit) / open, c.expected, 0.01) << c.diameter;
    }
}

TEST(HardSoftShadow, ErrorFallsWithTheSampleCount) {
    // The shadow factor itself (no 8-bit rounding), from the biased origin the renderer uses.
    const Vec3 origin = shadow_ray_origin(Vec3(0), Vec3(0, 1, 0), calculate_shadow_bias(0.001, 1.0));
    std::vector<double> mean_error;
    const std::vector<int> counts = {16, 64, 256, 1024, 4096};
    for (int n : counts) {
        double sum = 0.0;
        for (const Case& c : kCases) {
            const auto scene = hard::lit(disc_scene(c.diameter));
            const ShadowConfig config = make_shadow_config(kDefaultSampler, n, 1, kDiscRadius, 0.001);
            std::uint64_t rays = 0;
            const double visible = 1.0 - calculate_shadow_factor(scene->accel, origin, 0.0,
                                                                 Vec3(0, kLightHeight, 0), config, rays);
            sum += std::abs(visible - visible_fraction(origin.y, c.diameter));
        }
        mean_error.push_back(sum / std::size(kCases));
        std::printf("[ info ] %s, %5d samples: mean |error| %.6f\n",
                    std::string(sampler_name(kDefaultSampler)).c_str(), n, mean_error.back());
    }
    // Least-squares slope of log(error) against log(samples).
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double k = double(counts.size());
    for (std::size_t i = 0; i < counts.size(); ++i) {
        const double x = std::log(double(counts[i])), y = std::log(std::max(mean_error[i], 1e-12));
        sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double slope = (k * sxy - sx * sy) / (k * sxx - sx * sx);
    std::printf("[ info ] error ~ samples^%.2f\n", slope);
    EXPECT_LT(mean_error[3], 0.01);                        // 1024 samples: the issue's bound
    EXPECT_LT(mean_error.back(), mean_error.front() / 8);  // 256x the samples, well over 8x less error
    EXPECT_LT(slope, -0.5);                                // faster than independent random samples
}

}  // namespace
}  // namespace rt
