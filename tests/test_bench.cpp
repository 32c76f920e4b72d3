// rt-bench's pure parts: error metrics with known answers, the scene generator, the report files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>

#include "bench/error_metrics.h"
#include "bench/frame_timing.h"
#include "bench/reference.h"
#include "bench/report.h"
#include "bench/scenes.h"
#include "test_support.h"

namespace {

using rtbench::ErrorStats;
using rtbench::measure_error;

constexpr int kW = 64, kH = 48;
constexpr std::size_t kPixels = std::size_t(kW) * kH;

std::vector<float> gradient() {
    std::vector<float> v(kPixels * 3);
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = float(40 + (i / 3) % kW * 2);
    return v;
}

TEST(BenchErrorMetrics, ConstantOffsetGivesTheOffset) {
    const std::vector<float> ref = gradient();
    std::vector<float> test = ref;
    for (float& v : test) v += 3.0f;
    const std::vector<std::uint8_t> mask(kPixels, 1);
    const ErrorStats e = measure_error(ref, test, mask, kW, kH);
    EXPECT_NEAR(e.rmse, 3.0, 1e-9);
    EXPECT_NEAR(e.max_err, 3.0, 1e-9);
    EXPECT_NEAR(e.rmse_all, 3.0, 1e-9);
    EXPECT_NEAR(e.banding, 1.0, 1e-9);  // a bias is structured error
    EXPECT_NEAR(e.band_levels, 3.0, 1e-9);
    EXPECT_EQ(e.mask_pixels, kPixels);
}

TEST(BenchErrorMetrics, OnlyMaskedPixelsCount) {
    const std::vector<float> ref = gradient();
    std::vector<float> test = ref;
    std::vector<std::uint8_t> mask(kPixels, 0);
    for (std::size_t p = 0; p < kPixels; ++p) {
        if (p % kW < kW / 2)
            mask[p] = 1;  // left half is penumbra
        else
            test[p * 3] += 10.0f;  // the right half is wrong, in red only
    }
    const ErrorStats e = measure_error(ref, test, mask, kW, kH);
    EXPECT_EQ(e.mask_pixels, kPixels / 2);
    EXPECT_DOUBLE_EQ(e.rmse, 0.0);
    EXPECT_DOUBLE_EQ(e.max_err, 0.0);
    // Whole image: a tenth... of the channels: half the pixels, one channel of three, off by 10.
    EXPECT_NEAR(e.rmse_all, std::sqrt(100.0 / 6.0), 1e-6);
}

TEST(BenchErrorMetrics, SteppedRampBandsAndNoiseDoesNot) {
    // A smooth ramp rendered in steps of 8 pixels (bands) against white noise of the same RMSE.
    std::vector<float> ref(kPixels * 3), stepped(kPixels * 3);
    for (std::size_t p = 0; p < kPixels; ++p) {
        const double x = double(p % kW);
        for (int c = 0; c < 3; ++c) {
            ref[p * 3 + c] = float(x * 2.0);
            stepped[p * 3 + c] = float(std::floor(x / 8.0) * 8.0 * 2.0 + 8.0);
        }
    }
    const std::vector<std::uint8_t> mask(kPixels, 1);
    const ErrorStats bands = measure_error(ref, stepped, mask, kW, kH);
    std::mt19937 rng(5);
    std::normal_distribution<double> normal(0.0, bands.rmse);
    std::vector<float> noisy = ref;
    for (float& v : noisy) v += float(normal(rng));
    const ErrorStats noise = measure_error(ref, noisy, mask, kW, kH);
    EXPECT_NEAR(noise.rmse, bands.rmse, 0.05 * bands.rmse);
    EXPECT_GT(bands.banding, 0.7);
    EXPECT_LT(std::abs(noise.banding), 0.1);
    EXPECT_GT(bands.band_levels, 5.0 * noise.band_levels);
}

TEST(BenchErrorMetrics, RejectsMismatchedSizes) {
    const std::vector<float> ref = gradient();
    const std::vector<float> shorter(ref.begin(), ref.end() - 3);
    const std::vector<std::uint8_t> mask(kPixels, 1);
    EXPECT_THROW(measure_error(ref, shorter, mask, kW, kH), std::invalid_argument);
}

TEST(BenchTiming, SpreadIsMedianMinMax) {
    const rtbench::Spread odd = rtbench::spread_of({5.0, 1.0, 9.0, 3.0, 7.0});
    EXPECT_DOUBLE_EQ(odd.median, 5.0);
    EXPECT_DOUBLE_EQ(odd.min, 1.0);
    EXPECT_DOUBLE_EQ(odd.max, 9.0);
    EXPECT_DOUBLE_EQ(rtbench::spread_of({4.0, 1.0, 2.0, 3.0}).median, 2.5);
    EXPECT_DOUBLE_EQ(rtbench::spread_of({}).median, 0.0);
}

TEST(BenchScenes, SphereFieldIsSeededAndHasNSpheresAbovePlane) {
    const rt::Scene a = rtbench::make_sphere_field(1000, 4, 42);
    EXPECT_EQ(a, rtbench::make_sphere_field(1000, 4, 42));
    EXPECT_NE(a, rtbench::make_sphere_field(1000, 4, 43));
    ASSERT_EQ(a.spheres.size(), 1000u);
    EXPECT_EQ(a.lights.size(), 4u);
    ASSERT_EQ(a.planes.size(), 1u);
    for (const rt::Sphere& s : a.spheres) {
        EXPECT_GE(s.center.y, s.diameter / 2 - 1e-12);  // resting on or above y = 0
        EXPECT_GT(s.diameter, 0.0);
    }
    EXPECT_NEAR(glm::length(a.camera.direction), 1.0, 1e-12);
    EXPECT_EQ(rtbench::make_sphere_field(100, 1, 1).lights.size(), 1u);
}

TEST(BenchScenes, NamesMakeTheScenesTheySay) {
    const rtbench::BenchScene field = rtbench::make_scene("spheres_1k_4L");
    EXPECT_EQ(field.parsed.scene.spheres.size(), 1000u);
    EXPECT_EQ(field.parsed.scene.lights.size(), 4u);
    EXPECT_EQ(field.primitives(), 1001u);
    EXPECT_EQ(rtbench::make_scene("spheres_100_1L").parsed.scene.spheres.size(), 100u);
    EXPECT_THROW(rtbench::make_scene("spheres_1x_1L"), std::invalid_argument);
    EXPECT_EQ(rtbench::make_scene("spheres_100_2L").parsed.scene.lights.size(), 2u);
    EXPECT_THROW(rtbench::make_scene("spheres_100_3L"), std::invalid_argument);
    EXPECT_THROW(rtbench::make_scene("nothing"), std::invalid_argument);
    const rtbench::BenchScene soft = rtbench::make_scene("mixed@r2");
    EXPECT_EQ(soft.radius, 2.0);
    EXPECT_EQ(soft.parsed.scene, rtbench::make_scene("mixed").parsed.scene);
    EXPECT_THROW(rtbench::make_scene("mixed@r"), std::invalid_argument);
    EXPECT_THROW(rtbench::make_scene("mixed@r-1"), std::invalid_argument);
    for (const std::string& name : rtbench::perf_scene_names()) {
        EXPECT_GT(rtbench::make_scene(name).primitives(), 0u) << name;
    }
    // The perf scenes, the stress scene, mixed, five field sizes with 1 and 4 lights, the 1M file
    // and the two Embree fields.
    EXPECT_EQ(rtbench::all_scene_names().size(), rtbench::perf_scene_names().size() + 2 + 10 + 1 + 2);
    for (const std::string& name : rtbench::all_scene_names())
        EXPECT_NO_THROW(rtbench::check_scene_name(name));
    EXPECT_THROW(rtbench::check_scene_name("spheres_1k_1L_fil"), std::invalid_argument);
    EXPECT_THROW(rtbench::check_scene_name("nothing@r2"), std::invalid_argument);
    const rtbench::BenchScene stress = rtbench::make_scene("stress_200_objects");
    EXPECT_EQ(stress.primitives(), 200u);
    EXPECT_GT(stress.parse_ms, 0.0);
    EXPECT_EQ(stress.file_bytes,
              std::filesystem::file_size(rt::test::seed_dir() / "valid/stress_200_objects.rt"));
    EXPECT_NO_THROW(rt::prepare_scene(stress.parsed, stress.file));  // its bump maps load
    EXPECT_EQ(rtbench::embree_reference_ms("spheres_10k_2L@r0.6"), 165.0);
    EXPECT_EQ(rtbench::embree_reference_ms("spheres_10k_1L"), 0.0);
}

// A "_file" field is the rounded field written to a file and parsed back (timed), the file gone.
TEST(BenchScenes, FileFieldIsTheRoundedFieldParsedFromItsFile) {
    const rtbench::BenchScene written = rtbench::make_scene("spheres_1k_1L_file@r2", 3);
    const rtbench::BenchScene field = rtbench::make_scene("spheres_1k_1L");
    EXPECT_EQ(written.parsed.scene, rtbench::round_sphere_field(field.parsed.scene));
    EXPECT_NE(written.parsed.scene, field.parsed.scene);
    EXPECT_EQ(written.parsed.places.spheres.size(), 1000u);
    EXPECT_EQ(written.radius, 2.0);
    EXPECT_GT(written.parse_ms, 0.0);
    // About 43 bytes a sphere, as in the 43 MB file of a million.
    EXPECT_GT(written.file_bytes, 40u * 1000u);
    EXPECT_LT(written.file_bytes, 46u * 1000u);
    for (const rt::Sphere& s : written.parsed.scene.spheres)
        EXPECT_EQ(s.diameter, std::round(s.diameter * 1000.0) / 1000.0);
    for (const auto& e : std::filesystem::directory_iterator(std::filesystem::temp_directory_path()))
        EXPECT_EQ(e.path().filename().string().find("rt-bench-" + std::to_string(getpid())),
                  std::string::npos);
}

TEST(BenchScenes, MixedSceneHasAllFourPrimitivesCheckerAndBump) {
    const rtbench::BenchScene mixed = rtbench::make_scene("mixed");
    const rt::Scene& s = mixed.parsed.scene;
    EXPECT_FALSE(s.spheres.empty());
    EXPECT_FALSE(s.planes.empty());
    EXPECT_FALSE(s.cylinders.empty());
    EXPECT_FALSE(s.cones.empty());
    const rt::PreparedScene lit = rt::prepare_scene(mixed.parsed, mixed.file);
    EXPECT_EQ(lit.height_maps.size(), 1u);  // the bump map loads from scenes/textures
    EXPECT_TRUE(lit.plane_looks[0].has_checker);
}

TEST(BenchReference, LowSampleReferenceEqualsTheRenderer) {
    // The reference loop is the renderer's arithmetic: at the renderer's own sample count it must
    // give the renderer's image, and its penumbra mask must find the soft edges.
    const rtbench::BenchScene scene = rtbench::make_scene("perf_all_objects");
    const auto lit = std::make_shared<const rt::PreparedScene>(rt::prepare_scene(scene.parsed, scene.file));
    rt::RenderSettings rs;
    rs.width = 96;
    rs.height = 60;
    const rtbench::Reference ref =
        rtbench::render_converged_reference(lit, scene.parsed.scene.camera, rs, 16);
    rs.sampler = rt::Sampler::hammersley;
    rs.samples = 16;
    const rt::Image image = rt::render_image(*lit, scene.parsed.scene.camera, rs);
    const ErrorStats e = measure_error(ref.rgb, rtbench::to_float(image.rgb), ref.mask, rs.width, rs.height);
    EXPECT_LE(e.max_err, 0.5 + 1e-4);  // only the 8-bit rounding
    EXPECT_GT(e.mask_pixels, 0u);
    EXPECT_LT(e.mask_pixels, std::size_t(rs.width * rs.height) / 2);
}

rtbench::ErrorRow row(const std::string& scene, const std::string& sampler, int samples, double ms,
                      double rmse) {
    rtbench::ErrorRow r;
    r.scene = scene;
    r.sampler = sampler;
    r.samples = samples;
    r.ms = ms;
    r.rmse = rmse;
    r.penumbra_px = 10;
    return r;
}

TEST(BenchReport, CsvHasTheColumnsAndOneLinePerRow) {
    const std::string csv =
        rtbench::error_csv({row("a", "seed", 16, 1.5, 2.0), row("a", "fibonacci", 16, 1.6, 1.0)});
    EXPECT_EQ(csv.substr(0, csv.find('\n')).rfind("scene,sampler,samples,ms,rmse,max_err", 0), 0u);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
    EXPECT_NE(csv.find("\na,fibonacci,16,1.6000,1.0000,"), std::string::npos);
}

TEST(BenchReport, SummaryIsGeometricMeanOverScenes) {
    const std::vector<rtbench::ErrorRow> s =
        rtbench::summarize({row("a", "seed", 4, 1.0, 1.0), row("b", "seed", 4, 4.0, 16.0)});
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(s[0].ms, 2.0, 1e-9);
    EXPECT_NEAR(s[0].rmse, 4.0, 1e-9);
}

TEST(BenchReport, SvgHasOneLinePerSamplerAndPanel) {
    std::vector<rtbench::ErrorRow> rows;
    for (const char* scene : {"a", "b"}) {
        for (const char* sampler : {"seed", "fibonacci"}) {
            for (int n : {1, 4, 16}) rows.push_back(row(scene, sampler, n, n * 0.5, 8.0 / n));
        }
    }
    const std::string svg = rtbench::error_svg(rows, "caption");
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    std::size_t lines = 0;
    for (std::size_t at = 0; (at = svg.find("<polyline", at)) != std::string::npos; ++at) ++lines;
    EXPECT_EQ(lines, 2u * 3u);  // two samplers in the summary panel and in each scene's panel
}

TEST(BenchReport, DiscTableShowsSeedOutsideAndTheOthersInside) {
    const std::string t = rtbench::disc_table({10, 16});
    // seed at 10 samples: grid 3, its last ring at (3 + 0.5) / 3 = 1.167; the others stay inside.
    EXPECT_NE(t.find("| seed | 1.167 |"), std::string::npos) << t;
    for (const char* name : {"fibonacci", "rotated", "hammersley"}) {
        const std::size_t row = t.find(std::string("| ") + name + " |");
        ASSERT_NE(row, std::string::npos) << name;
        std::istringstream line(t.substr(row + std::strlen(name) + 4, t.find('\n', row) - row));
        double r10 = 0.0, r16 = 0.0;
        char bar = 0;
        ASSERT_TRUE(line >> r10 >> bar >> r16) << t;
        EXPECT_GT(r10, 0.5) << name;
        EXPECT_LE(r10, 1.0) << name;
        EXPECT_LE(r16, 1.0) << name;
    }
}

TEST(BenchReport, ReplacesOnlyTheMarkedSection) {
    std::string doc = "head\n<!-- rt-bench:begin -->\nold\n<!-- rt-bench:end -->\ntail\n";
    ASSERT_TRUE(rtbench::replace_marked_section(doc, "new\n"));
    EXPECT_EQ(doc, "head\n<!-- rt-bench:begin -->\nnew\n<!-- rt-bench:end -->\ntail\n");
    std::string none = "no markers";
    EXPECT_FALSE(rtbench::replace_marked_section(none, "x"));
    EXPECT_EQ(none, "no markers");
}

}  // namespace

