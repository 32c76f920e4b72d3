// rt-render as a user runs it: exit codes, error output, atomic PNG, --stats, --help.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "render/kernel_dispatch.h"
#include "test_support.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

using test::slurp;
using CliRun = test::ProcessRun;

class RenderCli : public test::TempDirTest {
protected:
    // Runs rt-render with `args` in the seed folder; `prefix` goes before it (e.g. "taskset -c 0").
    CliRun run(const std::string& args, const std::string& prefix = "") {
        return test::run_in(test::seed_dir(), prefix + " '" RT_RENDER_EXE "' " + args, dir_);
    }
    std::string scene(const std::string& rel) { return (test::seed_dir() / rel).string(); }
    std::string write_scene(const std::string& text) {
        const fs::path p = dir_ / "scene.rt";
        std::ofstream(p) << text;
        return p.string();
    }
    // Files in the output folder other than the captured stdout/stderr.
    std::vector<std::string> outputs() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(dir_)) {
            const std::string n = e.path().filename().string();
            if (n != "out.txt" && n != "err.txt" && n != "scene.rt") names.push_back(n);
        }
        return names;
    }
    // rt-render of the broken seed scene `rel` to the image `png`: exit 1, stderr beginning
    // "Error\n<file>:<line>:" and no file written. The run, for further checks.
    CliRun expect_scene_error(const std::string& rel, int line, const std::string& png) {
        const std::string bad = scene(rel);
        const CliRun r = run(bad + " -o " + (dir_ / png).string());
        EXPECT_EQ(r.exit_code, 1);
        EXPECT_EQ(r.err.rfind("Error\n" + bad + ":" + std::to_string(line) + ":", 0), 0u) << r.err;
        EXPECT_TRUE(outputs().empty());
        return r;
    }
};

TEST_F(RenderCli, RendersAPngAndPrintsStats) {
    const std::string png = (dir_ / "a.png").string();
    const CliRun r =
        run(scene("valid/valid_bonus_combined.rt") + " -o " + png + " --width 64 --height 40 --stats");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const Image img = read_png(png);
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.height, 40);
    for (const char* key : {"\"render_ms\":", "\"build_ms\":", "\"primary_rays\":2560,", "\"shadow_rays\":",
                            "\"width\":64,", "\"height\":40,", "\"samples\":16,", "\"threads\":"}) {
        EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
    }
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
    EXPECT_EQ(outputs(), std::vector<std::string>{"a.png"});  // no temporary left behind
}

TEST_F(RenderCli, SameImageAsTheLibrary) {
    const std::string png = (dir_ / "b.png").string();
    ASSERT_EQ(run(scene("perf/perf_spheres_20.rt") + " -o " + png +
                  " --width 80 --height 50 --sampler seed"
                  " --samples 9 --radius 1.5 --bias 0.002 --brightness 0.5 --threads 2")
                  .exit_code,
              0);
    RenderSettings s;
    s.width = 80;
    s.height = 50;
    s.sampler = Sampler::seed;
    s.samples = 9;
    s.radius = 1.5;
    s.bias = 0.002;
    s.brightness = 0.5;
    EXPECT_EQ(read_png(png), test::render_file(scene("perf/perf_spheres_20.rt"), s));
}

TEST_F(RenderCli, AdaptiveIsTheLibrarysAdaptiveImage) {
    const std::string png = (dir_ / "d.png").string();
    const CliRun r = run(scene("perf/perf_spheres_20.rt") + " -o " + png +
                         " --width 80 --height 50 --samples 4 --radius 1.5 --adaptive --stats");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"adaptive\":true,"), std::string::npos) << r.out;
    RenderSettings s;
    s.width = 80;
    s.height = 50;
    s.samples = 4;
    s.radius = 1.5;
    s.adaptive = true;
    const Image adaptive = test::render_file(scene("perf/perf_spheres_20.rt"), s);
    EXPECT_EQ(read_png(png), adaptive);
    s.adaptive = false;
    EXPECT_GT(
        compare_images(adaptive, test::render_file(scene("perf/perf_spheres_20.rt"), s)).differing_pixels, 0);
}

