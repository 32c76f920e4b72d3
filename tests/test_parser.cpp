// Parser tests: the seed scenes (valid ones load, invalid ones fail at the line INDEX.md names)
// and inline inputs with exact line, column and message words.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "scene/parser.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

const std::string kSeedDir = std::string(RT_SOURCE_DIR) + "/tests/seed-scenes/";

// The .rt files directly inside `dir`, sorted so failures are reported in a stable order.
std::vector<std::string> scenes_in(const std::string& dir) {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.is_regular_file() && entry.path().extension() == ".rt")
            files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// Lines 1-3 of most inline cases, so the element under test is on line 4.
const std::string kHeader = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nL 0,10,0 0.7 255,255,255\n";

SceneError error_of(const std::string& text) {
    try {
        parse_scene(text, "t.rt");
    } catch (const SceneError& e) {
        return e;
    }
    ADD_FAILURE() << "parsed without error:\n" << text;
    return SceneError("t.rt", 0, 0, "no error");
}

// ---- Seed scenes ------------------------------------------------------------------------------------

TEST(ParserSeeds, EveryValidPerfAndTopLevelSceneParses) {
    std::vector<std::string> files = scenes_in(kSeedDir + "valid");
    for (const char* dir : {"perf", ""}) {
        const auto more = scenes_in(kSeedDir + dir);
        files.insert(files.end(), more.begin(), more.end());
    }
    ASSERT_GE(files.size(), 40u);
    for (const std::string& file : files) {
        try {
            const ParsedScene parsed = parse_scene_file(file);
            EXPECT_GE(parsed.scene.lights.size(), 1u) << file;
            EXPECT_GE(parsed.scene.object_count(), 1u) << file;
        } catch (const SceneError& e) {
            ADD_FAILURE() << e.what();
        }
    }
}

TEST(ParserSeeds, PerfAllObjectsFieldValues) {
    const Scene s = parse_scene_file(kSeedDir + "perf/perf_all_objects.rt").scene;
    EXPECT_EQ(s.spheres.size(), 7u);
    EXPECT_EQ(s.cylinders.size(), 7u);
    EXPECT_EQ(s.planes.size(), 4u);
    EXPECT_EQ(s.cones.size(), 0u);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.ambient.ratio, 0.3);
    EXPECT_EQ(s.ambient.color, (Color8{255, 255, 255}));
    EXPECT_EQ(s.camera.position, Vec3(10, 20, -50));
    EXPECT_EQ(s.camera.fov_degrees, 80.0);
    const double len = std::sqrt(0.2 * 0.2 + 0.35 * 0.35 + 1.0);
    EXPECT_NEAR(s.camera.direction.x, -0.2 / len, 1e-15);
    EXPECT_NEAR(s.camera.direction.y, -0.35 / len, 1e-15);
    EXPECT_NEAR(s.camera.direction.z, 1.0 / len, 1e-15);
    const Vec3 d = s.camera.direction;
    EXPECT_NEAR(d.x * d.x + d.y * d.y + d.z * d.z, 1.0, 1e-15);
    EXPECT_EQ(s.lights[0].position, Vec3(-25, 40, -25));
    EXPECT_EQ(s.lights[0].brightness, 1.0);
    EXPECT_EQ(s.spheres[1].center, Vec3(-5, 3, 10));
    EXPECT_EQ(s.spheres[1].diameter, 8.0);
    EXPECT_EQ(s.spheres[1].color, (Color8{255, 127, 0}));
    // cy 15,3,40 1,1,0 3 10: the axis is normalised.
    const Cylinder& cy = s.cylinders[6];
    EXPECT_NEAR(cy.axis.x, std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(cy.axis.y, std::sqrt(0.5), 1e-15);
    EXPECT_EQ(cy.axis.z, 0.0);
    EXPECT_EQ(cy.diameter, 3.0);
    EXPECT_EQ(cy.height, 10.0);
    EXPECT_EQ(s.planes[3].normal, Vec3(0, 0, -1));
}

TEST(ParserSeeds, SubjectExampleDecimals) {
    const Scene s = parse_scene_file(kSeedDir + "valid/valid_us01_basic.rt").scene;
    ASSERT_EQ(s.cylinders.size(), 1u);
    EXPECT_EQ(s.cylinders[0].center, Vec3(50.0, 0.0, 20.6));
    EXPECT_EQ(s.cylinders[0].diameter, 14.2);
    EXPECT_EQ(s.cylinders[0].height, 21.42);
    EXPECT_EQ(s.spheres[0].diameter, 12.6);
    EXPECT_EQ(s.planes[0].color, (Color8{0, 0, 225}));
    EXPECT_EQ(s.lights[0].brightness, 0.6);
}

