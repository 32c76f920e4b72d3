// Adaptive penumbra sampling (lighting/adaptive_shadow.h): what a settled point costs, what a
// penumbra gets, the rim that catches an edge the first samples miss, and the error of whole
// images against a dense reference. Its images equal the plain reference renderer's and the
// progressive renderer's bit for bit (test_reference.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lighting/adaptive_shadow.h"
#include "lighting/shadow_query.h"
#include "render/settings.h"
#include "test_support.h"

namespace rt {
namespace {

// A scene of the given shapes under one light at (0, 10, 0); the light's disc faces the origin.
struct OneLight {
    PreparedScene lit;
    ShadowConfig config;
    Vec3 light{0, 10, 0};
    double levels = 255.0;  // the light's shadow spans the whole 8-bit range

    explicit OneLight(const Scene& shapes, int samples = 16, double radius = 1.0) {
        ParsedScene parsed;
        parsed.scene = shapes;
        parsed.scene.lights = {Light{light, 1.0, {255, 255, 255}}};
        lit = prepare_scene(parsed, "test.rt");
        config = make_shadow_config(kDefaultSampler, samples, 1, radius, 0.001, true);
    }
    // The first samples seen from `origin`, then settle_shadow; `rays` gets what settle_shadow adds.
    ShadowCount settle(const Vec3& origin, std::uint64_t& rays, int* first_blocked = nullptr) const {
        Occluders found;
        gather_occluders(lit.accel, origin, light, config, found);
        EXPECT_FALSE(found.empty());
        const int n = config.samples_per_light();
        const int blocked =
            ShadowQuery(lit.accel, config, light, 0, n).count_blocked_among(origin, 0.0, 7, found);
        if (first_blocked) *first_blocked = blocked;
        return settle_shadow(lit.accel, config, light, origin, 0.0, 7, found, blocked, n, levels, rays);
    }
    // The blocked fraction of the disc, with 16384 Hammersley samples ray by ray.
    double truth(const Vec3& origin) const {
        const ShadowConfig dense = make_shadow_config(Sampler::hammersley, 16384, 1, config.radius, 0.001);
        return double(test::blocked_ray_by_ray(lit.accel, origin, light, dense, 16384)) / 16384.0;
    }
};

Scene with_sphere(const Vec3& center, double diameter) {
    Scene s;
    s.spheres.push_back(Sphere{center, diameter, {200, 200, 200}, {}});
    return s;
}

TEST(AdaptiveShadow, HiddenDiscCostsNoMoreRays) {
    // A sphere of radius 2 at half the way hides the whole disc (radius 1) from the origin.
    const OneLight scene(with_sphere(Vec3(0, 5, 0), 4.0));
    std::uint64_t rays = 0;
    const ShadowCount c = scene.settle(Vec3(0, 0, 0), rays);
    EXPECT_EQ(c.blocked, 16);
    EXPECT_EQ(c.samples, 16);
    EXPECT_EQ(rays, 0u);
    // The same from a cylinder's and a cone's inner ball.
    Scene cylinder;
    cylinder.cylinders.push_back(Cylinder{Vec3(0, 5, 0), Vec3(0, 1, 0), 6.0, 2.0, {200, 200, 200}, {}});
    EXPECT_EQ(OneLight(cylinder).settle(Vec3(0, 0, 0), rays).blocked, 16);
    Scene cone;
    cone.cones.push_back(Cone{Vec3(0, 5, 0), Vec3(0, 1, 0), 8.0, 3.0, {200, 200, 200}, {}});
    EXPECT_EQ(OneLight(cone).settle(Vec3(0, 0, 0), rays).blocked, 16);
    EXPECT_EQ(rays, 0u);
}

TEST(AdaptiveShadow, PenumbraIsCountedWithThePenumbraSet) {
    // The sphere's edge passes near the disc's centre: part of the disc is hidden.
    const OneLight scene(with_sphere(Vec3(1.0, 5, 0), 1.6));
    const Vec3 origin(0, 0, 0);
    std::uint64_t rays = 0;
    int first = 0;
    const ShadowCount c = scene.settle(origin, rays, &first);
    ASSERT_GT(first, 0);
    ASSERT_LT(first, 16);
    EXPECT_EQ(c.samples, penumbra_samples(255.0, 16));
    EXPECT_EQ(rays, std::uint64_t(penumbra_samples(255.0, 16)));
    const double truth = scene.truth(origin);
    EXPECT_GT(truth, 0.2);
    EXPECT_LT(truth, 0.8);
    EXPECT_NEAR(c.factor(), truth, 0.01);  // 16 samples alone are off by up to 1/16 and more
}

TEST(AdaptiveShadow, RimCatchesAnEdgeTheFirstSamplesMiss) {
    // The plane x = 0.95 hides the disc's sliver beyond it (0.67% of its area): the first 4
    // samples lie within 0.935 of the centre and all miss it, a rim sample falls in it.
    Scene s;
    s.planes.push_back(Plane{Vec3(0.95, 0, 0), Vec3(1, 0, 0), {200, 200, 200}, {}});
    const OneLight scene(s, 4);
    const Vec3 origin(0, 0, 0);
    std::uint64_t rays = 0;
    int first = -1;
    const ShadowCount c = scene.settle(origin, rays, &first);
    EXPECT_EQ(first, 0);
    EXPECT_EQ(c.samples, penumbra_samples(255.0, 4));
    EXPECT_EQ(rays, std::uint64_t(kRimSamples + penumbra_samples(255.0, 4)));
    const double sliver = (std::acos(0.95) - 0.95 * std::sqrt(1 - 0.95 * 0.95)) / std::numbers::pi;
    EXPECT_NEAR(scene.truth(origin), sliver, 0.001);
    EXPECT_GT(c.blocked, 0);
    EXPECT_NEAR(c.factor(), sliver, 1.5 / double(c.samples));  // a sliver is hard even for 256 samples
}

TEST(AdaptiveShadow, TheSettingIsAFlag) {
    RenderSettings s;
    Scene scene;
    EXPECT_FALSE(s.adaptive);
    EXPECT_EQ(set_parameter(s, scene, "adaptive", "on"), "");
    EXPECT_TRUE(s.adaptive);
    EXPECT_EQ(parameter_text(s, param::adaptive), "on");
    EXPECT_EQ(set_parameter(s, scene, "adaptive=off"), "");
    EXPECT_FALSE(s.adaptive);
    EXPECT_EQ(set_parameter(s, scene, "adaptive", "maybe"), "adaptive: expected on or off, found 'maybe'");
}

TEST(AdaptiveShadow, PenumbraSetFollowsTheLevelsAtStake) {
    // M = (levels * 0.15 / 0.25)^(4/3) rounded up to a size of kPenumbraSizes, and >= 4n.
    EXPECT_EQ(penumbra_samples(0.0, 1), 8);
    EXPECT_EQ(penumbra_samples(0.0, 3), 16);      // 4 per first sample
    EXPECT_EQ(penumbra_samples(35.0, 1), 64);     // needs 59
    EXPECT_EQ(penumbra_samples(80.0, 1), 192);    // needs 174
    EXPECT_EQ(penumbra_samples(150.0, 1), 512);   // needs 403
    EXPECT_EQ(penumbra_samples(255.0, 1), 1024);  // needs 818
    EXPECT_EQ(penumbra_samples(40.0, 64), 256);
    EXPECT_EQ(penumbra_samples(1e9, 1), kMaxPenumbraSamples);
    const ShadowConfig config = make_shadow_config(kDefaultSampler, 16, 1, 1.0, 0.001, true);
    for (int m : kPenumbraSizes) EXPECT_EQ(config.penumbra_set(m).offsets.size(), std::size_t(m));
}

// The spheres of a seed scene on their plane, 160 x 100.
RenderSettings sized(int samples, bool adaptive, Sampler sampler = kDefaultSampler) {
    RenderSettings s;
    s.width = 160;
    s.height = 100;
    s.samples = samples;
    s.sampler = sampler;
    s.adaptive = adaptive;
    s.radius = 1.5;
    s.threads = 2;
    return s;
}

// RMSE in 8-bit levels over the pixels where `mask` differs from `truth`.
double rmse_where_differs(const Image& a, const Image& truth, const Image& mask) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < truth.rgb.size(); i += 3) {
        if (std::equal(&mask.rgb[i], &mask.rgb[i] + 3, &truth.rgb[i])) continue;
        ++n;
        for (int k = 0; k < 3; ++k) sum += std::pow(double(a.rgb[i + k]) - double(truth.rgb[i + k]), 2);
    }
    return n ? std::sqrt(sum / (3.0 * n)) : 0.0;
}