TEST_F(RenderCli, SceneErrorExitsOneWithPlaceAndNoOutput) {
    expect_scene_error("invalid/invalid_color_range.rt", 8, "c.png");
}

TEST_F(RenderCli, MissingBumpMapIsASceneErrorNamingThePath) {
    const CliRun r = expect_scene_error("invalid/invalid_bump_nonexistent.rt", 4, "d.png");
    EXPECT_NE(r.err.find("/nonexistent/path.xpm"), std::string::npos) << r.err;
}

TEST_F(RenderCli, ExistingOutputSurvivesAFailedRender) {
    const fs::path png = dir_ / "keep.png";
    std::ofstream(png) << "old";
    EXPECT_EQ(run(scene("invalid/invalid_fov_zero.rt") + " -o " + png.string()).exit_code, 1);
    EXPECT_EQ(slurp(png), "old");
}

TEST_F(RenderCli, UnwritableOutputFailsCleanly) {
    const CliRun r = run(scene("valid/valid_smoke_simple.rt") + " -o " +
                         (dir_ / "no" / "such" / "x.png").string() + " --width 8 --height 8");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("Error\n", 0), 0u);
    EXPECT_FALSE(fs::exists(dir_ / "no"));
}

TEST_F(RenderCli, UsageErrorsExitTwo) {
    const std::string ok = scene("valid/valid_smoke_simple.rt");
    for (const std::string& args :
         {std::string(""), ok, ok + " -o", ok + " -o x.png --width 0", ok + " -o x.png --width abc",
          ok + " -o x.png --samples 1.5", ok + " -o x.png --sampler nope", ok + " -o x.png --frobnicate",
          ok + " " + ok + " -o x.png", ok + " -o x.png --radius -1", ok + " -o x.exr", ok + " -o x",
          ok + " -o x.png --stats=yes", ok + " -o x.png --width=", ok + " -o x.png --set ambient",
          ok + " -o x.png --set ambient=2", ok + " -o x.png --set brightness.9=1",
          std::string("-- -o x.png")}) {
        const CliRun r = run(args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_NE(r.err.find("Try 'rt-render --help'"), std::string::npos) << args;
    }
    EXPECT_TRUE(outputs().empty());
}

TEST_F(RenderCli, HelpListsEveryOption) {
    const CliRun r = run("--help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* opt :
         {"--width", "--height", "--samples", "--radius", "--bias", "--brightness", "--sampler", "--threads",
          "--stats", "-o", "--set", "--version", "--progressive", "--check", "--no-warnings"}) {
        EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
    }
    for (std::size_t start = 0, end; start < r.out.size(); start = end + 1) {
        end = r.out.find('\n', start);
        EXPECT_LE(end - start, 79u) << r.out.substr(start, end - start);  // wrapped for a terminal
    }
}

// The worker count follows the CPUs the process may use; more may be asked for, and --stats says
// both.
TEST_F(RenderCli, ThreadsFollowTheAffinityMask) {
    const std::string ok = scene("valid/valid_smoke_simple.rt"), png = (dir_ / "a.png").string();
    const CliRun one = run("--stats " + ok + " -o " + png + " --width 16 --height 8", "taskset -c 0");
    ASSERT_EQ(one.exit_code, 0) << one.err;
    EXPECT_NE(one.out.find("\"threads\":1,"), std::string::npos) << one.out;
    EXPECT_NE(one.out.find("\"cpus\":1,"), std::string::npos) << one.out;
    const CliRun more = run("--stats " + ok + " -o " + png + " --width 16 --height 8 --threads 3");
    EXPECT_NE(more.out.find("\"threads\":3,"), std::string::npos) << more.out;
}

// RT_ISA chooses the level of the hot kernels and --stats names it; each available level renders
// the same image. An unknown level, or one the build or CPU lacks, is an error.
TEST_F(RenderCli, RtIsaChoosesTheKernelsAndStatsNameThem) {
    const std::string ok = scene("test_all_objects.rt") + " --width 48 --height 30 --samples 5";
    std::string first_png;
    for (IsaLevel level : available_isa_levels()) {
        const std::string name(isa_name(level)), png = (dir_ / (name + ".png")).string();
        const CliRun r = run("--stats " + ok + " -o " + png, "RT_ISA=" + name);
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_NE(r.out.find("\"isa\":\"" + name + "\"}"), std::string::npos) << r.out;
        if (first_png.empty()) first_png = png;
        EXPECT_EQ(slurp(png), slurp(first_png)) << name;
    }
    const CliRun unknown = run(ok + " -o " + (dir_ / "x.png").string(), "RT_ISA=sse9");
    EXPECT_EQ(unknown.exit_code, 1);
    EXPECT_EQ(unknown.err, "Error\nRT_ISA=sse9: expected base or avx2\n");
    EXPECT_FALSE(fs::exists(dir_ / "x.png"));
    if (available_isa_levels().size() == 1) {  // RT_NATIVE, another compiler, or a CPU without AVX2
        const CliRun missing = run(ok + " -o " + (dir_ / "x.png").string(), "RT_ISA=avx2");
        EXPECT_EQ(missing.exit_code, 1);
        EXPECT_EQ(missing.err, "Error\nRT_ISA=avx2: this build or CPU has no such kernels (it has base)\n");
    }
}

// Many warnings of one kind: the first three, then one line that counts them all (as the window's
// Scene panel lists them).
TEST_F(RenderCli, ManyWarningsOfOneKindAreCounted) {
    std::string text = "A 0.2 255,255,255\nC 0,5,-50 0,0,1 60\nL 0,50,0 1 255,255,255\n";
    for (int i = 0; i < 1234; ++i)
        text += "sp " + std::to_string(i % 30) + ",0," + std::to_string(200 + i) + " 0.001 200,0,0\n";
    const std::string file = write_scene(text);
    const CliRun r = run(file + " --check");
    EXPECT_EQ(r.exit_code, 0);
    const std::string tiny = ": warning: sphere is smaller than a pixel at 1280x720 (";
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 4) << r.err;
    EXPECT_EQ(r.err.find(file + ":4:1" + tiny), 0u) << r.err;
    EXPECT_NE(r.err.find("\n" + file + ":5:1" + tiny), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\n" + file + ":6:1" + tiny), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\n" + file + ": warning: 1,234 spheres are smaller than a pixel at 1280x720\n"),
              std::string::npos)
        << r.err;
}

