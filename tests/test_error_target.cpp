// Refinement to an error target (lighting/shadow_error_estimate.h): the strata estimate against the
// true error of counted discs, the rules that choose a set and end a pixel, and whole renders:
// one-shot, progressive on any thread count and the plain reference renderer give the same image
// bit for bit, every pixel ends under the target, and the image is closer to a dense truth.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "isa_levels.h"
#include "lighting/shadow_error_estimate.h"
#include "lighting/shadow_query.h"
#include "render/kernel_dispatch.h"
#include "render/progressive.h"
#include "render/reference.h"
#include "test_support.h"

namespace rt {
namespace {

using namespace std::chrono_literals;

TEST(ErrorEstimate, StrataThatAgreeGiveTheFloor) {
    // Four strata of four samples, each half blocked: no spread, so the floor for 16 samples.
    EXPECT_DOUBLE_EQ(fraction_error({2, 2, 2, 2}, 16), kPenumbraErrorScale * std::pow(16.0, -0.75));
    EXPECT_DOUBLE_EQ(fraction_error({0, 0, 0, 0}, 1024), kPenumbraErrorScale * std::pow(1024.0, -0.75));
}

TEST(ErrorEstimate, StrataSpreadScalesTheError) {
    // Strata 0 and 2 lit, 1 and 3 blocked: fractions 0, 1, 0, 1 about a mean of 0.5, a spread of
    // 1, a standard error of the mean sqrt(1 / (4 * 3)).
    EXPECT_DOUBLE_EQ(fraction_error({0, 4, 0, 4}, 16), kStrataErrorScale * std::sqrt(1.0 / 12.0));
    // Unequal strata: 10 samples make strata of 3, 3, 2 and 2.
    const double mean = 5.0 / 10.0;
    const double f[4] = {3.0 / 3.0, 0.0, 2.0 / 2.0, 0.0};
    double spread = 0.0;
    for (double x : f) spread += (x - mean) * (x - mean);
    EXPECT_DOUBLE_EQ(fraction_error({3, 0, 2, 0}, 10), kStrataErrorScale * std::sqrt(spread / 12.0));
}

TEST(ErrorEstimate, TheTargetLeavesRoomForRounding) {
    EXPECT_DOUBLE_EQ(sampling_target(0.5), std::sqrt(0.25 - 1.0 / 12.0));  // 0.41
    EXPECT_DOUBLE_EQ(sampling_target(0.3), 0.3 / std::sqrt(2.0));          // within rounding's 0.29
    EXPECT_DOUBLE_EQ(sampling_target(2.0), std::sqrt(4.0 - 1.0 / 12.0));
}

TEST(ErrorEstimate, RefineSizeFollowsTheStratifiedRate) {
    // An error of 4 levels after 16 samples: (16 / M)^3/4 <= 1/8 wants M >= 256.
    EXPECT_EQ(refine_size(16, 4.0, 0.5), 256);
    EXPECT_EQ(refine_size(16, 4.01, 0.5), 384);
    // Just over the share: the next size up.
    EXPECT_EQ(refine_size(64, 0.51, 0.5), 96);
    // A penumbra the rim found (no estimate yet): the floor's error for one sample.
    const double levels = 255.0;
    const int m = refine_size(0, kPenumbraErrorScale * levels, 0.35);
    EXPECT_LE(kPenumbraErrorScale * levels * std::pow(double(m), -0.75), 0.35);
    EXPECT_GT(kPenumbraErrorScale * levels * std::pow(double(m) / 1.5, -0.75), 0.35);
    // Never beyond the cap.
    EXPECT_EQ(refine_size(1024, 1000.0, 0.1), kMaxRefineSamples);
    EXPECT_EQ(refine_size(3072, 1000.0, 0.1), kMaxRefineSamples);
}

ShadowRecord counted(int blocked, int samples, std::uint16_t s0, std::uint16_t s1, std::uint16_t s2,
                     std::uint16_t s3) {
    ShadowRecord r;
    r.state = ShadowRecord::counted;
    r.blocked = std::uint16_t(blocked);
    r.samples = std::uint16_t(samples);
    r.strata[0] = s0, r.strata[1] = s1, r.strata[2] = s2, r.strata[3] = s3;
    return r;
}

TEST(ErrorEstimate, APixelIsDoneUnderTheTargetOrAtTheCap) {
    ShadowRecord settled;  // exact
    const ShadowRecord noisy = counted(8, 16, 0, 4, 0, 4);
    const double levels[2] = {200.0, 200.0};
    const ShadowRecord both[2] = {settled, noisy};
    EXPECT_DOUBLE_EQ(pixel_error(both, levels), record_error(noisy, 200.0));
    EXPECT_FALSE(pixel_done(both, levels, 0.5));
    EXPECT_TRUE(pixel_done(both, levels, 30.0));
    // First samples that agree are unknown until settled.
    ShadowRecord first;
    first.state = ShadowRecord::first;
    first.samples = 16;
    EXPECT_TRUE(std::isinf(record_error(first, 1.0)));
    // At the cap nothing can refine it: done whatever its error.
    const ShadowRecord capped[1] = {counted(2048, 4096, 0, 1024, 0, 1024)};
    EXPECT_GT(pixel_error(capped, levels), 0.5);
    EXPECT_TRUE(pixel_done(capped, levels, 0.5));
}

// A disc light of radius 1 at (0, 10, 0) above a big sphere whose edge crosses the disc as seen
// from points along the x axis: the estimated and the true error of counts of the first samples
// at those points, over a band of penumbra.
TEST(ErrorEstimate, EstimateFollowsTheTrueErrorAcrossAPenumbra) {
    Scene shapes;
    shapes.spheres.push_back(Sphere{Vec3(-40.0, 5.0, 0.0), 80.0, {200, 200, 200}, {}});
    shapes.lights = {Light{Vec3(0, 10, 0), 1.0, {255, 255, 255}}};
    ParsedScene parsed;
    parsed.scene = shapes;
    const PreparedScene lit = prepare_scene(parsed, "test.rt");
    const Vec3 light(0, 10, 0);
    const ShadowConfig dense = make_shadow_config(Sampler::hammersley, 16384, 1, 1.0, 0.001);
    for (int samples : {16, 64, 256}) {
        const ShadowConfig config = make_shadow_config(kDefaultSampler, samples, 1, 1.0, 0.001, false, 0.5);
        double true_sq = 0.0, estimated_sq = 0.0;
        int points = 0;
        for (int k = 0; k < 400; ++k) {
            // Points under the sphere's rim, where its edge crosses the disc (x from 0 to 1).
            const Vec3 origin(0.0025 * k, 0.0, 0.003 * (k % 7));
            Occluders found;
            gather_occluders(lit.accel, origin, light, config, found);
            const double truth =
                ShadowQuery(lit.accel, dense, light, 0, 16384).count_blocked_among(origin, 0.0, 0, found) /
                16384.0;
            if (!(truth > 0.0 && truth < 1.0)) continue;
            ShadowRecord r;
            r.state = ShadowRecord::first;
            r.samples = std::uint16_t(samples);
            const std::uint32_t pixel = std::uint32_t(1000 + 37 * k);  // a turn of its own
            r.blocked = std::uint16_t(ShadowQuery(lit.accel, config, light, 0, samples)
                                          .count_blocked_strata(origin, 0.0, pixel, found, r.strata));
            if (r.agrees()) continue;  // first samples that agree have no estimate (the rim settles them)
            true_sq += (r.fraction() - truth) * (r.fraction() - truth);
            const double e = record_error(r, 1.0);
            estimated_sq += e * e;
            ++points;
        }
        ASSERT_GT(points, 100) << samples;
        const double ratio = std::sqrt(estimated_sq / true_sq);
        EXPECT_GT(ratio, 1.0 / 1.5) << samples << " samples";
        EXPECT_LT(ratio, 1.5) << samples << " samples";
    }
}

RenderSettings sized(int width, int height, int samples, double target, bool adaptive = false) {
    RenderSettings s;
    s.width = width;
    s.height = height;
    s.samples = samples;
    s.error_target = target;
    s.adaptive = adaptive;
    s.threads = 2;
    return s;
}

Image converge(ProgressiveRenderer& r, const test::LoadedScene& scene, const RenderSettings& s) {
    r.restart(scene.lit, scene.camera, s, RenderMode::progressive);
    EXPECT_TRUE(r.wait_until_converged(120s));
    return r.converged_image();
}

// Where refinement stops is a function of the scene and the settings: the progressive job's
// converged image is the one-shot image on one, two and three threads, and both report every pixel
// done and under the target.
TEST(ErrorTarget, ConvergedImageIsTheOneShotImageOnAnyThreadCount) {
    for (const char* name : {"perf/perf_all_objects.rt", "valid/valid_light_multispot.rt"}) {
        const test::LoadedScene scene = test::load_scene(test::seed_dir() / name);
        const RenderSettings s = sized(160, 100, 16, 0.5);
        RenderSettings one = s;
        one.threads = 1;
        const Image reference = render_image(*scene.lit, scene.camera, one);
        for (int threads : {1, 2, 3}) {
            RenderSettings t = s;
            t.threads = threads;
            EXPECT_EQ(compare_images(render_image(*scene.lit, scene.camera, t), reference).differing_pixels,
                      0)
                << name << " one-shot, threads " << threads;
            ProgressiveRenderer r(threads);
            EXPECT_EQ(compare_images(converge(r, scene, t), reference).differing_pixels, 0)
                << name << " progressive, threads " << threads;
            const RenderProgress p = r.progress();
            EXPECT_TRUE(p.converged);
            EXPECT_TRUE(p.errors_known);
            EXPECT_EQ(p.open_pixels, 0u) << name;
            EXPECT_EQ(p.above_target, 0u) << name;
            EXPECT_GT(p.uncertain_pixels, 0u) << name;
            EXPECT_LE(p.error_rms, 0.5) << name;
            EXPECT_GT(p.refine_steps, 0) << name;
            // The job ends with the first refinement pass that leaves no pixel open.
            EXPECT_LT(p.pass_count, int(plan_passes(16, RenderMode::progressive, kCoarseBlock, true).size()));
        }
        // Without a target the same scene ends with its samples, and reports no error figures.
        ProgressiveRenderer r(2);
        converge(r, scene, sized(160, 100, 16, 0.0));
        EXPECT_FALSE(r.progress().errors_known);
        EXPECT_EQ(r.progress().pass_count, 2);
    }
}

// Interactive jobs (coarse passes while the view moves) are never refined.
TEST(ErrorTarget, InteractiveJobsAreNotRefined) {
    const test::LoadedScene scene = test::load_scene(test::seed_dir() / "perf/perf_spheres_20.rt");
    ProgressiveRenderer r(2);
    r.restart(scene.lit, scene.camera, sized(160, 100, 16, 0.5), RenderMode::interactive);
    ASSERT_TRUE(r.wait_until_converged(60s));
    const RenderProgress p = r.progress();
    EXPECT_TRUE(p.interactive);
    EXPECT_EQ(p.pass_count, 3);
    EXPECT_FALSE(p.errors_known);
}

// The mean square error over the pixels where the 16-sample image and a dense truth differ (its
// penumbrae), in levels.
double rmse_where_differs(const Image& a, const Image& truth, const Image& mask_from) {
    double sum = 0.0;
    long n = 0;
    for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
        if (mask_from.rgb[i] == truth.rgb[i] && mask_from.rgb[i + 1] == truth.rgb[i + 1] &&
            mask_from.rgb[i + 2] == truth.rgb[i + 2])
            continue;
        ++n;
        for (int k = 0; k < 3; ++k) sum += std::pow(double(a.rgb[i + k]) - double(truth.rgb[i + k]), 2);
    }
    return n ? std::sqrt(sum / (3.0 * n)) : 0.0;
}

TEST(ErrorTarget, RefinedImageIsCloseToADenseTruth) {
    for (const char* name : {"perf/perf_spheres_20.rt", "valid/valid_bonus_combined.rt"}) {
        const test::LoadedScene scene = test::load_scene(test::seed_dir() / name);
        const Image plain = render_image(*scene.lit, scene.camera, sized(160, 100, 16, 0.0));
        const Image refined = render_image(*scene.lit, scene.camera, sized(160, 100, 16, 0.5));
        RenderSettings dense = sized(160, 100, 0, 0.0);
        dense.sampler = Sampler::hammersley;
        dense.samples = 4096 * int(scene.lit->lights.size());
        const Image truth = render_image(*scene.lit, scene.camera, dense);
        const double plain_error = rmse_where_differs(plain, truth, plain);
        const double refined_error = rmse_where_differs(refined, truth, plain);
        EXPECT_GT(plain_error, 2.0) << name;
        EXPECT_LT(refined_error, 0.6) << name;  // 8-bit rounding of both images is part of it
    }
}

class ErrorTargetVsReference : public ::testing::TestWithParam<std::filesystem::path> {};

// The fast renderer (one-shot and progressive, at every kernel level) and the plain reference
// renderer, which casts every ray against every shape and settles agreeing first samples by the
// rim alone, refine every pixel alike: no pixel differs. With a first pass of part of a packet, a
// whole one and three slices, with and without adaptive sampling, at two targets.
TEST_P(ErrorTargetVsReference, IdenticalImages) {
    const std::filesystem::path& file = GetParam();
    const test::LoadedScene scene = test::load_scene(file);
    const bool big = scene.lit->accel.bounded.size() > 100;  // the reference tests every shape per ray
    ProgressiveRenderer progressive(2);
    struct Case {
        int samples;
        bool adaptive;
        double target;
    };
    for (const Case c : {Case{5, false, 0.5}, Case{16, false, 0.5}, Case{33, false, 0.5}, Case{16, true, 0.5},
                         Case{33, true, 1.5}, Case{1, false, 2.0}}) {
        const RenderSettings s = sized(big ? 32 : 64, big ? 20 : 40, c.samples, c.target, c.adaptive);
        const std::string what = file.filename().string() + " samples " + std::to_string(c.samples) +
                                 (c.adaptive ? " adaptive" : "") + " target " + std::to_string(c.target);
        const Image reference = render_reference(*scene.lit, scene.camera, s);
        test::for_each_isa_level([&](const std::string& level) {
            EXPECT_EQ(compare_images(render_image(*scene.lit, scene.camera, s), reference).differing_pixels,
                      0)
                << what << level << " one-shot";
            EXPECT_EQ(compare_images(converge(progressive, scene, s), reference).differing_pixels, 0)
                << what << level << " progressive";
        });
    }
}

INSTANTIATE_TEST_SUITE_P(SeedScenes, ErrorTargetVsReference, ::testing::ValuesIn(test::valid_seed_scenes()),
                         test::scene_test_name);

}  // namespace
}  // namespace rt
