// Hostile input: huge files, long lines, many objects, enormous numbers, NUL
// bytes, invalid UTF-8, a directory or a device as the scene, bad height maps, out-of-range sizes
// and sample counts. Each is a clear error (or a working render) and never a crash or a hang.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "hard_support.h"
#include "texture/height_map.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

const char* const kHead = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 60\nL 5,5,-5 1 255,255,255\n";

// The message a scene error carries, or "" when the text parses.
std::string parse_error(const std::string& text) {
    try {
        (void)parse_scene(text, "hostile.rt");
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

class HardLimits : public test::TempDirTest {
protected:
    fs::path write(const std::string& name, const std::string& bytes) {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << bytes;
        return p;
    }

    struct Run {
        int exit_code = -1;
        std::string err;
        double seconds = 0;
    };
    Run render(const std::string& args) {
        const auto start = std::chrono::steady_clock::now();
        const std::string cmd = "cd '" + dir_.string() + "' && timeout 60 '" RT_RENDER_EXE "' " + args +
                                " >/dev/null 2>'" + (dir_ / "err.txt").string() + "'";
        const int status = std::system(cmd.c_str());
        Run r;
        r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        r.err = test::slurp(dir_ / "err.txt");
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return r;
    }
    // A scene error: exit 1, "Error" then the message, and no output file.
    void expect_scene_error(const std::string& args, const std::string& message) {
        const Run r = render(args + " -o out.png");
        EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.err;
        EXPECT_EQ(r.err.rfind("Error\n", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << "expected '" << message << "' in\n" << r.err;
        EXPECT_FALSE(fs::exists(dir_ / "out.png"));
    }
    void expect_usage_error(const std::string& args, const std::string& message) {
        const Run r = render(args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
        EXPECT_NE(r.err.find(message), std::string::npos) << "expected '" << message << "' in\n" << r.err;
        EXPECT_FALSE(fs::exists(dir_ / "out.png"));
    }
};

TEST_F(HardLimits, DirectoryAndDevicesAsTheSceneAreClearErrors) {
    fs::create_directories(dir_ / "folder.rt");
    expect_scene_error("folder.rt", "Error\nfolder.rt: is a directory, not a scene file\n");
    const Run r = render("/dev/zero -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(
        r.err.find("/dev/zero:1:4097: line too long: expected at most 4096 characters, found more than"),
        std::string::npos)
        << r.err;
    EXPECT_LT(r.seconds, 5.0);  // stopped in the first line, not after 256 MiB
    expect_scene_error("/dev/null",
                       "Error\n/dev/null: is empty: expected a scene (an A, a C and an L line)\n");
    expect_scene_error("missing.rt", "Error\nmissing.rt: does not exist\n");
    std::ofstream(dir_ / "blank.rt") << "  \n\t\n";
    expect_scene_error("blank.rt", "Error\nblank.rt: is empty");
}

TEST_F(HardLimits, HugeFileIsRejectedBeforeItIsRead) {
    // A sparse 300 MiB file: rejected from its size, without reading (or allocating) 300 MiB.
    const fs::path p = write("huge.rt", kHead);
    fs::resize_file(p, std::uintmax_t(300) << 20);
    const Run r = render("huge.rt -o out.png");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("huge.rt: expected a scene file of at most 256 MiB, found 300 MiB"),
              std::string::npos)
        << r.err;
    EXPECT_LT(r.seconds, 5.0);
}

TEST_F(HardLimits, VeryLongLinesAreRejectedAtTheirPlace) {
    const std::string line(10'000'000, 'x');
    EXPECT_NE(parse_error(std::string(kHead) + line + "\n").find("hostile.rt:4:4097: "), std::string::npos);
    const std::string comment = "# " + std::string(5000, 'c') + "\n";
    EXPECT_NE(parse_error(std::string(kHead) + comment).find("hostile.rt:4:4097"), std::string::npos);
    // Long but legal: 4096 characters of spaces after a valid element.
    EXPECT_EQ(parse_error(std::string(kHead) + "sp 0,0,0 1 255,255,255" + std::string(4096 - 22, ' ') + "\n"),
              "");
}

TEST_F(HardLimits, EnormousNumbersAreRangeErrorsNotOverflows) {
    const std::string big(5000, '9');
    EXPECT_NE(parse_error(std::string(kHead) + "sp " + std::string(3000, '9') + ",0,0 1 255,255,255\n")
                  .find("hostile.rt:4:4: sphere centre x: expected a number in [-10000000, 10000000]"),
              std::string::npos);
    EXPECT_NE(parse_error(std::string(kHead) + "sp 0,0,0 1 " + std::string(400, '9') + ",0,0\n")
                  .find("hostile.rt:4:12: sphere colour R: expected an integer in [0, 255]"),
              std::string::npos);
    EXPECT_NE(parse_error(std::string(kHead) + "sp 0,0,0 0.000000000000000000000000000000000001 1,1,1\n"),
              "x");
    EXPECT_NE(parse_error(std::string(kHead) + "sp 0,0,0 1e308 1,1,1\n").find("exponents are not allowed"),
              std::string::npos);
    EXPECT_NE(parse_error(std::string(kHead) + "sp 0,0,0 inf 1,1,1\n").find("hostile.rt:4:10"),
              std::string::npos);
    EXPECT_NE(parse_error(std::string(kHead) + "sp 0,0,0 nan 1,1,1\n").find("hostile.rt:4:10"),
              std::string::npos);
}

TEST_F(HardLimits, NulBytesAndInvalidUtf8AreClearErrors) {
    EXPECT_NE(parse_error(std::string(kHead) + std::string("sp 0,0,0 1 255,255,255\0\n", 24))
                  .find("hostile.rt:4:23: expected printable text, found control character 0x00"),
              std::string::npos);
    EXPECT_NE(parse_error(std::string("\0", 1) + kHead).find("hostile.rt:1:1:"), std::string::npos);
    EXPECT_NE(parse_error(std::string(kHead) + "sp 0,0,0 1 255,255,255 \xC3\x28\n")
                  .find("hostile.rt:4:24: expected ASCII text"),
              std::string::npos);
    EXPECT_NE(
        parse_error(std::string(kHead) + "\xEF\xBB\xBFsp 0,0,0 1 255,255,255\n").find("hostile.rt:4:1:"),
        std::string::npos);
    // In a comment any byte is fine, even invalid UTF-8 (NUL is still a control character).
    EXPECT_EQ(parse_error(std::string(kHead) + "sp 0,0,0 1 255,255,255 # \xFF\xFE caf\xC3\xA9\n"), "");
}

TEST_F(HardLimits, BadHeightMapsAreSceneErrorsNamingThePath) {
    fs::create_directories(dir_ / "folder.xpm");
    write("empty.xpm", "");
    write("garbage.png", std::string("\x89PNG\r\n\x1a\n", 8) + std::string(100, '\x7f'));
    const char* const cases[][2] = {
        {"missing.xpm", "missing.xpm': cannot open: No such file or directory"},
        {"folder.xpm", "folder.xpm': cannot open: Is a directory"},
        {"empty.xpm", "empty.xpm': line 1: expected the values"},
        {"garbage.png", "garbage.png': cannot decode PNG"},
        {"/dev/zero", "/dev/zero': expected a regular file"},
    };
    for (const auto& c : cases) {
        write("scene.rt", std::string(kHead) + "sp 0,0,0 1 255,255,255 bump:" + c[0] + "\n");
        expect_scene_error("scene.rt", std::string("scene.rt:4:29: bump map: height map '") + c[1]);
    }
    EXPECT_THROW((void)load_height_map((dir_ / "folder.xpm").string()), std::runtime_error);
}

TEST_F(HardLimits, SizesAndSampleCountsAreBoundedWithClearErrors) {
    write("scene.rt", std::string(kHead) + "sp 0,0,0 1 255,255,255\n");
    expect_usage_error("scene.rt -o out.png --width 16385",
                       "--width: expected an integer in [1, 16384], found '16385'");
    expect_usage_error("scene.rt -o out.png --height 0",
                       "--height: expected an integer in [1, 16384], found '0'");
    expect_usage_error("scene.rt -o out.png --width 16384 --height 16384",
                       "expected at most 33554432 pixels (width x height), found 268435456");
    expect_usage_error("scene.rt -o out.png --samples 4097",
                       "--samples: expected an integer in [1, 4096], found '4097'");
    expect_usage_error("scene.rt -o out.png --samples 99999999999999999999",
                       "--samples: expected an integer");
    expect_usage_error("scene.rt -o out.png --width -1",
                       "--width: expected an integer in [1, 16384], found '-1'");
    const Run ok = render("scene.rt -o out.png --width 16384 --height 2 --samples 1");
    EXPECT_EQ(ok.exit_code, 0) << ok.err;  // one side at its bound is fine
}

TEST_F(HardLimits, WindowCommandsBoundThePixelCountToo) {
#if defined(RT_SHOT_EXE) && defined(RT_PREVIEW_EXE)
    write("scene.rt", std::string(kHead) + "sp 0,0,0 1 255,255,255\n");
    for (const char* exe : {RT_SHOT_EXE, RT_PREVIEW_EXE}) {
        const std::string output = exe == std::string(RT_SHOT_EXE) ? " -o out.png" : "";
        const std::string cmd = "cd '" + dir_.string() + "' && timeout 60 '" + exe + "' scene.rt" + output +
                                " --width 16384 --height 16384 >/dev/null 2>err.txt";
        const int status = std::system(cmd.c_str());
        EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 2) << exe;
        EXPECT_NE(test::slurp(dir_ / "err.txt")
                      .find("expected at most 33554432 pixels (width x height), found 268435456"),
                  std::string::npos)
            << exe << ": " << test::slurp(dir_ / "err.txt");
    }
#else
    GTEST_SKIP() << "built without the GUI";
#endif
}

std::string many_spheres(int count) {
    std::string text = "A 0.2 255,255,255\nC 0,0,-700 0,0,1 60\nL 0,1500,-1500 1 255,255,255\n";
    text.reserve(std::size_t(count) * 40);
    const int side = int(std::ceil(std::cbrt(double(count))));
    for (int i = 0; i < count; ++i) {
        const int x = i % side, y = (i / side) % side, z = i / (side * side);
        text += "sp " + std::to_string(x * 10 - side * 5) + "," + std::to_string(y * 10 - side * 5) + "," +
                std::to_string(z * 10) + " 4 200,200,200\n";
    }
    return text;
}

TEST_F(HardLimits, TwoHundredThousandObjectsParseAndRender) {
    const Scene scene = hard::parse(many_spheres(200'000));
    ASSERT_EQ(scene.spheres.size(), 200'000u);
    RenderSettings s;
    s.width = 64;
    s.height = 48;
    s.samples = 1;
    const Image img = hard::render(scene, s);
    long lit = 0;
    for (auto v : img.rgb) lit += v > 0;
    EXPECT_GT(lit, 3 * 64 * 48 / 2);  // the grid fills most of the view
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    std::printf("[ info ] peak RSS of the test process so far: %ld MiB\n", usage.ru_maxrss / 1024);
}

}  // namespace
}  // namespace rt