// Long work says how far it is, on a terminal only (script(1) gives the render one); --quiet and a
// pipe get nothing extra.
TEST_F(RenderCli, ProgressOnATerminalOnly) {
    const std::string png = (dir_ / "a.png").string();
    // Several seconds on one thread (3.6 s on an AMD EPYC of 2026; the progress line starts after
    // one): wide penumbrae, many samples, 4K.
    const std::string slow = scene("perf/perf_all_objects.rt") + " -o " + png +
                             " --width 3840 --height 2160 --samples 1024 --radius 3 --threads 1";
    const fs::path log = dir_ / "tty.txt";
    // script(1) runs the render on a pseudo-terminal and keeps what it printed in `log`.
    auto on_terminal = [&](const std::string& args) {
        return run(
            "", "script -qec \"'" RT_RENDER_EXE "' " + args + "\" '" + log.string() + "' >/dev/null 2>&1 #");
    };
    const CliRun tty = on_terminal(slow);
    ASSERT_EQ(tty.exit_code, 0) << tty.err;
    const std::string shown = slurp(log);
    EXPECT_NE(shown.find("rt-render: pass 1 of 1, "), std::string::npos) << shown;
    EXPECT_NE(shown.find("s left"), std::string::npos) << shown;
    const CliRun quiet = on_terminal(slow + " --quiet");
    EXPECT_EQ(slurp(log).find("rt-render: pass"), std::string::npos) << slurp(log);
    EXPECT_EQ(quiet.exit_code, 0);
    const CliRun piped = run(scene("perf/perf_all_objects.rt") + " -o " + png +
                             " --width 1920 --height 1080 --samples 512 --radius 3");
    EXPECT_EQ(piped.exit_code, 0);
    EXPECT_EQ(piped.err, "");
}