#ifdef RT_HAVE_EMBREE
#include "bench/embree_backend.h"

namespace {

// The Embree backend renders the model we render: its image equals ours pixel for pixel (the
// callbacks run our intersection tests on the exact rays, Embree's float boxes are grown to
// hold them), with the seed sampler's shortcut and the rotated sampler's general path, over
// spheres, cylinders, cones, planes, checkerboards, bump maps and several lights.
TEST(BenchEmbree, ImagesEqualOurs) {
    for (const char* name :
         {"perf_spheres_20", "perf_all_objects", "mixed", "stress_200_objects", "spheres_2000_2L"}) {
        SCOPED_TRACE(name);
        const rtbench::BenchScene scene = rtbench::make_scene(name);
        const auto ours =
            std::make_shared<const rt::PreparedScene>(rt::prepare_scene(scene.parsed, scene.file));
        const auto shapes = std::make_shared<const rt::PreparedScene>(
            rt::prepare_scene(scene.parsed, scene.file, rt::AccelMode::shapes_only));
        EXPECT_TRUE(shapes->accel.bounded.empty());
        EXPECT_TRUE(shapes->accel.bvh.nodes.empty());
        const rtbench::EmbreeScene embree(shapes, 2);
        EXPECT_GE(embree.build_ms(), 0.0);
        for (rt::Sampler sampler : {rt::Sampler::seed, rt::Sampler::rotated}) {
            rt::RenderSettings rs;
            rs.width = 180;
            rs.height = 112;
            rs.radius = scene.radius;
            rs.sampler = sampler;
            rt::Image image;
            EXPECT_GT(embree.render(scene.parsed.scene.camera, rs, image), 0.0);
            const rt::ImageDiff d =
                rt::compare_images(rt::render_image(*ours, scene.parsed.scene.camera, rs), image);
            EXPECT_EQ(d.max_diff, 0) << rt::sampler_name(sampler) << ": " << d.differing_pixels
                                     << " pixels differ";
        }
    }
}

// Every configuration with user spheres (the callbacks test the exact rays) renders our image:
// robust or not, any build quality, packets of 4, 8 or 16, single rays, streams.
TEST(BenchEmbree, EveryUserGeometryConfigurationRendersOurImage) {
    const rtbench::BenchScene scene = rtbench::make_scene("perf_all_objects");
    const auto ours = std::make_shared<const rt::PreparedScene>(rt::prepare_scene(scene.parsed, scene.file));
    const auto shapes = std::make_shared<const rt::PreparedScene>(
        rt::prepare_scene(scene.parsed, scene.file, rt::AccelMode::shapes_only));
    rt::RenderSettings rs;
    rs.width = 120;
    rs.height = 75;
    rs.sampler = rt::Sampler::seed;
    const rt::Image expected = rt::render_image(*ours, scene.parsed.scene.camera, rs);
    for (const char* words : {"robust", "low", "high", "8", "4", "1", "stream", "robust,high,stream"}) {
        SCOPED_TRACE(words);
        const rtbench::EmbreeConfig config = rtbench::parse_embree_config(words);
        EXPECT_FALSE(config.builtin_spheres);
        const rtbench::EmbreeScene embree(shapes, 2, config);
        rt::Image image;
        embree.render(scene.parsed.scene.camera, rs, image);
        EXPECT_EQ(rt::compare_images(expected, image).max_diff, 0) << rtbench::describe(config);
    }
}

TEST(BenchEmbree, ConfigurationsByWords) {
    EXPECT_EQ(rtbench::describe({}), "default flags, medium build, user spheres, packets of 16");
    EXPECT_EQ(rtbench::parse_embree_config(""), rtbench::EmbreeConfig{});
    const rtbench::EmbreeConfig c = rtbench::parse_embree_config("robust,high,builtin,stream");
    EXPECT_EQ(rtbench::describe(c), "robust, high build, built-in spheres, streams");
    EXPECT_EQ(rtbench::describe(rtbench::parse_embree_config("low,1")),
              "default flags, low build, user spheres, single rays");
    EXPECT_EQ(rtbench::parse_embree_config("8").width, 8);
    try {
        rtbench::parse_embree_config("robust,32");
        FAIL() << "no error";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("found '32'"), std::string::npos) << e.what();
    }
}

}  // namespace
#endif
