// Height maps (XPM, PNG), checkerboards and bump mapping as the original program does them.
#include <gtest/gtest.h>
#include <stb_image_write.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "image/image.h"
#include "test_support.h"
#include "texture/bump.h"
#include "texture/checker.h"
#include "texture/height_map.h"

namespace fs = std::filesystem;
using rt::Vec3;

namespace {

const std::string kTextures = std::string(RT_SOURCE_DIR) + "/tests/seed-scenes/textures";

float grey(int value) {
    return float(value / 255.0);
}

class TextureFiles : public rt::test::TempDirTest {
protected:
    std::string write(const std::string& name, const std::string& content) const {
        const std::string path = (dir_ / name).string();
        std::ofstream(path, std::ios::binary) << content;
        return path;
    }

    // The message of loading `content`, which must fail with std::runtime_error.
    std::string load_error(const std::string& content) const {
        const std::string path = write("bad.xpm", content);
        try {
            rt::load_height_map(path);
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "(no exception)";
    }
};

// A well-formed C-array XPM with the given body strings (already quoted, one per line).
std::string xpm(const std::string& body) {
    return "/* XPM */\nstatic char *t_xpm[] = {\n" + body + "};\n";
}

void expect_vec_near(const Vec3& got, const Vec3& want) {
    EXPECT_NEAR(got.x, want.x, 1e-12);
    EXPECT_NEAR(got.y, want.y, 1e-12);
    EXPECT_NEAR(got.z, want.z, 1e-12);
}

}  // namespace

// ------------------------------------------------------------------------------------ XPM loading

TEST(HeightMapSeed, EverySeedTextureLoads) {
    int count = 0;
    for (const auto& entry : fs::directory_iterator(kTextures)) {
        if (entry.path().extension() != ".xpm") continue;
        SCOPED_TRACE(entry.path().string());
        const rt::HeightMap map = rt::load_height_map(entry.path().string());
        EXPECT_EQ(map.width, 32);
        EXPECT_EQ(map.height, 32);
        ASSERT_EQ(map.heights.size(), 32u * 32u);
        for (float h : map.heights) {
            EXPECT_GE(h, 0.0f);
            EXPECT_LE(h, 1.0f);
        }
        ++count;
    }
    EXPECT_EQ(count, 5);
}

TEST(HeightMapSeed, BrickTexels) {
    const rt::HeightMap map = rt::load_height_map(kTextures + "/brick.xpm");
    EXPECT_EQ(map.at(0, 0), grey(0x40));   // ' ' = #404040 (mortar)
    EXPECT_EQ(map.at(0, 1), grey(192));    // '.' = #C0C0C0
    EXPECT_EQ(map.at(14, 1), grey(0x40));  // vertical joint
    EXPECT_EQ(map.at(7, 9), grey(192));    // offset course
    EXPECT_EQ(map.at(6, 9), grey(0x40));
    EXPECT_EQ(map.at(-1, -31), map.at(31, 1));  // wrap-around
}

TEST(HeightMapSeed, FourLevelTexels) {
    const rt::HeightMap relief = rt::load_height_map(kTextures + "/bump_brick_relief.xpm");
    EXPECT_EQ(relief.at(0, 0), grey(0x20));
    EXPECT_EQ(relief.at(1, 1), grey(0x60));
    EXPECT_EQ(relief.at(2, 2), grey(0xA0));
    EXPECT_EQ(relief.at(3, 3), grey(0xE0));

    const rt::HeightMap stone = rt::load_height_map(kTextures + "/bump_stone_noise.xpm");
    const char first_row[] = "abcacd";  // of "abcacdbcdb..."
    const float level[] = {grey(0x20), grey(0x60), grey(0xA0), grey(0xE0)};
    for (int x = 0; x < 6; ++x) EXPECT_EQ(stone.at(x, 0), level[first_row[x] - 'a']) << x;
    EXPECT_EQ(stone.at(31, 31), level['a' - 'a']);  // last texel of "...cacdbca"
}

TEST_F(TextureFiles, XpmColourForms) {
    const std::string path = write("forms.xpm", xpm("\"4 2 8 2 0 0\",\n"  // hotspot numbers are ignored
                                                    "\"aa c #F00\",\n"
                                                    "\"bb c #FFFF00000000\",\n"
                                                    "\"cc c None\",\n"
                                                    "\"dd c WHITE\",\n"
                                                    "\"e  c Grey\",\n"
                                                    "\" e m white c #808080\",\n"
                                                    "\"ff s sym g4 #404040\",\n"
                                                    "\"gg c #ffffff\",\n"
                                                    "/* a comment between strings */\n"
                                                    "\"aabbccdd\",\n"
                                                    "\"e  effgg\",\n"
                                                    "\"XPMEXT ignored\",\n"));
    const rt::HeightMap map = rt::load_height_map(path);
    ASSERT_EQ(map.width, 4);
    ASSERT_EQ(map.height, 2);
    EXPECT_FLOAT_EQ(map.at(0, 0), 0.2126f);  // red luminance
    EXPECT_FLOAT_EQ(map.at(1, 0), 0.2126f);  // 16-bit red
    EXPECT_EQ(map.at(2, 0), 0.0f);           // None
    EXPECT_EQ(map.at(3, 0), 1.0f);           // white
    EXPECT_EQ(map.at(0, 1), grey(190));      // X11 grey
    EXPECT_EQ(map.at(1, 1), grey(128));      // 'c' wins over 'm'
    EXPECT_EQ(map.at(2, 1), grey(64));       // g4 when there is no 'c'
    EXPECT_EQ(map.at(3, 1), 1.0f);
}

// --------------------------------------------------------------------------- malformed XPM files

TEST_F(TextureFiles, MissingFileNamesPathAndReason) {
    const std::string path = (dir_ / "absent.xpm").string();
    try {
        rt::load_height_map(path);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), ("height map '" + path + "': cannot open: No such file or directory").c_str());
    }
}

