// Whole-image tests: primary regions, thread counts and golden images (the fast renderer against
// the reference renderer is tests/test_reference.cpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_support.h"

namespace rt {
namespace {

using test::render_file;

RenderSettings small(Sampler sampler = kDefaultSampler) {
    RenderSettings s;
    s.width = 192;
    s.height = 120;
    s.samples = 16;
    s.sampler = sampler;
    return s;
}

// Narrowed primary targets: every pixel's hit through its region's list equals a search of the
// whole scene, and on a scene without a plane whole regions beside the spheres test nothing.
TEST(PrimaryRegions, NarrowedListsFindEveryPrimaryHit) {
    for (const char* name : {"perf_spheres_50.rt", "perf_all_objects.rt"}) {
        const ParsedScene parsed = parse_scene_file((test::seed_dir() / "perf" / name).string());
        Accel linear = build_accel(parsed.scene);  // every ray tests every shape
        linear.use_bvh = false;
        RenderSettings s = small();
        s.width = 360;
        s.height = 225;
        const FrameJob job = make_frame_job(std::make_shared<const PreparedScene>(prepare_scene(parsed, "")),
                                            parsed.scene.camera, s);
        PrimaryTargets levels[kRegionLevels];
        long pixels = 0, hits = 0, narrowed_pixels = 0, empty_pixels = 0;
        for (const Tile& tile : make_tiles(s.width, s.height)) {
            for_each_primary_region(
                job, tile, Pass{}, levels, [&](const Tile& region, const PrimaryTargets& t) {
                    const bool narrowed = region.x1 - region.x0 < tile.x1 - tile.x0;
                    for (int y = region.y0; y < region.y1; ++y) {
                        for (int x = region.x0; x < region.x1; ++x) {
                            const Ray ray = primary_ray(job.camera, x, y);
                            Hit found, expected;
                            const bool hit = trace_primary(job, ray, t, found);
                            ASSERT_EQ(hit, closest_hit(linear, ray, 0.0, kInfinity, expected))
                                << name << " " << x << "," << y;
                            EXPECT_EQ(found.t, expected.t) << name << " " << x << "," << y;
                            EXPECT_TRUE(found.prim == expected.prim) << name << " " << x << "," << y;
                            ++pixels;
                            hits += hit;
                            narrowed_pixels += narrowed && t.culled;
                            empty_pixels += t.culled && t.candidates.empty();
                        }
                    }
                });
        }
        EXPECT_EQ(pixels, long(s.width) * s.height) << name;
        EXPECT_GT(hits, pixels / 20) << name;
        EXPECT_GT(narrowed_pixels, pixels / 10) << name;
        if (parsed.scene.planes.empty()) {
            EXPECT_GT(empty_pixels, pixels / 2) << name;
        }
    }
}

TEST(Render, SameImageWithAnyThreadCount) {
    const auto file = test::seed_dir() / "perf" / "perf_all_objects.rt";
    RenderSettings s = small();
    s.threads = 1;
    const Image one = render_file(file, s);
    s.threads = 3;
    EXPECT_EQ(render_file(file, s), one);
}

TEST(Render, BackgroundIsBlackAndObjectsAreLit) {
    RenderSettings s = small();
    const Image img = render_file(test::seed_dir() / "valid" / "valid_us04_intersect_sphere.rt", s);
    const std::uint8_t* corner = img.pixel(0, 0);
    EXPECT_EQ(corner[0] + corner[1] + corner[2], 0);
    long lit = 0;
    for (std::size_t i = 0; i < img.rgb.size(); ++i) lit += img.rgb[i] > 0;
    EXPECT_GT(lit, 1000);
}

// Golden images. Metric: at most 0.1% of the pixels may differ and no channel by more than 16
// levels (exact on the toolchain that made them; the margin covers a silhouette pixel flipping
// under another compiler's rounding). Re-bless after an intended change with
//   RT_BLESS_GOLDENS=1 ./build/rt-tests --gtest_filter='Golden*'
struct GoldenCase {
    const char* name;
    const char* scene;  // relative to the source folder
    Sampler sampler;
};

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesTheStoredImage) {
    const GoldenCase& c = GetParam();
    RenderSettings s;
    s.width = 320;
    s.height = 200;
    s.sampler = c.sampler;
    const Image img = render_file(test::source_dir() / c.scene, s);
    const auto golden = test::source_dir() / "tests" / "golden" / (std::string(c.name) + ".png");
    if (std::getenv("RT_BLESS_GOLDENS")) {
        write_png_atomic(golden.string(), img);
        GTEST_SKIP() << "blessed " << golden;
    }
    const Image expected = read_png(golden.string());
    const ImageDiff d = compare_images(img, expected);
    EXPECT_LE(d.differing_pixels, long(img.width) * img.height / 1000) << c.name;
    EXPECT_LE(d.max_diff, 16) << c.name;
    if (d.differing_pixels > 0) {
        const auto actual = std::filesystem::temp_directory_path() / (std::string(c.name) + "-actual.png");
        write_png_atomic(actual.string(), img);
        std::cerr << c.name << ": " << d.differing_pixels << " pixels differ (max " << d.max_diff
                  << "), RMSE " << d.rmse << "; wrote " << actual << "\n";
    }
}

INSTANTIATE_TEST_SUITE_P(
    SeedScenes, Golden,
    ::testing::Values(
        GoldenCase{"bonus_combined", "tests/seed-scenes/valid/valid_bonus_combined.rt", kDefaultSampler},
        GoldenCase{"all_objects_seed", "tests/seed-scenes/perf/perf_all_objects.rt", Sampler::seed},
        GoldenCase{"texture_checker", "tests/seed-scenes/valid/valid_texture_checker.rt", kDefaultSampler},
        GoldenCase{"intersect_inside", "tests/seed-scenes/valid/valid_intersect_inside.rt", kDefaultSampler},
        GoldenCase{"light_multispot", "tests/seed-scenes/valid/valid_light_multispot.rt", kDefaultSampler},
        GoldenCase{"default_scene", "scenes/default.rt", kDefaultSampler}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace rt
