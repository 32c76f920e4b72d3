// The progressive renderer: pass plans, exact convergence, restarts from another thread, LUT
// lifetime, observability and an idle pool.
#include <gtest/gtest.h>
#include <time.h>

#include <cstring>
#include <random>
#include <thread>

#include "render/progressive.h"
#include "test_support.h"

namespace rt {
namespace {

using namespace std::chrono_literals;

std::shared_ptr<const PreparedScene> load(const std::filesystem::path& file, Camera& camera) {
    const ParsedScene parsed = parse_scene_file(file.string());
    camera = parsed.scene.camera;
    const auto cwd = std::filesystem::current_path();
    std::filesystem::current_path(test::seed_dir());  // the original's bump paths are relative to it
    auto scene = std::make_shared<const PreparedScene>(prepare_scene(parsed, file.string()));
    std::filesystem::current_path(cwd);
    return scene;
}

RenderSettings small(int samples, int threads = 2) {
    RenderSettings s;
    s.width = 96;
    s.height = 64;
    s.samples = samples;
    s.threads = threads;
    return s;
}

Image converge(ProgressiveRenderer& r, std::shared_ptr<const PreparedScene> scene, const Camera& camera,
               const RenderSettings& s, RenderMode mode = RenderMode::progressive) {
    r.restart(std::move(scene), camera, s, mode);
    EXPECT_TRUE(r.wait_until_converged(60s));
    return r.converged_image();
}

double process_cpu_ms() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

// A coarse pass, then one full shadow packet (up to 16 samples: the one-shot pass), then slices
// growing fourfold.
TEST(PassPlan, ProgressiveSlicesStartWithAPacketAndGrowFourfold) {
    EXPECT_EQ(plan_passes(16, RenderMode::progressive), (std::vector<Pass>{{8, 0, 1}, {1, 0, 16}}));
    EXPECT_EQ(plan_passes(1, RenderMode::progressive), (std::vector<Pass>{{8, 0, 1}, {1, 0, 1}}));
    EXPECT_EQ(plan_passes(6, RenderMode::progressive), (std::vector<Pass>{{8, 0, 1}, {1, 0, 6}}));
    EXPECT_EQ(plan_passes(33, RenderMode::progressive),
              (std::vector<Pass>{{8, 0, 1}, {1, 0, 16}, {1, 16, 33}}));
    EXPECT_EQ(plan_passes(256, RenderMode::progressive),
              (std::vector<Pass>{{8, 0, 1}, {1, 0, 16}, {1, 16, 64}, {1, 64, 256}}));
}

TEST(PassPlan, CoarseBlockOfZeroLeavesTheCoarsePassOut) {
    EXPECT_EQ(plan_passes(16, RenderMode::progressive, 0), (std::vector<Pass>{{1, 0, 16}}));
    EXPECT_EQ(plan_passes(33, RenderMode::progressive, 16),
              (std::vector<Pass>{{16, 0, 1}, {1, 0, 16}, {1, 16, 33}}));
    EXPECT_EQ(plan_passes(16, RenderMode::one_shot, 16), (std::vector<Pass>{{1, 0, 16}}));
}

// The coarse pass from what the last passes took: none before a full pass under 12 ms, blocks
// of 16 when those of 8 would take over 5% of the full pass, back to 8 below 2.5%.
TEST(PassPlan, CoarseBlockFollowsTheLastPasses) {
    EXPECT_EQ(choose_coarse_block({}), 8);               // nothing measured
    EXPECT_EQ(choose_coarse_block({-1.0, 0, 11.9}), 0);  // a fast full pass
    EXPECT_EQ(choose_coarse_block({1.0, 8, 11.9}), 0);
    EXPECT_EQ(choose_coarse_block({-1.0, 0, 12.0}), 8);  // slower again, no coarse pass measured
    EXPECT_EQ(choose_coarse_block({5.0, 8, 100.0}), 8);  // 5%
    EXPECT_EQ(choose_coarse_block({5.01, 8, 100.0}), 16);
    EXPECT_EQ(choose_coarse_block({0.625, 16, 100.0}), 8);  // 2.5 ms at 8 (4x the rays)
    EXPECT_EQ(choose_coarse_block({0.7, 16, 100.0}), 16);   // 2.8 ms at 8: stays
}

// Planned by time, a progressive job after a fast full pass has no coarse pass (after a slow one,
// one of 8 or 16), and the image is still the one-shot image. Which case a run sees depends on
// the machine's load (a 96x64 frame takes well under 12 ms unless the sanitizers and other tests
// slow it), so the test reads the time the plan was made from.
TEST(Progressive, FastFramesLeaveTheCoarsePassOut) {
    Camera camera;
    const auto scene = load(test::seed_dir() / "perf/perf_all_objects.rt", camera);
    ProgressiveRenderer r(2);
    r.plan_coarse_pass_by_time(true);
    const RenderSettings s = small(16);
    const Image first = converge(r, scene, camera, s);
    EXPECT_EQ(r.progress().pass_count, 2);  // nothing measured yet: coarse, then [0,16)
    const double full_ms = r.progress().last_pass_ms;
    const Image second = converge(r, scene, camera, s);
    const RenderProgress p = r.progress();
    if (full_ms < kNoCoarseBelowMs) {
        EXPECT_EQ(p.pass_count, 1) << full_ms << " ms";
        EXPECT_EQ(p.primary_rays, std::uint64_t(96 * 64));
    } else {
        EXPECT_EQ(p.pass_count, 2) << full_ms << " ms";
    }
    EXPECT_EQ(compare_images(first, second).max_diff, 0);
    EXPECT_EQ(compare_images(second, converge(r, scene, camera, s, RenderMode::one_shot)).max_diff, 0);
}

TEST(PassPlan, OneShotAndInteractive) {
    EXPECT_EQ(plan_passes(16, RenderMode::one_shot), (std::vector<Pass>{{1, 0, 16}}));
    for (const Pass& p : plan_passes(16, RenderMode::interactive))
        EXPECT_GT(p.block, 1);  // never full resolution
}

// The converged progressive image equals the one-shot render exactly, whatever the scene,
// sample count and thread count.
TEST(Progressive, ConvergedImageEqualsOneShot) {
    for (const char* name :
         {"perf/perf_all_objects.rt", "valid/valid_bonus_combined.rt", "valid/valid_light_multispot.rt",
          "valid/valid_intersect_inside.rt", "valid/stress_200_objects.rt"}) {
        Camera camera;
        const auto scene = load(test::seed_dir() / name, camera);
        for (int samples : {1, 5, 16, 33}) {
            for (int threads : {1, 2, 3}) {
                ProgressiveRenderer r(threads);
                const RenderSettings s = small(samples, threads);
                const Image progressive = converge(r, scene, camera, s);
                const Image one_shot = render_image(*scene, camera, s);
                EXPECT_EQ(compare_images(progressive, one_shot).differing_pixels, 0)
                    << name << " samples " << samples << " threads " << threads;
            }
        }
    }
}

TEST(Progressive, EveryPassIsReportedAndTheLastIsTheResult) {
    Camera camera;
    const auto scene = load(test::seed_dir() / "valid/valid_bonus_combined.rt", camera);
    ProgressiveRenderer r(2);
    std::vector<DisplayFrame> frames;
    r.set_pass_listener([&](const DisplayFrame& f) { frames.push_back(f); });
    const Image final_image = converge(r, scene, camera, small(64));  // two lights: coarse, [0,16), [16,32)
    ASSERT_EQ(frames.size(), 3u);
    for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i].passes_done, int(i) + 1);
    EXPECT_EQ(to_image(frames.back()), final_image);
    EXPECT_NE(to_image(frames.front()), final_image);  // the coarse pass is blocky
    // The coarse pass fills whole 8x8 blocks with one colour.
    const Image coarse = to_image(frames.front());
    for (int y = 0; y < 8; ++y) {
        for (int x = 8; x < 16; ++x) EXPECT_EQ(0, std::memcmp(coarse.pixel(x, y), coarse.pixel(8, 0), 3));
    }
}