TEST(ParserSeeds, StressSceneCountsAndBumpReferences) {
    const ParsedScene p = parse_scene_file(kSeedDir + "valid/stress_200_objects.rt");
    EXPECT_EQ(p.scene.object_count(), 200u);
    EXPECT_EQ(p.scene.lights.size(), 5u);
    EXPECT_EQ(p.bump_references.size(), 13u);
    ASSERT_FALSE(p.scene.planes.empty());
    EXPECT_EQ(p.scene.planes[0].options.checker, (Color8{40, 40, 40}));
}

// The bump reference points at the path's first character, counted in the file's own text.
TEST(ParserSeeds, BumpReferenceLineAndColumn) {
    const std::string file = kSeedDir + "valid/valid_texture_bump.rt";
    const ParsedScene p = parse_scene_file(file);
    ASSERT_EQ(p.bump_references.size(), 1u);
    std::ifstream in(file);
    std::string line;
    for (int i = 0; i < 7; ++i) std::getline(in, line);
    EXPECT_EQ(p.bump_references[0].path, "textures/brick.xpm");
    EXPECT_EQ(p.bump_references[0].line, 7);
    EXPECT_EQ(p.bump_references[0].column, static_cast<int>(line.find("bump:")) + 6);
    EXPECT_EQ(p.scene.spheres[0].options.bump_path, "textures/brick.xpm");
}

// Every element knows its line and the column of its identifier (after leading blanks), in
// the order of its kind's list; comments and blank lines count as lines.
TEST(Parser, RecordsEachElementsLineAndColumn) {
    const ParsedScene p = parse_scene(
        "# scene\n"
        "  A 0.2 255,255,255\n"
        "\n"
        "sp 0,0,5 1 255,0,0\n"
        "\tC 0,0,0 0,0,1 70\n"
        "L 1,1,1 0.5 255,255,255\n"
        "pl 0,-1,0 0,1,0 9,9,9\n"
        "   sp 2,0,5 1 0,255,0\n"
        "cy 0,0,9 0,1,0 1 2 1,2,3\n"
        "L 2,2,2 0.5 255,255,255 # second\n"
        "co 0,0,9 0,1,0 1 2 1,2,3\n",
        "places.rt");
    const ScenePlaces& at = p.places;
    EXPECT_EQ(at.ambient, (SourcePlace{2, 3}));
    EXPECT_EQ(at.camera, (SourcePlace{5, 2}));
    EXPECT_EQ(at.lights, (std::vector<SourcePlace>{{6, 1}, {10, 1}}));
    EXPECT_EQ(at.spheres, (std::vector<SourcePlace>{{4, 1}, {8, 4}}));
    EXPECT_EQ(at.planes, (std::vector<SourcePlace>{{7, 1}}));
    EXPECT_EQ(at.cylinders, (std::vector<SourcePlace>{{9, 1}}));
    EXPECT_EQ(at.cones, (std::vector<SourcePlace>{{11, 1}}));
}

TEST(ParserSeeds, NonexistentBumpFileStillParses) {
    const ParsedScene p = parse_scene_file(kSeedDir + "invalid/invalid_bump_nonexistent.rt");
    ASSERT_EQ(p.bump_references.size(), 1u);
    EXPECT_EQ(p.bump_references[0].path, "/nonexistent/path.xpm");
    EXPECT_EQ(p.bump_references[0].line, 4);
    EXPECT_EQ(p.bump_references[0].column, 25);  // "sp 0,0,0 5 255,0,0 bump:" is 24 characters
}

struct SeedCase {
    const char* file;
    int line;    // from INDEX.md
    int column;  // where the offending token starts
};

