// rt-render as a user runs it: exit codes, error output, atomic PNG, --stats, --help.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "test_support.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

struct CliRun {
    int exit_code = -1;
    std::string out, err;
};

using test::slurp;

class RenderCli : public test::TempDirTest {
protected:
    // Runs rt-render with `args` in the seed folder; `prefix` goes before it (e.g. "taskset -c 0").
    CliRun run(const std::string& args, const std::string& prefix = "") {
        const std::string cmd = std::string("cd '") + test::seed_dir().string() + "' && " + prefix +
                                " '" RT_RENDER_EXE "' " + args + " >'" + (dir_ / "out.txt").string() +
                                "' 2>'" + (dir_ / "err.txt").string() + "'";
        const int status = std::system(cmd.c_str());
        CliRun r;
        r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.out = slurp(dir_ / "out.txt");
        r.err = slurp(dir_ / "err.txt");
        return r;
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

TEST_F(RenderCli, SceneErrorExitsOneWithPlaceAndNoOutput) {
    const std::string png = (dir_ / "c.png").string();
    const std::string bad = scene("invalid/invalid_color_range.rt");
    const CliRun r = run(bad + " -o " + png);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("Error\n" + bad + ":8:", 0), 0u) << r.err;
    EXPECT_TRUE(outputs().empty());
}

TEST_F(RenderCli, MissingBumpMapIsASceneErrorNamingThePath) {
    const std::string png = (dir_ / "d.png").string();
    const std::string bad = scene("invalid/invalid_bump_nonexistent.rt");
    const CliRun r = run(bad + " -o " + png);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("Error\n" + bad + ":4:", 0), 0u) << r.err;
    EXPECT_NE(r.err.find("/nonexistent/path.xpm"), std::string::npos) << r.err;
    EXPECT_TRUE(outputs().empty());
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
          ok + " -o x.png --set ambient=2", ok + " -o x.png --set brightness.9=1", std::string("-- -o x.png")}) {
        const CliRun r = run(args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_NE(r.err.find("Try 'rt-render --help'"), std::string::npos) << args;
    }
    EXPECT_TRUE(outputs().empty());
}

TEST_F(RenderCli, HelpListsEveryOption) {
    const CliRun r = run("--help");
    EXPECT_EQ(r.exit_code, 0);
    for (const char* opt : {"--width", "--height", "--samples", "--radius", "--bias", "--brightness",
                            "--sampler", "--threads", "--stats", "-o", "--set", "--version", "--progressive"}) {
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
    EXPECT_NE(one.out.find("\"cpus\":1}"), std::string::npos) << one.out;
    const CliRun more = run("--stats " + ok + " -o " + png + " --width 16 --height 8 --threads 3");
    EXPECT_NE(more.out.find("\"threads\":3,"), std::string::npos) << more.out;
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
    ASSERT_EQ(run(scene_file + " -o " + one + " --width 120 --height 80").exit_code, 0);
    const CliRun r = run(scene_file + " -o " + prog + " --width 120 --height 80 --progressive --stats");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(slurp(one), slurp(prog));
    EXPECT_NE(r.out.find("\"mode\":\"progressive\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"passes\":4,"), std::string::npos) << r.out;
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
    EXPECT_EQ(names,
              (std::vector<std::string>{"pass-000.png", "pass-001.png", "pass-002.png", "pass-003.png"}));
    EXPECT_EQ(read_png((passes / "pass-003.png").string()), read_png(out));
    EXPECT_NE(read_png((passes / "pass-000.png").string()), read_png(out));
}

}  // namespace
}  // namespace rt
