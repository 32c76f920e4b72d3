// The scene doctor (core/doctor/diagnose.h): one scene per finding with its exact names, places
// and messages, near misses that must give none, the tolerances at their edges, the seed corpus
// with its expected findings, and renders that show each finding's consequence is true.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <random>

#include "doctor/diagnose.h"
#include "render/pick.h"
#include "render/progressive.h"
#include "scene/writer.h"
#include "test_support.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

fs::path diagnose_dir() {
    return test::source_dir() / "tests" / "diagnose";
}

ParsedScene load(const std::string& name) {
    return parse_scene_file((diagnose_dir() / name).string());
}

// "name@line" for each finding, in order.
std::vector<std::string> summary(const std::vector<Finding>& findings) {
    std::vector<std::string> out;
    for (const Finding& f : findings) out.push_back(f.name + "@" + std::to_string(f.place.line));
    return out;
}

std::vector<std::string> summary_of(const std::string& name, const DiagnoseSettings& settings = {}) {
    return summary(diagnose_scene(load(name), settings));
}

std::vector<std::string> messages_of(const fs::path& file, const DiagnoseSettings& settings = {}) {
    std::vector<std::string> out;
    for (const Finding& f : diagnose_scene(parse_scene_file(file.string()), settings))
        out.push_back(format_finding(file.filename().string(), f));
    return out;
}

using Strings = std::vector<std::string>;
using Counts = std::vector<std::pair<std::string, std::size_t>>;

// ---- A few findings of each kind -------------------------------------------------------------------

// The summary keeps what the full list shows first of each name, in its order, and counts them all.
TEST(DiagnoseSummary, KeepsTheFirstOfEachNameAndCountsThemAll) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(diagnose_dir())) files.push_back(e.path());
    for (const char* dir : {"tests/seed-scenes", "tests/seed-scenes/valid"}) {
        for (const auto& e : fs::directory_iterator(test::source_dir() / dir))
            if (e.path().extension() == ".rt") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    int with_repeats = 0;
    for (const fs::path& file : files) {
        SCOPED_TRACE(file.filename().string());
        const ParsedScene parsed = parse_scene_file(file.string());
        const std::vector<Finding> all = diagnose_scene(parsed, {});
        std::map<std::string, std::size_t> counts;
        for (const Finding& f : all) ++counts[f.name];
        with_repeats += std::any_of(counts.begin(), counts.end(), [](const auto& c) { return c.second > 1; });
        for (std::size_t per_kind : {1, 2, 10}) {
            std::vector<Finding> first;
            std::map<std::string, std::size_t> seen;
            for (const Finding& f : all)
                if (++seen[f.name] <= per_kind) first.push_back(f);
            const DiagnoseSummary kept = diagnose_scene(parsed, {}, per_kind);
            EXPECT_EQ(kept.findings, first) << per_kind;
            EXPECT_EQ(kept.counts, Counts(counts.begin(), counts.end()));
        }
    }
    EXPECT_GE(with_repeats, 3);  // the limit was put to work
}

// Past the solids whose pairs are checked (4096), the doctor makes each solid when it reads it
// instead of keeping a list of them: the findings of a big field are still exact.
TEST(DiagnoseSummary, AFieldOfTinySpheresKeepsTenOfAMillionWarnings) {
    std::string text =
        "A 0.2 255,255,255\nC 0,0,0 0,0,1 70\nL 100,0,0 0.5 255,255,255\n"
        "sp 0,0,0 10 255,0,0\nsp 100,0,0 10 0,255,0\n";
    constexpr int kTiny = 5000;
    for (int i = 0; i < kTiny; ++i)
        text +=
            "sp " + std::to_string(i % 100 - 50) + "," + std::to_string(i / 100 - 25) + ",1000 0.001 9,9,9\n";
    const ParsedScene parsed = parse_scene(text, "field.rt");
    const DiagnoseSummary kept = diagnose_scene(parsed, {}, 3);
    EXPECT_EQ(summary(kept.findings),
              (Strings{"camera-inside-object@2", "light-inside-object@3", "object-below-pixel@6",
                       "object-below-pixel@7", "object-below-pixel@8"}));
    EXPECT_EQ(
        kept.counts,
        (Counts{{"camera-inside-object", 1}, {"light-inside-object", 1}, {"object-below-pixel", kTiny}}));
    EXPECT_EQ(diagnose_scene(parsed, {}).size(), std::size_t(kTiny + 2));
}

// ---- One scene per finding ------------------------------------------------------------------------