// Every invalid scene of INDEX.md except invalid_bump_nonexistent.rt (which parses).
const SeedCase kInvalidSeeds[] = {
    {"invalid_ambient_missing_color", 1, 6},
    {"invalid_ambient_ratio_negative", 1, 3},
    {"invalid_bump_empty_path", 4, 25},
    {"invalid_camera_direction_out_of_range", 5, 22},
    {"invalid_camera_missing_fov", 2, 16},
    {"invalid_camera_zero_direction", 2, 11},
    {"invalid_checker_missing_component", 4, 28},
    {"invalid_checker_negative_color", 4, 28},
    {"invalid_checker_overflow", 4, 28},
    {"invalid_color_float", 4, 12},
    {"invalid_color_four_components", 4, 20},
    {"invalid_color_negative", 4, 12},
    {"invalid_color_range", 8, 49},
    {"invalid_color_two_components", 4, 12},
    {"invalid_cone_zero_axis", 4, 10},
    {"invalid_cone_zero_diameter", 4, 16},
    {"invalid_cone_zero_height", 4, 18},
    {"invalid_coord_inf", 4, 4},
    {"invalid_coord_nan", 4, 4},
    {"invalid_cylinder_axis_out_of_range", 8, 20},
    {"invalid_cylinder_zero_axis", 4, 10},
    {"invalid_cylinder_zero_diameter", 4, 16},
    {"invalid_cylinder_zero_height", 4, 18},
    {"invalid_double_sign", 4, 4},
    {"invalid_fov_180", 2, 17},
    {"invalid_fov_181", 2, 17},
    {"invalid_fov_zero", 2, 17},
    {"invalid_huge_coordinate", 4, 4},
    {"invalid_leading_dot", 4, 4},
    {"invalid_light_brightness_negative", 3, 10},
    {"invalid_light_brightness_over", 3, 10},
    {"invalid_light_missing_color", 3, 13},
    {"invalid_line_too_long", 8, 4097},
    {"invalid_number_format", 8, 33},
    {"invalid_plane_normal_out_of_range", 8, 22},
    {"invalid_plane_zero_normal", 4, 10},
    {"invalid_sign_only", 4, 4},
    {"invalid_sphere_missing_color", 4, 11},
    {"invalid_sphere_missing_diameter", 4, 9},
    {"invalid_sphere_zero_diameter", 4, 10},
    {"invalid_trailing_dot", 4, 4},
    {"invalid_trailing_token", 8, 57},
    {"invalid_unknown_option", 4, 20},
    {"invalid_vector_components", 8, 4},
    {"invalid_vector_spaces", 4, 4},
};

class InvalidSeed : public testing::TestWithParam<SeedCase> {};

TEST_P(InvalidSeed, RejectedAtIndexLine) {
    const std::string file = kSeedDir + "invalid/" + GetParam().file + ".rt";
    try {
        parse_scene_file(file);
        FAIL() << file << " parsed";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.line(), GetParam().line) << e.what();
        EXPECT_EQ(e.column(), GetParam().column) << e.what();
        EXPECT_EQ(e.file(), file);
        EXPECT_NE(e.message().find("expected"), std::string::npos) << e.what();
        EXPECT_NE(e.message().find("found"), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()), file + ":" + std::to_string(GetParam().line) + ":" +
                                             std::to_string(GetParam().column) + ": " + e.message());
    }
}

INSTANTIATE_TEST_SUITE_P(Seeds, InvalidSeed, testing::ValuesIn(kInvalidSeeds),
                         [](const auto& info) { return std::string(info.param.file); });

// Every invalid seed file is in the table above, so a new one cannot be silently skipped.
TEST(ParserSeeds, InvalidTableCoversTheDirectory) {
    std::vector<std::string> expected;
    for (const SeedCase& c : kInvalidSeeds) expected.push_back(kSeedDir + "invalid/" + c.file + ".rt");
    expected.push_back(kSeedDir + "invalid/invalid_bump_nonexistent.rt");
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(scenes_in(kSeedDir + "invalid"), expected);
}

// ---- Malformed inline inputs ------------------------------------------------------------------------

struct BadCase {
    const char* name;
    std::string text;
    int line;
    int column;
    std::vector<std::string> words;  // each must appear in the message
};

std::string object(const std::string& line) {
    return kHeader + line + "\n";
}

const std::string kSphere = "sp 0,0,0 5 255,0,0\n";

