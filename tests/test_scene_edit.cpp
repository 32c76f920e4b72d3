// The edit model without a window: apply, undo/redo, coalescing, dirty flag, save (atomic, also
// when the write fails or the process is killed midway), hot reload, and picking.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "document/document.h"
#include "document/item_names.h"
#include "document/scene_file.h"
#include "document/structural_edits.h"
#include "document/user_state.h"
#include "render/pick.h"
#include "render/progressive.h"
#include "scene/parser.h"
#include "scene/writer.h"
#include "test_support.h"

namespace rt {
namespace {

namespace fs = std::filesystem;
using test::slurp;

const char* const kSmallScene =
    "A 0.2 255,255,255\n"
    "C 0,0,0 0,0,1 60\n"
    "L 0,8,0 0.6 255,255,255\n"
    "sp 0,0,10 2 200,40,40\n"
    "pl 0,-3,0 0,1,0 90,90,90\n";

class SceneEdit : public test::TempDirTest {
protected:
    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = dir_ / name;
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
    SceneDocument open_small() { return open_document(write("small.rt", kSmallScene), RenderSettings{}); }
    std::vector<std::string> files() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

TEST_F(SceneEdit, ApplyUndoRedoAndDirtyFlag) {
    SceneDocument doc = open_small();
    const Scene original = doc.state.scene;
    EXPECT_FALSE(is_dirty(doc));

    EditState next = doc.state;
    next.scene.spheres[0].center = Vec3(1, 2, 12);
    EXPECT_EQ(apply_edit(doc, next), "");
    EXPECT_TRUE(is_dirty(doc));
    EXPECT_EQ(doc.state.scene.spheres[0].center, Vec3(1, 2, 12));
    EXPECT_EQ(doc.lit->accel.spheres[0].center, Vec3(1, 2, 12));  // the render sees the edit

    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.scene, original);
    EXPECT_FALSE(is_dirty(doc));  // back at the saved state
    EXPECT_EQ(doc.lit->accel.spheres[0].center, Vec3(0, 0, 10));
    EXPECT_FALSE(undo(doc));

    ASSERT_TRUE(redo(doc));
    EXPECT_EQ(doc.state.scene.spheres[0].center, Vec3(1, 2, 12));
    EXPECT_TRUE(is_dirty(doc));
    EXPECT_FALSE(redo(doc));

    // A new edit after an undo drops the redo branch.
    ASSERT_TRUE(undo(doc));
    next = doc.state;
    next.scene.ambient.ratio = 0.5;
    EXPECT_EQ(apply_edit(doc, next), "");
    EXPECT_FALSE(redo(doc));
    EXPECT_EQ(doc.undo.size(), 1u);
}

TEST_F(SceneEdit, SliderDragCoalescesIntoOneStep) {
    SceneDocument doc = open_small();
    for (int i = 1; i <= 20; ++i) {
        EditState next = doc.state;
        next.scene.spheres[0].diameter = 2.0 + 0.1 * i;
        ASSERT_EQ(apply_edit(doc, next, "sphere.0.diameter"), "");
    }
    EXPECT_EQ(doc.undo.size(), 1u);
    end_edit(doc);
    ASSERT_TRUE(is_dirty(doc));
    save_document(doc, doc.path);
    // Render settings go through the same stack: a samples drag is one more step, but the file
    // does not hold them, so the document stays clean.
    for (int s : {20, 40, 64}) {
        EditState next = doc.state;
        next.settings.samples = s;
        ASSERT_EQ(apply_edit(doc, next, "controls.samples"), "");
    }
    end_edit(doc);
    EXPECT_EQ(doc.undo.size(), 2u);
    EXPECT_EQ(doc.state.settings.samples, 64);
    EXPECT_FALSE(is_dirty(doc));

    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.settings.samples, 16);
    EXPECT_DOUBLE_EQ(doc.state.scene.spheres[0].diameter, 4.0);
    EXPECT_FALSE(is_dirty(doc));
    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.scene.spheres[0].diameter, 2.0);
    EXPECT_TRUE(is_dirty(doc));  // the file has the 4.0 diameter

    // The same key after end_edit is a new step.
    for (int k = 0; k < 2; ++k) {
        end_edit(doc);
        EditState next = doc.state;
        next.scene.spheres[0].diameter += 1.0;
        ASSERT_EQ(apply_edit(doc, next, "sphere.0.diameter"), "");
    }
    EXPECT_EQ(doc.undo.size(), 2u);
}

TEST_F(SceneEdit, DragBackToTheStartIsNoEdit) {
    SceneDocument doc = open_small();
    EditState next = doc.state;
    next.scene.lights[0].brightness = 0.9;
    ASSERT_EQ(apply_edit(doc, next, "light.0.brightness"), "");
    next.scene.lights[0].brightness = 0.6;
    ASSERT_EQ(apply_edit(doc, next, "light.0.brightness"), "");
    EXPECT_TRUE(doc.undo.empty());
    EXPECT_FALSE(is_dirty(doc));
}

