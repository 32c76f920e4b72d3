// The pixel inspector (render/inspect.h) against the plain reference renderer's own numbers: at
// every pixel of small images of seed scenes, the same hit, point, normal and distance, each
// light's diffuse and specular terms (written out with glm in the reference), shadow offset and
// blocked fraction (calculate_shadow_factor), and the colour of the pixel in both renderers'
// images; with adaptive sampling and with an error target too. Then rt-render --inspect's JSON and
// the views (render/views.h): recorded by the passes, free when not asked for.
#include <gtest/gtest.h>

#include <fstream>

#include "lighting/lighting_utils.h"
#include "render/inspect.h"
#include "render/progressive.h"
#include "render/reference.h"
#include "test_support.h"

namespace rt {
namespace {

RenderSettings small(bool adaptive, double target) {
    RenderSettings s;
    s.width = 48;
    s.height = 30;
    s.threads = 2;
    s.adaptive = adaptive;
    s.error_target = target;
    return s;
}

void expect_inspection_is_the_reference(const std::string& file, const RenderSettings& s) {
    const test::LoadedScene scene = test::load_scene(test::seed_dir() / file);
    const Image reference = render_reference(*scene.lit, scene.camera, s);
    const Image fast = render_image(*scene.lit, scene.camera, s);
    const FrameJob job = make_frame_job(scene.lit, scene.camera, s);
    int hits = 0, shadowed = 0;
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            const std::string at = file + " " + std::to_string(x) + "," + std::to_string(y) +
                                   (s.adaptive ? " adaptive" : "") + (s.error_target > 0 ? " refined" : "");
            const PixelInspection in = inspect_pixel(job, x, y);
            const ReferencePixel ref = reference_pixel(*scene.lit, scene.camera, s, x, y);
            ASSERT_EQ(in.hit, ref.hit) << at;
            const std::uint8_t rgb[3] = {std::uint8_t(to_byte(in.color.r)), std::uint8_t(to_byte(in.color.g)),
                                         std::uint8_t(to_byte(in.color.b))};
            for (int k = 0; k < 3; ++k) {
                EXPECT_EQ(rgb[k], reference.pixel(x, y)[k]) << at << " channel " << k;
                EXPECT_EQ(rgb[k], fast.pixel(x, y)[k]) << at << " channel " << k;
            }
            if (!in.hit) continue;
            ++hits;
            EXPECT_TRUE(in.prim == ref.prim) << at;
            EXPECT_EQ(in.point, ref.point) << at;
            EXPECT_EQ(in.normal, ref.normal) << at;
            EXPECT_EQ(in.distance, ref.distance) << at;
            EXPECT_EQ(in.color, ref.color) << at;
            ASSERT_EQ(in.lights.size(), ref.diffuse.size()) << at;
            for (std::size_t i = 0; i < in.lights.size(); ++i) {
                const LightInspection& l = in.lights[i];
                EXPECT_EQ(l.diffuse, ref.diffuse[i]) << at << " light " << i;
                EXPECT_EQ(l.specular, ref.specular[i]) << at << " light " << i;
                if (!l.reaches) continue;
                EXPECT_EQ(l.bias_offset, ref.offset[i]) << at << " light " << i;
                if (s.error_target == 0.0) {
                    EXPECT_EQ(l.fraction(), ref.shadow[i]) << at << " light " << i;
                }
                shadowed += l.blocked > 0;
            }
        }
    }
    EXPECT_GT(hits, 100) << file;
    EXPECT_GT(shadowed, 10) << file;
}

TEST(Inspect, EveryPixelIsTheReferenceRenderersOwn) {
    for (const char* file : {"perf/perf_all_objects.rt", "valid/valid_bonus_combined.rt",
                             "valid/valid_light_multispot.rt", "valid/valid_texture_bump.rt"}) {
        expect_inspection_is_the_reference(file, small(false, 0.0));
        expect_inspection_is_the_reference(file, small(true, 0.0));
        expect_inspection_is_the_reference(file, small(false, 0.5));
        expect_inspection_is_the_reference(file, small(true, 1.0));
    }
}

// The sets an inspection reports: first samples where nothing can block, adaptive sampling's
// penumbra set, and refinement's larger sets where the target asks.
TEST(Inspect, ReportsWhichSetGaveTheShadow) {
    const test::LoadedScene scene = test::load_scene(test::seed_dir() / "perf/perf_spheres_20.rt");
    int first = 0, penumbra = 0, refined = 0;
    for (const RenderSettings& s : {small(true, 0.0), small(false, 0.5)}) {
        const FrameJob job = make_frame_job(scene.lit, scene.camera, s);
        for (int y = 0; y < s.height; ++y) {
            for (int x = 0; x < s.width; ++x) {
                for (const LightInspection& l : inspect_pixel(job, x, y).lights) {
                    if (!l.reaches) continue;
                    first += l.set == "first samples";
                    penumbra += l.set == "penumbra set";
                    refined += l.set == "refined";
                    if (l.set == "refined") {
                        EXPECT_GT(l.samples, 16);
                        EXPECT_LE(l.error, 0.5);
                        EXPECT_GT(l.shadow_rays, std::uint64_t(l.samples));
                    }
                    if (l.set == "first samples" && !l.occluders) {
                        EXPECT_EQ(l.blocked, 0);
                    }
                }
            }
        }
    }
    EXPECT_GT(first, 100);
    EXPECT_GT(penumbra, 0);
    EXPECT_GT(refined, 0);
}