TEST(Diagnose, EachSceneGivesExactlyItsFindings) {
    const std::map<std::string, Strings> expected = {
        {"camera_inside_sphere.rt", {"camera-inside-object@4"}},
        {"camera_inside_cylinder_and_cone.rt",
         {"camera-inside-object@3", "camera-inside-object@3", "light-inside-object@4",
          "light-inside-object@4"}},
        {"camera_on_surfaces.rt", {"camera-on-surface@3", "camera-on-surface@3"}},
        {"light_inside_cone.rt", {"light-inside-object@5"}},
        {"light_on_surfaces.rt", {"light-on-surface@4", "light-on-surface@5", "light-on-surface@6"}},
        {"light_below_floor.rt", {"light-behind-plane@5", "light-behind-plane@6", "object-unlit@7"}},
        {"nothing_in_view.rt", {"camera-on-surface@4", "nothing-in-view@4"}},
        {"object_unlit_enclosed.rt", {"camera-inside-object@4", "object-unlit@7"}},
        {"object_hidden.rt", {"object-hidden@6"}},
        {"planes_coincide.rt", {"planes-coincide@6", "planes-coincide@7"}},
        {"tiny_object.rt", {"object-below-pixel@6"}},
    };
    for (const auto& [file, names] : expected) EXPECT_EQ(summary_of(file), names) << file;
}

TEST(Diagnose, MessagesNameTheOtherElementsLine) {
    // Each scene's messages from the `from`th on (the ones before are other findings).
    struct Case {
        const char* file;
        Strings messages;
        std::size_t from = 0;
    };
    const Case cases[] = {
        {"camera_inside_sphere.rt",
         {"camera_inside_sphere.rt:4:1: warning: camera is inside the sphere on line 6; only the "
          "sphere's inside and what it encloses can be seen, and every light is outside it"}},
        {"camera_on_surfaces.rt",
         {"camera_on_surfaces.rt:3:1: warning: camera lies on the surface of the sphere on line 6; "
          "what it sees of that surface depends on rounding",
          "camera_on_surfaces.rt:3:1: warning: camera lies in the plane on line 5; the plane is seen "
          "edge on, so it is missing from the image or drawn wrongly"}},
        {"light_below_floor.rt",
         {"light_below_floor.rt:5:1: warning: light is on the far side of the plane on line 7 from "
          "the camera; none of its light reaches the camera's side of that plane",
          "light_below_floor.rt:6:1: warning: light is on the far side of the plane on line 7 from "
          "the camera; none of its light reaches the camera's side of that plane",
          "light_below_floor.rt:7:1: warning: plane gets no direct light (every light is on its far "
          "side from the camera); it shows in ambient light only"}},
        {"light_on_surfaces.rt",
         {"light_on_surfaces.rt:4:1: warning: light lies in the plane on line 7; it reaches the "
          "plane only at grazing angles",
          "light_on_surfaces.rt:5:1: warning: light lies on the surface of the cylinder on line 8; it "
          "reaches the cylinder's outside only at grazing angles",
          "light_on_surfaces.rt:6:1: warning: light lies on the surface of the sphere on line 9; it "
          "reaches the sphere's outside only at grazing angles"}},
        {"nothing_in_view.rt",
         {"nothing_in_view.rt:4:1: warning: no object is in view: each lies behind the camera, outside its "
          "60 degree field of view or edge on; the image is all background (black)"},
         1},
        {"object_hidden.rt",
         {"object_hidden.rt:6:1: warning: cone is inside the sphere on line 5; the camera is outside "
          "it, so it cannot be seen"}},
        {"object_unlit_enclosed.rt",
         {"object_unlit_enclosed.rt:7:1: warning: sphere gets no direct light (it is inside the sphere on "
          "line 6, every light outside); it shows in ambient light only"},
         1},
        {"planes_coincide.rt",
         {"planes_coincide.rt:6:1: warning: plane coincides with the plane on line 5; the renderer "
          "draws that plane in its place",
          "planes_coincide.rt:7:1: warning: plane coincides with the plane on line 5; the renderer "
          "draws that plane in its place"}},
        {"tiny_object.rt",
         {"tiny_object.rt:6:1: warning: sphere is smaller than a pixel at 1280x720 (0.018 x 0.018 "
          "pixels); it covers at most one pixel"}},
    };
    for (const Case& c : cases) {
        const Strings all = messages_of(diagnose_dir() / c.file);
        ASSERT_GE(all.size(), c.from) << c.file;
        EXPECT_EQ(Strings(all.begin() + std::ptrdiff_t(c.from), all.end()), c.messages) << c.file;
    }
}

TEST(Diagnose, FindingsPointAtTheirElements) {
    const auto findings = diagnose_scene(load("light_on_surfaces.rt"), {});
    ASSERT_EQ(findings.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(findings[i].item, (SceneItem{ItemKind::light, i}));
        EXPECT_EQ(findings[i].place, (SourcePlace{int(4 + i), 1}));
    }
    const auto planes = diagnose_scene(load("planes_coincide.rt"), {});
    ASSERT_EQ(planes.size(), 2u);
    EXPECT_EQ(planes[0].item, (SceneItem{ItemKind::plane, 1}));
    EXPECT_EQ(planes[1].item, (SceneItem{ItemKind::plane, 2}));
    EXPECT_EQ(diagnose_scene(load("object_hidden.rt"), {})[0].item, (SceneItem{ItemKind::cone, 0}));
    EXPECT_EQ(diagnose_scene(load("camera_inside_sphere.rt"), {})[0].item, (SceneItem{ItemKind::camera, 0}));
}

