// rt-bench as a user runs it: --version and --help, usage errors, stderr with and without --quiet
// when it is not a terminal (the progress line itself is rt-render's, tested in test_cli.cpp).
#include <gtest/gtest.h>

#include "test_support.h"

namespace rt {
namespace {

using BenchRun = test::ProcessRun;

class BenchCli : public test::TempDirTest {
protected:
    BenchRun run(const std::string& args) { return test::run_in(dir_, "'" RT_BENCH_EXE "' " + args, dir_); }
};

TEST_F(BenchCli, VersionAndHelp) {
    const BenchRun v = run("--version");
    EXPECT_EQ(v.exit_code, 0);
    EXPECT_EQ(v.out.rfind("rt-bench (rtpreview) ", 0), 0u) << v.out;
    const BenchRun h = run("--help");
    EXPECT_EQ(h.exit_code, 0);
    EXPECT_EQ(h.out.rfind("Usage: rt-bench [options]\n", 0), 0u) << h.out;
    EXPECT_NE(h.out.find("  --quiet "), std::string::npos) << h.out;
    EXPECT_NE(h.out.find("--micro"), std::string::npos) << h.out;
}

TEST_F(BenchCli, UsageErrorsExitTwo) {
    const std::string tail = "Try 'rt-bench --help'.\n";
    const std::pair<std::string, std::string> cases[] = {
        {"--bogus", "rt-bench: unknown option '--bogus'\n"},
        {"--sweep-size 3", "rt-bench: --sweep-size: expected WxH (each 1..16384), found '3'\n"},
        {"--sweep-size=0x5", "rt-bench: --sweep-size: expected WxH (each 1..16384), found '0x5'\n"},
        {"--scenes nope", "rt-bench: unknown scene 'nope'\n"},
        {"extra", "rt-bench: expected no arguments, found 'extra'\n"},
        {"--out", "rt-bench: --out: expected a value (DIR), found end of arguments\n"},
        {"--write-scene perf_spheres_20",
         "rt-bench: --write-scene: expected NAME:FILE, found 'perf_spheres_20'\n"},
        {"--write-scene mixed:x.rt", "rt-bench: --write-scene: 'mixed' is not a sphere field\n"},
        {"--embree robust,32",
         "rt-bench: Embree configuration: expected robust, low, medium, high, builtin, user, 1, 4, 8, 16, "
         "stream or float, found '32'\n"},
    };
    for (const auto& [args, message] : cases) {
        const BenchRun r = run(args);
        EXPECT_EQ(r.exit_code, 2) << args;
        EXPECT_EQ(r.err, message + tail) << args;
        EXPECT_EQ(r.out, "") << args;
    }
}

// The field rt-bench parses as spheres_<N>_<L>L_file, written for other programs to read.
TEST_F(BenchCli, WritesTheFieldItParses) {
    const BenchRun r = run("--write-scene spheres_1k_2L:field.rt");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out + r.err, "");
    const ParsedScene p = parse_scene_file((dir_ / "field.rt").string());
    EXPECT_EQ(p.scene.spheres.size(), 1000u);
    EXPECT_EQ(p.scene.lights.size(), 2u);
    EXPECT_EQ(p.scene.planes.size(), 1u);
}

// Not a terminal: a line per scene and a closing line, or nothing at all with --quiet; the
// report on stdout is the same.
TEST_F(BenchCli, QuietLeavesStderrEmpty) {
    const std::string args = "--no-speed --sweep-scenes spheres_100_1L --sweep-size 8x5";
    const BenchRun loud = run(args + " --out loud");
    ASSERT_EQ(loud.exit_code, 0) << loud.err;
    EXPECT_EQ(loud.err.rfind("sweep: spheres_100_1L (reference ", 0), 0u) << loud.err;
    EXPECT_NE(loud.err.find("rt-bench: "), std::string::npos) << loud.err;
    EXPECT_EQ(loud.err.find('\r'), std::string::npos) << "no progress line off a terminal";
    EXPECT_NE(loud.out.find("spheres_100_1L"), std::string::npos) << loud.out;
    const BenchRun quiet = run(args + " --out quiet --quiet");
    ASSERT_EQ(quiet.exit_code, 0);
    EXPECT_EQ(quiet.err, "");
    EXPECT_TRUE(std::filesystem::is_regular_file(dir_ / "quiet" / "report.md"));
}

}  // namespace
}  // namespace rt
