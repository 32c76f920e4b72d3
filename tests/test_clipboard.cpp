// Copy, paste and duplicate without a window (document/clipboard.h): the copied text is the
// writer's lines, a paste reads them with the parser (its errors as clipboard:LINE:COLUMN) and adds
// them where they belong, a duplicate sits beside its original along the view's right vector, and
// each is one undo step of the document.
#include <gtest/gtest.h>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <fstream>

#include "document/clipboard.h"
#include "document/document.h"
#include "lighting/prepared_scene.h"
#include "preview/keys.h"
#include "scene/parser.h"
#include "scene/writer.h"
#include "test_support.h"

namespace rt {
namespace {

// The camera at the origin looks down +z at the sphere (its front at z = 9); screen right is -x.
const char* const kScene =
    "A 0.2 255,255,255\n"
    "C 0,0,0 0,0,1 60\n"
    "L -5,8,-5 0.7 255,255,255\n"
    "sp 0,0,10 2 200,40,40\n"
    "pl 0,-3,0 0,1,0 90,90,90\n"
    "cy 3,0,10 0,1,0 1 2 10,200,10 checker:1,2,3\n";

Scene scene_of(const std::string& text) {
    return parse_scene(text, "t.rt").scene;
}

std::string error_of(const Scene& scene, const std::string& text) {
    try {
        pasting(scene, text, std::nullopt);
    } catch (const SceneError& e) {
        return e.what();
    }
    ADD_FAILURE() << "pasted without error:\n" << text;
    return {};
}

Scene after(Scene scene, const Addition& a) {
    apply_change(scene, a.change, Direction::forward);
    return scene;
}

TEST(Clipboard, CopiedTextIsTheWritersLines) {
    const Scene s = scene_of(kScene);
    EXPECT_EQ(copied_text(s, {{ItemKind::sphere, 0}}), "sp 0,0,10 2 200,40,40\n");
    EXPECT_EQ(copied_text(s, {{ItemKind::cylinder, 0}, {ItemKind::light, 0}, {ItemKind::camera, 0}}),
              "cy 3,0,10 0,1,0 1 2 10,200,10 checker:1,2,3\n"
              "L -5,8,-5 0.7 255,255,255\n"
              "C 0,0,0 0,0,1 60\n");
    EXPECT_EQ(copied_text(s, {{ItemKind::ambient, 0}, {ItemKind::sphere, 7}, {ItemKind::none, 0}}),
              "A 0.2 255,255,255\n");
    // The whole scene's lines are the writer's, element by element.
    EXPECT_EQ(copied_text(s, {{ItemKind::ambient, 0},
                              {ItemKind::camera, 0},
                              {ItemKind::light, 0},
                              {ItemKind::sphere, 0},
                              {ItemKind::plane, 0},
                              {ItemKind::cylinder, 0}}),
              write_scene(s));
}

TEST(Clipboard, PasteAddsTheLinesAtTheEndAsGiven) {
    const Scene s = scene_of(kScene);
    const Addition a =
        pasting(s, "L 1,2,3 0.5 255,0,0\n# from another file\nsp 5,0.25,-1 1.5 9,9,9\n", std::nullopt);
    EXPECT_EQ(a.items, (std::vector<SceneItem>{{ItemKind::light, 1}, {ItemKind::sphere, 1}}));
    const Scene t = after(s, a);
    ASSERT_EQ(t.lights.size(), 2u);
    ASSERT_EQ(t.spheres.size(), 2u);
    EXPECT_EQ(t.lights[1], (Light{Vec3(1, 2, 3), 0.5, {255, 0, 0}}));
    EXPECT_EQ(t.spheres[1], (Sphere{Vec3(5, 0.25, -1), 1.5, {9, 9, 9}, {}}));
    EXPECT_EQ(t.spheres[0], s.spheres[0]);
    EXPECT_EQ(t.camera, s.camera);
    Scene back = t;
    apply_change(back, a.change, Direction::backward);
    EXPECT_EQ(back, s);
}

TEST(Clipboard, PastedAmbientAndCameraReplaceTheScenes) {
    const Scene s = scene_of(kScene);
    const Addition a = pasting(s, "C 1,1,1 0,0,-1 90\nco 0,0,0 0,1,0 1 1 5,5,5\nA 0.5 1,2,3\n", std::nullopt);
    EXPECT_EQ(a.items,
              (std::vector<SceneItem>{{ItemKind::ambient, 0}, {ItemKind::camera, 0}, {ItemKind::cone, 0}}));
    const Scene t = after(s, a);
    EXPECT_EQ(t.ambient, (Ambient{0.5, {1, 2, 3}}));
    EXPECT_EQ(t.camera, (Camera{Vec3(1, 1, 1), Vec3(0, 0, -1), 90.0}));
    EXPECT_EQ(t.cones.size(), 1u);
    EXPECT_EQ(t.lights, s.lights);
}

TEST(Clipboard, ABrokenPasteSaysWhereAndAddsNothing) {
    const Scene s = scene_of(kScene);
    EXPECT_EQ(error_of(s, "L 1,2,3 0.5 255,0,0\nsp 0,0 2 200,40,40\n"),
              "clipboard:2:4: sphere centre: expected x,y,z (3 numbers separated by single commas, no "
              "spaces), found '0,0'");
    EXPECT_EQ(
        error_of(s, "A 0.1 1,1,1\nA 0.2 1,1,1\n"),
        "clipboard:2:1: ambient: expected one 'A' line, found a second one (already declared at line 1)");
    EXPECT_EQ(error_of(s, ""), "clipboard: holds no .rt lines");
    EXPECT_EQ(error_of(s, " \n\t\n"), "clipboard: holds no .rt lines");
    EXPECT_EQ(error_of(s, "# just a comment\n"), "clipboard: holds no .rt lines");
    EXPECT_EQ(error_of(s, "Hello, world"),
              "clipboard:1:1: expected an element identifier (A, C, L, sp, pl, cy, co), found 'Hello,'");
}

// Objects copied from the window go where the view's centre ray meets the scene, as a new item
// does: off the surface by their bounding radius, the lights with them.
TEST(Clipboard, PasteWithATargetPutsTheObjectsWhereTheViewLooks) {
    const ParsedScene parsed = parse_scene(kScene, "t.rt");
    const PreparedScene lit = prepare_scene(parsed, "t.rt");
    const Scene& s = parsed.scene;
    const PasteTarget target{s.camera, &lit};
    // The sphere's front is at z = 9: the copy's centre goes a radius before it.
    Scene t = after(s, pasting(s, copied_text(s, {{ItemKind::sphere, 0}}), target));
    ASSERT_EQ(t.spheres.size(), 2u);
    EXPECT_EQ(t.spheres[1].center, Vec3(0, 0, 8));
    EXPECT_EQ(t.spheres[1].diameter, 2.0);

    // A sphere and a light: the sphere's bounds centre lands there, the light keeps its offset.
    t = after(s, pasting(s, "sp 10,10,10 2 1,1,1\nL 13,10,10 0.5 255,255,255\n", target));
    EXPECT_EQ(t.spheres[1].center, Vec3(0, 0, 8));
    EXPECT_EQ(t.lights[1].position, Vec3(3, 0, 8));

    // A cylinder (bounding radius sqrt(0.5^2 + 1^2)) keeps the panel's 3 decimals.
    t = after(s, pasting(s, "cy 100,0,0 0,1,0 1 2 1,1,1\n", target));
    EXPECT_EQ(t.cylinders[1].center, Vec3(0, 0, 7.882));

    // Lights alone go as given.
    t = after(s, pasting(s, "L 13,10,10 0.5 255,255,255\n", target));
    EXPECT_EQ(t.lights[1].position, Vec3(13, 10, 10));
}

TEST(Clipboard, DuplicateSitsBesideAlongTheViewsRight) {
    const Scene s = scene_of(kScene);
    const Camera& view = s.camera;  // looking down +z: right is -x
    Addition a;
    ASSERT_EQ(duplicating(s, {{ItemKind::sphere, 0}}, view, a), "");
    EXPECT_EQ(a.items, (std::vector<SceneItem>{{ItemKind::sphere, 1}}));
    Scene t = after(s, a);
    ASSERT_EQ(t.spheres.size(), 2u);
    EXPECT_EQ(t.spheres[1], (Sphere{Vec3(-2, 0, 10), 2.0, {200, 40, 40}, {}}));

    // A group moves by its whole width (x from -1 to 3.5), each copy keeping its place in it; a
    // light in it moves along.
    ASSERT_EQ(
        duplicating(s, {{ItemKind::cylinder, 0}, {ItemKind::sphere, 0}, {ItemKind::sphere, 0}}, view, a), "");
    EXPECT_EQ(a.items, (std::vector<SceneItem>{{ItemKind::sphere, 1}, {ItemKind::cylinder, 1}}));
    t = after(s, a);
    EXPECT_EQ(t.spheres[1].center, Vec3(-4.5, 0, 10));
    EXPECT_EQ(t.cylinders[1].center, Vec3(-1.5, 0, 10));
    EXPECT_EQ(t.cylinders[1].options, s.cylinders[0].options);

    // Seen from the side at 45 degrees, the sphere's box is 2 * sqrt(2) wide along right.
    Camera oblique = view;
    oblique.direction = glm::normalize(Vec3(1, 0, 1));
    ASSERT_EQ(duplicating(s, {{ItemKind::sphere, 0}}, oblique, a), "");
    EXPECT_EQ(after(s, a).spheres[1].center, Vec3(-2, 0, 12));
}

TEST(Clipboard, DuplicatesOfThingsWithoutSizeMoveAUnit) {
    const Scene s = scene_of(kScene);
    Addition a;
    ASSERT_EQ(duplicating(s, {{ItemKind::light, 0}}, s.camera, a), "");
    EXPECT_EQ(after(s, a).lights[1].position, Vec3(-6, 8, -5));
    // A floor's copy moves along the view's right, which lies in it: it coincides.
    ASSERT_EQ(duplicating(s, {{ItemKind::plane, 0}}, s.camera, a), "");
    EXPECT_EQ(after(s, a).planes[1].point, Vec3(-1, -3, 0));
    EXPECT_EQ(duplicating(s, {{ItemKind::camera, 0}}, s.camera, a),
              "the ambient light and the camera cannot be duplicated");
    EXPECT_EQ(duplicating(s, {}, s.camera, a), "select a light or an object to duplicate");
    EXPECT_TRUE(a.change.empty());
}

class ClipboardDocument : public test::TempDirTest {
protected:
    SceneDocument open() {
        const std::string path = (dir_ / "scene.rt").string();
        std::ofstream(path) << kScene;
        return open_document(path, RenderSettings{});
    }
};

// Each is one undo step; an undo takes the copy away and the save holds what the panel shows.
TEST_F(ClipboardDocument, DuplicateAndPasteAreOneUndoStepEach) {
    SceneDocument doc = open();
    const Scene before = doc.state.scene;
    Addition a;
    ASSERT_EQ(duplicating(doc.state.scene, {{ItemKind::sphere, 0}}, doc.state.scene.camera, a), "");
    ASSERT_EQ(apply_change(doc, a.change), "");
    EXPECT_EQ(doc.undo.size(), 1u);
    EXPECT_EQ(doc.state.scene.spheres.size(), 2u);
    EXPECT_EQ(doc.lit->sphere_looks.size(), 2u);
    save_document(doc, doc.path);
    EXPECT_EQ(parse_scene_file(doc.path).scene, doc.state.scene);
    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.scene, before);