TEST(Diagnose, ColumnIsTheIdentifiers) {
    const ParsedScene p = parse_scene(
        "A 0.2 255,255,255\n  \tC 0,0,0 0,0,1 70\nL 0,9,0 1 255,255,255\nsp 0,0,0 4 1,1,1\n", "t.rt");
    const auto findings = diagnose_scene(p, {});
    ASSERT_EQ(findings.size(), 1u);
    EXPECT_EQ(format_finding("t.rt", findings[0]).substr(0, 24), "t.rt:2:4: warning: camer");
}

// One light below the floor, the other shut in a sphere above it: the floor is dark for a reason of
// its own and one of the light's.
TEST(Diagnose, UnlitForMixedReasons) {
    const ParsedScene p = parse_scene(
        "A 0.2 255,255,255\nC 0,5,-20 0,0,1 70\nL 0,-3,0 1 255,255,255\nL 0,4,10 1 255,255,255\n"
        "pl 0,0,0 0,1,0 9,9,9\nsp 0,4,10 6 9,9,9\n",
        "t.rt");
    const auto findings = diagnose_scene(p, {});
    EXPECT_EQ(summary(findings),
              (Strings{"light-behind-plane@3", "light-inside-object@4", "object-unlit@5"}));
    EXPECT_EQ(findings.back().message,
              "plane gets no direct light (each light is behind it, outside what holds it or shut off); it "
              "shows in ambient light only");
}

// ---- Near misses ------------------------------------------------------------------------------------

TEST(Diagnose, NearMissesGiveNoFinding) {
    for (const char* file :
         {"near_camera.rt", "near_lights.rt", "near_planes.rt", "near_small.rt", "near_view.rt"})
        EXPECT_EQ(summary_of(file), Strings{}) << file;
}

TEST(Diagnose, SceneWithoutObjectsGivesNoFinding) {
    const ParsedScene p = parse_scene("A 0.2 255,255,255\nC 0,0,0 0,0,1 70\nL 0,0,0 1 255,255,255\n", "t.rt");
    EXPECT_TRUE(diagnose_scene(p, {}).empty());
}

// ---- Tolerances -------------------------------------------------------------------------------------

TEST(Diagnose, TolerancesAreTheRenderersLengths) {
    const Scene s = load("near_lights.rt").scene;
    const Tolerances t = renderer_tolerances(s, {}, Vec3(0.0));
    // bias 0.001 x the local unit at the point's distance from the camera (0,5,-20) / 30 (bias_unit_at).
    EXPECT_DOUBLE_EQ(t.surface, 0.001 * std::sqrt(425.0) / 30.0);
    EXPECT_DOUBLE_EQ(t.offset, 0.003 * std::sqrt(425.0) / 30.0);  // at grazing light: 1 + 2 (1 - 0)
    EXPECT_DOUBLE_EQ(renderer_tolerances(s, {}, Vec3(0, 5, 40)).surface, 0.002);  // 60 units away
    EXPECT_EQ(t.rounding, 64 * std::numeric_limits<double>::epsilon() * 20.0);    // the camera's z
    // Four lights share 16 rotated samples: 4 each, the farthest at sqrt(3.5 / 4) of the radius.
    EXPECT_DOUBLE_EQ(t.reach, 0.6 * std::sqrt(3.5 / 4.0));
    DiagnoseSettings seed;
    seed.sampler = Sampler::seed;
    seed.samples = 3;  // one spoke, rings at 0.5, 1.5 and 2.5: beyond the rim
    EXPECT_DOUBLE_EQ(renderer_tolerances(s, seed, Vec3(0.0)).reach, 0.6 * 2.5);
    // A far point's own rounding counts.
    EXPECT_EQ(renderer_tolerances(s, DiagnoseSettings{.bias = 0.0}, Vec3(0, 1e6, 0)).surface,
              64 * std::numeric_limits<double>::epsilon() * 1e6);
}

// A light at height h above a plane is on it exactly while |h| <= the shortest shadow offset (the
// light is 20.83 units from the camera: the bias unit there is 0.694, the offset 0.000694).
TEST(Diagnose, LightOnAPlaneAtTheEdgeOfTheTolerance) {
    auto scene = [](const char* height) {
        return parse_scene(std::string("A 0.2 255,255,255\nC 0,5,-20 0,0,1 70\nL 3,") + height +
                               ",0 1 255,255,255\npl 0,0,0 0,1,0 9,9,9\nsp 0,3,0 6 9,9,9\n",
                           "t.rt");
    };
    EXPECT_EQ(summary(diagnose_scene(scene("0.0006"), {})), Strings{"light-on-surface@3"});
    EXPECT_EQ(summary(diagnose_scene(scene("0.00069"), {})), Strings{"light-on-surface@3"});
    EXPECT_EQ(summary(diagnose_scene(scene("0.0007"), {})), Strings{});
    EXPECT_EQ(summary(diagnose_scene(scene("-0.0006"), {})), Strings{"light-on-surface@3"});
    EXPECT_EQ(summary(diagnose_scene(scene("0.0006"), DiagnoseSettings{.bias = 0.0005})), Strings{});
    // Below the plane by more than the disc's reach (0.6 x sqrt(15.5 / 16) for one light).
    EXPECT_EQ(summary(diagnose_scene(scene("-0.5"), {})), (Strings{"object-unlit@4"}));
    EXPECT_EQ(summary(diagnose_scene(scene("-0.6"), {})),
              (Strings{"light-behind-plane@3", "object-unlit@4"}));
    EXPECT_EQ(summary(diagnose_scene(scene("-0.6"), DiagnoseSettings{.radius = 1.0})),
              (Strings{"object-unlit@4"}));
}

