// rt-shot as a test drives it: goldens of the window with and without the Controls panel (through
// OSMesa and through EGL, which give the same pixels), the UI at content scale 2, the converged
// window image against rt-render, a slider dragged by scripted mouse input, --set, and which
// libraries the GUI binaries link.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "present/letterbox.h"
#include "render/settings.h"
#include "scene/parser.h"
#include "test_support.h"
#include "ui/layout.h"
#include "window_golden.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

TEST(Letterbox, KeepsTheImageAspectAndCentresIt) {
    EXPECT_EQ(letterbox(640, 400, 640, 400), (ViewRect{0, 0, 640, 400}));     // 1:1, no scaling
    EXPECT_EQ(letterbox(640, 400, 1280, 400), (ViewRect{320, 0, 640, 400}));  // pillarbox
    EXPECT_EQ(letterbox(640, 400, 640, 800), (ViewRect{0, 200, 640, 400}));   // letterbox
    EXPECT_EQ(letterbox(320, 200, 1280, 720), (ViewRect{64, 0, 1152, 720}));  // scaled up
}

// The table's names reach the render settings and the scene alike (--set, the options, the panel).
TEST(SetParameter, SetsEveryTunableName) {
    Scene scene = parse_scene_file((test::source_dir() / "scenes" / "default.rt").string()).scene;
    ASSERT_EQ(scene.lights.size(), 2u);
    RenderSettings s;
    for (const char* set : {"samples=33", "radius=1.5", "bias=0.01", "ambient=0.5", "sampler=seed",
                            "brightness.1=0.2", "brightness=2", "width=64", "height=48", "threads=3"})
        EXPECT_EQ(set_parameter(s, scene, set), "") << set;
    EXPECT_EQ(s.samples, 33);
    EXPECT_EQ(s.radius, 1.5);
    EXPECT_EQ(s.bias, 0.01);
    EXPECT_EQ(s.sampler, Sampler::seed);
    EXPECT_EQ(s.brightness, 2.0);
    EXPECT_EQ(s.width, 64);
    EXPECT_EQ(s.height, 48);
    EXPECT_EQ(s.threads, 3);
    EXPECT_EQ(scene.ambient.ratio, 0.5);
    EXPECT_EQ(scene.lights[1].brightness, 0.2);
    EXPECT_EQ(scene.lights[0].brightness, 0.75);  // the file's value

    const RenderSettings before = s;
    const Scene scene_before = scene;
    for (const char* bad :
         {"samples=0", "samples=1.5", "radius=-1", "ambient=2", "sampler=halton", "brightness.2=0",
          "brightness.x=0", "brightness.0=1.5", "speed=1", "samples", "width=0", "threads=0"}) {
        EXPECT_NE(set_parameter(s, scene, bad), "") << bad;
    }
    EXPECT_EQ(set_parameter(s, scene, "samples=5000"),
              "samples: expected an integer in [1, 4096], found '5000'");
    EXPECT_EQ(s, before);  // a rejected setting changes nothing
    EXPECT_EQ(scene, scene_before);
}

// The parser's limits are the table's: a scene value the table refuses is a parse error.
TEST(SetParameter, TheParserUsesTheTablesRanges) {
    const auto error = [](const std::string& ambient) {
        try {
            parse_scene(
                "A " + ambient + " 255,255,255\nC 0,0,0 0,0,1 70\nL 0,0,0 1 255,255,255\nsp 0,0,5 1 9,9,9\n",
                "t.rt");
        } catch (const SceneError& e) {
            return e.message();
        }
        return std::string();
    };
    EXPECT_EQ(error("0.5"), "");
    EXPECT_EQ(error("1.5"),
              std::string("ambient ratio: expected ") + param::ambient.hard.text + ", found '1.5'");
}

#ifdef RT_SHOT_EXE

using test::ProcessRun;
using test::slurp;