    const Addition p = pasting(doc.state.scene, "L 1,2,3 0.5 255,0,0\nsp 0,0,0 1 1,1,1\n", std::nullopt);
    ASSERT_EQ(apply_change(doc, p.change), "");
    EXPECT_EQ(doc.state.scene.lights.size(), 2u);
    EXPECT_EQ(doc.lit->lights.size(), 2u);
    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.scene, before);
}

// Ctrl with the key printing d, c or v (keys.h: the printed character, as Ctrl+Z); never with Alt.
TEST(Keys, CopyPasteAndDuplicateFollowThePrintedCharacter) {
    EXPECT_EQ(key_action(GLFW_KEY_D, GLFW_MOD_CONTROL).shortcut, Shortcut::duplicate);
    EXPECT_EQ(key_action(GLFW_KEY_C, GLFW_MOD_CONTROL).shortcut, Shortcut::copy);
    EXPECT_EQ(key_action(GLFW_KEY_V, GLFW_MOD_CONTROL).shortcut, Shortcut::paste);
    EXPECT_FALSE(key_action(GLFW_KEY_V, GLFW_MOD_CONTROL | GLFW_MOD_ALT).shortcut);
    EXPECT_FALSE(key_action(GLFW_KEY_D, 0).shortcut);  // D alone flies
}

}  // namespace
}  // namespace rt