std::vector<BadCase> bad_cases() {
    return {
        {"Exponent",
         object("sp 1e3,0,0 5 255,0,0"),
         4,
         4,
         {"sphere centre x", "expected a number", "'1e3'", "exponent"}},
        {"ExponentInDiameter", object("sp 0,0,0 5E1 255,0,0"), 4, 10, {"diameter", "'5E1'"}},
        {"LeadingDot", object("sp 0,0,0 .5 255,0,0"), 4, 10, {"sphere diameter", "'.5'", "before the dot"}},
        {"TrailingDot", object("sp 0,0,0 5. 255,0,0"), 4, 10, {"'5.'", "after the dot"}},
        {"DoubleSign", object("sp 0,0,--1 5 255,0,0"), 4, 8, {"centre z", "'--1'"}},
        {"SignOnly",
         kHeader.substr(0, 37) + "L 0,10,0 + 255,255,255\n" + kSphere,
         3,
         10,
         {"light brightness", "expected a number in [0, 1]", "'+'"}},
        {"Nan", object("sp 0,0,0 nan 255,0,0"), 4, 10, {"diameter", "'nan'"}},
        {"Inf", object("sp inf,0,0 5 255,0,0"), 4, 4, {"centre x", "'inf'"}},
        {"NegativeInf", object("sp 0,-inf,0 5 255,0,0"), 4, 6, {"centre y", "'-inf'"}},
        {"DoubleDot", object("sp 0,0,0 12..3 255,0,0"), 4, 10, {"'12..3'"}},
        {"Colour256",
         object("sp 0,0,0 5 0,256,0"),
         4,
         14,
         {"sphere colour G", "integer in [0, 255]", "'256'"}},
        {"ColourFraction", object("sp 0,0,0 5 0,0,255.5"), 4, 16, {"colour B", "integer", "'255.5'"}},
        {"ColourNegative", object("sp 0,0,0 5 -1,0,0"), 4, 12, {"colour R", "'-1'"}},
        {"ColourIntOverflow", object("sp 0,0,0 5 99999999999,0,0"), 4, 12, {"integer", "'99999999999'"}},
        {"ColourFourComponents", object("sp 0,0,0 5 1,2,3,4"), 4, 18, {"R,G,B", "more than 3", "'1,2,3,4'"}},
        {"ColourTwoComponents", object("sp 0,0,0 5 1,2"), 4, 12, {"sphere colour", "R,G,B", "'1,2'"}},
        {"ColourEmptyComponent", object("sp 0,0,0 5 1,,2"), 4, 14, {"colour G", "found nothing"}},
        {"VectorWithSpaces",
         "A 0.2 255,255,255\nC 0, 0, -10 0,0,1 70\n",
         2,
         3,
         {"camera position", "x,y,z", "no spaces", "'0,'"}},
        {"VectorEmptyComponent", object("sp 0,,0 1 1,1,1"), 4, 6, {"centre y", "found nothing"}},
        {"ZeroDirection",
         object("pl 0,0,0 0,0,0 255,0,0"),
         4,
         10,
         {"plane normal", "direction must not be zero", "'0,0,0'"}},
        {"TinyDirection", object("pl 0,0,0 0.00001,0,0 1,1,1"), 4, 10, {"direction must not be zero"}},
        {"DirectionOutOfRange",
         object("cy 0,0,0 0,1.5,0 1 1 1,1,1"),
         4,
         12,
         {"cylinder axis y", "[-1, 1]", "'1.5'"}},
        {"DirectionMissing", object("co 0,0,0"), 4, 9, {"cone axis", "found end of line"}},
        {"FovZero", "A 0.2 255,255,255\nC 0,0,-10 0,0,1 0\n", 2, 17, {"camera fov", "> 0 and < 180", "'0'"}},
        {"Fov180", "A 0.2 255,255,255\nC 0,0,-10 0,0,1 180\n", 2, 17, {"camera fov", "'180'"}},
        {"FovNegative", "C 0,0,-10 0,0,1 -5\n", 1, 17, {"camera fov", "'-5'"}},
        {"RatioAboveOne", "A 1.01 255,255,255\n", 1, 3, {"ambient ratio", "[0, 1]", "'1.01'"}},
        {"DuplicateAmbient",
         kHeader + "A 0.5 1,1,1\n" + kSphere,
         4,
         1,
         {"ambient", "found a second one", "already declared at line 1"}},
        {"DuplicateCameraIndented",
         kHeader + kSphere + "\t C 0,0,0 0,0,1 60\n",
         5,
         3,
         {"camera", "'C'", "already declared at line 2"}},
        {"MissingAmbient",
         "C 0,0,-10 0,0,1 70\nL 0,0,0 1 1,1,1\nsp 0,0,0 1 1,1,1",
         3,
         1,
         {"expected an ambient 'A' line", "found end of file"}},
        {"MissingCamera",
         "A 0.2 1,1,1\nL 0,0,0 1 1,1,1\nsp 0,0,0 1 1,1,1\n",
         3,
         1,
         {"expected a camera 'C' line", "found end of file"}},
        {"MissingLight",
         "A 0.2 1,1,1\nC 0,0,0 0,0,1 70\nsp 0,0,0 1 1,1,1\n\n",
         4,
         1,
         {"light 'L'", "found end of file"}},
        // Objects are optional (tests/test_empty_scene.cpp); the light still is not.
        {"MissingLightInASceneWithoutObjects",
         "A 0.2 1,1,1\nC 0,0,0 0,0,1 70\n# nothing else\n",
         3,
         1,
         {"expected at least one light 'L' line", "found end of file"}},
        {"EmptyFile", "", 1, 1, {"expected an ambient 'A' line", "found end of file"}},
        {"OnlyBlankLines", "\n  \n\t\n", 3, 1, {"ambient 'A'", "end of file"}},
        {"UnknownIdentifier",
         "xx 1 2\n",
         1,
         1,
         {"expected an element identifier (A, C, L, sp, pl, cy, co), found 'xx'"}},
        {"IdentifierWithoutSpace",
         object("sp0,0,0 5 255,0,0"),
         4,
         1,
         {"element identifier", "found 'sp0,0,0'"}},
        {"LowerCaseIdentifier", "  a 0.2 255,255,255\n", 1, 3, {"element identifier", "found 'a'"}},
        {"HashInsideTokenIsNotAComment", object("sp 0,0,0 5 1,1,1#x"), 4, 16, {"colour B", "'1#x'"}},
        {"CommentGluedToIdentifier", "A#x 0.2 1,1,1\n", 1, 1, {"element identifier", "'A#x'"}},
        {"ExtraTokenOnAmbient",
         "A 0.2 255,255,255 extra\n",
         1,
         19,
         {"ambient", "expected end of line", "'extra'"}},
        {"OptionOnLight",
         kHeader.substr(0, 37) + "L 0,10,0 0.7 255,255,255 checker:1,1,1\n",
         3,
         26,
         {"light", "expected end of line", "'checker:1,1,1'"}},
        {"MissingDiameterBeforeComment",
         object("sp 0,0,0   # no diameter"),
         4,
         9,
         {"sphere diameter", "found end of line"}},
        {"ZeroDiameter",
         object("sp 0,0,0 0 1,1,1"),
         4,
         10,
         {"sphere diameter", "> 0 and <= 10000000", "'0'"}},
        {"DiameterTooLarge", object("sp 0,0,0 10000000.1 1,1,1"), 4, 10, {"'10000000.1'"}},
        {"NegativeHeight", object("co 0,0,0 0,1,0 1 -2 1,1,1"), 4, 18, {"cone height", "'-2'"}},
        {"CoordinateTooLarge",
         object("sp 10000000.5,0,0 5 1,1,1"),
         4,
         4,
         {"sphere centre x", "[-10000000, 10000000]", "'10000000.5'"}},
        {"CoordinateTooSmall", object("sp 0,0,-10000000.5 5 1,1,1"), 4, 8, {"centre z", "'-10000000.5'"}},
        {"HugeDigitString",
         object("sp 0," + std::string(400, '9') + ",0 5 1,1,1"),
         4,
         6,
         {"centre y", "expected a number", "...'"}},
        {"UnknownOption",
         object("sp 0,0,0 5 1,1,1 shiny"),
         4,
         18,
         {"sphere option", "expected checker:R,G,B, bump:PATH or end of line, found 'shiny'"}},
        {"RepeatedChecker",
         object("sp 0,0,0 5 1,1,1 checker:0,0,0 checker:1,1,1"),
         4,
         32,
         {"expected checker:R,G,B, bump:PATH or end of line", "'checker:1,1,1'", "already given"}},
        {"RepeatedBump",
         object("pl 0,0,0 0,1,0 1,1,1 bump:a.xpm checker:1,1,1 bump:b.xpm"),
         4,
         47,
         {"plane option", "'bump:b.xpm'", "already given"}},
        {"CheckerWithoutColour",
         object("sp 0,0,0 5 1,1,1 checker:"),
         4,
         26,
         {"checker colour", "R,G,B", "found nothing"}},
        {"CheckerBadComponent",
         object("cy 0,0,0 0,1,0 1 1 1,1,1 checker:1,2,x"),
         4,
         38,
         {"checker colour B", "'x'"}},
        {"EmptyBumpPath",
         object("sp 0,0,0 5 1,1,1 bump:"),
         4,
         23,
         {"bump path", "after 'bump:'", "end of line"}},
        {"EmptyBumpPathThenOption",
         object("sp 0,0,0 5 1,1,1 bump: checker:1,1,1"),
         4,
         23,
         {"bump path", "a space"}},
        {"LineTooLong",
         "A 0.2 255,255,255\n# " + std::string(5000, 'x') + "\n",
         2,
         4097,
         {"line too long", "at most 4096 characters", "found 5002"}},
        {"NulByte", object(std::string("sp 0,0\0,0 5 1,1,1", 17)), 4, 7, {"control character 0x00"}},
        {"ControlCharInComment", kHeader + "# bell \x07 here\n", 4, 8, {"control character 0x07"}},
        {"LoneCarriageReturn", "A 0.2\r 255,255,255\n", 1, 6, {"control character 0x0D"}},
        {"NonAsciiOutsideComment", object("sp 0,0,0 5 1,1,1 bump:caf\xC3\xA9.xpm"), 4, 26, {"byte 0xC3"}},
    };
}