TEST_F(RenderCli, VersionNamesTheProgramAndTheProject) {
    const CliRun r = run("--version");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out.rfind("rt-render (rtpreview) ", 0), 0u) << r.out;
}

// GNU conventions: --name=value, -- before operands, - for standard output, the format from the
// extension.
TEST_F(RenderCli, OptionSpellingsAndOutputFormats) {
    const std::string small = " --width=24 --height 16 --samples=4";
    const std::string ok = scene("valid/valid_smoke_simple.rt");
    const std::string png = (dir_ / "a.png").string();
    ASSERT_EQ(run(ok + " -o " + png + small).exit_code, 0);
    const Image reference = read_png(png);
    EXPECT_EQ(reference.width, 24);

    ASSERT_EQ(run("-o " + (dir_ / "b.png").string() + small + " -- " + ok).exit_code, 0);
    EXPECT_EQ(read_png((dir_ / "b.png").string()), reference);

    const CliRun stdout_png = run(ok + " -o -" + small);
    ASSERT_EQ(stdout_png.exit_code, 0) << stdout_png.err;
    EXPECT_EQ(stdout_png.out, slurp(png));  // the same PNG bytes
    EXPECT_FALSE(fs::exists(test::seed_dir() / "-"));

    for (const char* ext : {"bmp", "tga", "ppm", "BMP"}) {
        const std::string file = (dir_ / (std::string("c.") + ext)).string();
        ASSERT_EQ(run(ok + " -o " + file + small).exit_code, 0) << ext;
        EXPECT_EQ(read_png(file), reference) << ext;  // stb reads all three losslessly
    }
    const std::string jpg = (dir_ / "d.jpg").string();
    ASSERT_EQ(run(ok + " -o " + jpg + small).exit_code, 0);
    EXPECT_EQ(slurp(jpg).substr(0, 3), "\xFF\xD8\xFF");  // a JPEG (lossy: compared by its header)
    const Image decoded = read_png(jpg);
    EXPECT_LT(compare_images(decoded, reference).rmse, 8.0);

    // --set reaches the scene: a zero ambient and no light leave only black.
    const std::string dark = (dir_ / "dark.png").string();
    ASSERT_EQ(run(ok + " -o " + dark + small + " --set ambient=0 --brightness 0").exit_code, 0);
    const Image black = read_png(dark);
    EXPECT_TRUE(std::all_of(black.rgb.begin(), black.rgb.end(), [](std::uint8_t c) { return c == 0; }));
}

// A scene without objects renders the background: black at every size, one-shot or progressive.
TEST_F(RenderCli, SceneWithoutObjectsRendersBlack) {
    const std::string empty = write_scene("A 0.5 255,255,255\nC 0,0,0 0,0,1 70\nL 0,5,5 1 255,255,255\n");
    for (const char* size : {"1 --height 1", "7 --height 3", "64 --height 40"}) {
        for (const char* mode : {"", " --progressive"}) {
            const std::string png = (dir_ / "empty.png").string();
            const CliRun r = run(empty + " -o " + png + " --width " + size + mode);
            ASSERT_EQ(r.exit_code, 0) << size << mode << ": " << r.err;
            EXPECT_EQ(r.err, "");  // no warning either
            const Image img = read_png(png);
            EXPECT_EQ(std::count(img.rgb.begin(), img.rgb.end(), 0), std::ptrdiff_t(img.rgb.size()))
                << size << mode;
            fs::remove(png);
        }
    }
}

TEST_F(RenderCli, MissingSceneFileIsASceneError) {
    const CliRun r = run((dir_ / "missing.rt").string() + " -o " + (dir_ / "x.png").string());
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("Error\n", 0), 0u);
    EXPECT_NE(r.err.find("missing.rt"), std::string::npos);
}

}  // namespace
}  // namespace rt

