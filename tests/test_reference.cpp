// The fast renderer against the plain reference (core/render/reference.h): render_image and the
// progressive passes, on every seed scene, with every sampler and several sample counts. The
// arithmetic is the same (the packets, lanes and culling reproduce the scalar tests bit for
// bit), so the metric is exact: no pixel may differ. Each level of the hot kernels this build
// and CPU have (render/kernel_dispatch.h: base, AVX2) renders the fast images in turn.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <iterator>
#include <mutex>
#include <string>

#include "isa_levels.h"
#include "render/kernel_dispatch.h"
#include "render/progressive.h"
#include "render/reference.h"
#include "test_support.h"

namespace rt {
namespace {

using namespace std::chrono_literals;

// Small images (every sampler and count is rendered three times, once by the slow reference).
RenderSettings small(int width, int height) {
    RenderSettings s;
    s.width = width;
    s.height = height;
    s.threads = 2;
    return s;
}

// Fast one-shot and converged progressive images equal the reference for every sampler (seed's
// disc in world XY, fibonacci's facing the point, rotated's turned per pixel, hammersley's other
// table) and each sample count.
// With `adaptive`, the default sampler and seed's (whose disc is not the penumbra sets' frame) with
// adaptive penumbra sampling: the renderer settles lights with its occluder lists and proofs, the
// reference by plain rays (lighting/shadow_calc.h).
void expect_fast_equals_reference(const test::LoadedScene& scene, const RenderSettings& base,
                                  std::initializer_list<int> sample_counts, const std::string& name,
                                  bool adaptive = false) {
    ProgressiveRenderer progressive(2);
    const std::vector<Sampler> samplers =
        adaptive ? std::vector<Sampler>{kDefaultSampler, Sampler::seed}
                 : std::vector<Sampler>(std::begin(kAllSamplers), std::end(kAllSamplers));
    for (Sampler sampler : samplers) {
        for (int samples : sample_counts) {
            RenderSettings s = base;
            s.sampler = sampler;
            s.samples = samples;
            s.adaptive = adaptive;
            const std::string what = name + " " + std::string(sampler_name(sampler)) + " " +
                                     std::to_string(samples) + (adaptive ? " adaptive" : "");
            const Image reference = render_reference(*scene.lit, scene.camera, s);
            test::for_each_isa_level([&](const std::string& level) {
                EXPECT_EQ(
                    compare_images(render_image(*scene.lit, scene.camera, s), reference).differing_pixels, 0)
                    << what << level << " one-shot";
                progressive.restart(scene.lit, scene.camera, s, RenderMode::progressive);
                ASSERT_TRUE(progressive.wait_until_converged(120s)) << what << level;
                EXPECT_EQ(compare_images(progressive.converged_image(), reference).differing_pixels, 0)
                    << what << level << " progressive";
            });
        }
    }
}

class FastVsReference : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(FastVsReference, IdenticalImages) {
    const std::filesystem::path& file = GetParam();
    const test::LoadedScene scene = test::load_scene(file);
    const std::string name = file.filename().string();
    // One sample, part of a packet, a whole packet, and three packets (the last in part) with
    // progressive slices [0,16), [16,33) for one light, at 2 x 2 tiles; then the default count on
    // 5 x 4 tiles (the last row in part), where primary regions are narrowed.
    expect_fast_equals_reference(scene, small(64, 40), {1, 5, 16, 33}, name);
    expect_fast_equals_reference(scene, small(160, 100), {16}, name + " 160x100");
    // Adaptive: settled in the first full pass (a whole packet or part of one), and after a
    // later slice of kept pixels.
    expect_fast_equals_reference(scene, small(64, 40), {1, 5, 16, 33}, name, true);
}

INSTANTIATE_TEST_SUITE_P(SeedScenes, FastVsReference, ::testing::ValuesIn(test::valid_seed_scenes()),
                         test::scene_test_name);

TEST(FastVsReferenceScenes, EverySeedSceneIsCovered) {
    EXPECT_GE(test::valid_seed_scenes().size(), 35u);
}

// `count` spheres of radius 0.5-1 (times `size`) scattered over 60 x 60 on a plane under two
// lights, everything moved by `shift` along x and z.
test::LoadedScene sphere_field(int count, double size = 1.0, double shift = 0.0) {
    auto at = [&](double x, double y, double z) {
        return std::to_string(x + shift) + "," + std::to_string(y) + "," + std::to_string(z + shift);
    };
    std::string text = "A 0.15 255,255,255\nC " + at(0, 30, -40) + " 0,-0.6,0.8 70\nL " + at(-20, 40, -10) +
                       " 0.5 255,255,255\nL " + at(25, 30, 5) + " 0.5 255,255,255\npl " + at(0, 0, 0) +
                       " 0,1,0 200,200,200\n";
    unsigned state = 12345;
    auto next = [&] { return double((state = state * 1103515245u + 12345u) >> 8 & 0xffff) / 65536.0; };
    for (int i = 0; i < count; ++i) {
        const double r = (0.5 + 0.5 * next()) * size;
        const double x = (next() - 0.5) * 60.0, y = r + next(), z = (next() - 0.5) * 60.0;
        text += "sp " + at(x, y, z) + " " + std::to_string(2.0 * r) + " 200,120,80\n";
    }
    // Parsed from memory: tests running side by side (ctest -j) share no file.
    const ParsedScene parsed = parse_scene(text, "sphere_field.rt");
    return {parsed.scene.camera,
            std::make_shared<const PreparedScene>(prepare_scene(parsed, "sphere_field.rt"))};
}

// A field of 400 spheres: tiles whose occluder pools overflow fall back to per-point gathers, and
// every sampler's packets must still match ray-by-ray tests.
TEST(FastVsReferenceField, IdenticalImagesOnASphereField) {
    const test::LoadedScene scene = sphere_field(400);
    ASSERT_TRUE(scene.lit->accel.use_bvh);
    expect_fast_equals_reference(scene, small(96, 60), {16}, "sphere field");
    expect_fast_equals_reference(scene, small(96, 60), {16}, "sphere field", true);
}

// The culling tests read floats (accel/accel.h FloatBall): far from the origin a float step is
// about as large as the spheres, so the balls and boxes are much looser than the shapes, and the
// images must still equal the reference's. At 9.5e6 (the format allows 1e7) a float step is 1.
TEST(FastVsReferenceField, IdenticalImagesFarFromTheOrigin) {
    for (const double shift : {1e5, 9.5e6}) {
        const test::LoadedScene scene = sphere_field(400, 0.5, shift);
        const std::string name = "sphere field at " + std::to_string(shift);
        expect_fast_equals_reference(scene, small(96, 60), {16}, name);
        expect_fast_equals_reference(scene, small(96, 60), {16}, name, true);
    }
}

// The coarse passes (interactive mode: one ray per block of 8, 4 and 2 pixels, each with sample 0
// of every light), taken by the pass listener: every block has the colour the reference gives
// its centre pixel. With one sample per light, sample 0 is the reference's whole LUT.
void expect_coarse_passes_equal_reference(const test::LoadedScene& scene, const std::string& name) {
    RenderSettings s = small(96, 64);  // whole blocks of 8
    s.samples = 1;
    const Image reference = render_reference(*scene.lit, scene.camera, s);
    test::for_each_isa_level([&](const std::string& level) {
        std::mutex m;
        std::vector<Image> passes;
        ProgressiveRenderer renderer(2);
        renderer.set_pass_listener([&](const DisplayFrame& f) {
            std::lock_guard lock(m);
            passes.push_back(to_image(f));
        });
        renderer.restart(scene.lit, scene.camera, s, RenderMode::interactive);
        ASSERT_TRUE(renderer.wait_until_converged(120s)) << name << level;
        std::lock_guard lock(m);
        ASSERT_EQ(passes.size(), 3u) << name << level;
        for (std::size_t k = 0; k < passes.size(); ++k) {
            const int block = 8 >> k;
            int differing = 0;
            for (int y = 0; y < s.height; ++y) {
                for (int x = 0; x < s.width; ++x) {
                    const std::uint8_t* centre =
                        reference.pixel(x / block * block + block / 2, y / block * block + block / 2);
                    differing += std::memcmp(passes[k].pixel(x, y), centre, 3) != 0;
                }
            }
            EXPECT_EQ(differing, 0) << name << level << ", blocks of " << block;
        }
    });
}

// Coarse passes of the sphere fields trace every ray through the BVH and gather each point's
// occluders; those of the seed scenes share gathers as full-resolution passes do (shares_gathers
// in render/render.h).
TEST(FastVsReferenceField, CoarsePassesEqualTheReferenceAtBlockCentres) {
    expect_coarse_passes_equal_reference(sphere_field(400), "400 spheres");
    expect_coarse_passes_equal_reference(sphere_field(3000), "3000 spheres");
    for (const char* file : {"test_all_objects.rt", "valid/valid_bonus_combined.rt"})
        expect_coarse_passes_equal_reference(test::load_scene(test::seed_dir() / file), file);
}

// The images above would not notice every difference of the last bit: with the AVX2 copy
// compiled with -ffp-contract=fast (359 fused multiply-adds) they all still pass. So the test of
// the arithmetic is that no build of the renderer holds a fused multiply-add: -ffp-contract=off
// leaves one vfmaddsub of GCC's vectoriser, hence -mno-fma for the AVX2 copy and RT_NATIVE
// (CMakeLists.txt), and the core uses no std::fma.
TEST(KernelLevels, NoFusedMultiplyAddInTheRenderer) {
    const auto listing =
        std::filesystem::temp_directory_path() / ("rt_fma_listing_" + std::to_string(getpid()) + ".txt");
    const std::string cmd = "objdump -d --no-show-raw-insn '" RT_RENDER_EXE
                            "' | grep -E '\\svfn?m(add|sub)' | head -3 >'" +
                            listing.string() + "'";
    ASSERT_EQ(std::system("objdump --version >/dev/null"), 0) << "objdump (binutils) is needed";
    std::system(cmd.c_str());  // grep's status is 1 when nothing matches
    EXPECT_EQ(test::slurp(listing), "");
    std::filesystem::remove(listing);
}

}  // namespace
}  // namespace rt
