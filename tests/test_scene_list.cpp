// The Scene panel's list filter: which rows typed text keeps (by label, kind, index or colour).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "document/document.h"
#include "document/item_names.h"
#include "ui/scene_list.h"

namespace rt {
namespace {

Scene scene() {
    Scene s;
    s.ambient.color = Color8{255, 255, 255};
    s.lights = {Light{Vec3(0), 1.0, Color8{255, 0, 0}}, Light{Vec3(1), 1.0, Color8{12, 34, 56}}};
    for (int i = 0; i < 13; ++i) s.spheres.push_back(Sphere{Vec3(i), 1.0, Color8{200, 40, i}, {}});
    s.planes = {Plane{Vec3(0), Vec3(0, 1, 0), Color8{255, 0, 0}, {}}};
    s.cylinders = {Cylinder{Vec3(0), Vec3(0, 1, 0), 1.0, 1.0, Color8{1, 2, 3}, {}}};
    s.cones = {Cone{Vec3(0), Vec3(0, 1, 0), 1.0, 1.0, Color8{9, 9, 9}, {}}};
    return s;
}

// The labels of the rows the text keeps, as the list shows them.
std::vector<std::string> kept(const Scene& s, std::string_view text) {
    const ListRows rows{s};
    std::vector<std::string> labels;
    for (const std::size_t row : filter_rows(s, text)) labels.push_back(item_label(rows.item(row)));
    return labels;
}

using V = std::vector<std::string>;

TEST(SceneList, FilterByLabelKindIndexAndColour) {
    const Scene s = scene();
    EXPECT_EQ(filter_rows(s, "").size(), ListRows{s}.count());  // empty: every row
    EXPECT_EQ(filter_rows(s, "   ").size(), ListRows{s}.count());
    EXPECT_EQ(kept(s, "light"), (V{"light 0", "light 1"}));
    EXPECT_EQ(kept(s, "LIGHT"), (V{"light 0", "light 1"}));  // any case
    EXPECT_EQ(kept(s, "  Light 1 "), (V{"light 1"}));        // the spaces around it do not count
    EXPECT_EQ(kept(s, "L"), (V{"light 0", "light 1"}));      // the file's identifier
    EXPECT_EQ(kept(s, "sphere 1"), (V{"sphere 1", "sphere 10", "sphere 11", "sphere 12"}));
    EXPECT_EQ(kept(s, "sp 12"), (V{"sphere 12"}));
    EXPECT_EQ(kept(s, "sp"), kept(s, "sphere"));
    EXPECT_EQ(kept(s, "sp").size(), 13u);
    EXPECT_EQ(kept(s, "c"), (V{"camera", "cylinder 0", "cone 0"}));
    EXPECT_EQ(kept(s, "cy"), (V{"cylinder 0"}));
    EXPECT_EQ(kept(s, "co"), (V{"cone 0"}));
    EXPECT_EQ(kept(s, "a"), (V{"ambient"}));
    EXPECT_EQ(kept(s, "pl 0"), (V{"plane 0"}));
    EXPECT_EQ(kept(s, "sphere 13"), V{});
    EXPECT_EQ(kept(s, "spheres"), V{});
    EXPECT_EQ(kept(s, "camera 0"), V{});  // the camera has no index
    // An index on its own: the rows of every kind with that index, and colours that start with it.
    EXPECT_EQ(kept(s, "12"), (V{"light 1", "sphere 12"}));  // light 1 is 12,34,56
    EXPECT_EQ(kept(s, "0"), (V{"light 0", "sphere 0", "plane 0", "cylinder 0", "cone 0"}));
    // A colour as the file writes it, whole or its start.
    EXPECT_EQ(kept(s, "255,0,0"), (V{"light 0", "plane 0"}));
    EXPECT_EQ(kept(s, "255,"), (V{"ambient", "light 0", "plane 0"}));
    EXPECT_EQ(kept(s, "200,40,1"), (V{"sphere 1", "sphere 10", "sphere 11", "sphere 12"}));
    EXPECT_EQ(kept(s, "1,2,3"), (V{"cylinder 0"}));
    EXPECT_EQ(kept(s, "9,9,9,"), V{});
    EXPECT_EQ(kept(s, "x"), V{});
}

// The rows are the list's: ambient, camera, then lights and objects in the file's order.
TEST(SceneList, RowsInTheFilesOrder) {
    const Scene s = scene();
    const ListRows rows{s};
    EXPECT_EQ(rows.count(), 2u + 2 + 13 + 1 + 1 + 1);
    for (std::size_t row = 0; row < rows.count(); ++row) EXPECT_EQ(rows.row_of(rows.item(row)), row);
    EXPECT_EQ(rows.item(4), (SceneItem{ItemKind::sphere, 0}));
    EXPECT_EQ(rows.detail({ItemKind::light, 1}), "12,34,56");
    EXPECT_EQ(rows.detail({ItemKind::camera, 0}), "");
    const std::vector<std::size_t> spheres = filter_rows(s, "sp 1");
    EXPECT_EQ(spheres, (std::vector<std::size_t>{5, 14, 15, 16}));
}

// The filter's rule written plainly, each row's texts made and compared: the filter must keep
// exactly these rows without making any text.
std::vector<std::size_t> reference_rows(const Scene& s, std::string t) {
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    t.erase(0, t.find_first_not_of(' '));
    t.erase(t.find_last_not_of(' ') + 1);
    static const char* const kIds[] = {"", "a", "c", "l", "sp", "pl", "cy", "co"};
    const ListRows rows{s};
    std::vector<std::size_t> kept;
    for (std::size_t row = 0; row < rows.count(); ++row) {
        const SceneItem item = rows.item(row);
        const bool single = item.kind == ItemKind::ambient || item.kind == ItemKind::camera;
        const std::string index = single ? "" : std::to_string(item.index);
        std::vector<std::string> texts = {
            item_label(item), kIds[int(item.kind)] + (single ? "" : " " + index), rows.detail(item)};
        if (!single) texts.push_back(index);
        if (std::any_of(texts.begin(), texts.end(), [&](const std::string& x) { return x.starts_with(t); }))
            kept.push_back(row);
    }
    return kept;
}

TEST(SceneList, FilterKeepsWhatThePlainRuleKeeps) {
    Scene s;
    std::uint32_t seed = 12345;
    auto next = [&] { return seed = seed * 1664525u + 1013904223u; };
    auto colour = [&] {
        return Color8{int(next() >> 24), int((next() >> 28) * 17), int(next() % 3 == 0 ? 0 : 255)};
    };
    s.ambient.color = colour();
    for (int i = 0; i < 12; ++i) s.lights.push_back(Light{Vec3(0), 1.0, colour()});
    for (int i = 0; i < 2345; ++i) s.spheres.push_back(Sphere{Vec3(0), 1.0, colour(), {}});
    for (int i = 0; i < 101; ++i) s.planes.push_back(Plane{Vec3(0), Vec3(0, 1, 0), colour(), {}});
    for (int i = 0; i < 10; ++i) s.cylinders.push_back(Cylinder{Vec3(0), Vec3(0, 1, 0), 1, 1, colour(), {}});
    s.cones.push_back(Cone{Vec3(0), Vec3(0, 1, 0), 1, 1, Color8{0, 0, 0}, {}});
    std::size_t queries = 0, nonempty = 0;
    for (const std::string full :
         {"sphere 1234", "SP 10",  "l 1",   "light 11", "12,34,5",  "255,0,0",  "0,0,0,",   "00",
          "7,",          "1,255,", "cy 0",  "camera",   " Cone 0 ", "a",        "c 1",      "plane 100",
          "pl 9",        "2345",   "sp  1", "1,",       ",1",       "sphere x", "ambient 0"}) {
        for (std::size_t n = 1; n <= full.size(); ++n) {
            const std::string t = full.substr(0, n);
            const std::vector<std::size_t> got = filter_rows(s, t), want = reference_rows(s, t);
            EXPECT_EQ(got, want) << "'" << t << "'";
            ++queries;
            nonempty += !want.empty();
        }
    }
    EXPECT_GT(nonempty, queries / 2);  // the queries find things
}

}  // namespace
}  // namespace rt