TEST(AdaptiveRender, PenumbraErrorFallsFivefoldAndSettledPixelsCostNothing) {
    const test::LoadedScene scene = test::load_scene(test::seed_dir() / "perf/perf_spheres_20.rt");
    RenderStats plain_stats, adaptive_stats;
    const Image plain = render_image(*scene.lit, scene.camera, sized(16, false), &plain_stats);
    const Image adaptive = render_image(*scene.lit, scene.camera, sized(16, true), &adaptive_stats);
    const Image truth = render_image(*scene.lit, scene.camera, sized(4096, false, Sampler::hammersley));
    // The penumbra: where 16 samples miss the truth.
    const double plain_error = rmse_where_differs(plain, truth, plain);
    const double adaptive_error = rmse_where_differs(adaptive, truth, plain);
    EXPECT_GT(plain_error, 2.0);
    EXPECT_LT(adaptive_error, 0.6);
    EXPECT_LT(adaptive_error * 5.0, plain_error);
    // Its extra rays go to the few pixels near an occluder: well under the 512 per pixel it gives a penumbra.
    EXPECT_GT(adaptive_stats.rays.shadow, plain_stats.rays.shadow);
    EXPECT_LT(adaptive_stats.rays.shadow, 4 * plain_stats.rays.shadow);

    // A sphere alone seen from its light's side: its own sphere is each lit point's occluder, and
    // its cone misses the disc (the disc stands above every visible point's horizon), so no pixel
    // costs a ray more.
    Scene alone = with_sphere(Vec3(0, 0, 5), 2.0);
    alone.camera = {Vec3(0, 8, 5), Vec3(0, -1, 0), 60.0};
    alone.lights.push_back(Light{Vec3(0, 10, 5), 0.8, {255, 255, 255}});
    ParsedScene parsed;
    parsed.scene = alone;
    const PreparedScene lit = prepare_scene(parsed, "test.rt");
    RenderSettings small_light = sized(16, false);
    small_light.radius = 0.3;
    render_image(lit, alone.camera, small_light, &plain_stats);
    small_light.adaptive = true;
    render_image(lit, alone.camera, small_light, &adaptive_stats);
    EXPECT_GT(plain_stats.rays.shadow, 0u);
    EXPECT_EQ(adaptive_stats.rays.shadow, plain_stats.rays.shadow);
}

}  // namespace
}  // namespace rt
