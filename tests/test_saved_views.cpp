// The views Ctrl+1..9 stores: kept per scene file in the state folder, read back to the last bit,
// and a damaged file still gives what parses.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "document/saved_views.h"
#include "test_support.h"

namespace rt {
namespace {

namespace fs = std::filesystem;

// Numbers with no short decimal form: a round trip through text that rounded would change them.
SavedView awkward_view() {
    return {{Vec3(1.0 / 3.0, -std::sqrt(2.0), 1e-300), glm::normalize(Vec3(0.1, -0.7, std::acos(-1.0))),
             62.123456789012345},
            std::nextafter(17.0, 18.0)};
}

class SavedViews : public test::TempDirTest {};

TEST_F(SavedViews, RoundTripIsExactToTheLastDigit) {
    const std::string file = (dir_ / "views.txt").string();
    const std::string scene = (dir_ / "scene.rt").string();
    StoredViews views;
    store_view(file, views, scene, 3, awkward_view());
    const StoredViews loaded = load_stored_views(file);
    ASSERT_TRUE(saved_view(loaded, scene, 3));
    const SavedView v = *saved_view(loaded, scene, 3);
    EXPECT_EQ(v, awkward_view());  // every double bit for bit
    EXPECT_EQ(std::signbit(v.camera.position.y), true);
    for (const int empty : {1, 2, 4, 9}) EXPECT_FALSE(saved_view(loaded, scene, empty)) << empty;
    EXPECT_FALSE(saved_view(loaded, scene, 0));
    EXPECT_FALSE(saved_view(loaded, scene, 10));
    // One line per view, the path last, absolute.
    EXPECT_EQ(test::slurp(file).find("3 0.3333333333333333 "), 0u) << test::slurp(file);
    EXPECT_NE(test::slurp(file).find(" " + scene + "\n"), std::string::npos) << test::slurp(file);
}

TEST_F(SavedViews, TwoSceneFilesKeepSeparateSlots) {
    const std::string file = (dir_ / "views.txt").string();
    const std::string a = (dir_ / "a.rt").string(), b = (dir_ / "sub" / ".." / "b.rt").string();
    SavedView va = awkward_view(), vb = awkward_view();
    vb.camera.position = Vec3(7, 8, 9);
    StoredViews views;
    store_view(file, views, a, 1, va);
    store_view(file, views, b, 1, vb);
    store_view(file, views, a, 9, vb);
    const StoredViews loaded = load_stored_views(file);
    EXPECT_EQ(saved_view(loaded, a, 1), va);
    EXPECT_EQ(saved_view(loaded, a, 9), vb);
    EXPECT_EQ(saved_view(loaded, (dir_ / "b.rt").string(), 1), vb);  // the same file by another path
    EXPECT_FALSE(saved_view(loaded, (dir_ / "b.rt").string(), 9));
    EXPECT_FALSE(saved_view(loaded, (dir_ / "c.rt").string(), 1));
    // Storing again replaces that slot only.
    store_view(file, views, a, 1, vb);
    EXPECT_EQ(saved_view(load_stored_views(file), a, 1), vb);
    EXPECT_EQ(saved_view(load_stored_views(file), a, 9), vb);
    EXPECT_EQ(saved_view(load_stored_views(file), b, 1), vb);
}

// Another window stored a view since this one read the file: a store keeps it.
TEST_F(SavedViews, AStoreKeepsWhatAnotherWindowStored) {
    const std::string file = (dir_ / "views.txt").string(), scene = (dir_ / "a.rt").string();
    StoredViews mine, theirs;
    store_view(file, theirs, scene, 2, awkward_view());
    store_view(file, mine, scene, 5, awkward_view());
    EXPECT_TRUE(saved_view(load_stored_views(file), scene, 2));
    EXPECT_TRUE(saved_view(mine, scene, 2));
}

TEST_F(SavedViews, ACorruptFileLoadsWhatParses) {
    const std::string good = "4 1 2 3 0 0 1 60 10 /x/a.rt\n";
    const std::string text = "garbage\n" + good +
                             "4 1 2 3 0 0 1 60 10 relative.rt\n"  // not absolute
                             "0 1 2 3 0 0 1 60 10 /x/a.rt\n"      // no slot 0
                             "10 1 2 3 0 0 1 60 10 /x/a.rt\n"     // nor 10
                             "2.5 1 2 3 0 0 1 60 10 /x/a.rt\n"    // nor 2.5
                             "5 1 2 3 0 0 0 60 10 /x/a.rt\n"      // no direction
                             "6 1 2 3 0 0 1 180 10 /x/a.rt\n"     // fov out of range
                             "7 1 2 3 0 0 1 60 0 /x/a.rt\n"       // no pivot distance
                             "8 1 nan 3 0 0 1 60 10 /x/a.rt\n"    // not finite
                             "9 1 2 3 0 0 1 60 /x/a.rt\n"         // a number short
                             "1e400 1 2 3 0 0 1 60 10 /x/a.rt\n"
                             "3 1 2 3 0 0 1 60 10 /x/b.rt\r\n"  // a Windows line end
                             "\n\n3 1 2";                       // cut short
    const StoredViews views = parse_stored_views(text);
    const SavedView expected{{Vec3(1, 2, 3), Vec3(0, 0, 1), 60.0}, 10.0};
    EXPECT_EQ(saved_view(views, "/x/a.rt", 4), expected);
    for (int slot = 1; slot <= kViewSlots; ++slot) {
        if (slot != 4) {
            EXPECT_FALSE(saved_view(views, "/x/a.rt", slot)) << slot;
        }
    }
    EXPECT_EQ(saved_view(views, "/x/b.rt", 3), expected);
    EXPECT_EQ(views.size(), 2u);
    EXPECT_EQ(stored_views_text(parse_stored_views(stored_views_text(views))), stored_views_text(views));

    // A store over a corrupt file keeps what parsed and drops the rest.
    const std::string file = (dir_ / "views.txt").string();
    std::ofstream(file) << text;
    StoredViews mine;
    store_view(file, mine, "/x/a.rt", 1, expected);
    EXPECT_EQ(test::slurp(file), "1 1 2 3 0 0 1 60 10 /x/a.rt\n" + good + "3 1 2 3 0 0 1 60 10 /x/b.rt\n");
}

TEST_F(SavedViews, AMissingFileHasNoViewsAndAnUnwritableOneThrows) {
    EXPECT_TRUE(load_stored_views((dir_ / "none.txt").string()).empty());
    EXPECT_TRUE(load_stored_views("").empty());
    StoredViews views;
    store_view("", views, "/x/a.rt", 2, awkward_view());  // no state folder: kept in memory
    EXPECT_TRUE(saved_view(views, "/x/a.rt", 2));
    const std::string file = (dir_ / "no-such-folder" / "views.txt").string();
    EXPECT_THROW(store_view(file, views, "/x/a.rt", 3, awkward_view()), std::runtime_error);
    EXPECT_TRUE(saved_view(views, "/x/a.rt", 3));  // stored in memory all the same
}

}  // namespace
}  // namespace rt