// Five lights share 16 samples (stress_200_objects): after the sample passes some pixels have too
// few samples per light to estimate their error. Every pass's figures stay finite levels: those
// pixels are counted apart, never averaged in as the 1e30 that marks them.
TEST(Progressive, ErrorFiguresWhileRefiningAreLevels) {
    Camera camera;
    const auto scene = load(test::seed_dir() / "valid/stress_200_objects.rt", camera);
    ProgressiveRenderer r(2);
    std::vector<RenderProgress> seen;
    r.set_pass_listener([&](const DisplayFrame&) { seen.push_back(r.progress()); });
    RenderSettings s = small(16);
    s.error_target = 0.5;
    converge(r, scene, camera, s);
    bool some_unknown = false;
    for (const RenderProgress& p : seen) {
        if (!p.errors_known) continue;
        EXPECT_LT(p.error_rms, 255.0);
        EXPECT_LE(p.unknown_pixels, p.uncertain_pixels);
        some_unknown |= p.unknown_pixels > 0;
    }
    EXPECT_TRUE(some_unknown)
        << "the scene no longer has pixels without an estimate: the test checks nothing";
    EXPECT_EQ(r.progress().unknown_pixels, 0u);
}

TEST(Progressive, ObservabilityAfterConvergence) {
    Camera camera;
    const auto scene = load(test::seed_dir() / "perf/perf_all_objects.rt", camera);
    ProgressiveRenderer r(2);
    const RenderSettings s = small(16);
    converge(r, scene, camera, s);
    const RenderProgress p = r.progress();
    EXPECT_TRUE(p.converged);
    EXPECT_EQ(p.passes_done, 2);  // coarse, then [0,16)
    EXPECT_EQ(p.pass_count, 2);
    EXPECT_EQ(p.converged_fraction, 1.0);
    EXPECT_GE(p.coarse_ms, 0.0);
    EXPECT_LE(p.coarse_ms, p.elapsed_ms);
    EXPECT_GT(p.last_pass_ms, 0.0);
    // One primary ray per 8x8 block, then one per pixel for the first full pass.
    EXPECT_EQ(p.primary_rays, std::uint64_t(12 * 8 + 96 * 64));
    EXPECT_GT(p.shadow_rays, 0u);
    EXPECT_GT(p.primary_rays_per_s, 0.0);
    EXPECT_EQ(p.lut_version, r.current_lut()->version);
}

