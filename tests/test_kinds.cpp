// The kind vocabulary and the visitors over each list: the kind table, the conversions between
// the scene model's and the renderer's kinds, with_element / with_type, with_shape, place_of,
// and the enum name tables.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "accel/accel.h"
#include "lighting/shadow_sampling.h"
#include "render/views.h"
#include "scene/parser.h"
#include "scene/scene_visit.h"

namespace rt {
namespace {

const char* kScene =
    "A 0.2 255,255,255\n"
    "C 0,0,-10 0,0,1 70\n"
    "L 5,5,-5 0.6 255,255,255\n"
    "L -5,5,-5 0.4 255,0,0\n"
    "sp 0,0,0 2 255,0,0\n"
    "pl 0,-1,0 0,1,0 0,255,0\n"
    "cy 3,0,0 0,1,0 1 2 0,0,255\n"
    "co -3,0,0 0,1,0 1 2 255,255,0\n"
    "sp 0,3,0 1 9,9,9\n";

TEST(Kinds, TheTableGivesEachKindItsIdentifierAndName) {
    const std::pair<const char*, const char*> expected[] = {
        {"A", "ambient"}, {"C", "camera"},    {"L", "light"}, {"sp", "sphere"},
        {"pl", "plane"},  {"cy", "cylinder"}, {"co", "cone"}};
    ASSERT_EQ(std::size(kElementKinds), std::size(expected));
    for (std::size_t i = 0; i < std::size(expected); ++i) {
        const ItemKind kind = ItemKind(i + 1);
        EXPECT_EQ(element_kind(kind).text, expected[i].first);
        EXPECT_STREQ(kind_name(kind), expected[i].second);
        ASSERT_NE(find_identifier(expected[i].first), nullptr);
        EXPECT_EQ(find_identifier(expected[i].first)->kind, kind);
    }
    EXPECT_STREQ(kind_name(ItemKind::none), "none");
    EXPECT_EQ(find_identifier("SP"), nullptr);
    EXPECT_EQ(find_identifier(""), nullptr);
}

TEST(Kinds, ObjectKindsConvertBothWays) {
    const std::pair<ItemKind, ShapeKind> pairs[] = {{ItemKind::sphere, ShapeKind::sphere},
                                                    {ItemKind::plane, ShapeKind::plane},
                                                    {ItemKind::cylinder, ShapeKind::cylinder},
                                                    {ItemKind::cone, ShapeKind::cone}};
    for (const auto& [item, shape] : pairs) {
        EXPECT_TRUE(is_object(item));
        EXPECT_EQ(item_kind(shape), item);
        EXPECT_EQ(shape_kind(item), shape);
        EXPECT_EQ(item_of(PrimId{shape, 7}), (SceneItem{item, 7}));
        EXPECT_EQ(prim_of(SceneItem{item, 7}), (PrimId{shape, 7}));
    }
    for (ItemKind k : {ItemKind::none, ItemKind::ambient, ItemKind::camera, ItemKind::light})
        EXPECT_FALSE(is_object(k));
}

TEST(Kinds, WithElementVisitsTheElementTheItemNames) {
    const Scene scene = parse_scene(kScene, "kinds.rt").scene;
    auto colour = [&](SceneItem item) {
        std::string text = "-";
        with_element(scene, item, [&](const auto& e) {
            if constexpr (requires { e.color; })
                text = std::to_string(e.color.r) + "," + std::to_string(e.color.b);
        });
        return text;
    };
    EXPECT_EQ(colour({ItemKind::ambient, 0}), "255,255");
    EXPECT_EQ(colour({ItemKind::camera, 0}), "-");  // the camera has no colour
    EXPECT_EQ(colour({ItemKind::light, 1}), "255,0");
    EXPECT_EQ(colour({ItemKind::sphere, 1}), "9,9");
    EXPECT_EQ(colour({ItemKind::plane, 0}), "0,0");
    EXPECT_EQ(colour({ItemKind::cylinder, 0}), "0,255");
    EXPECT_EQ(colour({ItemKind::cone, 0}), "255,0");
    EXPECT_EQ(colour({ItemKind::none, 0}), "-");

    EXPECT_TRUE(item_exists(scene, {ItemKind::sphere, 1}));
    EXPECT_FALSE(item_exists(scene, {ItemKind::sphere, 2}));
    EXPECT_TRUE(item_exists(scene, {ItemKind::camera, 5}));  // one per scene: any index
    EXPECT_FALSE(item_exists(scene, {ItemKind::none, 0}));

    int visits = 0;
    with_type(ItemKind::cone, [&](auto t) {
        EXPECT_TRUE((std::is_same_v<decltype(t), Cone>));
        ++visits;
    });
    with_type(ItemKind::none, [&](auto) { ++visits; });
    EXPECT_EQ(visits, 1);
}

TEST(Kinds, WithShapeVisitsTheShapeThePrimNames) {
    const Accel accel = build_accel(parse_scene(kScene, "kinds.rt").scene);
    auto centre_x = [&](PrimId prim) {
        return with_shape(accel, prim, [](const auto& s) {
            if constexpr (std::is_same_v<std::decay_t<decltype(s)>, PlaneShape>)
                return s.point.x;
            else
                return s.center.x;
        });
    };
    EXPECT_EQ(centre_x({ShapeKind::sphere, 0}), 0.0);
    EXPECT_EQ(centre_x({ShapeKind::plane, 0}), 0.0);
    EXPECT_EQ(centre_x({ShapeKind::cylinder, 0}), 3.0);
    EXPECT_EQ(centre_x({ShapeKind::cone, 0}), -3.0);
    EXPECT_EQ(with_bounded_shape(accel, {ShapeKind::sphere, 1}, [](const auto& s) { return s.center.y; }),
              3.0);
    EXPECT_EQ(with_bounded_shape(accel, {ShapeKind::cone, 0}, [](const auto& s) { return s.center.x; }),
              -3.0);
}

TEST(Kinds, PlaceOfIsTheLineOfEachElement) {
    const ScenePlaces places = parse_scene(kScene, "kinds.rt").places;
    EXPECT_EQ(place_of(places, {ItemKind::ambient, 0}).line, 1);
    EXPECT_EQ(place_of(places, {ItemKind::camera, 0}).line, 2);
    EXPECT_EQ(place_of(places, {ItemKind::light, 1}).line, 4);
    EXPECT_EQ(place_of(places, {ItemKind::sphere, 0}).line, 5);
    EXPECT_EQ(place_of(places, {ItemKind::sphere, 1}).line, 9);
    EXPECT_EQ(place_of(places, {ItemKind::plane, 0}).line, 6);
    EXPECT_EQ(place_of(places, {ItemKind::cylinder, 0}).line, 7);
    EXPECT_EQ(place_of(places, {ItemKind::cone, 0}).line, 8);
    EXPECT_EQ(place_of(places, {ItemKind::cone, 0}).column, 1);
    EXPECT_EQ(place_of(places, {ItemKind::sphere, 2}).line, 0);  // no such sphere
    EXPECT_EQ(place_of(places, {ItemKind::none, 0}).line, 0);
}

TEST(Kinds, EnumNamesReadBothWays) {
    for (Sampler s : kAllSamplers) EXPECT_EQ(sampler_from_name(sampler_name(s)), s);
    EXPECT_EQ(sampler_name(Sampler::hammersley), "hammersley");
    EXPECT_EQ(sampler_from_name("Seed"), std::nullopt);
    for (ViewKind k : kAllViews) EXPECT_EQ(view_from_name(view_name(k)), k);
    EXPECT_EQ(view_name(ViewKind::difference), "difference");
    EXPECT_EQ(view_from_name(""), std::nullopt);
}

}  // namespace
}  // namespace rt