TEST_F(SceneEdit, WindowSizeIsNotPartOfTheDocument) {
    SceneDocument doc = open_small();
    EditState next = doc.state;
    next.settings.width = 77;  // a resize, no lighting change
    EXPECT_EQ(apply_edit(doc, next), "");
    EXPECT_TRUE(doc.undo.empty());
    RenderSettings window;
    window.width = 300;
    window.samples = 3;
    const RenderSettings used = render_settings(doc, window);
    EXPECT_EQ(used.width, 300);
    EXPECT_EQ(used.samples, 16);  // the document's
}

// --set reaches the document as one edit: scene fields change what Save writes.
TEST_F(SceneEdit, AssignmentsEditTheDocumentAndTheWindow) {
    SceneDocument doc = open_small();
    RenderSettings window;
    EXPECT_EQ(apply_assignments(doc, window, {"ambient=0.35", "brightness.0=0.25", "samples=9", "width=64"}),
              "");
    EXPECT_EQ(doc.state.scene.ambient.ratio, 0.35);
    EXPECT_EQ(doc.state.scene.lights[0].brightness, 0.25);
    EXPECT_EQ(doc.state.settings.samples, 9);
    EXPECT_EQ(doc.state.settings.width, RenderSettings{}.width);  // the window's, not the document's
    EXPECT_EQ(window.width, 64);
    EXPECT_EQ(window.samples, 9);
    EXPECT_TRUE(is_dirty(doc));
    save_document(doc, doc.path);
    const Scene saved = parse_scene_file(doc.path).scene;
    EXPECT_EQ(saved.ambient.ratio, 0.35);
    EXPECT_EQ(saved.lights[0].brightness, 0.25);

    const EditState before = doc.state;
    EXPECT_EQ(apply_assignments(doc, window, {"ambient=0.5", "brightness.3=0.1"}),
              "brightness.3: expected a light index in [0, 1), found '3'");
    EXPECT_EQ(doc.state.scene, before.scene);  // nothing applied
}

// Whatever a panel asks for, the document holds only scenes the parser accepts.
TEST_F(SceneEdit, RejectsWhatTheParserRejects) {
    SceneDocument doc = open_small();
    const Scene before = doc.state.scene;
    auto try_edit = [&](auto change) {
        EditState next = doc.state;
        change(next.scene);
        return apply_edit(doc, next);
    };
    EXPECT_NE(try_edit([](Scene& s) { s.planes[0].normal = Vec3(0); }).find("direction must not be zero"),
              std::string::npos);
    EXPECT_NE(try_edit([](Scene& s) { s.spheres[0].diameter = 0; }), "");
    EXPECT_NE(try_edit([](Scene& s) { s.camera.fov_degrees = 180; }), "");
    EXPECT_NE(try_edit([](Scene& s) { s.spheres[0].color.r = 256; }), "");
    EXPECT_NE(try_edit([](Scene& s) { s.lights[0].brightness = 1.5; }), "");
    EXPECT_NE(try_edit([](Scene& s) { s.spheres[0].center.x = 2e7; }), "");
    EXPECT_NE(try_edit([](Scene& s) { s.spheres[0].options.bump_path = "no/such/map.xpm"; }).find("bump map"),
              std::string::npos);
    EXPECT_EQ(doc.state.scene, before);
    EXPECT_TRUE(doc.undo.empty());
    EXPECT_FALSE(is_dirty(doc));
}

// 30 spheres in rows and a cylinder on a plane, under two lights.
std::string field_text() {
    std::string text =
        "A 0.2 255,255,255\nC 0,4,-30 0,-0.1,1 60\nL -6,12,-4 0.7 255,255,255\n"
        "L 8,10,-6 0.4 255,200,160\npl 0,-1,0 0,1,0 90,90,90\ncy 3,0,2 0,1,0 1 3 40,200,40\n";
    for (int i = 0; i < 30; ++i)
        text += "sp " + std::to_string(i % 6 * 3 - 7) + ",0," + std::to_string(i / 6 * 3) + " 1.6 " +
                std::to_string(40 + i * 7) + ",90,160\n";
    return text;
}

// The renderer's converged image of the document's prepared scene equals that of its scene prepared anew.
void expect_renders_as_fresh(ProgressiveRenderer& renderer, const SceneDocument& doc,
                             const RenderSettings& small) {
    renderer.restart(doc.lit, doc.state.scene.camera, small);
    ASSERT_TRUE(renderer.wait_until_converged(std::chrono::seconds(60)));
    const PreparedScene fresh = prepare_scene({doc.state.scene, {}, {}}, doc.path);
    EXPECT_EQ(compare_images(renderer.converged_image(), render_image(fresh, doc.state.scene.camera, small))
                  .differing_pixels,
              0);
}