// A new LUT only for a new sample count or sampler, and the LUT of a replaced job is freed.
TEST(Progressive, OnlySampleCountOrSamplerMakeANewLutAndReplacedOnesAreFreed) {
    Camera camera;
    const auto scene = load(test::seed_dir() / "perf/perf_spheres_20.rt", camera);
    ProgressiveRenderer r(2);
    RenderSettings s = small(16);
    converge(r, scene, camera, s);
    const std::uint64_t v16 = r.current_lut()->version;
    const std::weak_ptr<const ShadowLut> lut16 = r.current_lut();
    s.radius = 2.0;
    s.bias = 0.01;
    s.brightness = 0.5;
    converge(r, scene, camera, s);
    EXPECT_EQ(r.current_lut()->version, v16);
    s.samples = 32;
    converge(r, scene, camera, s);
    EXPECT_GT(r.current_lut()->version, v16);
    const std::uint64_t v32 = r.current_lut()->version;
    s.sampler = Sampler::seed;
    converge(r, scene, camera, s);
    EXPECT_GT(r.current_lut()->version, v32);
    // Workers drop their reference as they finish; the displayed frame moves on once the new
    // job's first pass is done.
    for (int i = 0; i < 200 && !lut16.expired(); ++i) std::this_thread::sleep_for(5ms);
    EXPECT_TRUE(lut16.expired()) << "the 16-sample LUT outlived its jobs";
}

TEST(Progressive, IdleRendererUsesNoCpu) {
    Camera camera;
    const auto scene = load(test::seed_dir() / "perf/perf_all_objects.rt", camera);
    ProgressiveRenderer r(2);
    converge(r, scene, camera, small(16));
    std::this_thread::sleep_for(20ms);  // let the workers park
    const double before = process_cpu_ms();
    std::this_thread::sleep_for(300ms);
    EXPECT_LT(process_cpu_ms() - before, 5.0);
}

TEST(Progressive, InteractiveModeStaysCoarseThenRefines) {
    Camera camera;
    const auto scene = load(test::seed_dir() / "valid/valid_bonus_combined.rt", camera);
    ProgressiveRenderer r(2);
    const RenderSettings s = small(16);
    std::vector<int> blocks;
    converge(r, scene, camera, s, RenderMode::interactive);
    const RenderProgress p = r.progress();
    EXPECT_EQ(p.pass_count, 3);
    EXPECT_EQ(p.primary_rays, std::uint64_t(12 * 8 + 24 * 16 + 48 * 32));  // no full-resolution pass
    DisplayFrame frame;
    ASSERT_TRUE(r.fetch_display(frame));
    EXPECT_EQ(frame.passes_done, 3);
    EXPECT_EQ(converge(r, scene, camera, s), render_image(*scene, camera, s));
}

// Thousands of random edits from another thread while the workers render and a "UI" thread
// reads the display: no crash, no race (run under ThreadSanitizer), displayed generations
// never go back, and the final image equals a clean render of the final settings.
TEST(Progressive, RestartStormEndsOnACleanImage) {
    Camera camera;
    const auto scene = load(test::seed_dir() / "valid/valid_bonus_combined.rt", camera);
    ProgressiveRenderer r(2);
    std::atomic<bool> done{false};
    std::thread ui([&] {
        DisplayFrame frame;
        std::uint64_t last = 0;
        while (!done.load()) {
            if (r.fetch_display(frame)) {
                EXPECT_GE(frame.generation, last);
                last = frame.generation;
                r.progress();
            }
            std::this_thread::yield();
        }
    });
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    RenderSettings s = small(16);
    Camera moved = camera;
    std::thread editor([&] {
        for (int i = 0; i < 2000; ++i) {
            s.samples = 1 + int(unit(rng) * 40);
            s.radius = unit(rng) * 2.0;
            s.bias = 0.0001 + unit(rng) * 0.01;
            s.brightness = unit(rng);
            s.sampler = unit(rng) < 0.5 ? Sampler::seed : Sampler::fibonacci;
            moved.position = camera.position + Vec3(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
            r.restart(scene, moved, s, unit(rng) < 0.3 ? RenderMode::interactive : RenderMode::progressive);
            if (i % 100 == 0) std::this_thread::sleep_for(1ms);
        }
    });
    editor.join();
    RenderSettings final_settings = small(12);
    final_settings.radius = 1.1;
    const Image final_image = converge(r, scene, camera, final_settings);
    done = true;
    ui.join();
    EXPECT_EQ(final_image, render_image(*scene, camera, final_settings));
    EXPECT_EQ(r.progress().generation, 2001u);
}

}  // namespace
}  // namespace rt