TEST(Diagnose, SmallerThanAPixelAtTheGivenImageSize) {
    EXPECT_EQ(summary_of("near_small.rt"), Strings{});
    EXPECT_EQ(messages_of(diagnose_dir() / "near_small.rt", DiagnoseSettings{.width = 320, .height = 180}),
              Strings{"near_small.rt:5:1: warning: sphere is smaller than a pixel at 320x180 (0.41 x 0.41 "
                      "pixels); it covers at most one pixel"});
    EXPECT_EQ(summary_of("tiny_object.rt", DiagnoseSettings{.width = 16384, .height = 2048}),
              Strings{"object-below-pixel@6"});  // 0.23 pixels even there
}

// ---- The seed's scenes ------------------------------------------------------------------------------

// Every valid seed scene at rt-render's defaults. The findings are all real:
// - stress_200_objects: lights 1 and 2 (lines 4, 5) lie in the ceiling plane y = 60 (line 12);
//   light 3 (line 6) at y = 80 is above that ceiling, which the camera (y = 40) sees from below.
// - valid_intersect_inside: camera and light inside the capped cylinder (d 50, h 100) of line 5.
// - valid_us01_basic: the camera (0,0,20) is inside the sphere of line 7 (centre z 20.6, radius
//   6.3) and in the plane y = 0 of line 6; the light is outside the sphere: the image is the
//   sphere's inside in ambient light.
// - valid_us02_parse: camera and light in the plane y = 0 of line 6; the sphere and the cylinder
//   lie 90 degrees to the side of the camera's 70 degree view: the image is black.
// - us07_sphere_sizes: three concentric spheres; the two smaller ones (lines 6, 7) are inside the
//   one of line 8 and never show.
// Findings of one kind are grouped: the first three in file order, then one line counting them
// all; the groups made while diagnosing (nothing kept past the examples) are those of the whole list.
TEST(Diagnose, FindingsOfOneKindAreGroupedWithThreeExamples) {
    std::string text =
        "A 0.2 255,255,255\nC 0,5,-50 0,0,1 60\nL 0,10,0 0.5 255,255,255\n"
        "pl 0,0,0 0,1,0 90,90,90\nL 5,0,5 0.5 255,255,255\n";
    for (int i = 0; i < 1234; ++i)
        text +=
            (i % 500 == 7
                 ? "cy " + std::to_string(i % 30) + ",20," + std::to_string(200 + i) + " 0,1,0 0.001 0.001 "
                 : "sp " + std::to_string(i % 30) + ",20," + std::to_string(200 + i) + " 0.001 ") +
            "200,0,0\n";
    const ParsedScene parsed = parse_scene(text, "g.rt");
    const std::vector<FindingGroup> groups = diagnose_grouped(parsed, {});
    // The groups are the whole list's: each name's first three and its count.
    const std::vector<Finding> all = diagnose_scene(parsed, {});
    for (const FindingGroup& g : groups) {
        std::vector<Finding> of_name;
        for (const Finding& f : all)
            if (f.name == g.name) of_name.push_back(f);
        EXPECT_EQ(g.count, of_name.size()) << g.name;
        of_name.resize(std::min(of_name.size(), kExamplesPerGroup));
        EXPECT_EQ(g.examples, of_name) << g.name;
    }
    ASSERT_EQ(groups.size(), 2u);
    // The light in the plane (line 5) comes first: groups go in the order of their first lines.
    EXPECT_EQ(groups[0].name, "light-on-surface");
    EXPECT_EQ(groups[0].count, 1u);
    EXPECT_EQ(groups[0].summary, "");
    EXPECT_EQ(groups[1].name, "object-below-pixel");
    EXPECT_EQ(groups[1].count, 1234u);
    ASSERT_EQ(groups[1].examples.size(), kExamplesPerGroup);
    EXPECT_EQ(groups[1].examples[0].place.line, 6);
    EXPECT_EQ(groups[1].examples[2].place.line, 8);
    EXPECT_EQ(groups[1].summary,
              "1,234 objects are smaller than a pixel at 1280x720");  // spheres and cylinders
    EXPECT_EQ(warned_items(groups), 1235u);
    EXPECT_EQ(format_summary("g.rt", groups[1]),
              "g.rt: warning: 1,234 objects are smaller than a pixel at 1280x720");
    EXPECT_EQ(with_thousands(0), "0");
    EXPECT_EQ(with_thousands(999), "999");
    EXPECT_EQ(with_thousands(1000), "1,000");
    EXPECT_EQ(with_thousands(1234567), "1,234,567");
}

