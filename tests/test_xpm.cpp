// XPM colours as ImageMagick and GIMP write them: the X11 colour names, None, the hex forms, the
// keys of a colour line, and the messages for a colour the loader does not know.
//
// Fixtures in tests/xpm/: imagemagick_*.xpm were written by ImageMagick 6.9.11 (the commands are in
// the live tests below); gimp_relief.xpm and libxpm_every_key.xpm are written by hand in the layout
// of libXpm, which GIMP's XPM export uses (a tab after the key characters, "};" after the last row).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gui_support.h"
#include "test_support.h"
#include "texture/height_map.h"
#include "texture/x11_colours.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

const fs::path kFixtures = test::source_dir() / "tests" / "xpm";

float grey(int value) {
    return float(value / 255.0);
}

// The height the loader gives an opaque colour (height_map.h): a grey is exactly value / 255.
float height_of(Color8 c) {
    if (c.r == c.g && c.g == c.b) return grey(c.r);
    return float((0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b) / 255.0);
}

// X11's grayN is N percent of 255 rounded to nearest; of the five exact halves the database rounds
// 10, 30 and 70 up and 50 and 90 down.
int x11_gray_level(int percent) {
    switch (percent) {
        case 10:
            return 26;
        case 30:
            return 77;
        case 50:
            return 127;
        case 70:
            return 179;
        case 90:
            return 229;
        default:
            return (percent * 255 + 50) / 100;
    }
}

// A one-row XPM with a texel per colour, in order ("KK c <colour>", two-character keys).
std::string one_texel_per_colour(const std::vector<std::string>& colours) {
    static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789+-";
    const auto key = [](std::size_t i) { return std::string{kAlphabet[i / 64], kAlphabet[i % 64]}; };
    const std::string n = std::to_string(colours.size());
    // Appended piece by piece: GCC 12 gives a false -Wrestrict for "\"" + std::string.
    std::string text = "/* XPM */\nstatic char *t_xpm[] = {\n\"" + n + " 1 " + n + " 2\",\n", row;
    for (std::size_t i = 0; i < colours.size(); ++i) {
        text.append("\"").append(key(i)).append(" c ").append(colours[i]).append("\",\n");
        row += key(i);
    }
    return text.append("\"").append(row).append("\"};\n");
}

std::vector<float> heights_of(const std::vector<std::string>& colours) {
    return decode_height_map(one_texel_per_colour(colours), "colours.xpm").heights;
}

