// The parser split into parts (ParseOptions::parts): every split gives the scene, places, bump
// references and first error of the text parsed as one part, including the errors that only the
// whole text shows (a second A or C, a missing element, elements of several kinds).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "scene/parser.h"
#include "scene/writer.h"
#include "test_support.h"

namespace rt {
namespace {

// What a parse gives: the parsed scene or the error's what(), comparable as a whole.
struct Outcome {
    bool parsed = false;
    ParsedScene scene;
    std::string error;
};

Outcome parse_in(const std::string& text, int parts) {
    Outcome o;
    try {
        o.scene = parse_scene(text, "t.rt", ParseOptions{parts});
        o.parsed = true;
    } catch (const SceneError& e) {
        o.error = e.what();
    }
    return o;
}

void expect_same_places(const ScenePlaces& a, const ScenePlaces& b) {
    EXPECT_EQ(a.ambient, b.ambient);
    EXPECT_EQ(a.camera, b.camera);
    EXPECT_EQ(a.lights, b.lights);
    EXPECT_EQ(a.spheres, b.spheres);
    EXPECT_EQ(a.planes, b.planes);
    EXPECT_EQ(a.cylinders, b.cylinders);
    EXPECT_EQ(a.cones, b.cones);
}

void expect_same_bumps(const std::vector<BumpReference>& a, const std::vector<BumpReference>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].path, b[i].path) << i;
        EXPECT_EQ(a[i].line, b[i].line) << i;
        EXPECT_EQ(a[i].column, b[i].column) << i;
    }
}

// The text parsed in each number of parts up to `max_parts` gives what one part gives.
void expect_every_split_agrees(const std::string& text, int max_parts, const std::string& what) {
    const Outcome whole = parse_in(text, 1);
    for (int parts = 2; parts <= max_parts; ++parts) {
        SCOPED_TRACE(what + " in " + std::to_string(parts) + " parts");
        const Outcome split = parse_in(text, parts);
        ASSERT_EQ(split.parsed, whole.parsed) << split.error << whole.error;
        EXPECT_EQ(split.error, whole.error);
        if (!whole.parsed) continue;
        EXPECT_TRUE(split.scene.scene == whole.scene.scene);
        expect_same_places(split.scene.places, whole.scene.places);
        expect_same_bumps(split.scene.bump_references, whole.scene.bump_references);
    }
}

std::string error_in(const std::string& text, int parts) {
    const Outcome o = parse_in(text, parts);
    EXPECT_FALSE(o.parsed) << "parsed in " << parts << " parts";
    return o.error;
}

const std::string kHeader = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nL 0,10,0 0.7 255,255,255\n";

// `count` numbered sphere lines ("sp <i>,0,5 1 1,2,3"), one per line.
std::string spheres(int count, int first = 0) {
    std::string text;
    for (int i = first; i < first + count; ++i) text += "sp " + std::to_string(i) + ",0,5 1 1,2,3\n";
    return text;
}

TEST(ParserParts, EverySeedSceneGivesTheSameResultInAnySplit) {
    std::vector<std::filesystem::path> files = test::valid_seed_scenes();
    for (const auto& e : std::filesystem::directory_iterator(test::seed_dir() / "invalid"))
        files.push_back(e.path());
    ASSERT_GE(files.size(), 80u);
    for (const auto& file : files) expect_every_split_agrees(test::slurp(file), 9, file.filename().string());
}

TEST(ParserParts, MixedSceneWithOptionsCommentsAndCrlf) {
    std::mt19937 rng(11);
    std::string text = "\xEF\xBB\xBF# generated\r\n" + kHeader;
    for (int i = 0; i < 3000; ++i) {
        const std::string at = std::to_string(int(rng() % 200) - 100) + "." + std::to_string(rng() % 1000) +
                               ",1.5," + std::to_string(i);
        switch (rng() % 6) {
            case 0:
                text += "sp " + at + " 2 10,20,30 checker:1,2,3\r\n";
                break;
            case 1:
                text += "\tpl " + at + " 0,1,0 9,9,9 bump:maps/m" + std::to_string(i % 7) + ".xpm  # plane\n";
                break;
            case 2:
                text += "cy " + at + " 0,1,0.5 1 2 1,2,3 bump:c.xpm checker:4,5,6\n";
                break;
            case 3:
                text += "co " + at + " 1,0,0 1 2 1,2,3\n";
                break;
            case 4:
                text += "L " + at + " 0.3 200,100,50\n\n";
                break;
            default:
                text += "   # comment " + std::to_string(i) + "\n";
        }
    }
    const Outcome whole = parse_in(text, 1);
    ASSERT_TRUE(whole.parsed) << whole.error;
    EXPECT_GT(whole.scene.bump_references.size(), 500u);
    expect_every_split_agrees(text, 16, "mixed scene");
}