// With a renderer to pause, an edit of a few objects changes the prepared scene in place (no new
// one is prepared), while the renderer keeps rendering between edits; after every edit, undo and
// redo the converged image equals that of the scene prepared anew. Adding an object or changing
// a bump path prepares a new one.
TEST_F(SceneEdit, EditsOfAFewObjectsChangeTheLitSceneInPlace) {
    SceneDocument doc = open_document(write("field.rt", field_text()), RenderSettings{});
    ProgressiveRenderer renderer(2);
    int pauses = 0;
    doc.pause_readers = [&] {
        ++pauses;
        renderer.pause();
    };
    RenderSettings small;
    small.width = 64;
    small.height = 48;
    const PreparedScene* const original = doc.lit.get();
    auto expect_fresh = [&](const char* what) {
        SCOPED_TRACE(what);
        expect_renders_as_fresh(renderer, doc, small);
    };
    renderer.restart(doc.lit, doc.state.scene.camera, small);
    auto edit = [&](auto change, const std::string& key = {}) {
        EditState next = doc.state;
        change(next.scene);
        EXPECT_EQ(apply_edit(doc, next, key), "");
    };
    edit([](Scene& s) { s.spheres[3].center.x += 20.0; });  // a far move
    EXPECT_EQ(doc.lit.get(), original);
    EXPECT_EQ(pauses, 1);
    expect_fresh("moved");
    edit([](Scene& s) {
        s.spheres[7].diameter = 3.0;
        s.spheres[8].color = {255, 255, 0};
        s.cylinders[0].axis = Vec3(0, 0.6, 0.6);  // normalised as the parser does
        s.lights[1].brightness = 0.9;
    });
    EXPECT_EQ(doc.lit.get(), original);
    EXPECT_NEAR(doc.state.scene.cylinders[0].axis.y, std::sqrt(0.5), 1e-12);
    expect_fresh("resized, recoloured, turned");
    ASSERT_TRUE(undo(doc));
    expect_fresh("undone once");
    ASSERT_TRUE(undo(doc));
    expect_fresh("undone twice");
    ASSERT_TRUE(redo(doc));
    expect_fresh("redone");
    // A drag that comes back to where it started restores the state before it.
    const Scene before_drag = doc.state.scene;
    edit([](Scene& s) { s.spheres[0].center.y += 1.0; }, "sphere.0.centre");
    edit([](Scene& s) { s.spheres[0].center.y -= 1.0; }, "sphere.0.centre");
    EXPECT_EQ(doc.state.scene, before_drag);
    expect_fresh("dragged back");
    EXPECT_EQ(doc.lit.get(), original);
    edit([](Scene& s) { s.spheres.push_back({Vec3(0, 3, 0), 1.0, {}, {}}); });
    EXPECT_NE(doc.lit.get(), original);
    expect_fresh("added");
    ASSERT_TRUE(undo(doc));
    expect_fresh("added, undone");
}

// A panel's field or slider edits through apply_small_edit, which changes the state in place once
// a drag coalesces: after every step the document is what apply_edit makes of the same change (a
// twin document), and the converged image equals that of the scene prepared anew.
TEST_F(SceneEdit, SmallEditsOfADragEqualWholeEdits) {
    const std::string path = write("drag.rt", field_text());
    SceneDocument doc = open_document(path, RenderSettings{}), twin = open_document(path, RenderSettings{});
    ProgressiveRenderer renderer(2);
    doc.pause_readers = [&] { renderer.pause(); };
    twin.pause_readers = [] {};
    RenderSettings small;
    small.width = 64;
    small.height = 48;
    const PreparedScene* const original = doc.lit.get();
    renderer.restart(doc.lit, doc.state.scene.camera, small);
    auto step = [&](SceneItem object, auto change, const std::string& key) {
        const SmallEdit edit{object, [&](EditState& s) { change(s); }};
        EditState next = twin.state;
        change(next);
        const std::string error = apply_small_edit(doc, edit, key);
        EXPECT_EQ(error, apply_edit(twin, next, key)) << key;
        EXPECT_EQ(doc.state.scene, twin.state.scene) << key;
        EXPECT_EQ(doc.state.settings, twin.state.settings) << key;
        EXPECT_EQ(doc.undo.size(), twin.undo.size()) << key;
        EXPECT_EQ(is_dirty(doc), is_dirty(twin)) << key;
        EXPECT_EQ(doc.lit->coordinate_scale, twin.lit->coordinate_scale) << key;
        return error;
    };
    auto expect_fresh = [&](const char* what) {
        SCOPED_TRACE(what);
        expect_renders_as_fresh(renderer, doc, small);
    };
    // A sphere dragged far, the outermost for a while (the scene's scale grows and shrinks back).
    const SceneItem sphere{ItemKind::sphere, 3};
    for (int i = 1; i <= 8; ++i) {
        step(
            sphere,
            [i](EditState& s) { s.scene.spheres[3].center.x = -4.0 + (i < 6 ? 9.0 * i : 30.0 - 3.0 * i); },
            "sphere.3.centre");
        if (i % 4 == 0) expect_fresh("dragged");
    }
    end_edit(doc), end_edit(twin);
    // A value the parser rejects changes nothing, also in the middle of a drag.
    step(
        sphere, [](EditState& s) { s.scene.spheres[3].diameter = 2.5; }, "sphere.3.diameter");
    EXPECT_NE(step(
                  sphere, [](EditState& s) { s.scene.spheres[3].diameter = 0.0; }, "sphere.3.diameter"),
              "");
    step(
        sphere, [](EditState& s) { s.scene.spheres[3].diameter = 3.0; }, "sphere.3.diameter");
    end_edit(doc), end_edit(twin);
    // A light, the ambient ratio and a render setting, as the Controls panel edits them.
    for (const double b : {0.5, 0.6, 0.8})
        step(
            {}, [b](EditState& s) { s.scene.lights[1].brightness = b; }, "controls.brightness.1");
    for (const double r : {0.3, 0.35})
        step(
            {}, [r](EditState& s) { s.scene.ambient.ratio = r; }, "controls.ambient");
    for (const double radius : {0.9, 1.2})
        step(
            {}, [radius](EditState& s) { s.settings.radius = radius; }, "controls.radius");
    end_edit(doc), end_edit(twin);
    expect_fresh("lights and settings");
    // A drag that comes back to where it started is no edit at all.
    const std::size_t steps = doc.undo.size();
    step(
        {ItemKind::cylinder, 0}, [](EditState& s) { s.scene.cylinders[0].center.y += 2.0; },
        "cylinder.0.centre");
    step(
        {ItemKind::cylinder, 0}, [](EditState& s) { s.scene.cylinders[0].center.y -= 1.0; },
        "cylinder.0.centre");
    step(
        {ItemKind::cylinder, 0}, [](EditState& s) { s.scene.cylinders[0].center.y -= 1.0; },
        "cylinder.0.centre");
    EXPECT_EQ(doc.undo.size(), steps);
    expect_fresh("dragged back");
    ASSERT_TRUE(undo(doc) && undo(twin));
    ASSERT_TRUE(undo(doc) && undo(twin));
    EXPECT_EQ(doc.state.scene, twin.state.scene);
    expect_fresh("undone");
    EXPECT_EQ(doc.lit.get(), original);  // changed in place throughout
}