std::string decode_error(const std::string& text) {
    try {
        (void)decode_height_map(text, "bad.xpm");
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(no exception)";
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

// --- what the fixtures and ImageMagick's maps must decode to

// A grey ramp of 64 texels, texel x the level x / 63 of white rounded. (Above 64 colours ImageMagick
// 6.9's XPM writer merges some of them, so a wider ramp has no such simple answer.)
int ramp_level(int x) {
    return int(std::lround(x * 255.0 / 63));
}

void expect_grey_ramp(const HeightMap& map) {
    ASSERT_EQ(map.width, 64);
    ASSERT_EQ(map.height, 1);
    for (int x = 0; x < 64; ++x) EXPECT_EQ(map.at(x, 0), grey(ramp_level(x))) << x;
}

// An ImageMagick colour argument: one texel of the colour.
std::string srgb(Color8 c) {
    return "xc:srgb(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + ")";
}

// `convert -size 8x8 gradient:black-white` (16-bit colours): row y is y / 7 of white.
void expect_16bit_gradient(const HeightMap& map) {
    ASSERT_EQ(map.width, 8);
    ASSERT_EQ(map.height, 8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
            EXPECT_EQ(map.at(x, y), grey(int(std::lround(y * 255.0 / 7)))) << x << "," << y;
}

// The colours of imagemagick_colours.xpm, left to right, then a transparent texel. ImageMagick names
// the first eight (DimGray, LightGray, gray, green, maroon, purple, MediumForestGreen, navy; X11's
// gray, green, maroon and purple are not CSS's) and writes #0C2238 and None.
const std::vector<Color8> kImageMagickColours = {{105, 105, 105}, {211, 211, 211}, {190, 190, 190},
                                                 {0, 255, 0},     {176, 48, 96},   {160, 32, 240},
                                                 {50, 129, 75},   {0, 0, 128},     {12, 34, 56}};

void expect_imagemagick_colours(const HeightMap& map) {
    ASSERT_EQ(map.width, int(kImageMagickColours.size()) + 1);
    ASSERT_EQ(map.height, 1);
    for (std::size_t i = 0; i < kImageMagickColours.size(); ++i)
        EXPECT_EQ(map.at(int(i), 0), height_of(kImageMagickColours[i])) << i;
    EXPECT_EQ(map.at(int(kImageMagickColours.size()), 0), 0.0f);  // None
}

}  // namespace

// ------------------------------------------------------------------------------ X11 colour names

TEST(XpmX11Colours, EveryGrayLevelHasTheDatabaseValue) {
    std::vector<std::string> names;
    for (const char* spelling : {"gray", "grey", "Gray", "GREY"})
        for (int n = 0; n <= 100; ++n) names.push_back(spelling + std::to_string(n));
    const std::vector<float> heights = heights_of(names);
    ASSERT_EQ(heights.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
        const int level = x11_gray_level(int(i % 101));
        EXPECT_EQ(heights[i], grey(level)) << names[i];
        EXPECT_EQ(find_x11_colour(names[i]), (Color8{level, level, level})) << names[i];
    }
}

TEST(XpmX11Colours, NamesIgnoreCaseSpacesAndTheSpellingOfGrey) {
    const struct {
        std::vector<std::string> names;
        Color8 rgb;
    } groups[] = {
        {{"light gray", "LightGray", "lightgrey", "LIGHT GREY", "Light   Grey"}, {211, 211, 211}},
        {{"dark slate gray", "DarkSlateGrey", "darkslategray", "Dark Slate Grey"}, {47, 79, 79}},
        {{"navy blue", "NavyBlue", "navy"}, {0, 0, 128}},
        {{"lemon chiffon", "LemonChiffon", "lemonchiffon1"}, {255, 250, 205}},
    };
    for (const auto& group : groups) {
        const std::vector<float> heights = heights_of(group.names);  // through XPM colour lines
        for (std::size_t i = 0; i < group.names.size(); ++i) {
            EXPECT_EQ(heights[i], height_of(group.rgb)) << group.names[i];
            EXPECT_EQ(find_x11_colour(group.names[i]), group.rgb) << group.names[i];
        }
    }
}

TEST(XpmX11Colours, ValuesAsTheDatabaseHasThem) {
    const struct {
        const char* name;
        Color8 rgb;
    } cases[] = {
        // Where X11 and CSS differ, XPM means X11; the Web* names are CSS's.
        {"gray", {190, 190, 190}},
        {"green", {0, 255, 0}},
        {"maroon", {176, 48, 96}},
        {"purple", {160, 32, 240}},
        {"WebGray", {128, 128, 128}},
        {"WebGreen", {0, 128, 0}},
        {"WebMaroon", {128, 0, 0}},
        {"WebPurple", {128, 0, 128}},
        {"X11Gray", {190, 190, 190}},
        // The numbered shades are their own values, not the base colour darkened by a formula.
        {"DarkOrange", {255, 140, 0}},
        {"DarkOrange1", {255, 127, 0}},
        {"SeaGreen3", {67, 205, 128}},
        {"LightGoldenrod4", {139, 129, 76}},
        {"snow4", {139, 137, 137}},
        {"thistle2", {238, 210, 238}},
        // First and last names of the sorted table.
        {"AliceBlue", {240, 248, 255}},
        {"YellowGreen", {154, 205, 50}},
        // The CSS names X.Org added, Debian's own, and ImageMagick's two that X11 dropped.
        {"RebeccaPurple", {102, 51, 153}},
        {"crimson", {220, 20, 60}},
        {"teal", {0, 128, 128}},
        {"DebianRed", {215, 7, 81}},
        {"MediumForestGreen", {50, 129, 75}},
        {"MediumGoldenRod", {209, 193, 102}},
    };
    for (const auto& c : cases) EXPECT_EQ(find_x11_colour(c.name), c.rgb) << c.name;
}

TEST(XpmX11Colours, UnknownNames) {
    for (const char* name :
         {"", " ", "notacolour", "red5", "gray101", "gray1000", "gray007", "grey05", "gray-1", "grayish",
          "light", "aliceblu", "zzz", "#FFFFFF", "lightgoldenrodyellowlightgoldenrodyellow"})
        EXPECT_EQ(find_x11_colour(name), std::nullopt) << "'" << name << "'";
}

// ----------------------------------------------------------------------- None, hex, keys, errors

TEST(XpmColours, NoneIsTransparentAtHeightZero) {
    const std::vector<float> heights = heights_of({"None", "none", "NONE", "None m white", "white m None"});
    EXPECT_EQ(heights, (std::vector<float>{0.0f, 0.0f, 0.0f, 0.0f, 1.0f}));
}

TEST(XpmColours, HexForms) {
    const float orange = height_of({255, 136, 0});
    const std::vector<float> heights =
        heights_of({"#888", "#808080", "#800800800", "#7FFF7FFF7FFF", "#80ff80ff80ff", "#f80", "#FF8800",
                    "#FFF888000", "#FFFF88880000", "#000", "#ffffffffffff"});
    EXPECT_EQ(heights, (std::vector<float>{grey(136), grey(128), grey(128), grey(127), grey(128), orange,
                                           orange, orange, orange, 0.0f, 1.0f}));
    for (const char* bad : {"#", "#12", "#12345", "#1234567", "#GGG", "#1234567890123", "# 808080"})
        EXPECT_NE(decode_error(one_texel_per_colour({bad})).find("expected a colour #RGB"), std::string::npos)
            << bad;
}

TEST(XpmColours, UnknownNameNamesLineAndColumn) {
    // gray20 (the name that failed before X11 names were known) loads; the misspelt name does not.
    const std::string text =
        "/* XPM */\nstatic char *m_xpm[] = {\n\"2 1 2 1\",\n\"a\tc gray20\",\n\"b\tc Light "
        "Gren\",\n\"ab\"};\n";
    EXPECT_EQ(
        decode_error(text),
        "height map 'bad.xpm': line 5, column 6: expected a colour #RGB, #RRGGBB, #RRRRGGGGBBBB, an X11 "
        "colour name or None, found 'Light Gren'");
    // An escaped key character is two bytes in the file: the column counts the file's bytes.
    EXPECT_EQ(
        decode_error("\"1 1 1 1\",\n\"\\\" c nocolour\",\n\"\\\"\"\n"),
        "height map 'bad.xpm': line 2, column 7: expected a colour #RGB, #RRGGBB, #RRRRGGGGBBBB, an X11 "
        "colour name or None, found 'nocolour'");
    // A 'c' value is not replaced by a good 'm' one: a wrong colour is an error, not a grey guess.
    EXPECT_NE(
        decode_error(one_texel_per_colour({"blau m white"})).find("line 4, column 7: expected a colour"),
        std::string::npos);
}

// ---------------------------------------------------------------------------------- the fixtures

TEST(XpmFixtures, ImageMagickGreyRamp) {
    const fs::path path = kFixtures / "imagemagick_gray_ramp.xpm";
    EXPECT_GE(count(test::slurp(path), " c gray"), 20u);  // the fixture names its greys
    expect_grey_ramp(load_height_map(path.string()));
}

TEST(XpmFixtures, ImageMagick16BitGradient) {
    expect_16bit_gradient(load_height_map((kFixtures / "imagemagick_gradient_16bit.xpm").string()));
}

TEST(XpmFixtures, ImageMagickColours) {
    const fs::path path = kFixtures / "imagemagick_colours.xpm";
    for (const char* name :
         {"DimGray", "LightGray", "gray", "green", "maroon", "purple", "MediumForestGreen", "navy"})
        EXPECT_EQ(count(test::slurp(path), std::string(" c ") + name + "\""), 1u) << name;
    expect_imagemagick_colours(load_height_map(path.string()));
}

TEST(XpmFixtures, GimpRelief) {
    const HeightMap map = load_height_map((kFixtures / "gimp_relief.xpm").string());
    const char* const rows[] = {"  ....  ", " .++++. ", ".+@@@@+.", " .++++. "};
    ASSERT_EQ(map.width, 8);
    ASSERT_EQ(map.height, 4);
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 8; ++x) {
            const char c = rows[y][x];
            const float want = c == ' ' ? 0.0f : c == '.' ? grey(0x40) : c == '+' ? grey(0x80) : grey(0xC0);
            EXPECT_EQ(map.at(x, y), want) << x << "," << y;
        }
    }
}