class BadInput : public testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ErrorPointsAtTheOffendingToken) {
    const BadCase& c = GetParam();
    const SceneError e = error_of(c.text);
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_EQ(e.file(), "t.rt");
    for (const std::string& word : c.words) {
        EXPECT_NE(e.message().find(word), std::string::npos) << "'" << word << "' not in: " << e.what();
    }
    EXPECT_EQ(std::string(e.what()),
              "t.rt:" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": " + e.message());
}

INSTANTIATE_TEST_SUITE_P(Inline, BadInput, testing::ValuesIn(bad_cases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ParserErrors, LongTokensAreCutInMessages) {
    const SceneError e = error_of(object("sp 0,0,0 5 1,1,1 " + std::string(300, 'q')));
    EXPECT_LT(e.message().size(), 160u) << e.what();
    EXPECT_NE(e.message().find("qqq...'"), std::string::npos) << e.what();
}

TEST(ParserErrors, WhatWithoutLine) {
    const SceneError e("scene.rt", 0, 0, "cannot open file: No such file or directory");
    EXPECT_STREQ(e.what(), "scene.rt: cannot open file: No such file or directory");
    const SceneError f("scene.rt", 3, 7, "bad");
    EXPECT_STREQ(f.what(), "scene.rt:3:7: bad");
}

// ---- Inputs that must be accepted -------------------------------------------------------------------

Scene parse(const std::string& text) {
    return parse_scene(text, "t.rt").scene;
}

TEST(ParserAccepts, CrlfLineEnds) {
    const Scene s =
        parse("A 0.2 255,255,255\r\nC 0,0,-10 0,0,1 70\r\nL 0,10,0 0.7 1,2,3\r\nsp 0,0,0 5 4,5,6\r\n");
    EXPECT_EQ(s.lights[0].color, (Color8{1, 2, 3}));
    EXPECT_EQ(s.spheres[0].color, (Color8{4, 5, 6}));
}

TEST(ParserAccepts, CrlfErrorsKeepColumns) {
    const SceneError e = error_of("A 0.2 255,255,255\r\nC 0,0,-10 0,0,1\r\n");
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.column(), 16);
}