TEST(Diagnose, SeedScenesGiveTheirKnownFindingsAndNoOthers) {
    const std::map<std::string, Strings> expected = {
        {"valid/stress_200_objects.rt", {"light-on-surface@4", "light-on-surface@5", "light-behind-plane@6"}},
        {"valid/valid_intersect_inside.rt", {"camera-inside-object@2", "light-inside-object@3"}},
        {"valid/valid_us01_basic.rt", {"camera-inside-object@3", "camera-on-surface@3"}},
        {"valid/valid_us02_parse.rt", {"camera-on-surface@3", "nothing-in-view@3", "light-on-surface@4"}},
        {"us07_sphere_sizes.rt", {"object-hidden@6", "object-hidden@7"}},
    };
    const auto files = test::valid_seed_scenes();
    ASSERT_GE(files.size(), 40u);
    std::size_t found = 0;
    for (const fs::path& file : files) {
        const std::string rel = fs::relative(file, test::seed_dir()).string();
        const auto it = expected.find(rel);
        const Strings names = summary(diagnose_scene(parse_scene_file(file.string()), {}));
        EXPECT_EQ(names, it == expected.end() ? Strings{} : it->second) << rel;
        found += it != expected.end();
    }
    EXPECT_EQ(found, expected.size());
    EXPECT_EQ(
        summary(diagnose_scene(parse_scene_file((test::source_dir() / "scenes/default.rt").string()), {})),
        Strings{});
}

TEST(Diagnose, SeedMessages) {
    EXPECT_EQ(
        messages_of(test::seed_dir() / "valid/valid_us02_parse.rt"),
        (Strings{"valid_us02_parse.rt:3:1: warning: camera lies in the plane on line 6; the plane is seen "
                 "edge on, so it is missing from the image or drawn wrongly",
                 "valid_us02_parse.rt:3:1: warning: no object is in view: each lies behind the camera, "
                 "outside its 70 degree field of view or edge on; the image is all background (black)",
                 "valid_us02_parse.rt:4:1: warning: light lies in the plane on line 6; it reaches the plane "
                 "only at grazing angles"}));
    EXPECT_EQ(
        messages_of(test::seed_dir() / "valid/valid_intersect_inside.rt"),
        (Strings{"valid_intersect_inside.rt:2:1: warning: camera is inside the cylinder on line 5; only the "
                 "cylinder's inside and what it encloses can be seen",
                 "valid_intersect_inside.rt:3:1: warning: light is inside the cylinder on line 5; it lights "
                 "only the cylinder's inside and what lies within it"}));
}

// ---- The consequences, seen in renders ----------------------------------------------------------------

// The scene with each light's brightness replaced.
PreparedScene with_brightness(const PreparedScene& scene, const std::vector<double>& brightness) {
    PreparedScene out = scene;
    for (std::size_t i = 0; i < out.lights.size(); ++i) out.lights[i].brightness = brightness[i];
    return out;
}

class Consequences : public ::testing::Test {
protected:
    static constexpr int kW = 160, kH = 90;

    void open_file(const fs::path& file) {
        parsed_ = parse_scene_file(file.string());
        const fs::path cwd = fs::current_path();
        fs::current_path(test::seed_dir());  // the seed's bump paths
        lit_ = prepare_scene(parsed_, file.string());
        fs::current_path(cwd);
    }
    void open(const std::string& name) { open_file(diagnose_dir() / name); }

    std::vector<Finding> findings() const {
        return diagnose_scene(parsed_, DiagnoseSettings{.width = kW, .height = kH});
    }
    Image render(const std::vector<double>& brightness = {}) const {
        RenderSettings s;
        s.width = kW;
        s.height = kH;
        return render_image(brightness.empty() ? lit_ : with_brightness(lit_, brightness),
                            parsed_.scene.camera, s);
    }
    // The file's brightness of every light, with light `off` at 0 (all lights when off < 0).
    std::vector<double> without(int off) const {
        std::vector<double> b;
        for (std::size_t i = 0; i < parsed_.scene.lights.size(); ++i)
            b.push_back(off < 0 || int(i) == off ? 0.0 : parsed_.scene.lights[i].brightness);
        return b;
    }
    std::size_t mask_pixels(SceneItem item, int w = kW, int h = kH) const {
        const SelectionMask m = selection_mask(lit_, parsed_.scene.camera, w, h, item);
        return std::size_t(std::count(m.pixels.begin(), m.pixels.end(), 255));
    }
    // The pixels of `item` are the same in both images.
    bool same_on(SceneItem item, const Image& a, const Image& b) const {
        const SelectionMask m = selection_mask(lit_, parsed_.scene.camera, kW, kH, item);
        for (std::size_t i = 0; i < m.pixels.size(); ++i) {
            if (m.pixels[i] && !std::equal(&a.rgb[3 * i], &a.rgb[3 * i + 3], &b.rgb[3 * i])) return false;
        }
        return true;
    }