TEST_F(TextureFiles, MalformedXpmMessages) {
    struct Case {
        const char* name;
        std::string content;
        std::string fragment;
    };
    const std::string ok_colours = "\"a c #000000\",\n\"b c #FFFFFF\",\n";  // lines 4 and 5
    const Case cases[] = {
        {"empty file", "",
         "line 1: expected the values \"WIDTH HEIGHT NCOLORS CHARS_PER_PIXEL\", found end of file"},
        {"header not numeric", xpm("\"2 x 2 1\",\n"),
         "line 3: expected the values \"WIDTH HEIGHT NCOLORS CHARS_PER_PIXEL\", found '2 x 2 1'"},
        {"header too short", xpm("\"2 2 2\",\n"), "line 3: expected the values"},
        {"zero width", xpm("\"0 4 1 1\",\n"), "line 3: expected a positive width and height, found 0x4"},
        {"negative height", xpm("\"4 -2 1 1\",\n"),
         "line 3: expected a positive width and height, found 4x-2"},
        {"huge dimensions", xpm("\"100000 100000 1 1\",\n"),
         "line 3: expected at most 67108864 texels, found 100000x100000"},
        {"overflowing number", xpm("\"99999999999999999999 2 1 1\",\n"), "line 3: expected the values"},
        {"zero colours", xpm("\"2 2 0 1\",\n"), "line 3: expected a positive number of colours, found 0"},
        {"too many chars per pixel", xpm("\"2 2 1 9\",\n"),
         "line 3: expected 1 to 8 characters per pixel, found 9"},
        {"missing colours", xpm("\"2 2 3 1\",\n" + ok_colours),
         "line 6: expected colour 3 of 3, found end of file"},
        {"unknown colour name", xpm("\"2 2 2 1\",\n\"a c #000000\",\n\"b c chartreuse5\",\n"),
         "line 5, column 6: expected a colour #RGB, #RRGGBB, #RRRRGGGGBBBB, an X11 colour name or None, "
         "found "
         "'chartreuse5'"},
        {"bad hex colour", xpm("\"2 2 2 1\",\n\"a c #GG0000\",\n"),
         "line 4, column 6: expected a colour #RGB"},
        {"wrong hex length", xpm("\"2 2 2 1\",\n\"a c #12345\",\n"), "found '#12345'"},
        {"colour without context", xpm("\"2 2 2 1\",\n\"a #FFFFFF\",\n"),
         "line 4, column 4: expected \"<chars> c <colour>\", found 'a #FFFFFF'"},
        {"colour with empty value", xpm("\"2 2 2 1\",\n\"a c\",\n"),
         "line 4, column 4: expected a colour after 'c', found nothing in 'a c'"},
        {"key given twice", xpm("\"2 2 2 1\",\n\"a c red m black c blue\",\n"),
         "line 4, column 18: expected each key once, found a second 'c' in 'a c red m black c blue'"},
        {"colour line too short", xpm("\"2 2 2 1\",\n\"a\",\n"),
         "line 4, column 2: expected \"<chars> c <colour>\""},
        {"duplicate key", xpm("\"2 2 2 1\",\n\"a c #000000\",\n\"a c #FFFFFF\",\n"),
         "line 5, column 2: expected a new colour key, found duplicate 'a'"},
        {"missing rows", xpm("\"2 3 2 1\",\n" + ok_colours + "\"ab\",\n\"ba\",\n"),
         "line 8: expected pixel row 3 of 3, found end of file"},
        {"short row", xpm("\"2 2 2 1\",\n" + ok_colours + "\"ab\",\n\"b\",\n"),
         "line 7: pixel row 2: expected 2 characters, found 1"},
        {"long row", xpm("\"2 2 2 1\",\n" + ok_colours + "\"abb\",\n"),
         "line 6: pixel row 1: expected 2 characters, found 3"},
        {"unknown key in row", xpm("\"2 2 2 1\",\n" + ok_colours + "\"az\",\n\"ab\",\n"),
         "line 6, column 3: pixel 2 of row 1: expected a defined colour key, found 'z'"},
        {"truncated string at end of file", "/* XPM */\n\"2 2 2 1\",\n\"a c #00",
         "line 3: expected a closing '\"', found end of file"},
        {"string broken across lines", xpm("\"2 2 2 1\",\n\"a c\n#000000\",\n"),
         "line 4: expected a closing '\"', found end of line"},
        {"binary garbage", std::string("\x00\x01\x02\"\xff\xfe\"", 7),
         "line 1: expected the values \"WIDTH HEIGHT NCOLORS CHARS_PER_PIXEL\", found '\\xFF\\xFE'"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const std::string message = load_error(c.content);
        const std::string prefix = "height map '" + (dir_ / "bad.xpm").string() + "': ";
        EXPECT_EQ(message.rfind(prefix, 0), 0u) << message;
        EXPECT_NE(message.find(c.fragment), std::string::npos) << message;
    }
}

TEST_F(TextureFiles, TruncatedPngIsAnError) {
    const std::string png = write("full.png", "");
    rt::write_png_atomic(png, rt::Image(8, 8));
    std::ifstream in(png, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string message = load_error(bytes.substr(0, 30));  // signature and part of IHDR
    EXPECT_NE(message.find("cannot decode PNG: "), std::string::npos) << message;
}

// ------------------------------------------------------------------------------------ PNG loading

TEST_F(TextureFiles, PngHeightMap) {
    rt::Image image(2, 2);
    image.rgb = {192, 192, 192, 255, 0, 0, 0, 0, 0, 255, 255, 255};
    const std::string path = (dir_ / "map.png").string();
    rt::write_png_atomic(path, image);
    const rt::HeightMap map = rt::load_height_map(path);
    ASSERT_EQ(map.width, 2);
    ASSERT_EQ(map.height, 2);
    EXPECT_EQ(map.at(0, 0), grey(192));
    EXPECT_FLOAT_EQ(map.at(1, 0), 0.2126f);
    EXPECT_EQ(map.at(0, 1), 0.0f);
    EXPECT_EQ(map.at(1, 1), 1.0f);
}

TEST_F(TextureFiles, GreyPngWithXpmExtensionIsDetectedByContent) {
    const unsigned char levels[] = {0, 64, 128, 255};
    const std::string path = (dir_ / "looks_like.xpm").string();
    ASSERT_NE(stbi_write_png(path.c_str(), 4, 1, 1, levels, 4), 0);
    const rt::HeightMap map = rt::load_height_map(path);
    ASSERT_EQ(map.width, 4);
    for (int x = 0; x < 4; ++x) EXPECT_EQ(map.at(x, 0), grey(levels[x]));
}

// --------------------------------------------------------------------------------------- checker

TEST(Checker, TangentChoice) {
    expect_vec_near(rt::get_tangent({0, 1, 0}), {0, 0, -1});
    expect_vec_near(rt::get_tangent({0, -1, 0}), {0, 0, 1});
    expect_vec_near(rt::get_tangent({0, 0, 1}), {-1, 0, 0});
    expect_vec_near(rt::get_tangent({1, 0, 0}), {0, 0, 1});
    // The switch is strict: |n.y| = 0.9 still uses (0,1,0), just above it uses (1,0,0).
    expect_vec_near(rt::get_tangent({0, 0.9, 0.1}), {-1, 0, 0});
    expect_vec_near(rt::get_tangent({0, 0.9000001, 0.1}), glm::normalize(Vec3(0, 0.1, -0.9000001)));
    expect_vec_near(rt::get_tangent({0, -0.95, 0.1}), glm::normalize(Vec3(0, 0.1, 0.95)));
}

TEST(Checker, PlaneFloorParity) {
    // n = +y: T = (0,0,-1), B = (-1,0,0), pattern = floor(-z/2) + floor(-x/2).
    const Vec3 up(0, 1, 0);
    EXPECT_FALSE(rt::checker_plane({0.5, 0, 0.5}, up));    // -1 + -1
    EXPECT_TRUE(rt::checker_plane({-0.5, 0, 0.5}, up));    // -1 + 0
    EXPECT_FALSE(rt::checker_plane({-0.5, 0, -0.5}, up));  // 0 + 0
    EXPECT_TRUE(rt::checker_plane({-2.5, 0, -0.5}, up));   // 0 + 1
    EXPECT_TRUE(rt::checker_plane({-3, 7, 0}, up));        // 0 + 1, height ignored (world-anchored)
    EXPECT_FALSE(rt::checker_plane({3, -7, 0}, up));       // 0 + -2
    EXPECT_FALSE(rt::checker_plane({-5, 0, 3}, up));       // -2 + 2
    EXPECT_TRUE(rt::checker_plane({-5, 0, 1}, up));        // -1 + 2
}

TEST(Checker, PlaneFacingZ) {
    // n = +z: T = (-1,0,0), B = (0,-1,0), pattern = floor(-x/2) + floor(-y/2).
    const Vec3 n(0, 0, 1);
    EXPECT_FALSE(rt::checker_plane({0.5, 0.5, 7}, n));   // -1 + -1
    EXPECT_TRUE(rt::checker_plane({0.5, -0.5, 7}, n));   // -1 + 0
    EXPECT_TRUE(rt::checker_plane({-4.5, 0.5, -3}, n));  // 2 + -1
}

TEST(Checker, PlaneTangentSwitchChangesTheFrame) {
    // n.y = 0.95: T = (0, n.z, -n.y), B = (-1,0,0). n.y = 0.85: T = (-1,0,0), B = (0, -n.z, n.y).
    const Vec3 steep = glm::normalize(Vec3(0, 0.95, std::sqrt(1 - 0.95 * 0.95)));
    const Vec3 shallow = glm::normalize(Vec3(0, 0.85, std::sqrt(1 - 0.85 * 0.85)));
    EXPECT_FALSE(rt::checker_plane({1, 0, 1}, steep));   // floor(-0.475) + floor(-0.5) = -2
    EXPECT_TRUE(rt::checker_plane({1, 0, 1}, shallow));  // floor(-0.5) + floor(0.425) = -1
}

TEST(Checker, NonFiniteAndHugeCoordinatesAreSafe) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(rt::checker_plane({nan, 0, nan}, {0, 1, 0}));
    EXPECT_FALSE(rt::checker_plane({1e300, 0, -1e300}, {0, 1, 0}));
    EXPECT_FALSE(rt::checker_plane({inf, 0, -inf}, {0, 1, 0}));
    EXPECT_FALSE(rt::checker_sphere({nan, 0, 0}, {0, 0, 0}));
    (void)rt::checker_body({1e308, -1e308, 3}, {0, 0, 0}, {0, 1, 0}, 1e300);
}

TEST(Checker, SphereUv) {
    const Vec3 c(1, 2, 3);
    EXPECT_DOUBLE_EQ(rt::sphere_uv(c + Vec3(0, 0, 5), c).x, 0.75);
    EXPECT_DOUBLE_EQ(rt::sphere_uv(c + Vec3(0, 0, -5), c).x, 0.25);
    EXPECT_DOUBLE_EQ(rt::sphere_uv(c + Vec3(-5, 0, 0), c).x, 1.0);
    EXPECT_DOUBLE_EQ(rt::sphere_uv(c + Vec3(5, 0, 0), c).x, 0.5);
    EXPECT_DOUBLE_EQ(rt::sphere_uv(c + Vec3(5, 0, 0), c).y, 0.5);
    EXPECT_DOUBLE_EQ(rt::sphere_uv(c + Vec3(0, 5, 0), c).y, 0.0);
    EXPECT_DOUBLE_EQ(rt::sphere_uv(c + Vec3(0, -5, 0), c).y, 1.0);
}

TEST(Checker, SphereEightByEightCells) {
    const Vec3 c(-2, 1, 4);
    for (double radius : {0.5, 3.0, 100.0}) {
        for (int i = 0; i < 8; ++i) {
            for (int j = 0; j < 8; ++j) {
                // The centre of cell (i, j): invert u and v.
                const double phi = ((i + 0.5) / 8 - 0.5) * 2 * std::numbers::pi;
                const double theta = (0.5 - (j + 0.5) / 8) * std::numbers::pi;
                const Vec3 q(std::cos(theta) * std::cos(phi), std::sin(theta),
                             std::cos(theta) * std::sin(phi));
                EXPECT_EQ(rt::checker_sphere(c + radius * q, c), ((i + j) & 1) != 0) << i << "," << j;
            }
        }
    }
    EXPECT_FALSE(rt::checker_sphere({1, 0, 0.01}, {0, 0, 0}));  // cells (4, 4)
    EXPECT_TRUE(rt::checker_sphere({1, 0.1, 0.1}, {0, 0, 0}));  // cells (4, 3)
}

TEST(Checker, BodyAroundY) {
    // A = +y: T = (0,0,-1), A x T = (-1,0,0), angle = atan2(-x, -z).
    const Vec3 a(0, 1, 0), c(0, 0, 0);
    EXPECT_FALSE(rt::checker_body({0, 0.5, -1}, c, a, 1.0));               // angle 0, height cell 0
    EXPECT_TRUE(rt::checker_body({0, 2.5, -1}, c, a, 1.0));                // height cell 1
    EXPECT_TRUE(rt::checker_body({0, -0.5, -1}, c, a, 1.0));               // height cell -1
    EXPECT_FALSE(rt::checker_body({-1, 0.5, 0}, c, a, 1.0));               // pi/2 * 1/2 -> 0
    EXPECT_TRUE(rt::checker_body({-2, 0.5, 0}, c, a, 2.0));                // pi/2 * 2/2 -> 1
    EXPECT_FALSE(rt::checker_body({-3, 0.5, 0}, c, a, 3.0));               // pi/2 * 3/2 -> 2
    EXPECT_TRUE(rt::checker_body({1, 0.5, 0}, c, a, 1.0));                 // -pi/2 * 1/2 -> -1
    EXPECT_FALSE(rt::checker_body({10, 20.5, 29}, {10, 20, 30}, a, 1.0));  // relative to the centre
    EXPECT_TRUE(rt::checker_body({10, 22.5, 29}, {10, 20, 30}, a, 1.0));
}

TEST(Checker, BodyAroundX) {
    // A = +x: T = (0,0,1), A x T = (0,-1,0), angle = atan2(-y, z).
    const Vec3 a(1, 0, 0), c(0, 0, 0);
    EXPECT_FALSE(rt::checker_body({0.5, 0, 1}, c, a, 2.0));
    EXPECT_TRUE(rt::checker_body({0.5, -1, 0}, c, a, 2.0));    // pi/2 -> 1, along 0
    EXPECT_FALSE(rt::checker_body({-0.5, -1, 0}, c, a, 2.0));  // 1 + -1
}

// ------------------------------------------------------------------------------------------ bump

TEST(Bump, UvMapping) {
    const rt::TexCoord s = rt::bump_uv_sphere({0, 0, 1}, {0, 0, 0});
    EXPECT_DOUBLE_EQ(s.u, 0.75);
    EXPECT_DOUBLE_EQ(s.v, 0.5);
    const rt::TexCoord top = rt::bump_uv_sphere({3, 7, 3}, {3, 2, 3});
    EXPECT_DOUBLE_EQ(top.u, 0.5);
    EXPECT_DOUBLE_EQ(top.v, 0.0);

    // n = +y: T = (0,0,-1), n x T = (-1,0,0).
    const rt::TexCoord up = rt::bump_uv_planar({2, 5, 4}, {0, 1, 0});
    EXPECT_DOUBLE_EQ(up.u, -2.0);
    EXPECT_DOUBLE_EQ(up.v, -1.0);
    // n = +z: T = (-1,0,0), n x T = (0,-1,0).
    const rt::TexCoord front = rt::bump_uv_planar({1, 2, 3}, {0, 0, 1});
    EXPECT_DOUBLE_EQ(front.u, -0.5);
    EXPECT_DOUBLE_EQ(front.v, -1.0);
}

TEST(Bump, FlatMapLeavesNormalUnchanged) {
    const rt::HeightMap flat{4, 4, std::vector<float>(16, 0.5f)};
    for (const Vec3& n : {Vec3(0, 0, 1), Vec3(0, 1, 0), glm::normalize(Vec3(0.3, -0.2, 0.9))}) {
        for (rt::TexCoord uv : {rt::TexCoord{0.1, 0.9}, rt::TexCoord{-3.7, 12.2}}) {
            EXPECT_EQ(rt::bump_perturb_normal(flat, uv, n), n);
        }
    }
}

TEST(Bump, StepInU) {
    const rt::HeightMap step{2, 1, {0.0f, 1.0f}};
    const Vec3 n(0, 0, 1);  // T = (-1,0,0), B = (0,-1,0)
    const double s = 1 / std::sqrt(2.0);
    expect_vec_near(rt::bump_perturb_normal(step, {0.25, 0.0}, n), {-s, 0, s});  // du = +1
    expect_vec_near(rt::bump_perturb_normal(step, {0.75, 0.0}, n), {s, 0, s});   // du = -1 (wraps)
}

TEST(Bump, StepInV) {
    const rt::HeightMap step{1, 2, {0.25f, 0.75f}};
    const Vec3 n(0, 0, 1);
    expect_vec_near(rt::bump_perturb_normal(step, {0.0, 0.1}, n), glm::normalize(Vec3(0, -0.5, 1)));
}

TEST(Bump, BothDirections) {
    // n = +y: T = (0,0,-1), B = (-1,0,0); du = 0.5, dv = 0.25 at texel (0,0).
    const rt::HeightMap map{2, 2, {0.0f, 0.5f, 0.25f, 0.0f}};
    const Vec3 got = rt::bump_perturb_normal(map, {0.1, 0.1}, {0, 1, 0});
    expect_vec_near(got, glm::normalize(Vec3(-0.25, 1, -0.5)));
    EXPECT_NEAR(glm::length(got), 1.0, 1e-15);
}

TEST(Bump, TexelIndexWrapsNegativeAndLarge) {
    const rt::HeightMap map{4, 1, {0.0f, 0.0f, 0.0f, 1.0f}};
    const Vec3 n(0, 0, 1);
    const double s = 1 / std::sqrt(2.0);
    // u = -0.1 -> floor(-0.4) = -1 -> texel 3: du = h(0) - h(3) = -1.
    expect_vec_near(rt::bump_perturb_normal(map, {-0.1, 0.0}, n), {s, 0, s});
    expect_vec_near(rt::bump_perturb_normal(map, {0.8, 0.0}, n), {s, 0, s});
    expect_vec_near(rt::bump_perturb_normal(map, {-1.1, 7.3}, n), {s, 0, s});
    // u = 1.1 -> texel 4 mod 4 = 0: flat there. u = 0.6 -> texel 2: du = +1.
    EXPECT_EQ(rt::bump_perturb_normal(map, {1.1, 0.0}, n), n);
    expect_vec_near(rt::bump_perturb_normal(map, {0.6, 0.0}, n), {-s, 0, s});
}

TEST(Bump, DegenerateInputsAreSafe) {
    const rt::HeightMap map{4, 1, {0.0f, 0.0f, 0.0f, 1.0f}};
    const Vec3 n(0, 0, 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (rt::TexCoord uv : {rt::TexCoord{nan, nan}, rt::TexCoord{inf, -inf}, rt::TexCoord{1e300, -1e300}}) {
        const Vec3 got = rt::bump_perturb_normal(map, uv, n);
        EXPECT_NEAR(glm::length(got), 1.0, 1e-12);
    }
    EXPECT_EQ(rt::bump_perturb_normal(rt::HeightMap{}, {0.5, 0.5}, n), n);
    // A zero normal has no tangent frame: the result is NaN, so the input comes back.
    const rt::HeightMap cliff{2, 1, {0.0f, 1.0f}};
    EXPECT_EQ(rt::bump_perturb_normal(cliff, {0.0, 0.0}, Vec3(0.0)), Vec3(0.0));
}