TEST(ParserAccepts, TabsAndRunsOfBlanks) {
    const Scene s = parse(
        "A\t0.2\t\t255,255,255\nC  \t 0,0,-10\t0,0,1 70\n\tL 0,10,0 0.7 255,255,255\t\n"
        "sp\t0,0,0\t\t5\t255,0,0 \t\n");
    EXPECT_EQ(s.ambient.ratio, 0.2);
    EXPECT_EQ(s.spheres[0].diameter, 5.0);
}

TEST(ParserAccepts, CommentsAfterElementsAndOnTheirOwn) {
    const Scene s = parse(
        "# header\n  # indented comment\nA 0.2 255,255,255 # ambient\nC 0,0,-10 0,0,1 70\t#cam\n"
        "L 0,10,0 0.7 255,255,255 #\nsp 0,0,0 5 255,0,0 checker:1,2,3 # two colours\n");
    ASSERT_EQ(s.spheres.size(), 1u);
    EXPECT_EQ(s.spheres[0].options.checker, (Color8{1, 2, 3}));
}

TEST(ParserAccepts, CommentsMayHoldUtf8) {
    EXPECT_NO_THROW(parse(kHeader + "# caf\xC3\xA9 \xE2\x80\x94 ok\n" + kSphere));
}

TEST(ParserAccepts, ManyFractionDigitsAreRoundedExactly) {
    const Scene s =
        parse(object("sp 0.12345678901234567890123,-0.1000000000000000055511151231257827,0 "
                     "1.00000000000000011102230246251565404236316680908203125 1,1,1"));
    EXPECT_EQ(s.spheres[0].center.x, 0.12345678901234567890123);
    EXPECT_EQ(s.spheres[0].center.y, -0.1);
    // Exactly halfway between 1 and the next double: ties to even gives 1.
    EXPECT_EQ(s.spheres[0].diameter, 1.0);
}

// Short numbers take a fast path (digits / 10^k), long ones std::from_chars: both give the
// correctly rounded double, as strtod does, for every length and position of the dot.
TEST(ParserAccepts, EveryNumberLengthIsCorrectlyRounded) {
    std::mt19937_64 rng(23);
    auto digits = [&](int count) {
        std::string d;
        for (int k = 0; k < count; ++k) d += char('0' + rng() % 10);
        return d;
    };
    std::string text = kHeader;
    std::vector<std::string> numbers;
    for (int i = 0; i < 3000; ++i) {
        // 1 to 7 integer digits (|x| < 1e7) and 0 to 15 fraction digits: 1 to 22 in all.
        const int fraction = int(rng() % 16);
        std::string n = rng() % 2 ? "-" : "";
        n += digits(1 + int(rng() % 7));
        if (fraction > 0) {
            n += '.';
            n += digits(fraction);
        }
        numbers.push_back(n);
        text += "sp " + n + ",0,0 1 1,1,1\n";
    }
    const Scene s = parse(text);
    ASSERT_EQ(s.spheres.size(), numbers.size());
    for (std::size_t i = 0; i < numbers.size(); ++i)
        EXPECT_EQ(s.spheres[i].center.x, std::strtod(numbers[i].c_str(), nullptr)) << numbers[i];
}

