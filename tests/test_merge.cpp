// The change model and the three-way merge without a document (document/scene_change.h,
// document/merge.h, scene/alignment.h): changes found between scenes make one from the other
// and take it back; the merge keeps changes to different elements from both sides and turns the
// same element changed on both sides, or changed on one and deleted on the other, into a
// conflict that keeps ours.
#include <gtest/gtest.h>

#include <random>

#include "document/merge.h"
#include "document/scene_change.h"
#include "scene/alignment.h"
#include "scene/parser.h"
#include "scene/writer.h"

namespace rt {
namespace {

const std::string kHead = "A 0.2 255,255,255\nC 0,0,-10 0,0,1 70\nL 0,10,0 0.5 255,255,255\n";

Scene scene_of(const std::string& body, const std::string& head = kHead) {
    return parse_scene(head + body, "m.rt").scene;
}

// "sp X,0,0 1 R,0,0" for a few named spheres: the x coordinate tells them apart, the red what
// was done to them.
std::string sp(int x, int red = 10) {
    return "sp " + std::to_string(x) + ",0,0 1 " + std::to_string(red) + ",0,0\n";
}

Scene merged(const Scene& ours, const MergeResult& m) {
    Scene s = ours;
    apply_change(s, m.change, Direction::forward);
    return s;
}

// What "use theirs" does: the conflict's hunk with the document's element before it.
Scene take_theirs(Scene s, const Conflict& c) {
    Hunk h = c.theirs;
    std::visit(
        [&](auto& r) {
            using T = typename std::decay_t<decltype(r.after)>::value_type;
            if constexpr (std::is_same_v<T, Ambient>) {
                r.before = {s.ambient};
            } else if constexpr (std::is_same_v<T, Camera>) {
                r.before = {s.camera};
            } else if (c.kind != Conflict::Kind::deleted_here) {
                r.before = {elements<T>(s)[h.index]};
            }
        },
        h.run);
    apply_change(s, {{h}}, Direction::forward);
    return s;
}

TEST(Merge, ChangesToDifferentElementsAreAllKept) {
    const Scene base = scene_of(sp(1) + sp(2) + sp(3));
    const Scene ours = scene_of(sp(1, 100) + sp(2) + sp(3));
    const Scene theirs = scene_of(sp(1) + sp(2) + sp(3, 200));
    const MergeResult m = merge_scenes(base, ours, theirs);
    EXPECT_TRUE(m.conflicts.empty());
    EXPECT_EQ(merged(ours, m), scene_of(sp(1, 100) + sp(2) + sp(3, 200)));
    // Neighbours: ours changes 2, theirs 3.
    const MergeResult n = merge_scenes(base, scene_of(sp(1) + sp(2, 50) + sp(3)), theirs);
    EXPECT_TRUE(n.conflicts.empty());
    EXPECT_EQ(merged(scene_of(sp(1) + sp(2, 50) + sp(3)), n), scene_of(sp(1) + sp(2, 50) + sp(3, 200)));
}

TEST(Merge, TheSameChangeOnBothSidesIsNoConflict) {
    const Scene base = scene_of(sp(1) + sp(2));
    const Scene both = scene_of(sp(1) + sp(2, 77));
    const MergeResult m = merge_scenes(base, both, both);
    EXPECT_TRUE(m.conflicts.empty());
    EXPECT_TRUE(m.change.empty());
}

TEST(Merge, TheSameElementChangedOnBothSidesKeepsOursAsAConflict) {
    const Scene base = scene_of(sp(1) + sp(2) + sp(3));
    const Scene ours = scene_of(sp(1) + sp(2, 100) + sp(3));
    const Scene theirs = scene_of(sp(1, 5) + sp(2, 200) + sp(3));
    const MergeResult m = merge_scenes(base, ours, theirs);
    ASSERT_EQ(m.conflicts.size(), 1u);
    const Conflict& c = m.conflicts[0];
    EXPECT_EQ(c.kind, Conflict::Kind::changed_on_both_sides);
    EXPECT_EQ(c.item, (SceneItem{ItemKind::sphere, 1}));
    EXPECT_EQ(describe(c), "sphere 1: changed here and in the file");
    const Scene mine = merged(ours, m);
    EXPECT_EQ(mine, scene_of(sp(1, 5) + sp(2, 100) + sp(3)));  // theirs' other change is in
    EXPECT_EQ(take_theirs(mine, c), theirs);
}

TEST(Merge, AChangeAgainstADeleteIsAConflict) {
    const Scene base = scene_of(sp(1) + sp(2) + sp(3) + sp(4));
    {  // ours changed sphere 1, theirs deleted it (and changed sphere 3)
        const Scene ours = scene_of(sp(1) + sp(2, 100) + sp(3) + sp(4));
        const Scene theirs = scene_of(sp(1) + sp(3) + sp(4, 9));
        const MergeResult m = merge_scenes(base, ours, theirs);
        ASSERT_EQ(m.conflicts.size(), 1u);
        EXPECT_EQ(m.conflicts[0].kind, Conflict::Kind::deleted_in_file);
        EXPECT_EQ(describe(m.conflicts[0]), "sphere 1: changed here, deleted in the file");
        const Scene mine = merged(ours, m);
        EXPECT_EQ(mine, scene_of(sp(1) + sp(2, 100) + sp(3) + sp(4, 9)));
        EXPECT_EQ(take_theirs(mine, m.conflicts[0]), theirs);
    }
    {  // ours deleted sphere 1, theirs changed it
        const Scene ours = scene_of(sp(1) + sp(3) + sp(4));
        const Scene theirs = scene_of(sp(1, 7) + sp(2, 200) + sp(3) + sp(4));
        const MergeResult m = merge_scenes(base, ours, theirs);
        ASSERT_EQ(m.conflicts.size(), 1u);
        const Conflict& c = m.conflicts[0];
        EXPECT_EQ(c.kind, Conflict::Kind::deleted_here);
        EXPECT_EQ(c.item, (SceneItem{ItemKind::sphere, 1}));  // where it would go back
        EXPECT_EQ(describe(c), "sphere 1: deleted here, changed in the file");
        const Scene mine = merged(ours, m);
        EXPECT_EQ(mine, scene_of(sp(1, 7) + sp(3) + sp(4)));
        EXPECT_EQ(take_theirs(mine, c), theirs);
    }
    {  // a delete against no change is no conflict; both deleting is one delete
        const Scene ours = scene_of(sp(1) + sp(3) + sp(4));
        const Scene theirs = scene_of(sp(1) + sp(3));
        const MergeResult m = merge_scenes(base, ours, theirs);
        EXPECT_TRUE(m.conflicts.empty());
        EXPECT_EQ(merged(ours, m), scene_of(sp(1) + sp(3)));
    }
}

TEST(Merge, AdditionsOnBothSidesAreKept) {
    const Scene base = scene_of(sp(1) + sp(2) + "pl 0,-1,0 0,1,0 1,1,1\n");
    const Scene ours = scene_of(sp(1) + sp(2) + sp(10) + "pl 0,-1,0 0,1,0 1,1,1\n");
    // Theirs adds one in the middle and one at the end, and a cylinder.
    const Scene theirs =
        scene_of(sp(1) + sp(5) + sp(2) + sp(20) + "pl 0,-1,0 0,1,0 1,1,1\n" + "cy 0,0,0 0,1,0 1 1 1,2,3\n");
    const MergeResult m = merge_scenes(base, ours, theirs);
    EXPECT_TRUE(m.conflicts.empty());
    // Where both add after the same element, the file's come first (its lines keep their places).
    EXPECT_EQ(merged(ours, m), scene_of(sp(1) + sp(5) + sp(2) + sp(20) + sp(10) + "pl 0,-1,0 0,1,0 1,1,1\n" +
                                        "cy 0,0,0 0,1,0 1 1 1,2,3\n"));
    // The same new light on both sides is kept twice: each side added one.
    const Scene l_base = scene_of("");
    const Scene l_both = scene_of("L 1,1,1 0.5 1,1,1\n");
    EXPECT_EQ(merged(l_both, merge_scenes(l_base, l_both, l_both)).lights.size(), 3u);
}

TEST(Merge, ElementOrderChanges) {
    const Scene base = scene_of(sp(1) + sp(2) + sp(3) + sp(4));
    // Theirs moves sphere 3 to the front; ours changes it and sphere 1.
    const Scene ours = scene_of(sp(1, 50) + sp(2) + sp(3, 60) + sp(4));
    const Scene theirs = scene_of(sp(3) + sp(1) + sp(2) + sp(4));
    const MergeResult m = merge_scenes(base, ours, theirs);
    EXPECT_TRUE(m.conflicts.empty());
    EXPECT_EQ(merged(ours, m), scene_of(sp(3, 60) + sp(1, 50) + sp(2) + sp(4)));
    // Two spheres swapped in the file, nothing here: the file's order.
    const Scene swapped = scene_of(sp(1) + sp(4) + sp(3) + sp(2));
    EXPECT_EQ(merged(base, merge_scenes(base, base, swapped)), swapped);
    // Swapped in the file, the moved one deleted here: deleted.
    const Scene without_2 = scene_of(sp(1) + sp(3) + sp(4));
    const MergeResult d = merge_scenes(base, without_2, swapped);
    EXPECT_TRUE(d.conflicts.empty());
    EXPECT_EQ(merged(without_2, d), scene_of(sp(1) + sp(4) + sp(3)));
    // Lines of other kinds between them do not matter: a scene has one list per kind.
}

TEST(Merge, AmbientCameraAndLights) {
    const Scene base = scene_of(sp(1));
    Scene ours = base, theirs = base;
    ours.ambient.ratio = 0.5;
    theirs.camera.fov_degrees = 50;
    theirs.lights.push_back({Vec3(1, 2, 3), 0.4, {1, 2, 3}});
    ours.lights[0].brightness = 0.9;
    MergeResult m = merge_scenes(base, ours, theirs);
    EXPECT_TRUE(m.conflicts.empty());
    Scene expected = theirs;
    expected.ambient.ratio = 0.5;
    expected.lights[0].brightness = 0.9;
    EXPECT_EQ(merged(ours, m), expected);
    // Both changed the camera: a conflict.
    ours.camera.fov_degrees = 90;
    m = merge_scenes(base, ours, theirs);
    ASSERT_EQ(m.conflicts.size(), 1u);
    EXPECT_EQ(describe(m.conflicts[0]), "camera: changed here and in the file");
    EXPECT_EQ(merged(ours, m).camera.fov_degrees, 90);
    EXPECT_EQ(take_theirs(merged(ours, m), m.conflicts[0]).camera.fov_degrees, 50);
}

TEST(Merge, AFieldOfAHundredThousand) {
    std::string body;
    for (int i = 0; i < 100000; ++i) body += sp(i);
    const Scene base = scene_of(body);
    Scene ours = base, theirs = base;
    ours.spheres[5].diameter = 3;
    theirs.spheres[99000].diameter = 4;
    theirs.spheres.erase(theirs.spheres.begin() + 50000);
    const MergeResult m = merge_scenes(base, ours, theirs);
    EXPECT_TRUE(m.conflicts.empty());
    EXPECT_LE(m.change.hunks.size(), 2u);  // what theirs changed, nothing else
    Scene expected = theirs;
    expected.spheres[5].diameter = 3;
    EXPECT_EQ(merged(ours, m), expected);
}

// Random lists: the runs hold equal elements in increasing order, and a diff makes one scene of
// the other and takes itself back.
TEST(Merge, DiffsOfRandomEditsMakeAndTakeBack) {
    std::mt19937 rng(7);
    for (int round = 0; round < 200; ++round) {
        std::vector<int> a, b;
        const int n = int(rng() % 40);
        for (int i = 0; i < n; ++i) a.push_back(int(rng() % 12));
        b = a;
        for (int e = int(rng() % 8); e > 0; --e) {
            const int op = int(rng() % 3);
            const std::size_t at = b.empty() ? 0 : rng() % b.size();
            if (op == 0 || b.empty()) b.insert(b.begin() + std::ptrdiff_t(at), int(rng() % 12));
            if (op == 1 && !b.empty()) b.erase(b.begin() + std::ptrdiff_t(at));
            if (op == 2 && !b.empty()) b[at] = int(rng() % 12);
        }
        std::size_t last_a = 0, last_b = 0, common = 0;
        for (const EqualRun& r : equal_runs(a, b)) {
            ASSERT_GE(r.a_begin, last_a);
            ASSERT_GE(r.b_begin, last_b);
            ASSERT_GT(r.length, 0u);
            for (std::size_t k = 0; k < r.length; ++k) ASSERT_EQ(a[r.a_begin + k], b[r.b_begin + k]);
            last_a = r.a_begin + r.length;
            last_b = r.b_begin + r.length;
            common += r.length;
        }
        ASSERT_GE(common + 8, std::min(a.size(), b.size()));  // at most 8 edits apart

        Scene from = scene_of(""), to = from;
        for (int x : a) from.spheres.push_back({Vec3(x, 0, 0), 1.0, {}, {}});
        for (int x : b) to.spheres.push_back({Vec3(x, 0, 0), 1.0, {}, {}});
        to.lights.push_back({Vec3(round, 0, 0), 0.5, {}});
        const SceneChange c = diff_scenes(from, to);
        Scene s = from;
        apply_change(s, c, Direction::forward);
        ASSERT_EQ(s, to) << round;
        apply_change(s, c, Direction::backward);
        ASSERT_EQ(s, from) << round;
    }
}

// Many hunks of one kind (a regenerated file) apply in one pass, forward and back.
TEST(Merge, ManyHunksApplyInOnePass) {
    Scene from = scene_of(""), to = from;
    for (int i = 0; i < 3000; ++i) {
        from.spheres.push_back({Vec3(i, 0, 0), 1.0, {}, {}});
        if (i % 10 == 3) continue;                                               // every tenth deleted
        to.spheres.push_back({Vec3(i, 0, 0), i % 10 == 5 ? 2.0 : 1.0, {}, {}});  // another changed
        if (i % 100 == 0) to.spheres.push_back({Vec3(-i, 0, 0), 1.0, {}, {}});   // one in a hundred added
    }
    const SceneChange c = diff_scenes(from, to);
    EXPECT_GT(c.hunks.size(), 16u);
    Scene s = from;
    apply_change(s, c, Direction::forward);
    EXPECT_EQ(s, to);
    apply_change(s, c, Direction::backward);
    EXPECT_EQ(s, from);
}

TEST(Merge, ItemsFollowTheirElementsThroughAChange) {
    const Scene from = scene_of(sp(1) + sp(2) + sp(3) + sp(4));
    const Scene to = scene_of(sp(9) + sp(1) + sp(3) + sp(4, 50));  // one added first, sphere 1 deleted
    const SceneChange c = diff_scenes(from, to);
    auto at = [&](std::size_t i, Direction d = Direction::forward) {
        return remap_item({ItemKind::sphere, i}, c, d);
    };
    EXPECT_EQ(at(0), (SceneItem{ItemKind::sphere, 1}));
    EXPECT_FALSE(at(1));
    EXPECT_EQ(at(2), (SceneItem{ItemKind::sphere, 2}));
    EXPECT_EQ(at(3), (SceneItem{ItemKind::sphere, 3}));  // changed in place
    EXPECT_EQ(at(2, Direction::backward), (SceneItem{ItemKind::sphere, 2}));
    EXPECT_FALSE(at(0, Direction::backward));  // the added one is not in `from`
    EXPECT_EQ(remap_item({ItemKind::camera, 0}, c, Direction::forward), (SceneItem{ItemKind::camera, 0}));
    // Taken back, the deleted sphere comes back at 1.
    EXPECT_EQ(inserted_items(c, Direction::backward), (std::vector<SceneItem>{{ItemKind::sphere, 1}}));
}

}  // namespace
}  // namespace rt