    ParsedScene parsed_;
    PreparedScene lit_;
};

bool has(const std::vector<Finding>& findings, const std::string& name) {
    return std::any_of(findings.begin(), findings.end(), [&](const Finding& f) { return f.name == name; });
}

TEST_F(Consequences, NothingInViewRendersBlack) {
    for (const fs::path& file :
         {diagnose_dir() / "nothing_in_view.rt", test::seed_dir() / "valid/valid_us02_parse.rt"}) {
        open_file(file);
        ASSERT_TRUE(has(findings(), "nothing-in-view")) << file;
        const Image img = render();
        EXPECT_EQ(std::count(img.rgb.begin(), img.rgb.end(), 0), std::ptrdiff_t(img.rgb.size())) << file;
    }
}

TEST_F(Consequences, HiddenAndCoincidingObjectsNeverShow) {
    open("object_hidden.rt");
    EXPECT_EQ(mask_pixels({ItemKind::cone, 0}), 0u);
    EXPECT_GT(mask_pixels({ItemKind::sphere, 0}), 1000u);
    open_file(test::seed_dir() / "us07_sphere_sizes.rt");
    EXPECT_EQ(mask_pixels({ItemKind::sphere, 0}) + mask_pixels({ItemKind::sphere, 1}), 0u);
    open("planes_coincide.rt");
    EXPECT_GT(mask_pixels({ItemKind::plane, 0}), 1000u);
    EXPECT_EQ(mask_pixels({ItemKind::plane, 1}) + mask_pixels({ItemKind::plane, 2}), 0u);
    open("camera_on_surfaces.rt");
    EXPECT_EQ(mask_pixels({ItemKind::plane, 0}), 0u);  // exactly in it: missing
}

TEST_F(Consequences, TinyObjectCoversAtMostOnePixel) {
    open("tiny_object.rt");
    ASSERT_TRUE(has(diagnose_scene(parsed_, {}), "object-below-pixel"));
    EXPECT_LE(mask_pixels({ItemKind::sphere, 0}, 1280, 720), 1u);
    EXPECT_GT(mask_pixels({ItemKind::cylinder, 0}, 1280, 720), 100u);
    open("near_small.rt");  // 1.6 pixels across at 1280x720, 0.41 at 320x180
    EXPECT_GE(mask_pixels({ItemKind::sphere, 0}, 1280, 720), 1u);
    EXPECT_LE(mask_pixels({ItemKind::sphere, 0}, 320, 180), 1u);
}

// A light the doctor calls hidden, shut in or behind a plane adds nothing to the image.
TEST_F(Consequences, ShutOutLightsAddNothing) {
    open("light_below_floor.rt");
    EXPECT_EQ(render(), render(without(-1)));
    open("light_inside_cone.rt");  // the camera is outside the cone
    EXPECT_EQ(render(), render(without(0)));
    EXPECT_NE(render(), render(without(1)));
    open_file(test::seed_dir() / "valid/stress_200_objects.rt");
    ASSERT_TRUE(has(findings(), "light-behind-plane"));
    EXPECT_EQ(render(), render(without(2)));
    // The near misses' lights do add light: the one below the floor by less than its reach, the
    // one in the sphere by less than its reach.
    open("near_lights.rt");
    for (int light : {2, 3}) EXPECT_NE(render(), render(without(light))) << light;
}

// Where the doctor says ambient light only, the pixels are those of a render without lights.
TEST_F(Consequences, UnlitObjectsShowAmbientOnly) {
    open("object_unlit_enclosed.rt");
    const Image dark = render(without(-1)), lit = render();
    EXPECT_EQ(lit, dark);  // the camera is inside the big sphere, every light outside
    EXPECT_GT(mask_pixels({ItemKind::sphere, 1}), 100u);
    open("light_below_floor.rt");
    EXPECT_TRUE(same_on({ItemKind::plane, 0}, render(), render(without(-1))));
    open_file(test::seed_dir() / "valid/valid_us01_basic.rt");
    EXPECT_EQ(render(), render(without(-1)));
}

}  // namespace
}  // namespace rt

namespace rt {
namespace {

// Random scenes that put cameras and lights inside objects and on surfaces, duplicate planes and
// shrink objects: whatever the doctor finds, the render bears it out. At bias 0, so that "within
// the shadow offset of a surface", where the renderer cannot tell a point from the surface (a
// cap's rim, where shadow rays start beyond the side), shrinks to rounding. (20000 seeds pass.)
class RandomScene {
public:
    explicit RandomScene(unsigned seed) : rng_(seed) {}