TEST(XpmFixtures, EveryKeyOnALine) {
    // a: c over g, g4, m, s; b: g (light gray) over g4; c: only m (None); d: g4 over m.
    const HeightMap map = load_height_map((kFixtures / "libxpm_every_key.xpm").string());
    ASSERT_EQ(map.width, 4);
    EXPECT_EQ(map.heights, (std::vector<float>{grey(0x40), grey(211), 0.0f, 1.0f}));
}

// ------------------------------------------------------- maps ImageMagick writes here and now

class XpmImageMagick : public test::TempDirTest {
protected:
    void SetUp() override {
        TempDirTest::SetUp();
        if (!test::on_path("convert"))
            GTEST_SKIP()
                << "convert (ImageMagick) is not on PATH: only the committed tests/xpm/ fixtures are tested";
    }

    // Runs convert with `args` and returns the output's path (written as XPM).
    std::string convert_to_xpm(std::vector<std::string> args) const {
        args.insert(args.begin(), "convert");
        args.push_back("xpm:out.xpm");
        const test::ChildRun run = test::run(args, dir_, {}, std::chrono::seconds(60));
        EXPECT_EQ(run.exit_code, 0) << run.err;
        return (dir_ / "out.xpm").string();
    }
};

// As tests/xpm/imagemagick_gray_ramp.xpm was made: `convert xc:srgb(0,0,0) xc:srgb(4,4,4) ...
// xc:srgb(255,255,255) +append -depth 8 xpm:...`.
TEST_F(XpmImageMagick, GreyRamp) {
    std::vector<std::string> args;
    for (int x = 0; x < 64; ++x) args.push_back(srgb({ramp_level(x), ramp_level(x), ramp_level(x)}));
    for (const char* a : {"+append", "-depth", "8"}) args.push_back(a);
    expect_grey_ramp(load_height_map(convert_to_xpm(args)));
}