TEST_F(SceneEdit, DirectionsAreNormalisedAsTheParserDoes) {
    SceneDocument doc = open_small();
    EditState next = doc.state;
    next.scene.planes[0].normal = Vec3(1, 1, 0);
    ASSERT_EQ(apply_edit(doc, next), "");
    const Vec3 n = doc.state.scene.planes[0].normal;
    EXPECT_NEAR(glm::length(n), 1.0, 1e-15);
    EXPECT_NEAR(n.x, std::sqrt(0.5), 1e-15);
    save_document(doc, doc.path);
    EXPECT_EQ(parse_scene_file(doc.path).scene, doc.state.scene);  // bit for bit
}

// New items go where the view's centre ray meets the scene, off the surface by their size.
TEST_F(SceneEdit, AddAndDeleteObjectsAndLights) {
    SceneDocument doc = open_small();
    const Camera& view = doc.state.scene.camera;  // at the origin, looking at the sphere at z = 10
    EditState next = doc.state;
    const SceneItem cone = add_item(next, ItemKind::cone, view, *doc.lit);
    EXPECT_EQ(cone, (SceneItem{ItemKind::cone, 0}));
    // The sphere's front is at z = 9; the cone's bounding radius is sqrt(0.5^2 + 1^2) = 1.118...,
    // and the position keeps the panel's 3 decimals.
    EXPECT_EQ(next.scene.cones[0].center, Vec3(0, 0, 7.882));
    ASSERT_EQ(apply_edit(doc, next), "");

    next = doc.state;
    const SceneItem light = add_item(next, ItemKind::light, view, *doc.lit);
    EXPECT_EQ(light, (SceneItem{ItemKind::light, 1}));
    // A light goes back along the ray, a unit before the new cone's surface (at z = 7.882 - 0.25
    // on the axis' height): in front of it, never inside.
    EXPECT_EQ(next.scene.lights[1].position, Vec3(0, 0, 6.632));
    ASSERT_EQ(apply_edit(doc, next), "");
    EXPECT_EQ(doc.state.scene.cones.size(), 1u);
    EXPECT_EQ(doc.state.scene.lights.size(), 2u);
    EXPECT_EQ(doc.lit->lights.size(), 2u);

    next = doc.state;
    EXPECT_EQ(remove_item(next, {ItemKind::light, 0}), "");
    EXPECT_EQ(next.scene.lights[0].brightness, 0.5);         // the added light is left
    EXPECT_NE(remove_item(next, {ItemKind::light, 0}), "");  // the last light stays
    EXPECT_EQ(remove_item(next, {ItemKind::sphere, 0}), "");
    EXPECT_EQ(remove_item(next, {ItemKind::plane, 0}), "");
    EXPECT_NE(remove_item(next, {ItemKind::camera, 0}), "");
    EXPECT_NE(remove_item(next, {ItemKind::sphere, 0}), "");  // gone already
    ASSERT_EQ(apply_edit(doc, next), "");
    EXPECT_EQ(doc.state.scene.object_count(), 1u);
    // The last object goes too: A, C and L alone are a scene (it renders the background), and
    // the editor builds from it.
    next = doc.state;
    EXPECT_EQ(remove_item(next, {ItemKind::cone, 0}), "");
    ASSERT_EQ(apply_edit(doc, next), "");
    EXPECT_EQ(doc.state.scene.object_count(), 0u);
    save_document(doc, doc.path);
    EXPECT_EQ(parse_scene_file(doc.path).scene, doc.state.scene);
    next = doc.state;
    add_item(next, ItemKind::sphere, doc.state.scene.camera, *doc.lit);  // from nothing: 8 units ahead
    EXPECT_EQ(next.scene.spheres.back().center, Vec3(0, 0, 8));
    ASSERT_EQ(apply_edit(doc, next), "");
    ASSERT_TRUE(undo(doc));
    ASSERT_TRUE(undo(doc));
    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.scene.object_count(), 3u);
}