    Scene make() {
        Scene s;
        s.ambient = {0.2, {255, 255, 255}};
        for (int i = pick(0, 4); i > 0; --i) add_solid(s);
        for (int i = pick(0, 2); i > 0; --i) {
            s.planes.push_back({coarse_point(), direction(), {100, 100, 100}, {}});
            if (chance(0.3))
                s.planes.push_back({in_plane(s.planes.back()), -s.planes.back().normal, {9, 9, 9}, {}});
        }
        if (chance(0.4)) s.spheres.push_back({coarse_point(), 0.005, {255, 0, 0}, {}});
        s.camera = {spot(s), direction(), std::array{40.0, 70.0, 110.0}[std::size_t(pick(0, 2))]};
        for (int i = pick(1, 3); i > 0; --i) s.lights.push_back({spot(s), 0.8, {255, 255, 255}});
        return s;
    }

private:
    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
    bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }
    Vec3 coarse_point() { return Vec3(pick(-8, 8), pick(-8, 8), pick(-8, 8)) * 0.5; }
    Vec3 direction() {
        static const Vec3 kDirections[] = {{0, 1, 0},  {1, 0, 0},  {0, 0, 1},
                                           {0, -1, 0}, {0, 0, -1}, {1, 1, 0}};
        return glm::normalize(kDirections[pick(0, 5)]);
    }
    // A point of the plane other than its own (exactly in it for these normals).
    Vec3 in_plane(const Plane& p) {
        const Vec3 n = p.normal;
        const Vec3 t = std::abs(n.y) < 0.5 ? Vec3(-n.y, n.x, 0) * (1.0 / glm::length(Vec3(n.x, n.y, 0)))
                                           : Vec3(0, -n.z, n.y);
        return p.point +
               (std::abs(n.x) == std::abs(n.y) ? Vec3(1, -1, 0) : glm::round(t)) * double(pick(-4, 4));
    }
    void add_solid(Scene& s) {
        const double d = std::array{1.0, 2.0, 4.0, 8.0, 16.0}[std::size_t(pick(0, 4))];
        const double h = std::array{1.0, 3.0, 8.0}[std::size_t(pick(0, 2))];
        switch (pick(0, 2)) {
            case 0:
                s.spheres.push_back({coarse_point(), d, {200, 50, 50}, {}});
                break;
            case 1:
                s.cylinders.push_back({coarse_point(), direction(), d, h, {50, 200, 50}, {}});
                break;
            default:
                s.cones.push_back({coarse_point(), direction(), d, h, {50, 50, 200}, {}});
        }
    }
    // Where a camera or a light goes: inside an object, on a plane, on a sphere, or anywhere.
    Vec3 spot(const Scene& s) {
        const int where = pick(0, 5);
        if (where == 0 && !s.spheres.empty())
            return s.spheres[std::size_t(pick(0, int(s.spheres.size()) - 1))].center;
        if (where == 1 && !s.cylinders.empty())
            return s.cylinders[std::size_t(pick(0, int(s.cylinders.size()) - 1))].center;
        if (where == 2 && !s.planes.empty())
            return in_plane(s.planes[std::size_t(pick(0, int(s.planes.size()) - 1))]);
        if (where == 3 && !s.spheres.empty()) {
            const Sphere& sp = s.spheres[std::size_t(pick(0, int(s.spheres.size()) - 1))];
            return sp.center + Vec3(0, sp.diameter * 0.5, 0);
        }
        return Vec3(pick(-24, 24), pick(-24, 24), pick(-24, 24)) * 0.5;
    }