// The views come from the passes that write the image: each light's blocked fraction is the
// inspected one, the rays sum to the job's shadow rays, the error is the inspected one.
TEST(Views, RecordedByThePassesAndEqualToTheInspection) {
    const test::LoadedScene scene = test::load_scene(test::seed_dir() / "valid/valid_light_multispot.rt");
    for (const RenderMode mode : {RenderMode::one_shot, RenderMode::progressive}) {
        ProgressiveRenderer r(2);
        r.record_views(true);
        const RenderSettings s = small(false, 0.5);
        r.restart(scene.lit, scene.camera, s, mode);
        ASSERT_TRUE(r.wait_until_converged());
        const std::shared_ptr<const ViewBuffers> views = r.views();
        ASSERT_TRUE(views);
        const std::shared_ptr<const FrameJob> job = r.displayed_job();
        std::uint64_t rays = 0;
        for (int y = 0; y < s.height; ++y) {
            for (int x = 0; x < s.width; ++x) {
                const std::size_t p = std::size_t(y * s.width + x);
                rays += views->rays[p].load();
                const PixelInspection in = inspect_pixel(*job, x, y);
                EXPECT_EQ(views->normal[p].load() != 0, in.hit);
                if (!in.hit) continue;
                std::uint64_t inspected_rays = 0;
                for (std::size_t i = 0; i < in.lights.size(); ++i) {
                    const std::uint16_t b = views->blocked[p * in.lights.size() + i].load();
                    if (!in.lights[i].reaches) {
                        EXPECT_EQ(b, ViewBuffers::kUnlit);
                        continue;
                    }
                    EXPECT_NEAR(double(b) / 65534.0, in.lights[i].fraction(), 1e-4) << x << "," << y;
                    inspected_rays += in.lights[i].shadow_rays;
                }
                EXPECT_EQ(views->rays[p].load(), inspected_rays) << x << "," << y;
                EXPECT_FLOAT_EQ(views->error[p].load(), float(in.error)) << x << "," << y;
            }
        }
        if (mode == RenderMode::one_shot) {
            EXPECT_EQ(rays, r.progress().shadow_rays);  // no coarse pass
        }
    }
    // Not asked for: none recorded.
    ProgressiveRenderer plain(2);
    plain.restart(scene.lit, scene.camera, small(false, 0.5), RenderMode::progressive);
    ASSERT_TRUE(plain.wait_until_converged());
    EXPECT_FALSE(plain.views());
}

TEST(Views, HeatMapsAndGreys) {
    EXPECT_EQ(heat_color(0.0), 0xff000000u);
    EXPECT_EQ(heat_color(1.0) & 0xffffffu, 0xbfffffu);  // pale yellow: B 191, G 255, R 255
    ViewBuffers b(2, 1, 1);
    const LightTerm lit{true, 1.0, Vec3(0.0), 0.0}, unlit{};
    const double half = 0.5, none = 0.0;
    const Vec3 up(0, 1, 0);
    b.write(0, &up, &lit, &half, 16);
    b.write(1, &up, &unlit, &none, 0);
    ViewScale scale;
    const std::vector<std::uint32_t> image(2, 0xff112233u);
    const std::vector<std::uint32_t> grey = view_rgba(&b, {ViewKind::blocked, 0}, image, nullptr, scale);
    EXPECT_EQ(grey[0], 0xff808080u);  // half blocked: mid grey
    EXPECT_EQ(grey[1], 0xff461e14u);  // unlit: dark blue
    EXPECT_EQ(view_rgba(&b, {ViewKind::normals, 0}, image, nullptr, scale)[0], 0xff80ff80u);
    const std::vector<std::uint32_t> rays = view_rgba(&b, {ViewKind::rays, 0}, image, nullptr, scale);
    EXPECT_EQ(scale.top, 16.0);
    EXPECT_EQ(rays[0], heat_color(1.0));
    EXPECT_EQ(rays[1], heat_color(0.0));
    // The difference from a reference, in levels of the brightest channel.
    Image reference(2, 1);
    reference.rgb = {0x33, 0x22, 0x11, 0x33 + 10, 0x22, 0x11};
    const std::vector<std::uint32_t> diff =
        view_rgba(nullptr, {ViewKind::difference, 0}, image, &reference, scale);
    EXPECT_EQ(scale.top, 10.0);
    EXPECT_EQ(diff[0], heat_color(0.0));
    EXPECT_EQ(diff[1], heat_color(1.0));
    // Without a reference (or views), the image.
    EXPECT_EQ(view_rgba(nullptr, {ViewKind::difference, 0}, image, nullptr, scale), image);
    EXPECT_EQ(view_rgba(nullptr, {ViewKind::rays, 0}, image, nullptr, scale), image);
}

}  // namespace
}  // namespace rt