// A number field of a one-line JSON object; -1 when missing.
double json_number(const std::string& json, const std::string& key) {
    const std::size_t at = json.find("\"" + key + "\":");
    return at == std::string::npos ? -1.0 : std::atof(json.c_str() + at + key.size() + 3);
}

class Shot : public test::TempDirTest {
protected:
    // Runs from the seed-scene folder as the other CLI tests do. One llvmpipe thread keeps the
    // load predictable when tests run in parallel (it changes no pixel, docs/gl-stack.md).
    ProcessRun run(const char* exe, const std::string& args) {
        return test::run_in(test::seed_dir(), "LP_NUM_THREADS=1 '" + std::string(exe) + "' " + args, dir_);
    }
    ProcessRun shot(const std::string& args) { return run(RT_SHOT_EXE, args); }
    ProcessRun render(const std::string& args) { return run(RT_RENDER_EXE, args); }
    std::string png(const std::string& name) const { return (dir_ / name).string(); }
    static std::string default_scene() { return (test::source_dir() / "scenes" / "default.rt").string(); }
    // Through both headless GL providers: the same image (byte for byte), and that the golden.
    // `stats` receives the --stats line of the OSMesa run.
    void expect_golden_with_both_providers(const std::string& args, const std::string& name,
                                           test::Panels panels, std::string* stats = nullptr);
};

// The viewport of a --stats line ("viewport":[x,y,w,h]).
PixelRect json_viewport(const std::string& json) {
    PixelRect r;
    const std::size_t at = json.find("\"viewport\":[");
    if (at != std::string::npos)
        std::sscanf(json.c_str() + at, "\"viewport\":[%d,%d,%d,%d]", &r.x, &r.y, &r.width, &r.height);
    return r;
}

// The pixels of `r` in `image`.
Image crop(const Image& image, const PixelRect& r) {
    Image out(r.width, r.height);
    for (int y = 0; y < r.height; ++y)
        std::copy_n(image.pixel(r.x, r.y + y), 3 * std::size_t(r.width), out.pixel(0, y));
    return out;
}

// Goldens of the window at 640x400 (tests/window_golden.h).
void Shot::expect_golden_with_both_providers(const std::string& args, const std::string& name,
                                             test::Panels panels, std::string* stats) {
    Image images[2];
    const char* providers[2] = {"osmesa", "egl"};
    for (int i = 0; i < 2; ++i) {
        const std::string out = png(name + "-" + providers[i] + ".png");
        const ProcessRun r = shot(args + " -o " + out + " --gl " + providers[i] + " --stats");
        ASSERT_EQ(r.exit_code, 0) << providers[i] << ": " << r.err;
        EXPECT_NE(r.out.find(std::string("\"gl\":\"") + providers[i] + "\""), std::string::npos) << r.out;
        images[i] = read_png(out);
        if (i == 0 && stats) *stats = r.out;
    }
    EXPECT_TRUE(images[0] == images[1]) << name << ": OSMesa and EGL differ";
    test::expect_window_golden(images[0], name, panels);
}

// The panels' pixels follow the ImGui version; the ray-traced part beside them is exactly
// rt-render's image of the viewport's size on every version.
TEST_F(Shot, GoldenDefaultSceneWithUi) {
    std::string stats;
    expect_golden_with_both_providers(default_scene() + " --width 640 --height 400 --threads 2",
                                      "shot_default_ui", test::Panels::shown, &stats);
    const PixelRect v = json_viewport(stats);
    ASSERT_EQ(v, (PixelRect{280, 0, 360, 400})) << stats;
    ASSERT_EQ(render(default_scene() + " -o " + png("ref.png") + " --width 360 --height 400").exit_code, 0);
    EXPECT_TRUE(crop(read_png(png("shot_default_ui-osmesa.png")), v) == read_png(png("ref.png")));
}