TEST(ParserAccepts, FovIsARealNumber) {
    EXPECT_EQ(
        parse("A 0.2 1,1,1\nC 0,0,0 0,0,1 179.5\nL 0,0,0 1 1,1,1\nsp 0,0,5 1 1,1,1\n").camera.fov_degrees,
        179.5);
    EXPECT_EQ(
        parse("A 0.2 1,1,1\nC 0,0,0 0,0,1 0.001\nL 0,0,0 1 1,1,1\nsp 0,0,5 1 1,1,1\n").camera.fov_degrees,
        0.001);
}

TEST(ParserAccepts, CoordinateAndSizeLimitsAreInclusive) {
    const Scene s = parse(object("sp 10000000,-10000000.0,+0 10000000 1,1,1"));
    EXPECT_EQ(s.spheres[0].center, Vec3(1e7, -1e7, 0));
    EXPECT_EQ(s.spheres[0].diameter, 1e7);
}

TEST(ParserAccepts, RangeEndsAndSignedZeros) {
    const Scene s = parse(
        "A 0 0,0,0\nC -0,0,0 0,0,-1 70\nL 0,0,0 1.0 255,255,255\nL 0,0,0 0.0 +255,-0,007\n"
        "sp 0,0,0 0.00001 1,1,1\n");
    EXPECT_EQ(s.ambient.ratio, 0.0);
    EXPECT_TRUE(std::signbit(s.camera.position.x));
    EXPECT_EQ(s.lights[1].color, (Color8{255, 0, 7}));
    EXPECT_EQ(s.spheres[0].diameter, 1e-5);
}

TEST(ParserAccepts, NoTrailingNewlineAndByteOrderMark) {
    const Scene s = parse("\xEF\xBB\xBF" + kHeader + "sp 0,0,0 5 255,0,0");
    EXPECT_EQ(s.spheres.size(), 1u);
    // Columns on the first line do not count the mark.
    const SceneError e = error_of(
        "\xEF\xBB\xBF"
        "A 2 1,1,1\n");
    EXPECT_EQ(e.column(), 3);
}

TEST(ParserAccepts, LineOfExactly4096Characters) {
    const std::string comment = "#" + std::string(4095, 'x');
    EXPECT_NO_THROW(parse(comment + "\n" + comment + "\r\n" + kHeader + kSphere));
}

TEST(ParserAccepts, AnyOrderAndManyLights) {
    std::string text = kSphere + "co 0,0,0 0,-1,0 2 3 9,9,9 bump:b.xpm checker:1,1,1\n";
    for (int i = 0; i < 40; ++i) text += "L " + std::to_string(i) + ",0,0 0.5 255,255,255\n";
    text += "C 0,0,-10 0,0,1 70\nA 0.2 255,255,255\n";
    const ParsedScene p = parse_scene(text, "t.rt");
    EXPECT_EQ(p.scene.lights.size(), 40u);
    ASSERT_EQ(p.scene.cones.size(), 1u);
    EXPECT_EQ(p.scene.cones[0].axis, Vec3(0, -1, 0));
    EXPECT_EQ(p.scene.cones[0].options.bump_path, "b.xpm");
    EXPECT_EQ(p.scene.cones[0].options.checker, (Color8{1, 1, 1}));
    ASSERT_EQ(p.bump_references.size(), 1u);
    EXPECT_EQ(p.bump_references[0].line, 2);
    EXPECT_EQ(p.bump_references[0].column, 32);
}

// The miniRT subject asks for A, C and L; objects are optional (the image is the background).
TEST(ParserAccepts, NoObjects) {
    const ParsedScene p = parse_scene(kHeader + "\n# only a comment\n", "t.rt");
    EXPECT_EQ(p.scene.object_count(), 0u);
    EXPECT_EQ(p.scene.lights.size(), 1u);
    EXPECT_EQ(p.scene.camera.position, Vec3(0, 0, -10));
}

TEST(ParserAccepts, BumpPathKeepsHashAndPunctuation) {
    const ParsedScene p = parse_scene(object("sp 0,0,0 5 1,1,1 bump:../tex/a#b,c:d.xpm"), "t.rt");
    EXPECT_EQ(p.scene.spheres[0].options.bump_path, "../tex/a#b,c:d.xpm");
}

TEST(ParserDirections, NormalisedOnLoad) {
    const Scene s = parse("A 0.2 1,1,1\nC 0,0,0 1,1,1 70\nL 0,0,0 1 1,1,1\npl 0,0,0 0,0,0.5 1,1,1\n");
    const double k = 1.0 / std::sqrt(3.0);
    EXPECT_NEAR(s.camera.direction.x, k, 1e-16);
    EXPECT_NEAR(s.camera.direction.z, k, 1e-16);
    EXPECT_EQ(s.planes[0].normal, Vec3(0, 0, 1));
}

