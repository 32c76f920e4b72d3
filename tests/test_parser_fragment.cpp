// The parser's fragment mode (ParseOptions::fragment, what a paste reads): no element is required,
// every other rule holds with the same line, column and words, and split into parts it gives the
// same result.
#include <gtest/gtest.h>

#include <string>

#include "scene/parser.h"

namespace rt {
namespace {

ParseOptions fragment(int parts = 0) {
    ParseOptions o;
    o.fragment = true;
    o.parts = parts;
    return o;
}

std::string error_of(const std::string& text, const ParseOptions& options) {
    try {
        parse_scene(text, "clipboard", options);
    } catch (const SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "parsed without error:\n" << text;
    return {};
}

TEST(ParserFragment, NeedsNoElement) {
    const ParsedScene one = parse_scene("sp 0,1,0 2 200,40,40\n", "clipboard", fragment());
    ASSERT_EQ(one.scene.spheres.size(), 1u);
    EXPECT_EQ(one.scene.spheres[0].center, Vec3(0, 1, 0));
    EXPECT_TRUE(one.scene.lights.empty());
    // Absent A and C have no place; the scene keeps the defaults there.
    EXPECT_EQ(one.places.ambient.line, 0);
    EXPECT_EQ(one.places.camera.line, 0);
    EXPECT_EQ(one.places.spheres[0], (SourcePlace{1, 1}));

    const ParsedScene blank = parse_scene("\n# a comment\n  \n", "clipboard", fragment());
    EXPECT_EQ(blank.scene, Scene{});
    EXPECT_EQ(parse_scene("", "clipboard", fragment()).scene, Scene{});

    // The same text is no scene without the option.
    EXPECT_EQ(error_of("sp 0,1,0 2 200,40,40\n", {}),
              "clipboard:1:1: expected an ambient 'A' line, found end of file");
}

TEST(ParserFragment, KeepsWhereAAndCStand) {
    const ParsedScene p = parse_scene("L 1,2,3 0.5 255,255,255\n  C 0,0,-5 0,0,1 60\nA 0.3 10,20,30\n",
                                      "clipboard", fragment());
    EXPECT_EQ(p.places.camera, (SourcePlace{2, 3}));
    EXPECT_EQ(p.places.ambient, (SourcePlace{3, 1}));
    EXPECT_EQ(p.scene.camera.fov_degrees, 60.0);
    EXPECT_EQ(p.scene.ambient.color, (Color8{10, 20, 30}));
    ASSERT_EQ(p.scene.lights.size(), 1u);
    EXPECT_EQ(p.scene.lights[0].position, Vec3(1, 2, 3));
}

TEST(ParserFragment, EveryOtherRuleHolds) {
    EXPECT_EQ(error_of("L 0,0,0 1 1,1,1\nsp 0,0 2 200,40,40\n", fragment()),
              "clipboard:2:4: sphere centre: expected x,y,z (3 numbers separated by single commas, no "
              "spaces), found '0,0'");
    EXPECT_EQ(error_of("sp 0,0,0 -1 1,1,1\n", fragment()),
              "clipboard:1:10: sphere diameter: expected a number > 0 and <= 10000000, found '-1'");
    // A and C still at most once.
    EXPECT_EQ(
        error_of("A 0.2 1,1,1\nsp 0,0,0 1 1,1,1\nA 0.5 1,1,1\n", fragment()),
        "clipboard:3:1: ambient: expected one 'A' line, found a second one (already declared at line 1)");
    EXPECT_EQ(error_of("xx 1 2\n", fragment()).rfind("clipboard:1:1: expected an element identifier", 0), 0u);
}

// Split into parts, a fragment gives the same elements, places and first error.
TEST(ParserFragment, PartsGiveTheSameResult) {
    std::string text;
    for (int i = 0; i < 50; ++i)
        text += "sp " + std::to_string(i) + ",0,0 1 1,1,1\nL 0," + std::to_string(i) + ",0 0.5 9,9,9\n";
    const ParsedScene whole = parse_scene(text, "clipboard", fragment(1));
    for (int parts : {2, 3, 7}) {
        const ParsedScene split = parse_scene(text, "clipboard", fragment(parts));
        EXPECT_EQ(split.scene, whole.scene) << parts;
        EXPECT_EQ(split.places.spheres, whole.places.spheres) << parts;
        EXPECT_EQ(split.places.lights, whole.places.lights) << parts;
    }
    const std::string broken = text + "C 0,0,0 0,0,1 70\n" + text + "C 0,0,0 0,0,1 70\n";
    for (int parts : {1, 2, 5})
        EXPECT_EQ(
            error_of(broken, fragment(parts)),
            "clipboard:202:1: camera: expected one 'C' line, found a second one (already declared at line "
            "101)")
            << parts;
}

}  // namespace
}  // namespace rt
