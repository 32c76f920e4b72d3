// Writer tests: exact output of a known scene, and parse(write(s)) == s bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "scene/parser.h"
#include "scene/writer.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

const std::string kSeedDir = std::string(RT_SOURCE_DIR) + "/tests/seed-scenes/";

std::vector<std::string> loadable_seed_scenes() {
    std::vector<std::string> files;
    for (const char* dir : {"valid", "perf", ""}) {
        for (const auto& entry : fs::directory_iterator(kSeedDir + dir)) {
            if (entry.is_regular_file() && entry.path().extension() == ".rt")
                files.push_back(entry.path().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

Scene reparse(const Scene& scene) {
    return parse_scene(write_scene(scene), "written.rt").scene;
}

// Equal text means equal bits: distinct doubles (-0 and 0 included) have distinct shortest forms.
void expect_exact_round_trip(const Scene& scene) {
    const std::string text = write_scene(scene);
    const Scene back = parse_scene(text, "written.rt").scene;
    EXPECT_EQ(back, scene) << text;
    EXPECT_EQ(write_scene(back), text);
}

Scene known_scene() {
    Scene s;
    s.ambient = {0.2, {255, 255, 255}};
    s.camera = {Vec3(0, 1.5, -10), Vec3(0, 0, 1), 70};
    s.lights = {{Vec3(-5, 10, 0.25), 0.7, {255, 240, 200}}, {Vec3(1, 2, 3), 1, {1, 2, 3}}};
    s.spheres = {{Vec3(0, 0, 0), 2.5, {255, 0, 0}, {}},
                 {Vec3(1, -1, 1e-5), 0.1, {0, 255, 0}, {Color8{0, 0, 0}, "tex/a.xpm"}}};
    s.planes = {{Vec3(0, -1, 0), Vec3(0, 1, 0), {200, 200, 200}, {Color8{50, 50, 50}, ""}}};
    s.cylinders = {{Vec3(3, 0, 0), Vec3(1, 0, 0), 1, 4, {10, 20, 30}, {std::nullopt, "b.xpm"}}};
    s.cones = {{Vec3(0, 2, 5), Vec3(0, -1, 0), 2, 3, {9, 9, 9}, {}}};
    return s;
}

TEST(Writer, KnownSceneExactText) {
    const std::string expected =
        "A 0.2 255,255,255\n"
        "C 0,1.5,-10 0,0,1 70\n"
        "L -5,10,0.25 0.7 255,240,200\n"
        "L 1,2,3 1 1,2,3\n"
        "sp 0,0,0 2.5 255,0,0\n"
        "sp 1,-1,0.00001 0.1 0,255,0 checker:0,0,0 bump:tex/a.xpm\n"
        "pl 0,-1,0 0,1,0 200,200,200 checker:50,50,50\n"
        "cy 3,0,0 1,0,0 1 4 10,20,30 bump:b.xpm\n"
        "co 0,2,5 0,-1,0 2 3 9,9,9\n";
    EXPECT_EQ(write_scene(known_scene()), expected);
}

TEST(Writer, KnownSceneReadsBack) {
    const ParsedScene p = parse_scene(write_scene(known_scene()), "written.rt");
    EXPECT_EQ(p.scene, known_scene());
    ASSERT_EQ(p.bump_references.size(), 2u);
    EXPECT_EQ(p.bump_references[0].path, "tex/a.xpm");
    EXPECT_EQ(p.bump_references[0].line, 6);
    EXPECT_EQ(p.bump_references[1].path, "b.xpm");
    EXPECT_EQ(p.bump_references[1].line, 8);
}

TEST(Writer, EverySeedSceneRoundTrips) {
    const auto files = loadable_seed_scenes();
    ASSERT_GE(files.size(), 40u);
    for (const std::string& file : files) {
        const ParsedScene original = parse_scene_file(file);
        const std::string text = write_scene(original.scene);
        const ParsedScene back = parse_scene(text, file);
        EXPECT_EQ(back.scene, original.scene) << file;
        EXPECT_EQ(write_scene(back.scene), text) << file;
        ASSERT_EQ(back.bump_references.size(), original.bump_references.size()) << file;
        for (std::size_t i = 0; i < back.bump_references.size(); ++i) {
            EXPECT_EQ(back.bump_references[i].path, original.bump_references[i].path) << file;
        }
    }
}

Vec3 unit(Vec3 v) {
    return v / std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

// Doubles whose decimal forms are long, repeating, tiny, signed zero or near the limits.
Scene awkward_scene() {
    Scene s;
    s.ambient = {1.0 / 3.0, {0, 128, 255}};
    s.camera = {Vec3(-0.0, 9999999.999999, 1e-5), unit(Vec3(0.1, -1.0 / 3.0, 0.7)),
                std::nextafter(180.0, 0.0)};
    s.lights = {{Vec3(0.1, 0.2, 0.3), 0.1, {1, 2, 3}},
                {Vec3(-1e7, 1e7, -9999999.999999), 1.0 / 3.0, {0, 0, 0}}};
    s.spheres = {{Vec3(1e-300, -5e-324, 0.1 + 0.2), std::numeric_limits<double>::denorm_min(), {7, 7, 7}, {}},
                 {Vec3(2.0 / 3.0, -0.0, 123456.789), 1e7, {255, 255, 255}, {}}};
    s.planes = {{Vec3(0, 0, 0), unit(Vec3(1e-3, 1, -1e-3)), {1, 1, 1}, {}}};
    s.cylinders = {{Vec3(std::numbers::pi, std::numbers::e, -std::numbers::sqrt2),
                    unit(Vec3(1, 1, 1)),
                    0.30000000000000004,
                    1e-5,
                    {2, 2, 2},
                    {}}};
    s.cones = {
        {Vec3(1.0 / 7.0, -1.0 / 9.0, 1e6 + 0.5), Vec3(0.6, 0.8, 0.0), 9999999.999999, 5e-6, {3, 3, 3}, {}}};
    return s;
}

TEST(Writer, AwkwardDoublesRoundTripExactly) {
    const Scene s = awkward_scene();
    expect_exact_round_trip(s);
    const Scene back = reparse(s);
    EXPECT_TRUE(std::signbit(back.camera.position.x));
    EXPECT_TRUE(std::signbit(back.spheres[1].center.y));
    EXPECT_EQ(back.spheres[0].diameter, std::numeric_limits<double>::denorm_min());
}

TEST(Writer, NumbersAreFixedPointShortest) {
    const std::string text = write_scene(awkward_scene());
    EXPECT_EQ(text.find('e'), std::string::npos) << text;  // no exponent anywhere
    EXPECT_NE(text.find("C -0,9999999.999999,0.00001 "), std::string::npos) << text;
    EXPECT_NE(text.find("A 0.3333333333333333 0,128,255\n"), std::string::npos) << text;
    EXPECT_NE(text.find("L 0.1,0.2,0.3 0.1 1,2,3\n"), std::string::npos) << text;
    EXPECT_NE(text.find(" 179.99999999999997\n"), std::string::npos) << text;
    EXPECT_NE(text.find("L -10000000,10000000,-9999999.999999 "), std::string::npos) << text;
    EXPECT_NE(text.find(" 0.30000000000000004 0.00001 2,2,2\n"), std::string::npos) << text;
}

TEST(Writer, OptionsFollowTheColourCheckerFirst) {
    Scene s = known_scene();
    s.spheres = {{Vec3(0), 1, {1, 2, 3}, {Color8{4, 5, 6}, "x.xpm"}}};
    const std::string text = write_scene(s);
    EXPECT_NE(text.find("sp 0,0,0 1 1,2,3 checker:4,5,6 bump:x.xpm\n"), std::string::npos) << text;
}

// Random scenes within the format's ranges, with random digit counts, read back unchanged.
TEST(Writer, RandomScenesRoundTrip) {
    std::mt19937_64 rng(2024);
    std::uniform_real_distribution<double> coord(-1e7, 1e7), size(1e-9, 1e7), unit01(0.0, 1.0),
        component(-1.0, 1.0), fov(1e-9, 180.0);
    std::uniform_int_distribution<int> byte(0, 255), digits(0, 17);
    // Rounds to a random number of decimals so short and long forms both occur.
    auto shorten = [&](double v) {
        const int d = digits(rng);
        if (d >= 17) return v;
        const double k = std::pow(10.0, d);
        return std::round(v * k) / k;
    };
    auto position = [&] { return Vec3(shorten(coord(rng)), shorten(coord(rng)), shorten(coord(rng))); };
    auto colour = [&] { return Color8{byte(rng), byte(rng), byte(rng)}; };
    auto direction = [&] {
        Vec3 v;
        do v = Vec3(component(rng), component(rng), component(rng));
        while (v.x * v.x + v.y * v.y + v.z * v.z < 1e-4);
        return unit(v);
    };
    auto positive = [&] {
        const double v = shorten(size(rng));
        return v > 0 ? v : 1.0;
    };
    for (int i = 0; i < 500; ++i) {
        Scene s;
        s.ambient = {shorten(unit01(rng)), colour()};
        const double f = shorten(fov(rng));
        s.camera = {position(), direction(), f > 0 && f < 180 ? f : 90.0};
        s.lights = {{position(), shorten(unit01(rng)), colour()}};
        s.spheres = {{position(), positive(), colour(), {colour(), ""}}};
        s.planes = {{position(), direction(), colour(), {}}};
        s.cylinders = {{position(), direction(), positive(), positive(), colour(), {std::nullopt, "c.xpm"}}};
        s.cones = {{position(), direction(), positive(), positive(), colour(), {}}};
        expect_exact_round_trip(s);
        if (HasFailure()) break;
    }
}

}  // namespace
}  // namespace rt