TEST_F(Shot, GoldenDefaultSceneWithoutUi) {
    expect_golden_with_both_providers(default_scene() + " --width 640 --height 400 --ui off --threads 2",
                                      "shot_default_noui", test::Panels::none);
}

// The Render section's views (render/views.h) and the pixel inspector's tooltip, refined to an
// error target: the surface normals, light 1's blocked fraction, shadow rays per pixel (with its
// scale), the estimated error (with its scale), the difference from a 4096-sample reference, and
// the tooltip at a penumbra pixel of the floor (light 1 refined to 64 samples).
TEST_F(Shot, GoldenViewsAndTheInspector) {
    const std::string base = default_scene() + " --width 640 --height 400 --threads 2 --error-target 0.5";
    for (const char* view : {"normals", "blocked.1", "rays", "error", "difference"}) {
        std::string name = std::string("shot_view_") + view;
        std::replace(name.begin(), name.end(), '.', '_');
        const std::string extra = std::string(view) == "difference" ? " --reference" : "";
        const ProcessRun r = shot(base + " --view " + view + extra + " -o " + png(name + ".png"));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        test::expect_window_golden(read_png(png(name + ".png")), name, test::Panels::shown);
    }
    const ProcessRun r = shot(base + " --inspect 138,215 -o " + png("inspector.png"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    test::expect_window_golden(read_png(png("inspector.png")), "shot_inspector", test::Panels::shown);
    const ProcessRun outside = shot(base + " --inspect 400,10 -o " + png("x.png"));
    EXPECT_EQ(outside.exit_code, 2);
    EXPECT_NE(outside.err.find("--inspect: the pixel is outside the 360x400 image"), std::string::npos)
        << outside.err;
}

// Without --gl, OSMesa is used when its library loads (it does wherever these tests run).
TEST_F(Shot, DefaultProviderIsOsmesa) {
    const ProcessRun r = shot(default_scene() + " -o " + png("x.png") + " --width 64 --height 40 --stats");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"gl\":\"osmesa\""), std::string::npos) << r.out;
}

// Content scale 2, as on a HiDPI display: at twice the window size the Controls panel covers
// twice the pixels in each direction, its text twice as tall. A scene with nothing in view, so
// the panel is all that is not black.
TEST_F(Shot, ScaleTwoDoublesThePanel) {
    const fs::path scene = dir_ / "empty.rt";
    std::ofstream(scene) << "A 0.2 255,255,255\nC 0,0,0 0,0,1 70\nL 0,5,0 0.5 255,255,255\n"
                            "sp 0,0,-100 1 255,255,255\n";
    struct Extent {
        int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // of the non-black pixels
        int title_text_rows = 0;  // rows of bright text in the title bar (19 pixels high at scale 1)
    };
    auto measure = [&](int scale) {
        const std::string out = png("scale" + std::to_string(scale) + ".png");
        const ProcessRun r =
            shot(scene.string() + " -o " + out + " --threads 2 --scale " + std::to_string(scale) +
                 " --width " + std::to_string(640 * scale) + " --height " + std::to_string(400 * scale));
        EXPECT_EQ(r.exit_code, 0) << r.err;
        const Image image = read_png(out);
        Extent e;
        for (int y = 0; y < image.height; ++y) {
            bool text = false;
            for (int x = 0; x < image.width; ++x) {
                const std::uint8_t* p = image.pixel(x, y);
                if (p[0] + p[1] + p[2] == 0) continue;
                e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x), e.y0 = std::min(e.y0, y),
                e.y1 = std::max(e.y1, y);
                text |= y < 19 * scale && p[0] > 200 && p[1] > 200 && p[2] > 200;
            }
            e.title_text_rows += text;
        }
        return e;
    };
    const Extent one = measure(1), two = measure(2);
    // The panel docks at the left edge, the whole window high.
    EXPECT_EQ(one.x0, 0);
    EXPECT_EQ(one.y0, 0);
    EXPECT_EQ(one.x1 + 1, 280);  // its width at scale 1
    EXPECT_EQ(one.y1 + 1, 400);
    EXPECT_EQ(two.x0, 0);
    EXPECT_EQ(two.y0, 0);
    EXPECT_EQ(two.x1 + 1, 2 * (one.x1 + 1));
    EXPECT_EQ(two.y1 + 1, 2 * (one.y1 + 1));
    EXPECT_GE(one.title_text_rows, 8);  // "Controls" at 13 pixels
    EXPECT_NEAR(two.title_text_rows, 2 * one.title_text_rows, 2);
    test::expect_window_golden(read_png(png("scale2.png")), "shot_scale2_ui", test::Panels::shown);
}