TEST(ParserDirections, UnitVectorsAreKeptBitForBit) {
    const Scene s = parse(object("pl 0,0,0 0.6,-0.8,0 1,1,1"));
    EXPECT_EQ(s.planes[0].normal, Vec3(0.6, -0.8, 0.0));
}

std::string fixed(double v) {
    std::array<char, 400> buf;
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed);
    return std::string(buf.data(), r.ptr);
}

// Normalising twice changes nothing: the property the writer's round trip relies on.
TEST(ParserDirections, NormalisationIsIdempotent) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> uniform(-1.0, 1.0);
    for (int i = 0; i < 10000; ++i) {
        const double x = uniform(rng), y = uniform(rng), z = i % 7 == 0 ? 0.0 : uniform(rng);
        if (x * x + y * y + z * z < 1e-8) continue;
        const std::string first = object("pl 0,0,0 " + fixed(x) + "," + fixed(y) + "," + fixed(z) + " 1,1,1");
        const Vec3 n = parse(first).planes[0].normal;
        const std::string second =
            object("pl 0,0,0 " + fixed(n.x) + "," + fixed(n.y) + "," + fixed(n.z) + " 1,1,1");
        ASSERT_EQ(parse(second).planes[0].normal, n) << first;
    }
}

// ---- Files ------------------------------------------------------------------------------------------

TEST(ParserFiles, MissingFile) {
    const std::string path = kSeedDir + "no_such_scene.rt";
    try {
        parse_scene_file(path);
        FAIL();
    } catch (const SceneError& e) {
        EXPECT_EQ(e.line(), 0);
        EXPECT_EQ(std::string(e.what()), path + ": does not exist");
    }
}

TEST(ParserFiles, DirectoryFailsCleanly) {
    try {
        parse_scene_file(kSeedDir + "valid");
        FAIL();
    } catch (const SceneError& e) {
        EXPECT_EQ(e.line(), 0);
        EXPECT_EQ(e.message(), "is a directory, not a scene file") << e.what();
    }
}

TEST(ParserFiles, AnyNameAndBinaryRead) {
    const fs::path path =
        fs::temp_directory_path() / ("rt_parser_test_" + std::to_string(::getpid()) + ".scene");
    {
        std::ofstream out(path, std::ios::binary);
        out << "A 0.2 255,255,255\r\nC 0,0,-10 0,0,1 70\r\nL 0,10,0 0.7 255,255,255\r\n" << kSphere;
    }
    EXPECT_EQ(parse_scene_file(path.string()).scene.spheres.size(), 1u);
    fs::remove(path);
}

// ---- Robustness -------------------------------------------------------------------------------------

// Mutated scenes either parse or throw SceneError; nothing else (the sanitizers watch for the rest).
TEST(ParserRobustness, MutatedInputsNeverCrash) {
    const std::string base =
        kHeader +
        "sp 0,0,0 5 255,0,0 checker:1,2,3 bump:x.xpm\n"
        "cy 1.5,-2,3 0,1,0 2 4 9,9,9\nco 0,0,0 1,0,0 1 1 1,1,1\npl 0,0,0 0,1,0 1,1,1 # c\n";
    const char alphabet[] = "0123456789.,+-# \t\r\nAeEsplcyobumpchekr:\0\x7f\xff";
    std::mt19937 rng(7);
    int parsed = 0;
    for (int i = 0; i < 20000; ++i) {
        std::string text = base;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < edits; ++k) {
            const std::size_t at = rng() % (text.size() + 1);
            const char c = alphabet[rng() % (sizeof alphabet - 1)];
            switch (rng() % 3) {
                case 0:
                    text.insert(at, 1, c);
                    break;
                case 1:
                    if (at < text.size()) text[at] = c;
                    break;
                default:
                    text.erase(at, std::min<std::size_t>(rng() % 8, text.size() - std::min(at, text.size())));
            }
        }
        try {
            parse_scene(text, "fuzz.rt");
            ++parsed;
        } catch (const SceneError& e) {
            EXPECT_GE(e.line(), 1);
            EXPECT_GE(e.column(), 1);
        }
    }
    EXPECT_GT(parsed, 0);
}

}  // namespace
}  // namespace rt

namespace rt {
namespace {

TEST(ParseSceneFile, EndlessDeviceIsRejectedNotReadForever) {
    // NUL bytes are never valid, so reading stops within the first overlong line.
    try {
        parse_scene_file("/dev/zero");
        FAIL() << "expected a SceneError";
    } catch (const SceneError& e) {
        EXPECT_EQ(e.line(), 1);
        EXPECT_EQ(e.column(), 4097);
        EXPECT_NE(
            std::string(e.what()).find("line too long: expected at most 4096 characters, found more than"),
            std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace rt
