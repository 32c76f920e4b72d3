// Several items selected at once (app/document/selection.h): Shift+click's toggling, a delete of
// all, and the hunk of one element edited alone.
#include <gtest/gtest.h>

#include "document/document.h"
#include "document/selection.h"

namespace rt {
namespace {

const SceneItem kSphere0{ItemKind::sphere, 0}, kSphere1{ItemKind::sphere, 1}, kLight0{ItemKind::light, 0},
    kLight1{ItemKind::light, 1};

TEST(Selection, ShiftClickAddsAndRemoves) {
    SceneItem primary = kSphere0;
    std::vector<SceneItem> others;
    toggle_selection(primary, others, kLight1);
    EXPECT_EQ(primary, kLight1);
    EXPECT_EQ(others, std::vector<SceneItem>{kSphere0});
    toggle_selection(primary, others, kSphere1);
    EXPECT_EQ(selected_items(primary, others), (std::vector<SceneItem>{kSphere1, kSphere0, kLight1}));
    toggle_selection(primary, others, kSphere0);  // one of the others leaves
    EXPECT_EQ(selected_items(primary, others), (std::vector<SceneItem>{kSphere1, kLight1}));
    toggle_selection(primary, others, kSphere1);  // the panel's item leaves: the last other takes its place
    EXPECT_EQ(primary, kLight1);
    EXPECT_TRUE(others.empty());
    toggle_selection(primary, others, {ItemKind::camera, 0});  // the camera is selected alone
    EXPECT_EQ(selected_items(primary, others), (std::vector<SceneItem>{SceneItem{ItemKind::camera, 0}}));
    toggle_selection(primary, others, kSphere0);
    EXPECT_EQ(selected_items(primary, others), std::vector<SceneItem>{kSphere0});
    SceneItem none;
    toggle_selection(none, others, kSphere1);  // from nothing: just it
    EXPECT_EQ(selected_items(none, others), std::vector<SceneItem>{kSphere1});
}

Scene three_spheres_two_lights() {
    Scene s;
    for (int i = 0; i < 2; ++i) s.lights.push_back({Vec3(i, 5, 0), 0.5, {255, 255, 255}});
    for (int i = 0; i < 3; ++i) {
        s.spheres.push_back({});
        s.spheres.back().center = Vec3(i, 0, 0);
    }
    return s;
}

TEST(Selection, DeletingAllRemovesEveryItemWhateverTheOrder) {
    const Scene s = three_spheres_two_lights();
    SceneChange change;
    ASSERT_EQ(removing_all(s, {kSphere0, {ItemKind::sphere, 2}, kLight1}, change), "");
    Scene after = s;
    apply_change(after, change, Direction::forward);
    ASSERT_EQ(after.spheres.size(), 1u);
    EXPECT_EQ(after.spheres[0].center, Vec3(1, 0, 0));
    ASSERT_EQ(after.lights.size(), 1u);
    EXPECT_EQ(after.lights[0].position, Vec3(0, 5, 0));
    apply_change(after, change, Direction::backward);
    EXPECT_EQ(after, s);
    // Every light: refused, nothing changes.
    SceneChange none;
    EXPECT_EQ(removing_all(s, {kLight0, kLight1, kSphere0}, none), "a scene needs at least one light");
    EXPECT_TRUE(none.empty());
}

TEST(Selection, AnEditedElementIsOneHunk) {
    const Scene s = three_spheres_two_lights();
    const Hunk h = edited_element(s, {ItemKind::sphere, 2}, [](Scene& one, SceneItem i) {
        ASSERT_EQ(one.spheres.size(), 1u);
        ASSERT_EQ(i.index, 0u);
        one.spheres[0].center.y = 7;
    });
    EXPECT_EQ(h.kind(), ItemKind::sphere);
    EXPECT_EQ(h.index, 2u);
    Scene after = s;
    apply_change(after, SceneChange{{h}}, Direction::forward);
    EXPECT_EQ(after.spheres[2].center, Vec3(2, 7, 0));
    EXPECT_EQ(after.spheres[1], s.spheres[1]);
}

}  // namespace
}  // namespace rt
