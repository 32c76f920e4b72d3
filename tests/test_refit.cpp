// Edits without a rebuild (accel/refit.h, update_prepared_scene in lighting/prepared_scene.h): after any
// sequence of edits the prepared scene renders bit for bit as a fresh prepare_scene of the edited scene
// does, and as the plain reference renderer does; the BVH's boxes still fit their contents.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "accel/refit.h"
#include "geometry/bounds.h"
#include "lighting/prepared_scene.h"
#include "render/progressive.h"
#include "render/reference.h"
#include "render/render.h"
#include "scene/parser.h"

namespace rt {
namespace {

Color8 colour(std::mt19937& rng) {
    std::uniform_int_distribution<int> c(0, 255);
    return {std::uint8_t(c(rng)), std::uint8_t(c(rng)), std::uint8_t(c(rng))};
}

Vec3 unit(std::mt19937& rng) {
    std::normal_distribution<double> n;
    for (;;) {
        const Vec3 v(n(rng), n(rng), n(rng));
        if (glm::length(v) > 1e-3) return glm::normalize(v);
    }
}

// Spheres, cylinders and cones in a box of side 20 above a checkered plane, two lights.
Scene field(std::mt19937& rng, int objects) {
    Scene s;
    s.ambient = {0.15, {255, 255, 255}};
    s.camera = {{0.0, 8.0, -32.0}, glm::normalize(Vec3(0.0, -0.2, 1.0)), 60.0};
    s.lights = {{{-8.0, 25.0, -10.0}, 0.7, {255, 240, 220}}, {{12.0, 18.0, 4.0}, 0.4, {200, 220, 255}}};
    s.planes.push_back({{0.0, -1.0, 0.0}, {0.0, 1.0, 0.0}, {180, 180, 180}, {Color8{40, 40, 40}, {}}});
    std::uniform_real_distribution<double> pos(-10.0, 10.0), size(0.3, 2.0);
    for (int i = 0; i < objects; ++i) {
        const Vec3 c(pos(rng), pos(rng) * 0.5 + 5.0, pos(rng));
        switch (i % 3) {
            case 0:
                s.spheres.push_back({c, size(rng), colour(rng), {}});
                break;
            case 1:
                s.cylinders.push_back({c, unit(rng), size(rng), size(rng), colour(rng), {}});
                break;
            default:
                s.cones.push_back({c, unit(rng), size(rng), size(rng), colour(rng), {}});
        }
    }
    return s;
}

// One random edit of an object as the editor makes them: a move (now and then far), a resize,
// a new direction, a recolour or a checker; or a light or the camera moved.
void random_edit(Scene& s, std::mt19937& rng) {
    std::uniform_real_distribution<double> step(-1.5, 1.5), size(0.3, 2.5);
    std::uniform_int_distribution<int> what(0, 9);
    const int choice = what(rng);
    const double far = what(rng) == 0 ? 15.0 : 1.0;
    const Vec3 move = Vec3(step(rng), step(rng), step(rng)) * far;
    auto pick = [&](auto& list) -> auto& {
        return list[std::uniform_int_distribution<std::size_t>(0, list.size() - 1)(rng)];
    };
    switch (choice) {
        case 0:
        case 1:
            pick(s.spheres).center += move;
            break;
        case 2:
            pick(s.spheres).diameter = size(rng);
            break;
        case 3: {
            Cylinder& c = pick(s.cylinders);
            c.center += move;
            c.axis = unit(rng);
            break;
        }
        case 4: {
            Cone& c = pick(s.cones);
            c.height = size(rng);
            c.diameter = size(rng);
            c.center += move;
            break;
        }
        case 5:
            pick(s.cones).axis = unit(rng);
            break;
        case 6:
            pick(s.spheres).options.checker = colour(rng);
            pick(s.cylinders).color = colour(rng);
            break;
        case 7:
            s.planes[0].point.y += 0.2 * step(rng);
            s.planes[0].normal = glm::normalize(Vec3(0.1 * step(rng), 1.0, 0.0));
            break;
        case 8:
            s.lights[0].position += move;
            s.lights[1].brightness = 0.5 + 0.1 * step(rng);
            break;
        default:
            s.camera.position += 0.1 * move;
    }
}

RenderSettings small_settings() {
    RenderSettings rs;
    rs.width = 96;
    rs.height = 64;
    rs.samples = 4;
    rs.radius = 0.8;
    rs.threads = 2;
    return rs;
}

PreparedScene fresh(const Scene& s) {
    return prepare_scene(ParsedScene{s, {}, {}}, "refit.rt");
}

// Every leaf box is the rounded union of its items' boxes, every interior box that of its
// children, and every stored box and ball is what build_accel computes from the shapes; the
// leaves' ranges follow each other in node order and cover every bounded shape once.
void expect_boxes_fit(const Accel& a) {
    std::uint32_t next = 0;
    for (const BvhNode& n : a.bvh.nodes) {
        if (!n.leaf()) continue;
        ASSERT_EQ(n.offset, next);
        next += n.count;
    }
    if (!a.bvh.nodes.empty()) {
        ASSERT_EQ(next, a.bounded.size());
    }
    std::vector<std::uint64_t> orders;
    for (const PrimId prim : a.bounded) orders.push_back(prim.order());
    std::sort(orders.begin(), orders.end());
    ASSERT_EQ(std::adjacent_find(orders.begin(), orders.end()), orders.end()) << "a shape listed twice";
    ASSERT_EQ(orders.size(), a.spheres.size() + a.cylinders.size() + a.cones.size());
    for (std::uint32_t pos = 0; pos < a.bounded.size(); ++pos) {
        const PrimId prim = a.bounded[pos];
        ASSERT_EQ(a.bounded_balls[pos], FloatBall(bounding_sphere(a, prim))) << pos;
        const FloatBox box(bounds_of(a, prim));
        if (prim.kind == ShapeKind::cylinder) {
            ASSERT_EQ(a.cylinder_boxes[prim.index], box) << pos;
        } else if (prim.kind == ShapeKind::cone) {
            ASSERT_EQ(a.cone_boxes[prim.index], box) << pos;
        }
    }
    for (std::uint32_t i = 0; i < a.bvh.nodes.size(); ++i) {
        const BvhNode& n = a.bvh.nodes[i];
        Aabb box;
        if (n.leaf()) {
            for (std::uint32_t k = n.offset; k < n.offset + n.count; ++k)
                box.grow(bounds_of(a, a.bounded[k]));
        } else {
            box = a.bvh.nodes[i + 1].box.aabb();
            box.grow(a.bvh.nodes[n.offset].box.aabb());
        }
        ASSERT_EQ(n.box, FloatBox(box)) << "node " << i;
        ASSERT_EQ(a.node_balls[i], FloatBall(node_sphere(n.box.aabb()))) << "node " << i;
    }
}

void expect_same_image(const Image& a, const Image& b, const std::string& what) {
    const ImageDiff d = compare_images(a, b);
    EXPECT_EQ(d.differing_pixels, 0) << what << ": max channel difference " << d.max_diff;
}

TEST(Refit, FreshBuildsFitTheirBoxes) {
    std::mt19937 rng(7);
    expect_boxes_fit(fresh(field(rng, 300)).accel);
}

TEST(Refit, RandomEditSequencesRenderAsFreshBuildsAndTheReference) {
    const RenderSettings rs = small_settings();
    for (const unsigned seed : {1u, 2u, 3u}) {
        std::mt19937 rng(seed);
        Scene before = field(rng, 240);
        PreparedScene lit = fresh(before);
        for (int edit = 1; edit <= 30; ++edit) {
            Scene after = before;
            random_edit(after, rng);
            if (edit % 7 == 0) random_edit(after, rng);  // two objects in one step
            const auto changed = changed_objects(before, after, 16);
            ASSERT_TRUE(changed);
            ASSERT_TRUE(update_prepared_scene(lit, before, after, *changed));
            before = after;
            ASSERT_EQ(lit.coordinate_scale, coordinate_scale(after)) << "seed " << seed << " edit " << edit;
            if (edit % 10 != 0) continue;
            expect_boxes_fit(lit.accel);
            const PreparedScene rebuilt = fresh(after);
            const std::string what = "seed " + std::to_string(seed) + " edit " + std::to_string(edit);
            const Image refitted = render_image(lit, after.camera, rs);
            expect_same_image(refitted, render_image(rebuilt, after.camera, rs), what + " vs a fresh build");
            expect_same_image(refitted, render_reference(rebuilt, after.camera, rs),
                              what + " vs the reference");
        }
    }
}

// The leaf of `prim` in `a`, and its box.
Aabb leaf_box_of(const Accel& a, PrimId prim) {
    const auto pos = std::uint32_t(std::find(a.bounded.begin(), a.bounded.end(), prim) - a.bounded.begin());
    for (const BvhNode& n : a.bvh.nodes) {
        if (n.leaf() && pos >= n.offset && pos < n.offset + n.count) return n.box.aabb();
    }
    return {};
}

// A sphere dragged in small steps from one side of the field to the other joins the leaves it
// passes (accel/refit.h): its leaf at the end does not reach back to where it started, and the
// tree renders as a fresh build.
TEST(Refit, AnObjectDraggedAcrossTheSceneJoinsTheLeavesOnItsWay) {
    std::mt19937 rng(11);
    Scene before = field(rng, 600);
    PreparedScene lit = fresh(before);
    const PrimId dragged{ShapeKind::sphere, 0};
    const Vec3 start(-10.0, 5.0, -10.0), end(10.0, 5.0, 10.0);
    for (int step = 0; step <= 40; ++step) {
        Scene after = before;
        after.spheres[0].center = start + (end - start) * (step / 40.0);
        after.spheres[0].diameter = 0.5;
        ASSERT_TRUE(update_prepared_scene(lit, before, after, {{ItemKind::sphere, 0}}));
        before = after;
    }
    expect_boxes_fit(lit.accel);
    const Aabb leaf = leaf_box_of(lit.accel, dragged);
    EXPECT_GT(leaf.lo.x, start.x + 5.0) << "the leaf stretches back to the start";
    EXPECT_GT(leaf.lo.z, start.z + 5.0);
    const RenderSettings rs = small_settings();
    expect_same_image(render_image(lit, before.camera, rs), render_image(fresh(before), before.camera, rs),
                      "after the drag");
}

TEST(Refit, TheOutermostObjectMovingInShrinksTheCoordinateScale) {
    std::mt19937 rng(4);
    Scene before = field(rng, 30);
    before.spheres[0].center = {400.0, 0.0, 0.0};
    PreparedScene lit = fresh(before);
    ASSERT_GT(lit.coordinate_scale, 400.0);
    Scene after = before;
    after.spheres[0].center = {1.0, 5.0, 1.0};
    ASSERT_TRUE(update_prepared_scene(lit, before, after, {{ItemKind::sphere, 0}}));
    EXPECT_EQ(lit.coordinate_scale, coordinate_scale(after));
    EXPECT_LT(lit.coordinate_scale, 40.0);
}

TEST(Refit, ChangedObjectsListsExactlyTheEditedOnes) {
    std::mt19937 rng(5);
    const Scene before = field(rng, 30);
    Scene after = before;
    after.cones[3].color = {1, 2, 3};
    after.spheres[2].diameter += 1.0;
    after.lights[0].brightness = 0.1;  // not an object
    const auto changed = changed_objects(before, after, 8);
    ASSERT_TRUE(changed);
    EXPECT_EQ(*changed, (std::vector<SceneItem>{{ItemKind::sphere, 2}, {ItemKind::cone, 3}}));
    EXPECT_FALSE(changed_objects(before, after, 1));  // over the limit
    after.spheres.pop_back();
    EXPECT_FALSE(changed_objects(before, after, 8));  // counts differ
}

TEST(Refit, RefusesWhatNeedsARebuildAndLeavesTheSceneAlone) {
    std::mt19937 rng(6);
    const Scene before = field(rng, 30);
    PreparedScene lit = fresh(before);
    const std::vector<FloatBall> balls = lit.accel.bounded_balls;

    Scene added = before;
    added.spheres.push_back({{0.0, 3.0, 0.0}, 1.0, {9, 9, 9}, {}});
    EXPECT_FALSE(update_prepared_scene(lit, before, added, {{ItemKind::sphere, added.spheres.size() - 1}}));

    Scene bumped = before;
    bumped.spheres[0].options.bump_path = "missing.xpm";
    bumped.spheres[0].center.x += 3.0;
    EXPECT_FALSE(update_prepared_scene(lit, before, bumped, {{ItemKind::sphere, 0}}));

    PreparedScene shapes_only =
        prepare_scene(ParsedScene{before, {}, {}}, "refit.rt", AccelMode::shapes_only);
    Scene moved = before;
    moved.spheres[0].center.x += 3.0;
    EXPECT_FALSE(update_prepared_scene(shapes_only, before, moved, {{ItemKind::sphere, 0}}));

    EXPECT_EQ(lit.accel.bounded_balls, balls);
    EXPECT_EQ(lit.sphere_looks[0].rgb, fresh(before).sphere_looks[0].rgb);
}

// The preview's order on an edit: pause the workers mid-frame, change the scene in place,
// restart. The converged image is that of a fresh build; under ThreadSanitizer no access races.
TEST(Refit, PausedRendererLetsTheSceneChangeInPlace) {
    std::mt19937 rng(8);
    Scene before = field(rng, 120);
    auto lit = std::make_shared<PreparedScene>(fresh(before));
    RenderSettings rs = small_settings();
    rs.width = 192;
    rs.height = 128;
    rs.samples = 16;
    ProgressiveRenderer renderer(2);
    for (int edit = 0; edit < 8; ++edit) {
        renderer.restart(lit, before.camera, rs, RenderMode::progressive);
        Scene after = before;
        random_edit(after, rng);
        renderer.pause();  // usually mid-frame
        const auto changed = changed_objects(before, after, 4);
        ASSERT_TRUE(changed);
        ASSERT_TRUE(update_prepared_scene(*lit, before, after, *changed));
        before = after;
    }
    renderer.restart(lit, before.camera, rs, RenderMode::progressive);
    ASSERT_TRUE(renderer.wait_until_converged(std::chrono::seconds(60)));
    expect_same_image(renderer.converged_image(), render_image(fresh(before), before.camera, rs),
                      "after 8 edits");
}

}  // namespace
}  // namespace rt