TEST_F(SceneEdit, SaveWritesWhatParsesBackAndCleansTheDocument) {
    SceneDocument doc = open_small();
    EditState next = doc.state;
    next.scene.spheres[0].options.checker = Color8{1, 2, 3};
    next.scene.spheres[0].center = Vec3(0.1, -0.000001, 1234567.125);
    ASSERT_EQ(apply_edit(doc, next), "");
    const std::string other = (dir_ / "other.rt").string();
    save_document(doc, other);  // "Save as"
    EXPECT_FALSE(is_dirty(doc));
    EXPECT_EQ(doc.path, other);
    EXPECT_EQ(parse_scene_file(other).scene, doc.state.scene);
    EXPECT_EQ(slurp(other), write_scene(doc.state.scene));
    EXPECT_EQ(slurp(dir_ / "small.rt"), kSmallScene);  // the old file is untouched
    // An undo after saving makes the document dirty again; redo cleans it.
    ASSERT_TRUE(undo(doc));
    EXPECT_TRUE(is_dirty(doc));
    ASSERT_TRUE(redo(doc));
    EXPECT_FALSE(is_dirty(doc));
    EXPECT_EQ(files(), (std::vector<std::string>{"other.rt", "small.rt"}));  // no temporary left
}

// A hand-written file keeps its comments, blank lines and the spacing of untouched lines.
TEST_F(SceneEdit, SaveKeepsTheFilesLayout) {
    const std::string text =
        "# my scene\n"
        "A   0.2   255,255,255   # dim\n"
        "C 0,0,0 0,0,1 60\n"
        "\n"
        "L 0,8,0 0.6 255,255,255\n"
        "sp  0,0,10   2  200,40,40   # the red one\n"
        "sp  3,0,10   1  40,200,40\n"
        "pl 0,-3,0 0,1,0 90,90,90\n";
    SceneDocument doc = open_document(write("layout.rt", text), RenderSettings{});
    EditState next = doc.state;
    next.scene.spheres[1].color = Color8{1, 2, 3};
    Camera down = doc.state.scene.camera;  // at the ground: 3 units above it
    down.direction = Vec3(0, -1, 0);
    add_item(next, ItemKind::cone, down, *doc.lit);
    ASSERT_EQ(apply_edit(doc, next), "");
    save_document(doc, doc.path);
    // Only the edited line is rewritten (by the writer), and the new cone is appended.
    std::string expected = text;
    const std::string edited = "sp  3,0,10   1  40,200,40\n";
    expected.replace(expected.find(edited), edited.size(), "sp 3,0,10 1 1,2,3\n");
    expected += "co 0,-1.882,0 0,1,0 1 2 200,200,200\n";
    EXPECT_EQ(slurp(doc.path), expected);
    EXPECT_EQ(parse_scene_file(doc.path).scene, doc.state.scene);

    // Deleting drops the element's line and keeps the rest.
    next = doc.state;
    ASSERT_EQ(remove_item(next, {ItemKind::sphere, 0}), "");
    ASSERT_EQ(apply_edit(doc, next), "");
    save_document(doc, doc.path);
    EXPECT_EQ(parse_scene_file(doc.path).scene, doc.state.scene);
    EXPECT_NE(slurp(doc.path).find("# my scene\nA   0.2   255,255,255   # dim\n"), std::string::npos);
    EXPECT_EQ(slurp(doc.path).find("the red one"), std::string::npos);
}

