// prepare_scene of a parsed scene it owns (lighting/prepared_scene.h), which frees the parsed scene
// before the BVH is built: the same prepared scene, and so the same images, as from a copy it reads.
#include <gtest/gtest.h>

#include <filesystem>
#include <utility>

#include "lighting/prepared_scene.h"
#include "render/render.h"
#include "scene/parser.h"
#include "test_support.h"

namespace rt {
namespace {

TEST(PrepareOwnedScene, RendersAsTheSharedOneAndFreesTheParsedScene) {
    int scenes = 0;
    for (const auto& file : test::valid_seed_scenes()) {
        SCOPED_TRACE(file.filename().string());
        const ParsedScene parsed = parse_scene_file(file.string());
        ParsedScene owned = parsed;
        // Bump paths resolve against the seed-scene folder, as test::load_scene has them.
        const std::filesystem::path cwd = std::filesystem::current_path();
        std::filesystem::current_path(test::seed_dir());
        const PreparedScene shared = prepare_scene(parsed, file.string());
        const PreparedScene moved = prepare_scene(std::move(owned), file.string());
        std::filesystem::current_path(cwd);
        EXPECT_EQ(owned.scene.object_count(), 0u);
        EXPECT_TRUE(owned.places.spheres.empty());
        EXPECT_EQ(moved.accel.bvh.nodes.size(), shared.accel.bvh.nodes.size());
        EXPECT_EQ(moved.accel.bounded_balls, shared.accel.bounded_balls);
        RenderSettings rs;
        rs.width = 96;
        rs.height = 60;
        const Image a = render_image(shared, parsed.scene.camera, rs),
                    b = render_image(moved, parsed.scene.camera, rs);
        EXPECT_EQ(a.rgb, b.rgb);
        ++scenes;
    }
    EXPECT_GT(scenes, 20);
}

}  // namespace
}  // namespace rt