TEST(ParserParts, WrittenSphereFieldMatchesTheSerialParse) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-500.0, 500.0);
    Scene s = parse_scene(kHeader + "sp 0,0,0 1 1,1,1\n", "h.rt").scene;
    s.spheres.clear();
    for (int i = 0; i < 20000; ++i)
        s.spheres.push_back({Vec3(u(rng), u(rng), u(rng)), 1.0 + u(rng) * 1e-3, {1, 2, 3}, {}});
    const std::string text = write_scene(s);
    const Outcome whole = parse_in(text, 1);
    ASSERT_TRUE(whole.parsed) << whole.error;
    EXPECT_TRUE(whole.scene.scene == s);
    for (int parts : {2, 3, 7, 64}) {
        const Outcome split = parse_in(text, parts);
        ASSERT_TRUE(split.parsed) << split.error;
        EXPECT_TRUE(split.scene.scene == s) << parts;
        expect_same_places(split.scene.places, whole.scene.places);
    }
    // The default split (one part per hardware thread above 1 MiB) gives the same scene.
    EXPECT_TRUE(parse_scene(text, "t.rt").scene == s);
}

// Lines 1-3 the header, then 4000 spheres: with 4 parts, line 10 is in the first part, line
// 3990 in the last.
TEST(ParserParts, ErrorInTheFirstOrLastPart) {
    const std::string body = spheres(4000);
    for (int line : {10, 3990}) {
        std::string text = kHeader + body;
        const std::size_t at = text.find("sp " + std::to_string(line - 4) + ",");
        text.replace(at, 2, "sq");
        const std::string expected =
            "t.rt:" + std::to_string(line) +
            ":1: expected an element identifier (A, C, L, sp, pl, cy, co), found 'sq'";
        for (int parts : {1, 2, 4, 9}) EXPECT_EQ(error_in(text, parts), expected) << parts;
    }
}

TEST(ParserParts, OfTwoErrorsInTwoPartsTheEarlierWins) {
    std::string text = kHeader + spheres(2000);
    text.replace(text.find("sp 1990,0,5 1 1,2,3"), 19, "sp 1990,0,5 0 1,2,3");  // last part: diameter 0
    text.replace(text.find("sp 20,0,5 1 1,2,3"), 17, "sp 20,0,5 1 1,2,300");    // first part: colour
    const std::string expected = "t.rt:24:17: sphere colour B: expected an integer in [0, 255], found '300'";
    for (int parts : {1, 2, 3, 5}) EXPECT_EQ(error_in(text, parts), expected) << parts;
}

TEST(ParserParts, SecondCameraInALaterPartNamesTheFirst) {
    const std::string text = kHeader + spheres(2000) + "C 1,1,1 0,0,1 60\n" + spheres(10, 2000);
    const std::string expected =
        "t.rt:2004:1: camera: expected one 'C' line, found a second one (already declared at line 2)";
    for (int parts : {1, 2, 4, 8}) EXPECT_EQ(error_in(text, parts), expected) << parts;
}

