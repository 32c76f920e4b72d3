// The document's history and its file (document/document.h): undo steps hold the changed
// elements only, a drag of one field is one small step, the history's cap drops the oldest steps,
// undo brings back what it deletes and follows the selection, a change on disk merges with unsaved
// edits (one undo step; conflicts keep ours until the user says otherwise), Save as rewrites bump
// map paths for the new folder, and a file that did not load is watched until it does.
#include <gtest/gtest.h>

#include <fstream>

#include "document/document.h"
#include "document/scene_file.h"
#include "document/structural_edits.h"
#include "scene/parser.h"
#include "test_support.h"

namespace rt {
namespace {

namespace fs = std::filesystem;
using test::slurp;

const char* const kHead =
    "# a comment that stays\n"
    "A 0.2 255,255,255\n"
    "C 0,2,-20 0,0,1 60\n"
    "L -5,10,-5 0.7 255,255,255\n";

std::string field(int n) {
    std::string text = kHead;
    for (int i = 0; i < n; ++i)
        text += "sp " + std::to_string(i % 100) + ",0," + std::to_string(i / 100) + " 0.5 200,40,40\n";
    return text;
}

class History : public test::TempDirTest {
protected:
    std::string write(const std::string& name, const std::string& text) {
        const fs::path p = dir_ / name;
        fs::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
    // An edit of sphere i's centre x, as the Scene panel's field makes it.
    static std::string move_sphere(SceneDocument& doc, std::size_t i, double x, const std::string& key = {}) {
        const SmallEdit edit{{ItemKind::sphere, i},
                             [i, x](EditState& s) { s.scene.spheres[i].center.x = x; }};
        return apply_small_edit(doc, edit, key);
    }
    static std::size_t elements_in(const EditStep& s) {
        std::size_t n = 0;
        for (const Hunk& h : s.change.hunks) n += h.before_size() + h.after_size();
        return n;
    }
};

TEST_F(History, StepsHoldTheChangedElementsOnly) {
    SceneDocument doc = open_document(write("field.rt", field(20000)), RenderSettings{});
    doc.pause_readers = [] {};  // no renderer: the prepared scene changes in place
    const Scene original = doc.state.scene;
    const PreparedScene* lit = doc.lit.get();
    for (int k = 1; k <= 100; ++k) ASSERT_EQ(move_sphere(doc, 5, 0.25 * k), "");
    ASSERT_EQ(doc.undo.size(), 100u);
    for (const EditStep& s : doc.undo) {
        ASSERT_EQ(s.change.hunks.size(), 1u);
        EXPECT_EQ(elements_in(s), 2u);  // the sphere before and after
    }
    // A step is a few hundred bytes, not the 20,000 spheres' 2 MB.
    EXPECT_LT(doc.history_bytes, 100u * 1024u) << doc.history_bytes;
    EXPECT_EQ(doc.lit.get(), lit);  // every edit in place
    // A drag of the field over 50 frames is one step of one element.
    for (int k = 1; k <= 50; ++k) ASSERT_EQ(move_sphere(doc, 7, 0.1 * k, "sphere.7.centre"), "");
    end_edit(doc);
    ASSERT_EQ(doc.undo.size(), 101u);
    EXPECT_EQ(elements_in(doc.undo.back()), 2u);
    EXPECT_EQ(doc.state.scene.spheres[7].center.x, 5.0);
    const Scene edited = doc.state.scene;
    while (undo(doc)) {
    }
    EXPECT_EQ(doc.state.scene, original);
    EXPECT_FALSE(is_dirty(doc));
    EXPECT_EQ(doc.lit->accel.spheres[5].center.x, original.spheres[5].center.x);
    while (redo(doc)) {
    }
    EXPECT_EQ(doc.state.scene, edited);
    EXPECT_EQ(doc.lit->accel.spheres[7].center.x, 5.0);
}

// What an in-image drag of a multi-selection will make: each frame a change of several elements
// with one key; the drag is one step of those elements, however many frames.
TEST_F(History, ADragOfSeveralElementsIsOneStep) {
    SceneDocument doc = open_document(write("s.rt", field(6)), RenderSettings{});
    doc.pause_readers = [] {};
    const Scene before = doc.state.scene;
    for (int frame = 1; frame <= 20; ++frame) {
        SceneChange c;
        for (const std::size_t i : {1u, 4u}) {
            Sphere moved = doc.state.scene.spheres[i];
            moved.center.y = 0.1 * frame;
            c.hunks.push_back(make_hunk<Sphere>(i, {doc.state.scene.spheres[i]}, {moved}));
        }
        Light lit = doc.state.scene.lights[0];
        lit.brightness = 0.5;
        c.hunks.push_back(make_hunk<Light>(0, {doc.state.scene.lights[0]}, {lit}));
        ASSERT_EQ(apply_change(doc, std::move(c), "drag"), "");
    }
    end_edit(doc);
    ASSERT_EQ(doc.undo.size(), 1u);
    EXPECT_EQ(doc.undo.back().change.hunks.size(), 3u);
    EXPECT_EQ(elements_in(doc.undo.back()), 6u);
    EXPECT_EQ(doc.state.scene.spheres[4].center.y, 2.0);
    EXPECT_EQ(doc.lit->accel.spheres[4].center.y, 2.0);
    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.scene, before);
    EXPECT_FALSE(is_dirty(doc));
}

TEST_F(History, UndoOfADeleteReselectsAndTheSelectionFollows) {
    SceneDocument doc = open_document(write("s.rt", field(5)), RenderSettings{});
    SceneChange remove;
    ASSERT_EQ(removing(doc.state.scene, {ItemKind::sphere, 1}, remove), "");
    ASSERT_EQ(apply_change(doc, remove), "");
    EXPECT_EQ(doc.state.scene.spheres.size(), 4u);
    SceneItem selected;  // the panel cleared it on delete
    ASSERT_TRUE(undo(doc, &selected));
    EXPECT_EQ(selected, (SceneItem{ItemKind::sphere, 1}));
    selected = {ItemKind::sphere, 3};
    ASSERT_TRUE(redo(doc, &selected));  // sphere 3 is sphere 2 once sphere 1 is gone again
    EXPECT_EQ(selected, (SceneItem{ItemKind::sphere, 2}));
    selected = {ItemKind::sphere, 0};
    SceneItem added;
    ASSERT_EQ(
        apply_change(doc, adding(doc.state.scene, ItemKind::sphere, doc.state.scene.camera, *doc.lit, added)),
        "");
    ASSERT_TRUE(undo(doc, &selected));
    EXPECT_EQ(selected, (SceneItem{ItemKind::sphere, 0}));  // an undone add leaves others alone
    ASSERT_TRUE(redo(doc, &selected));
    EXPECT_EQ(selected, added);  // a redone add selects it
}

TEST_F(History, TheCapDropsTheOldestSteps) {
    SceneDocument doc = open_document(write("s.rt", field(300)), RenderSettings{});
    doc.history_cap = 16 * 1024;
    std::vector<Scene> states{doc.state.scene};
    for (int k = 0; k < 200; ++k) {
        ASSERT_EQ(move_sphere(doc, std::size_t(k), -1.0 - k), "");
        states.push_back(doc.state.scene);
    }
    EXPECT_GT(doc.dropped_steps, 0u);
    EXPECT_LE(doc.history_bytes, doc.history_cap);
    EXPECT_EQ(doc.undo.size() + doc.dropped_steps, 200u);
    // What is left undoes back to the state after the dropped steps.
    while (undo(doc)) {
    }
    EXPECT_EQ(doc.state.scene, states[doc.dropped_steps]);
    EXPECT_TRUE(is_dirty(doc));
    while (redo(doc)) {
    }
    EXPECT_EQ(doc.state.scene, states.back());
}

// An outside change to another element merges with an unsaved edit: both are in the document and
// in what a save writes (in the file's own layout); the merge is one undo step.
TEST_F(History, AnOutsideChangeMergesWithUnsavedEdits) {
    const std::string path = write("s.rt", field(4));
    SceneDocument doc = open_document(path, RenderSettings{});
    ASSERT_EQ(move_sphere(doc, 0, 9.0), "");
    ASSERT_TRUE(is_dirty(doc));
    std::string theirs = field(4);
    theirs.replace(theirs.find("sp 2,0,0 0.5"), 12, "sp 2,0,0 1.5");
    theirs += "sp 7,7,7 1 1,2,3   # added in an editor\n";
    const ReloadResult r = reload_document_text(doc, theirs);
    EXPECT_EQ(r.error, "");
    EXPECT_TRUE(r.merged);
    EXPECT_EQ(r.conflicts, 0u);
    EXPECT_TRUE(r.changed);
    EXPECT_TRUE(is_dirty(doc));
    EXPECT_EQ(doc.state.scene.spheres[0].center.x, 9.0);
    EXPECT_EQ(doc.state.scene.spheres[2].diameter, 1.5);
    ASSERT_EQ(doc.state.scene.spheres.size(), 5u);
    EXPECT_EQ(doc.lit->accel.spheres.size(), 5u);
    save_document(doc, path);
    std::string expected = theirs;
    expected.replace(expected.find("sp 0,0,0 0.5 200,40,40"), 22, "sp 9,0,0 0.5 200,40,40");
    EXPECT_EQ(slurp(path), expected);  // the editor's comment and layout stay
    ASSERT_TRUE(undo(doc));            // the merge, in one step
    EXPECT_EQ(doc.state.scene.spheres.size(), 4u);
    EXPECT_EQ(doc.state.scene.spheres[0].center.x, 9.0);
    EXPECT_EQ(doc.state.scene.spheres[2].diameter, 0.5);
}

// The same element changed on both sides: ours stays, the conflict says so until the user takes
// theirs (an undo step of its own, which brings the conflict back when undone) or keeps ours.
TEST_F(History, AConflictKeepsOursUntilTheUserSays) {
    const std::string path = write("s.rt", field(4));
    SceneDocument doc = open_document(path, RenderSettings{});
    ASSERT_EQ(move_sphere(doc, 1, 9.0), "");
    ASSERT_EQ(move_sphere(doc, 3, 8.0), "");
    std::string theirs = field(4);
    theirs.replace(theirs.find("sp 1,0,0 0.5"), 12, "sp 1,5,0 0.5");
    const std::size_t at = theirs.find("sp 3,0,0");
    theirs.erase(at, theirs.find('\n', at) + 1 - at);                 // sphere 3 deleted in the file
    theirs.replace(theirs.find("sp 2,0,0 0.5"), 12, "sp 2,0,0 1.5");  // and sphere 2 changed
    const ReloadResult r = reload_document_text(doc, theirs);
    EXPECT_TRUE(r.merged);
    ASSERT_EQ(r.conflicts, 2u);
    ASSERT_EQ(doc.conflicts.size(), 2u);
    EXPECT_EQ(describe(doc.conflicts[0]), "sphere 1: changed here and in the file");
    EXPECT_EQ(describe(doc.conflicts[1]), "sphere 3: changed here, deleted in the file");
    EXPECT_EQ(doc.state.scene.spheres[1].center, Vec3(9, 0, 0));  // ours, both
    EXPECT_EQ(doc.state.scene.spheres[3].center, Vec3(8, 0, 0));
    EXPECT_EQ(doc.state.scene.spheres[2].diameter, 1.5);  // theirs, no conflict
    EXPECT_TRUE(is_dirty(doc));

    ASSERT_EQ(resolve_conflict(doc, 0, true), "");  // use theirs for sphere 1
    EXPECT_EQ(doc.state.scene.spheres[1].center, Vec3(1, 5, 0));
    ASSERT_EQ(doc.conflicts.size(), 1u);
    ASSERT_TRUE(undo(doc));  // takes back that choice: the conflict is back
    EXPECT_EQ(doc.state.scene.spheres[1].center, Vec3(9, 0, 0));
    ASSERT_EQ(doc.conflicts.size(), 2u);
    ASSERT_TRUE(redo(doc));
    EXPECT_EQ(doc.conflicts.size(), 1u);
    ASSERT_EQ(resolve_conflict(doc, 0, false), "");  // keep mine for sphere 3: nothing changes
    EXPECT_TRUE(doc.conflicts.empty());
    EXPECT_EQ(doc.state.scene.spheres.size(), 4u);
    // Undoing the merge leaves no conflict behind; redoing it brings back the one open then.
    ASSERT_TRUE(undo(doc));  // the resolution: sphere 1's conflict is open again
    ASSERT_TRUE(undo(doc));  // the merge
    EXPECT_TRUE(doc.conflicts.empty());
    EXPECT_EQ(doc.state.scene.spheres[2].diameter, 0.5);
    ASSERT_TRUE(redo(doc));
    ASSERT_EQ(doc.conflicts.size(), 1u);
    EXPECT_EQ(describe(doc.conflicts[0]), "sphere 1: changed here and in the file");
}

// Without unsaved edits the file's scene is taken as it is, and the document stays clean.
TEST_F(History, AReloadWithoutEditsTakesTheFile) {
    const std::string path = write("s.rt", field(3));
    SceneDocument doc = open_document(path, RenderSettings{});
    const ReloadResult r = reload_document_text(doc, field(5));
    EXPECT_TRUE(r.changed);
    EXPECT_FALSE(r.merged);
    EXPECT_FALSE(is_dirty(doc));
    EXPECT_EQ(doc.state.scene, parse_scene(field(5), path).scene);
    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.scene.spheres.size(), 3u);
    EXPECT_TRUE(is_dirty(doc));
}

// Save as into another folder: a relative bump map path is rewritten for the new file (in the
// history too), so the saved scene loads from any working directory; an absolute one stays.
TEST_F(History, SaveAsRewritesRelativeBumpMapPaths) {
    const fs::path map = test::source_dir() / "scenes" / "textures" / "bump_stone_noise.xpm";
    write("a/maps/stone.xpm", slurp(map));
    const std::string scene =
        write("a/scene.rt", std::string(kHead) + "sp 0,0,5 2 200,200,200 bump:maps/stone.xpm\n" +
                                "sp 3,0,5 2 200,200,200 bump:" + map.string() + "\n");
    SceneDocument doc = open_document(scene, RenderSettings{});
    ASSERT_EQ(move_sphere(doc, 0, 1.0), "");
    const std::string copy = (dir_ / "b" / "deeper" / "copy.rt").string();
    fs::create_directories(dir_ / "b" / "deeper");
    save_document(doc, copy);
    const Scene saved = parse_scene_file(copy).scene;
    EXPECT_EQ(saved.spheres[0].options.bump_path, "../../a/maps/stone.xpm");
    EXPECT_EQ(saved.spheres[1].options.bump_path, map.string());
    const fs::path cwd = fs::current_path();
    fs::current_path("/");
    EXPECT_NO_THROW(prepare_scene(parse_scene_file(copy), copy));
    fs::current_path(cwd);
    // The history's elements have the new path: undo prepares from the new folder.
    ASSERT_TRUE(undo(doc));
    EXPECT_EQ(doc.state.scene.spheres[0].options.bump_path, "../../a/maps/stone.xpm");
    EXPECT_EQ(doc.state.scene.spheres[0].center.x, 0.0);
    // Saved again into the same folder, nothing changes.
    save_document(doc, copy);
    EXPECT_EQ(parse_scene_file(copy).scene.spheres[0].options.bump_path, "../../a/maps/stone.xpm");
}

TEST_F(History, OpenSaysWhatIsWrongWithTheFile) {
    auto error_of = [](const std::string& path) {
        try {
            open_document(path, RenderSettings{});
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string("opened");
    };
    const std::string missing = (dir_ / "missing.rt").string();
    EXPECT_EQ(error_of(missing), missing + ": does not exist");
    fs::create_directories(dir_ / "adir.rt");
    EXPECT_EQ(error_of((dir_ / "adir.rt").string()),
              (dir_ / "adir.rt").string() + ": is a directory, not a scene file");
    const std::string empty = write("empty.rt", "");
    EXPECT_EQ(error_of(empty), empty + ": " + kEmptySceneFile);
    const std::string blank = write("blank.rt", "\n  \n");
    EXPECT_EQ(error_of(blank), blank + ": " + kEmptySceneFile);
}

// A file that did not load: the document is a placeholder, saved over nothing, until the file
// loads; then it is the file's (merged with edits made meanwhile).
TEST_F(History, AFileThatDidNotLoadLoadsOnceItIsThere) {
    const std::string path = (dir_ / "later.rt").string();
    SceneDocument doc = unloaded_document(path, RenderSettings{});
    EXPECT_FALSE(doc.loaded);
    EXPECT_EQ(doc.state.scene.object_count(), 0u);
    EXPECT_THROW(save_document(doc, path), std::runtime_error);
    EXPECT_FALSE(fs::exists(path));
    EXPECT_NE(reload_document(doc).error, "");
    write("later.rt", field(3));
    const ReloadResult r = reload_document(doc);
    EXPECT_EQ(r.error, "");
    EXPECT_TRUE(r.changed);
    EXPECT_TRUE(doc.loaded);
    EXPECT_FALSE(is_dirty(doc));
    EXPECT_TRUE(doc.undo.empty());
    EXPECT_EQ(doc.state.scene, parse_scene(field(3), path).scene);

    // Edits made before the file came keep their place.
    SceneDocument early = unloaded_document((dir_ / "early.rt").string(), RenderSettings{});
    SceneItem added;
    ASSERT_EQ(apply_change(early, adding(early.state.scene, ItemKind::cone, early.state.scene.camera,
                                         *early.lit, added)),
              "");
    write("early.rt", field(2));
    EXPECT_TRUE(reload_document(early).merged);
    EXPECT_EQ(early.state.scene.spheres.size(), 2u);
    EXPECT_EQ(early.state.scene.cones.size(), 1u);
    EXPECT_EQ(early.state.scene.camera, parse_scene(field(2), "x").scene.camera);
    EXPECT_TRUE(is_dirty(early));
}

}  // namespace
}  // namespace rt