namespace rt {
namespace {

TEST_F(RenderCli, ProgressiveOutputEqualsOneShotByteForByte) {
    const std::string one = (dir_ / "one.png").string(), prog = (dir_ / "prog.png").string();
    const std::string scene_file = scene("valid/valid_bonus_combined.rt");
    // 64 samples, 32 per light: a coarse pass, [0,16), then [16,32) on the pixels kept open.
    const std::string size = " --width 120 --height 80 --samples 64";
    ASSERT_EQ(run(scene_file + " -o " + one + size).exit_code, 0);
    const CliRun r = run(scene_file + " -o " + prog + size + " --progressive --stats");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(slurp(one), slurp(prog));
    EXPECT_NE(r.out.find("\"mode\":\"progressive\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"passes\":3,"), std::string::npos) << r.out;
}

TEST_F(RenderCli, DumpPassesWritesEveryPass) {
    const fs::path passes = dir_ / "passes";
    const std::string out = (dir_ / "final.png").string();
    const CliRun r = run(scene("perf/perf_all_objects.rt") + " -o " + out +
                         " --width 64 --height 48 --dump-passes " + passes.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(passes)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"pass-000.png", "pass-001.png"}));  // coarse, [0,16)
    EXPECT_EQ(read_png((passes / "pass-001.png").string()), read_png(out));
    EXPECT_NE(read_png((passes / "pass-000.png").string()), read_png(out));
}

}  // namespace
}  // namespace rt