// rt-shot loads OSMesa or EGL at run time, so it starts where either is missing; rt-preview gets
// GL through GLFW. Neither links a GL library, and neither contains ImGui's OpenGL3 backend.
TEST_F(Shot, GuiBinariesLinkNoGlLibrary) {
    for (const char* exe : {RT_SHOT_EXE, RT_PREVIEW_EXE}) {
        const ProcessRun needed = run("/usr/bin/env", std::string("readelf -d '") + exe + "'");
        ASSERT_EQ(needed.exit_code, 0) << needed.err;
        ASSERT_NE(needed.out.find("(NEEDED)"), std::string::npos) << needed.out;
        for (const char* library : {"libOSMesa", "libGL.", "libOpenGL", "libGLX", "libEGL"})
            EXPECT_EQ(needed.out.find(library), std::string::npos) << exe << " needs " << library << ":\n"
                                                                   << needed.out;
        const ProcessRun symbols = run("/usr/bin/env", std::string("nm -C '") + exe + "'");
        ASSERT_EQ(symbols.exit_code, 0) << symbols.err;
        EXPECT_NE(symbols.out.find("rt::ImGuiRenderer::render"), std::string::npos);
        EXPECT_EQ(symbols.out.find("ImGui_ImplOpenGL3"), std::string::npos) << exe;
    }
}

// The presenter draws the converged image 1:1 (NEAREST, no stretch), so the window's pixels
// are exactly rt-render's at the same settings.
TEST_F(Shot, ConvergedWindowEqualsRtRender) {
    const std::string size = " --width 160 --height 100";
    ASSERT_EQ(shot(default_scene() + " -o " + png("shot.png") + size +
                   " --ui off --converge --set samples=4 "
                   "--set radius=1.2 --set sampler=seed")
                  .exit_code,
              0);
    ASSERT_EQ(
        render(default_scene() + " -o " + png("ref.png") + size + " --samples 4 --radius 1.2 --sampler seed")
            .exit_code,
        0);
    EXPECT_TRUE(read_png(png("shot.png")) == read_png(png("ref.png")));
}

// Scripted mouse input through the real panel: press on the samples slider's left end, drag to a
// quarter of its width, release. The edit restarts the render with a new LUT, and the result is
// the image that --set gives for the sample count the drag produced (compared in the viewport:
// the panel shows the slider where it was left).
TEST_F(Shot, DraggedSliderMatchesSet) {
    const std::string base = default_scene() + " --width 640 --height 200 --stats";
    const ProcessRun plain = shot(base + " -o " + png("plain.png"));
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    const ProcessRun drag = shot(base + " -o " + png("drag.png") + " --drag-slider samples:0.25");
    ASSERT_EQ(drag.exit_code, 0) << drag.err;

    const int samples = int(json_number(drag.out, "samples"));
    EXPECT_EQ(json_number(plain.out, "samples"), 16);
    EXPECT_GT(samples, 16) << drag.out;  // a quarter of 1..256
    EXPECT_LT(samples, 128) << drag.out;
    EXPECT_GT(json_number(drag.out, "lut_version"), json_number(plain.out, "lut_version")) << drag.out;

    const ProcessRun set = shot(base + " -o " + png("set.png") + " --set samples=" + std::to_string(samples));
    ASSERT_EQ(set.exit_code, 0) << set.err;
    EXPECT_EQ(json_number(set.out, "samples"), samples);
    const PixelRect v = json_viewport(drag.out);
    EXPECT_EQ(v, (PixelRect{280, 0, 360, 200})) << drag.out;  // right of the Controls panel
    EXPECT_EQ(json_viewport(set.out), v);
    EXPECT_TRUE(crop(read_png(png("drag.png")), v) == crop(read_png(png("set.png")), v));
    EXPECT_FALSE(crop(read_png(png("drag.png")), v) == crop(read_png(png("plain.png")), v));
}