TEST(ParserParts, SecondAmbientBeatsALaterErrorAndLosesToAnEarlierOne) {
    // The first A is in the last part, the second one after it; a malformed second A is reported
    // as a second A (that check comes first on its line).
    const std::string tail = "A 0.3 1,1,1\nA 0.4 1,1\nsp 1,2,3 0 1,1,1\n";
    const std::string text = "C 0,0,-10 0,0,1 70\nL 0,10,0 0.7 255,255,255\n" + spheres(3000) + tail;
    const std::string second =
        "t.rt:3004:1: ambient: expected one 'A' line, found a second one (already declared at line 3003)";
    for (int parts : {1, 2, 3, 6}) EXPECT_EQ(error_in(text, parts), second) << parts;
    // An error in an earlier part than both comes first.
    std::string early = text;
    early.replace(early.find("sp 5,0,5 1"), 10, "sp 5,0,5 x");
    for (int parts : {1, 2, 3, 6}) {
        EXPECT_EQ(error_in(early, parts),
                  "t.rt:8:10: sphere diameter: expected a number > 0 and <= 10000000, found 'x'")
            << parts;
    }
}

TEST(ParserParts, MissingElementsAreReportedAtTheLastLine) {
    const std::string no_light = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\n" + spheres(3000) + "# end\n";
    for (int parts : {1, 2, 5})
        EXPECT_EQ(error_in(no_light, parts),
                  "t.rt:3003:1: expected at least one light 'L' line, found end of file");
    // The only camera and light in the last part, the ambient in the first: complete.
    const std::string spread =
        "A 0.2 255,255,255\n" + spheres(3000) + "L 0,10,0 0.7 1,1,1\nC 0,0,-10 0,0,1 70";
    for (int parts : {1, 2, 5}) {
        const Outcome o = parse_in(spread, parts);
        ASSERT_TRUE(o.parsed) << o.error;
        EXPECT_EQ(o.scene.places.camera, (SourcePlace{3003, 1}));
        EXPECT_EQ(o.scene.places.ambient, (SourcePlace{1, 1}));
        EXPECT_EQ(o.scene.places.lights, (std::vector<SourcePlace>{{3002, 1}}));
        EXPECT_EQ(o.scene.scene.spheres.size(), 3000u);
    }
    const std::string no_camera = "A 0.2 255,255,255\nL 0,10,0 0.7 1,1,1\n" + spheres(3000);
    for (int parts : {1, 2, 5})
        EXPECT_EQ(error_in(no_camera, parts), "t.rt:3002:1: expected a camera 'C' line, found end of file");
}

TEST(ParserParts, MorePartsThanLines) {
    expect_every_split_agrees(kHeader + "sp 0,0,0 1 1,2,3", 12, "five lines");
    expect_every_split_agrees("", 4, "empty text");
    expect_every_split_agrees("\n\n", 4, "blank lines");
}

// Mutated scenes give the same outcome in every split: the parsed scene or the same error.
TEST(ParserParts, MutatedScenesAgreeInEverySplit) {
    std::string base = kHeader;
    for (int i = 0; i < 12; ++i) {
        base += "sp " + std::to_string(i) +
                ",0,0 5 255,0,0 checker:1,2,3 bump:x.xpm\ncy 1.5,-2,3 0,1,0 2 4 9,9,9\n";
        base += "co 0,0,0 1,0,0 1 1 1,1,1\npl 0,0,0 0,1,0 1,1,1 # c\n";
    }
    base += "C 0,0,-10 0,0,1 70\nA 0.2 1,1,1\n";
    const char alphabet[] = "0123456789.,+-# \t\r\nACLspcoylbumpchekr:\0\x7f\xff";
    std::mt19937 rng(17);
    for (int i = 0; i < 1000; ++i) {
        std::string text = base;
        for (int k = 0; k < 1 + int(rng() % 6); ++k) {
            const std::size_t at = rng() % (text.size() + 1);
            const char c = alphabet[rng() % (sizeof alphabet - 1)];
            if (rng() % 2)
                text.insert(at, 1, c);
            else if (at < text.size())
                text[at] = c;
        }
        const Outcome whole = parse_in(text, 1);
        for (int parts : {2, 3, 7}) {
            const Outcome split = parse_in(text, parts);
            ASSERT_EQ(split.error, whole.error) << "mutation " << i << ", " << parts << " parts";
            if (whole.parsed) {
                ASSERT_TRUE(split.scene.scene == whole.scene.scene) << i;
            }
        }
    }
}

}  // namespace
}  // namespace rt