    std::mt19937 rng_;
};

// The element a message names as "the <kind> on line N".
SceneItem item_on_line(const ParsedScene& parsed, const std::string& message) {
    const std::size_t at = message.find(" on line ");
    const int line = std::stoi(message.substr(at + 9));
    const ScenePlaces& p = parsed.places;
    const std::pair<ItemKind, const std::vector<SourcePlace>*> lists[] = {{ItemKind::sphere, &p.spheres},
                                                                          {ItemKind::plane, &p.planes},
                                                                          {ItemKind::cylinder, &p.cylinders},
                                                                          {ItemKind::cone, &p.cones}};
    for (const auto& [kind, list] : lists) {
        for (std::size_t i = 0; i < list->size(); ++i) {
            if ((*list)[i].line == line) return {kind, i};
        }
    }
    ADD_FAILURE() << "no object on line " << line << ": " << message;
    return {};
}

TEST(DiagnoseProperties, RandomScenesBearOutEveryFinding) {
    constexpr int kW = 48, kH = 27;
    std::map<std::string, int> seen;
    ProgressiveRenderer renderer(1);  // one pool for every render (a new one per frame costs more than it)
    for (unsigned seed = 1; seed <= 600; ++seed) {
        const std::string text = write_scene(RandomScene(seed).make());
        const ParsedScene parsed = parse_scene(text, "random.rt");
        const auto shared = std::make_shared<const PreparedScene>(prepare_scene(parsed, "random.rt"));
        const PreparedScene& lit = *shared;
        const Scene& s = parsed.scene;
        auto render = [&](const std::vector<double>& brightness) {
            RenderSettings r;
            r.width = kW;
            r.height = kH;
            r.bias = 0.0;
            renderer.restart(brightness.empty()
                                 ? shared
                                 : std::make_shared<const PreparedScene>(with_brightness(lit, brightness)),
                             s.camera, r, RenderMode::one_shot);
            renderer.wait_until_converged();
            return renderer.converged_image();
        };
        const Image image = render({});
        auto without = [&](auto&& off) {
            std::vector<double> b;
            for (std::size_t i = 0; i < s.lights.size(); ++i) b.push_back(off(i) ? 0.0 : 0.8);
            return render(b);
        };
        std::optional<Image> dark_image;  // rendered when a finding needs it
        auto dark = [&]() -> const Image& {
            if (!dark_image) dark_image = without([](std::size_t) { return true; });
            return *dark_image;
        };
        auto mask = [&](SceneItem item) { return selection_mask(lit, s.camera, kW, kH, item); };
        auto count = [](const SelectionMask& m) { return std::count(m.pixels.begin(), m.pixels.end(), 255); };
        const DiagnoseSettings settings{.width = kW, .height = kH, .bias = 0.0};
        for (const Finding& f : diagnose_scene(parsed, settings)) {
            ++seen[f.name];
            const std::string what = f.message + "\n" + text;
            if (f.name == "nothing-in-view") {
                EXPECT_EQ(std::count(image.rgb.begin(), image.rgb.end(), 0), std::ptrdiff_t(image.rgb.size()))
                    << what;
            } else if (f.name == "object-hidden") {
                EXPECT_EQ(count(mask(f.item)), 0) << what;
            } else if (f.name == "planes-coincide") {
                // The first plane is drawn where they tie; the second one only where a third surface
                // lies between their hits (which differ by rounding), so it is the incumbent of the tie.
                const SelectionMask m = mask(f.item);
                const PrimId first{ShapeKind::plane, std::uint32_t(item_on_line(parsed, f.message).index)};
                for (std::size_t i = 0; i < m.pixels.size(); ++i) {
                    if (!m.pixels[i]) continue;
                    const Ray ray =
                        primary_ray(make_camera_basis(s.camera, kW, kH), int(i % kW), int(i / kW));
                    double t_first = 0, t_other = 0;
                    ShapePart part;
                    ASSERT_TRUE(intersect_prim(lit.accel, first, ray, 0.0, kInfinity, t_first, part)) << what;
                    bool between = false;
                    for (const PrimId other : lit.accel.bounded) {
                        between =
                            between || (intersect_prim(lit.accel, other, ray, 0.0, t_first, t_other, part) &&
                                        t_other >= t_first * (1.0 - kPlaneTie));
                    }
                    EXPECT_TRUE(between) << i % kW << "," << i / kW << " " << what;
                }
            } else if (f.name == "object-below-pixel") {
                EXPECT_LE(count(mask(f.item)), 1) << what;
            } else if (f.name == "light-behind-plane") {
                // Only points on that plane, to its tolerance, may differ: shadow rays from within the
                // shadow offset of it (or from another plane's tie with it) may start beyond it.
                const Plane& p = s.planes[item_on_line(parsed, f.message).index];
                const Image off = without([&](std::size_t i) { return i == f.item.index; });
                for (int y = 0; y < kH; ++y) {
                    for (int x = 0; x < kW; ++x) {
                        const std::size_t i = std::size_t(y * kW + x) * 3;
                        if (std::equal(&image.rgb[i], &image.rgb[i + 3], &off.rgb[i])) continue;
                        const Ray ray = primary_ray(make_camera_basis(s.camera, kW, kH), x, y);
                        Hit hit;
                        ASSERT_TRUE(closest_hit(lit.accel, ray, 0.0, kInfinity, hit)) << what;
                        const Vec3 at = ray.origin + ray.direction * hit.t;
                        EXPECT_LE(std::abs(glm::dot(at - p.point, p.normal)),
                                  renderer_tolerances(s, settings, at).offset + kPlaneTie * hit.t)
                            << x << "," << y << " " << what;
                    }
                }
            } else if (f.name == "object-unlit") {
                const SelectionMask m = mask(f.item);
                for (std::size_t i = 0; i < m.pixels.size(); ++i) {
                    if (m.pixels[i]) {
                        EXPECT_TRUE(std::equal(&image.rgb[3 * i], &image.rgb[3 * i + 3], &dark().rgb[3 * i]))
                            << what;
                    }
                }
            } else if (f.name == "camera-inside-object" && f.message.ends_with("every light is outside it")) {
                const SelectionMask m = mask(item_on_line(parsed, f.message));
                for (std::size_t i = 0; i < m.pixels.size(); ++i) {
                    if (m.pixels[i]) {
                        EXPECT_TRUE(std::equal(&image.rgb[3 * i], &image.rgb[3 * i + 3], &dark().rgb[3 * i]))
                            << what;
                    }
                }
            }
        }
    }
    // The generator reaches every finding.
    for (const char* name : {"camera-inside-object", "camera-on-surface", "light-inside-object",
                             "light-on-surface", "light-behind-plane", "nothing-in-view", "object-unlit",
                             "object-hidden", "planes-coincide", "object-below-pixel"})
        EXPECT_GE(seen[name], 3) << name;
}

}  // namespace
}  // namespace rt