TEST_F(Shot, DarkLightsGiveTheAmbientOnlyImage) {
    const std::string size = " --width 160 --height 100";
    ASSERT_EQ(shot(default_scene() + " -o " + png("dark.png") + size +
                   " --ui off --set samples=4 --set brightness.0=0 --set brightness.1=0")
                  .exit_code,
              0);
    ASSERT_EQ(
        render(default_scene() + " -o " + png("ref.png") + size + " --samples 4 --brightness 0").exit_code,
        0);
    const Image dark = read_png(png("dark.png"));
    EXPECT_TRUE(dark == read_png(png("ref.png")));
    // Ambient only: lit but dim (ratio 0.15), no pixel brighter than the ambient term allows.
    int brightest = 0;
    for (const std::uint8_t v : dark.rgb) brightest = std::max(brightest, int(v));
    EXPECT_GT(brightest, 0);
    EXPECT_LT(brightest, 128);
}

TEST_F(Shot, UsageAndSceneErrors) {
    const std::string out = " -o " + png("x.png");
    EXPECT_EQ(shot(default_scene() + out + " --set samples=0").exit_code, 2);
    EXPECT_EQ(shot(default_scene() + out + " --set brightness.9=0").exit_code, 2);
    EXPECT_EQ(shot(default_scene() + out + " --set nothing=1").exit_code, 2);
    EXPECT_EQ(shot(default_scene() + out + " --ui maybe").exit_code, 2);
    const ProcessRun gl = shot(default_scene() + out + " --gl vulkan");
    EXPECT_EQ(gl.exit_code, 2);
    EXPECT_NE(gl.err.find("--gl: expected 'osmesa' or 'egl', found 'vulkan'"), std::string::npos) << gl.err;
    for (const char* scale : {"0", "0.25", "5", "x", "nan", "2x"}) {
        const ProcessRun r = shot(default_scene() + out + " --scale " + scale);
        EXPECT_EQ(r.exit_code, 2) << scale;
        EXPECT_NE(r.err.find("--scale: expected a number in [0.5, 4], found"), std::string::npos) << r.err;
    }
    EXPECT_EQ(shot(default_scene() + out + " --drag-slider nothing:0.5 --width 64 --height 40").exit_code, 2);
    EXPECT_EQ(shot(default_scene()).exit_code, 2);

    const ProcessRun missing_shaders = shot(default_scene() + out + " --shaders '" + png("none") + "'");
    EXPECT_EQ(missing_shaders.exit_code, 1);
    EXPECT_NE(missing_shaders.err.find(png("none")), std::string::npos) << missing_shaders.err;

    const fs::path bad = dir_ / "bad.rt";
    std::ofstream(bad)
        << "A 0.2 255,255,255\nC 0,0,0 0,0,1 70\nL 0,5,0 0.5 255,255,255\nsp 0,0,5 x 255,0,0\n";
    const ProcessRun scene = shot(bad.string() + out);
    EXPECT_EQ(scene.exit_code, 1);
    EXPECT_EQ(scene.err.rfind("Error\n" + bad.string() + ":4:", 0), 0u) << scene.err;
    EXPECT_FALSE(fs::exists(png("x.png")));
}

#endif  // RT_SHOT_EXE

}  // namespace
}  // namespace rt