// The scene doctor through rt-render: warnings on stderr before a render, --check, --no-warnings.
namespace rt {
namespace {

const char* const kUs02Warnings =
    "valid/valid_us02_parse.rt:3:1: warning: camera lies in the plane on line 6; the plane is seen edge on, "
    "so "
    "it is missing from the image or drawn wrongly\n"
    "valid/valid_us02_parse.rt:3:1: warning: no object is in view: each lies behind the camera, outside its "
    "70 "
    "degree field of view or edge on; the image is all background (black)\n"
    "valid/valid_us02_parse.rt:4:1: warning: light lies in the plane on line 6; it reaches the plane only at "
    "grazing angles\n";

TEST_F(RenderCli, CheckPrintsTheWarningsAndNothingElse) {
    const CliRun r = run("valid/valid_us02_parse.rt --check");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, kUs02Warnings);
    EXPECT_EQ(r.out, "");
    // -o and --stats change nothing: no image, no statistics.
    const CliRun o = run("valid/valid_us02_parse.rt --check --stats -o " + (dir_ / "x.png").string());
    EXPECT_EQ(o.exit_code, 0);
    EXPECT_EQ(o.err, kUs02Warnings);
    EXPECT_EQ(o.out, "");
    EXPECT_TRUE(outputs().empty());
}

TEST_F(RenderCli, CheckOfASceneWithoutWarningsIsSilent) {
    for (const char* file : {"valid/valid_smoke_simple.rt", "perf/perf_all_objects.rt"}) {
        const CliRun r = run(std::string(file) + " --check");
        EXPECT_EQ(r.exit_code, 0) << file;
        EXPECT_EQ(r.err, "") << file;
        EXPECT_EQ(r.out, "") << file;
    }
    const CliRun quiet = run("valid/valid_us02_parse.rt --check --no-warnings");
    EXPECT_EQ(quiet.exit_code, 0);
    EXPECT_EQ(quiet.err + quiet.out, "");
}

TEST_F(RenderCli, CheckOfABrokenSceneExitsOneWithTheErrorOnly) {
    const CliRun r = run("invalid/invalid_color_range.rt --check");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("Error\ninvalid/invalid_color_range.rt:8:", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
    EXPECT_EQ(r.out, "");
    // --check loads the bump maps: a missing one is the scene's error.
    const CliRun bump = run("invalid/invalid_bump_nonexistent.rt --check");
    EXPECT_EQ(bump.exit_code, 1);
    EXPECT_EQ(bump.err.rfind("Error\ninvalid/invalid_bump_nonexistent.rt:4:", 0), 0u) << bump.err;
    EXPECT_EQ(run("--check").exit_code, 2);  // still needs a scene
}

TEST_F(RenderCli, CheckMeasuresPixelsAtTheRequestedSize) {
    const std::string scene_file = (test::source_dir() / "tests/diagnose/near_small.rt").string();
    EXPECT_EQ(run(scene_file + " --check").err, "");
    EXPECT_EQ(run(scene_file + " --check --width 320 --height 180").err,
              scene_file +
                  ":5:1: warning: sphere is smaller than a pixel at 320x180 (0.41 x 0.41 pixels); it covers "
                  "at most one pixel\n");
}

TEST_F(RenderCli, RenderPrintsTheWarningsFirstAndKeepsItsExitStatus) {
    const std::string png = (dir_ / "us02.png").string();
    const CliRun r = run("valid/valid_us02_parse.rt -o " + png + " --width 32 --height 20 --stats");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, kUs02Warnings);
    EXPECT_EQ(r.out.rfind("{\"render_ms\":", 0), 0u) << r.out;  // stdout holds the statistics only
    EXPECT_EQ(read_png(png).width, 32);
    fs::remove(png);
    const CliRun quiet = run("valid/valid_us02_parse.rt -o " + png + " --width 32 --height 20 --no-warnings");
    EXPECT_EQ(quiet.exit_code, 0);
    EXPECT_EQ(quiet.err, "");
    EXPECT_EQ(read_png(png).width, 32);
}

// --inspect X,Y: one JSON line per pixel, the object and light lines of the file, the shadow's
// samples; -o is optional then.
TEST_F(RenderCli, InspectPrintsWhyAPixelLooksAsItDoes) {
    const std::string file = write_scene(
        "A 0.2 255,255,255\nC 0,1,-10 0,0,1 60\nL -6,8,-4 0.8 255,255,255\nsp 0,1,0 2 200,40,40\n"
        "pl 0,0,0 0,1,0 90,90,90\n");
    std::string args = file + " --width 64 --height 40 --inspect 32,20";
    for (int y = 23; y < 28; ++y) {
        for (int x = 0; x < 64; ++x) args += " --inspect " + std::to_string(x) + "," + std::to_string(y);
    }
    const CliRun r = run(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_EQ(
        line.rfind("{\"pixel\":[32,20],\"hit\":true,\"object\":{\"kind\":\"sphere\",\"index\":0,\"line\":4},",
                   0),
        0u)
        << line;
    EXPECT_NE(line.find("{\"light\":0,\"line\":3,\"visible\":true,"), std::string::npos) << line;
    EXPECT_NE(line.find("\"samples\":16,\"set\":\"first samples\""), std::string::npos) << line;
    // On the plane, the sphere's umbra: every sample blocked, the ambient alone.
    bool umbra = false;
    while (std::getline(lines, line)) {
        if (line.find("\"kind\":\"plane\",\"index\":0,\"line\":5") == std::string::npos) continue;
        if (line.find("\"blocked\":1,\"blocked_samples\":16,\"samples\":16") == std::string::npos) continue;
        umbra = true;
        EXPECT_NE(line.find("\"rgb\":[18,18,18]"), std::string::npos) << line;  // 0.2 * 90
        EXPECT_NE(line.find("\"occluders\":true"), std::string::npos) << line;
    }
    EXPECT_TRUE(umbra) << r.out;
    EXPECT_TRUE(outputs().empty());  // no image without -o

    const CliRun outside = run(file + " --width 64 --height 40 --inspect 64,0");
    EXPECT_EQ(outside.exit_code, 2);
    EXPECT_NE(outside.err.find("--inspect: pixel 64,0 is outside the 64x40 image"), std::string::npos)
        << outside.err;
    const CliRun bad = run(file + " --inspect 3");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("--inspect: expected X,Y (pixel column and row from 0), found '3'"),
              std::string::npos)
        << bad.err;
}

TEST_F(RenderCli, ErrorTargetAndViews) {
    const std::string png = (dir_ / "rays.png").string();
    const CliRun r = run("valid/valid_light_multispot.rt -o " + png +
                         " --width 80 --height 50 --error-target 0.5 --view rays --stats --no-warnings");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"error_target\":0.5,"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"above_target\":0,"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("\"refine_steps\":0}"), std::string::npos) << r.out;
    const Image rays = read_png(png);
    EXPECT_EQ(rays.width, 80);
    const CliRun bad = run("perf/perf_spheres_20.rt -o " + png + " --view shadows");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("--view: expected image, normals, blocked.N, rays or error, found 'shadows'"),
              std::string::npos)
        << bad.err;
}

}  // namespace
}  // namespace rt