TEST_F(SceneEdit, SaveKeepsTheFilesPermissions) {
    SceneDocument doc = open_small();
    fs::permissions(doc.path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    EditState next = doc.state;
    next.scene.ambient.ratio = 0.7;
    ASSERT_EQ(apply_edit(doc, next), "");
    save_document(doc, doc.path);
    EXPECT_EQ(fs::status(doc.path).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
}

TEST_F(SceneEdit, ReloadKeepsTheCameraWhenTheCameraLineIsUnchanged) {
    SceneDocument doc = open_small();
    // An editor changes the sphere and reformats the camera line (same values).
    std::string text = kSmallScene;
    text.replace(text.find("C 0,0,0 0,0,1 60"), 16, "C   0,0,0   0,0,1.0   60.0");
    text.replace(text.find("sp 0,0,10 2"), 11, "sp 0,1,10 3");
    write("small.rt", text);
    ReloadResult r = reload_document(doc);
    EXPECT_EQ(r.error, "");
    EXPECT_TRUE(r.changed);
    EXPECT_FALSE(r.camera_changed);
    EXPECT_EQ(doc.state.scene.spheres[0].diameter, 3.0);
    EXPECT_EQ(doc.lit->accel.spheres[0].center, Vec3(0, 1, 10));
    EXPECT_FALSE(is_dirty(doc));

    // The same text again (our own save, or a touch) changes nothing.
    r = reload_document(doc);
    EXPECT_FALSE(r.changed);
    EXPECT_EQ(doc.undo.size(), 1u);

    write("small.rt", std::string(kSmallScene).replace(2, 3, "0.3").replace(20, 5, "1,2,3"));
    r = reload_document(doc);
    EXPECT_EQ(r.error, "");
    EXPECT_TRUE(r.camera_changed);
    EXPECT_EQ(doc.state.scene.camera.position, Vec3(1, 2, 3));

    // Unsaved edits are one undo away after a reload.
    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.scene.spheres[0].diameter, 3.0);
    EXPECT_TRUE(is_dirty(doc));
}

TEST_F(SceneEdit, ReloadOfABrokenFileKeepsTheLastGoodScene) {
    SceneDocument doc = open_small();
    const Scene good = doc.state.scene;
    const std::string path = write("small.rt",
                                   "A 0.2 255,255,255\nC 0,0,0 0,0,1 60\nL 0,8,0 0.6 255,255,255\n"
                                   "sp 0,0,10 2 200,40,4x0\n");
    ReloadResult r = reload_document(doc);
    EXPECT_EQ(r.error.rfind(path + ":4:", 0), 0u) << r.error;  // file:line:column: message
    EXPECT_NE(r.error.find("sphere colour"), std::string::npos) << r.error;
    EXPECT_FALSE(r.changed);
    EXPECT_EQ(doc.state.scene, good);
    EXPECT_TRUE(doc.undo.empty());

    // Still broken on the next poll; then fixed.
    EXPECT_NE(reload_document(doc).error, "");
    write("small.rt", std::string(kSmallScene) + "sp 3,0,10 1 0,255,0\n");
    r = reload_document(doc);
    EXPECT_EQ(r.error, "");
    EXPECT_TRUE(r.changed);
    EXPECT_EQ(doc.state.scene.spheres.size(), 2u);

    fs::remove(path);  // a file that went away keeps the scene too
    EXPECT_NE(reload_document(doc).error, "");
    EXPECT_EQ(doc.state.scene.spheres.size(), 2u);
}

TEST_F(SceneEdit, SaveIntoAMissingFolderFails) {
    SceneDocument doc = open_small();
    const std::string bad = (dir_ / "no" / "such" / "x.rt").string();
    try {
        save_document(doc, bad);
        FAIL() << "saved into a missing folder";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
    EXPECT_EQ(doc.path, (dir_ / "small.rt").string());  // the document is unchanged
}

// A full disk, faked with a file size limit in a child process: the write fails part way, the
// old file is byte for byte what it was, and no temporary file is left behind.
TEST_F(SceneEdit, FailedWriteLeavesTheOriginalIntact) {
    const std::string path = write("scene.rt", kSmallScene);
    std::string big(64 * 1024, '#');
    big += "\n";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::signal(SIGXFSZ, SIG_IGN);  // write() then fails with EFBIG instead of killing us
        const rlimit limit{4096, 4096};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        try {
            save_text_atomic(path, big);
        } catch (const std::runtime_error& e) {
            _exit(std::string(e.what()).find("write") != std::string::npos ? 0 : 3);
        }
        _exit(4);  // the save claimed success
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_EQ(slurp(path), kSmallScene);
    EXPECT_EQ(files(), (std::vector<std::string>{"scene.rt"}));
}

// A save killed at an arbitrary moment: the file is always the complete old or new text.
TEST_F(SceneEdit, SaveKilledMidwayLeavesOldOrNewText) {
    const std::string path = write("scene.rt", kSmallScene);
    std::string big = std::string(kSmallScene);
    while (big.size() < (4u << 20)) big += "sp 1,2,3 1 10,20,30\n";
    int saw_old = 0, saw_new = 0;
    for (int round = 0; round < 12; ++round) {
        write("scene.rt", kSmallScene);
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            save_text_atomic(path, big);
            _exit(0);
        }
        std::this_thread::sleep_for(std::chrono::microseconds(500 + 1500 * round));
        ::kill(pid, SIGKILL);
        int status = 0;
        ASSERT_EQ(::waitpid(pid, &status, 0), pid);
        const std::string now = slurp(path);
        ASSERT_TRUE(now == kSmallScene || now == big) << "round " << round << ": " << now.size() << " bytes";
        (now == big ? saw_new : saw_old)++;
        for (const std::string& f : files()) {  // a killed save may leave its hidden temporary
            if (f != "scene.rt") fs::remove(dir_ / f);
        }
    }
    EXPECT_GT(saw_old, 0);  // the kill did land mid-save at least once
    std::cerr << "killed saves: " << saw_old << " left the old text, " << saw_new << " the new\n";
}

// Where the loader finds a bump map path of a scene file: beside the file, else the working directory.
fs::path found_map(const std::string& path, const std::string& scene_file) {
    if (fs::path(path).is_absolute()) return path;
    const fs::path beside = fs::path(scene_file).parent_path() / path;
    return fs::exists(beside) ? beside : fs::absolute(path);
}

// Every valid seed scene goes through the document (open, edit nothing, save into another folder)
// and back: the same scene, its bump maps the same files from the new folder, and it loads from
// any working directory.
TEST_F(SceneEdit, RoundTripOfEverySeedScene) {
    int count = 0, maps = 0;
    for (const fs::path& scene : test::valid_seed_scenes()) {
        SCOPED_TRACE(scene.string());
        SceneDocument doc = open_document(scene.string(), RenderSettings{});
        const std::string out = (dir_ / scene.filename()).string();
        save_document(doc, out);
        Scene saved = parse_scene_file(out).scene, original = parse_scene_file(scene.string()).scene;
        auto same_maps = [&](auto& a, auto& b) {
            ASSERT_EQ(a.size(), b.size());
            for (std::size_t i = 0; i < a.size(); ++i) {
                std::string& p = a[i].options.bump_path;
                std::string& q = b[i].options.bump_path;
                if (p.empty() && q.empty()) continue;
                EXPECT_TRUE(fs::equivalent(found_map(p, out), found_map(q, scene.string()))) << p << " " << q;
                p = q;
                ++maps;
            }
        };
        same_maps(saved.spheres, original.spheres);
        same_maps(saved.planes, original.planes);
        same_maps(saved.cylinders, original.cylinders);
        same_maps(saved.cones, original.cones);
        EXPECT_EQ(saved, original);
        EXPECT_FALSE(reload_document(doc).changed);  // our own save is not a change
        const fs::path cwd = fs::current_path();
        fs::current_path("/");
        EXPECT_NO_THROW(prepare_scene(parse_scene_file(out), out));
        fs::current_path(cwd);
        ++count;
    }
    EXPECT_GE(count, 20);
    EXPECT_GE(maps, 5);  // the seed scenes' bump maps, found from the new folder
}

// rt-preview's recent files: newest first, no duplicates, at most kMaxRecentFiles, kept on disk.
TEST_F(SceneEdit, RecentFilesList) {
    std::vector<std::string> list;
    for (int i = 0; i < 12; ++i) {
        char name[16];
        std::snprintf(name, sizeof name, "s%d.rt", i);  // GCC 12 gives a false -Wrestrict for "s" + to_string
        add_recent_file(list, (dir_ / name).string());
    }
    add_recent_file(list, (dir_ / "s5.rt").string());
    ASSERT_EQ(list.size(), kMaxRecentFiles);
    EXPECT_EQ(list[0], (dir_ / "s5.rt").string());
    EXPECT_EQ(list[1], (dir_ / "s11.rt").string());
    EXPECT_EQ(std::count(list.begin(), list.end(), list[0]), 1);
    add_recent_file(list, "relative.rt");  // stored absolute
    EXPECT_EQ(list[0], (fs::current_path() / "relative.rt").string());

    const std::string file = (dir_ / "recent.txt").string();
    save_recent_files(file, list);
    EXPECT_EQ(load_recent_files(file), list);
    EXPECT_TRUE(load_recent_files((dir_ / "none.txt").string()).empty());
}

// ---- Picking ----------------------------------------------------------------------------------------

PreparedScene lit_of(const std::string& text) {
    return prepare_scene(parse_scene(text, "pick.rt"), "pick.rt");
}

TEST(Pick, PixelsSeeTheObjectsTheirRaysHit) {
    const ParsedScene parsed = parse_scene(kSmallScene, "pick.rt");
    const PreparedScene lit = prepare_scene(parsed, "pick.rt");
    const Camera& cam = parsed.scene.camera;
    EXPECT_EQ(pick(lit, cam, 64, 48, 32, 24), (SceneItem{ItemKind::sphere, 0}));  // straight ahead
    EXPECT_EQ(pick(lit, cam, 64, 48, 32, 47), (SceneItem{ItemKind::plane, 0}));   // down to the floor
    EXPECT_EQ(pick(lit, cam, 64, 48, 32, 0), SceneItem{});                        // up into the sky
    EXPECT_EQ(pick(lit, cam, 64, 48, 64, 0), SceneItem{});                        // outside the image
    EXPECT_EQ(pick(lit, cam, 64, 48, -1, 0), SceneItem{});
}

TEST(Pick, LightsArePickedNearTheirProjectionWhenInFront) {
    const std::string lights =
        "L 0,0,5 0.5 255,255,255\nL 0.7,0.3,30 0.5 255,255,255\nL 5,0,30 0.5 255,255,255\n";
    const PreparedScene lit = lit_of(std::string(kSmallScene) + lights);
    const Camera cam = parse_scene(kSmallScene, "pick.rt").scene.camera;
    const CameraBasis basis = make_camera_basis(cam, 64, 48);
    // Light 1 (0,0,5) projects to the centre, in front of the sphere.
    EXPECT_EQ(pick(lit, cam, 64, 48, 32, 24, 6.0), (SceneItem{ItemKind::light, 1}));
    EXPECT_EQ(pick(lit, cam, 64, 48, 36, 24, 6.0), (SceneItem{ItemKind::light, 1}));
    EXPECT_EQ(pick(lit, cam, 64, 48, 32, 24, 0.0), (SceneItem{ItemKind::sphere, 0}));  // no light radius
    double px = 0, py = 0;
    // Light 2 is hidden behind the sphere: the sphere is picked.
    ASSERT_TRUE(project_point(basis, Vec3(0.7, 0.3, 30), px, py));
    EXPECT_EQ(pick(lit, cam, 64, 48, int(px), int(py), 1.0), (SceneItem{ItemKind::sphere, 0}));
    // Light 3 is beside it, over the sky.
    ASSERT_TRUE(project_point(basis, Vec3(5, 0, 30), px, py));
    EXPECT_EQ(pick(lit, cam, 64, 48, int(px), int(py), 6.0), (SceneItem{ItemKind::light, 3}));
    // Light 0 (0,8,0) is level with the camera, outside the view.
    EXPECT_FALSE(project_point(basis, Vec3(0, 8, 0), px, py));
}

TEST(Pick, ProjectionInvertsThePrimaryRay) {
    const CameraBasis cam =
        make_camera_basis(Camera{Vec3(1, 2, 3), glm::normalize(Vec3(0.3, -0.2, 1)), 70}, 320, 200);
    double px = 0, py = 0;
    for (const auto& [x, y] : {std::pair{0, 0}, {319, 199}, {100, 37}}) {
        const Ray r = primary_ray(cam, x, y);
        ASSERT_TRUE(project_point(cam, r.origin + r.direction * 7.0, px, py));
        EXPECT_NEAR(px, x + 0.5, 1e-9);
        EXPECT_NEAR(py, y + 0.5, 1e-9);
    }
    EXPECT_FALSE(project_point(cam, Vec3(1, 2, 3) - cam.forward, px, py));  // behind the camera
}

// The mask is exactly the pixels pick() gives to the object (the bounds cut nothing off), and
// the sphere's is the disc its silhouette projects to.
TEST(Pick, SelectionMaskIsThePickedPixels) {
    const std::string text = std::string(kSmallScene) + "cy 3,0,12 0,1,0 1 3 0,200,0\n";
    const ParsedScene parsed = parse_scene(text, "pick.rt");
    const PreparedScene lit = prepare_scene(parsed, "pick.rt");
    const Camera& cam = parsed.scene.camera;
    const int w = 320, h = 240;
    for (const SceneItem item :
         {SceneItem{ItemKind::sphere, 0}, SceneItem{ItemKind::plane, 0}, SceneItem{ItemKind::cylinder, 0}}) {
        SCOPED_TRACE(item_label(item));
        const SelectionMask mask = selection_mask(lit, cam, w, h, item);
        ASSERT_EQ(mask.pixels.size(), std::size_t(w * h));
        long differ = 0, set = 0;
        for (int y = 0; y < h; ++y) {
            for (int x = 0; x < w; ++x) {
                const bool in = mask.pixels[std::size_t(y * w + x)] == 255;
                set += in;
                differ += in != (pick(lit, cam, w, h, x, y) == item);
            }
        }
        EXPECT_EQ(differ, 0);
        EXPECT_GT(set, 0);
        if (item.kind == ItemKind::sphere) {
            // Radius 1 at distance 10: tan(asin(0.1)) / tan(30 deg) * w / 2 pixels.
            const double r = std::tan(std::asin(0.1)) / std::tan(M_PI / 6) * w / 2;
            EXPECT_NEAR(double(set), M_PI * r * r, 0.03 * M_PI * r * r);
        }
    }
    EXPECT_TRUE(selection_mask(lit, cam, w, h, {ItemKind::light, 0}).empty());
    EXPECT_TRUE(selection_mask(lit, cam, w, h, {ItemKind::sphere, 5}).empty());
}

}  // namespace
}  // namespace rt