// 256 levels need two characters per pixel; the map reads as ImageMagick itself reads it back.
TEST_F(XpmImageMagick, WideRampReadsAsImageMagickReadsIt) {
    const HeightMap map =
        load_height_map(convert_to_xpm({"-size", "256x1", "gradient:black-white", "-depth", "8"}));
    const test::ChildRun run =
        test::run({"convert", "out.xpm", "-depth", "8", "gray:out.gray"}, dir_, {}, std::chrono::seconds(60));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string levels = test::slurp(dir_ / "out.gray");
    ASSERT_EQ(map.width, 256);
    ASSERT_EQ(levels.size(), 256u);
    for (int x = 0; x < 256; ++x)
        EXPECT_EQ(map.at(x, 0), grey(static_cast<unsigned char>(levels[std::size_t(x)]))) << x;
}

TEST_F(XpmImageMagick, SixteenBitGradient) {
    expect_16bit_gradient(load_height_map(convert_to_xpm({"-size", "8x8", "gradient:black-white"})));
}

TEST_F(XpmImageMagick, Colours) {
    std::vector<std::string> args;
    for (const Color8& c : kImageMagickColours) args.push_back(srgb(c));
    for (const char* a : {"(", "xc:red", "-alpha", "set", "-channel", "A", "-evaluate", "set", "0",
                          "+channel", ")", "+append", "-depth", "8"})
        args.push_back(a);
    expect_imagemagick_colours(load_height_map(convert_to_xpm(args)));
}

// Every name ImageMagick's XPM writer can emit (its colour list, XPM compliance) decodes to the value
// ImageMagick lists for it.
TEST_F(XpmImageMagick, EveryNameItsXpmWriterKnows) {
    const test::ChildRun run = test::run({"convert", "-list", "color"}, dir_, {}, std::chrono::seconds(60));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    std::vector<std::string> names;
    std::vector<Color8> values;
    std::istringstream lines(run.out);
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string name, colour, compliance;
        Color8 c;
        if (!(words >> name >> colour) ||
            std::sscanf(colour.c_str(), "srgb(%d,%d,%d)", &c.r, &c.g, &c.b) != 3)
            continue;
        bool xpm = false;
        while (words >> compliance) xpm = xpm || compliance == "XPM";
        if (!xpm) continue;
        names.push_back(name);
        values.push_back(c);
    }
    ASSERT_GE(names.size(), 200u) << "could not read `convert -list color`:\n" << run.out;
    const std::vector<float> heights = heights_of(names);
    for (std::size_t i = 0; i < names.size(); ++i)
        EXPECT_EQ(heights[i], names[i] == "none" ? 0.0f : height_of(values[i])) << names[i];
    std::printf("[ info ] %zu ImageMagick XPM colour names\n", names.size());
}

}  // namespace rt
