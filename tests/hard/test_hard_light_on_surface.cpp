// A light lying exactly on a surface is not blocked by that surface: the shadow
// segment ends the origin's shadow offset before the light's sample. Point lights (radius 0) on a
// plane and on top of a sphere light the sphere above them, at several scales and offsets, and the
// lights in stress_200_objects' ceiling plane give no speckle.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hard_support.h"
#include "lighting/lighting_utils.h"

namespace rt {
namespace {

using hard::transformed;

struct FacingPixels {
    long facing = 0;    // pixels of the object whose shading normal faces light 0
    long shadowed = 0;  // of those, pixels whose colour is not the unshadowed one
};

// Metric: every pixel of sphere `sphere` that faces light 0 shows exactly the colour it has with
// no shadow (prepare_lighting, then combine_lighting with shadow factors 0): lit fraction 1.
FacingPixels facing_pixels(const Scene& scene, const RenderSettings& settings, std::uint32_t sphere) {
    const auto lit = hard::lit(scene);
    const FrameJob job = make_frame_job(lit, scene.camera, settings);
    const Image img = render_image(*lit, scene.camera, settings);
    std::vector<LightTerm> terms(scene.lights.size());
    const std::vector<double> unshadowed(scene.lights.size(), 0.0);
    FacingPixels out;
    for (int y = 0; y < settings.height; ++y) {
        for (int x = 0; x < settings.width; ++x) {
            Hit hit;
            if (!trace_pixel(job, x, y, hit) || hit.prim != PrimId{ShapeKind::sphere, sphere}) continue;
            const Vec3 color = prepare_lighting(*lit, job.lighting, surface_of(job, x, y, hit), terms.data());
            if (!terms[0].lit) continue;
            ++out.facing;
            const Vec3 open = combine_lighting(*lit, job.lighting, color, terms.data(), unshadowed.data());
            bool same = true;
            for (int k = 0; k < 3; ++k) same &= img.pixel(x, y)[k] == std::uint8_t(to_byte(open[k]));
            out.shadowed += !same;
        }
    }
    return out;
}

RenderSettings point_light(double scale) {
    RenderSettings s;
    s.width = 160;
    s.height = 100;
    s.samples = 4;
    s.radius = 0.0 * scale;  // a point: every sample is the light's centre, on the surface
    return s;
}

void expect_lit_from_below(const Scene& base, std::uint32_t sphere, const char* what) {
    const struct {
        double scale;
        Vec3 shift;
    } cases[] = {{1.0, Vec3(0)}, {1e-3, Vec3(0)}, {1e4, Vec3(0)}, {1.0, Vec3(1e5, -1e5, 1e5)}};
    for (const auto& c : cases) {
        const FacingPixels p =
            facing_pixels(transformed(base, c.scale, c.shift), point_light(c.scale), sphere);
        EXPECT_GT(p.facing, 100) << what << " at scale " << c.scale << ", shift " << c.shift.x;
        EXPECT_EQ(p.shadowed, 0) << what << " at scale " << c.scale << ", shift " << c.shift.x;
    }
}

TEST(HardLightOnSurface, PointLightOnAPlaneLightsTheSphereAboveIt) {
    expect_lit_from_below(hard::parse("A 0 255,255,255\nC 0,2,-8 0,0,1 60\nL 0,0,0 1 255,255,255\n"
                                      "pl 0,0,0 0,1,0 200,200,200\nsp 0,2,0 2 255,255,255\n"),
                          0, "light on a plane");
}

TEST(HardLightOnSurface, LightOnTopOfASphereLightsTheSphereAboveIt) {
    expect_lit_from_below(hard::parse("A 0 255,255,255\nC 0,1.5,-8 0,0,1 60\nL 0,1,0 1 255,255,255\n"
                                      "sp 0,0,0 2 200,200,200\nsp 0,3,0 2 255,255,255\n"),
                          1, "light on a sphere");
}

// An occluder between the light and the point still blocks: a plane through the light does not
// hide a sphere lying between the two.
TEST(HardLightOnSurface, AnOccluderBeforeTheLightStillBlocks) {
    const Scene scene = hard::parse(
        "A 0 255,255,255\nC 0,2,-8 0,0,1 60\nL 0,0,0 1 255,255,255\n"
        "pl 0,0,0 0,1,0 200,200,200\nsp 0,2,0 2 255,255,255\n"
        "sp 0,0.5,0 0.6 255,255,255\n");
    const FacingPixels p = facing_pixels(scene, point_light(1.0), 0);
    EXPECT_GT(p.shadowed, 20);
    EXPECT_LT(p.shadowed, p.facing);
}

// stress_200_objects has two lights in its ceiling plane (y = 60). Metric: at radius 0 its back
// wall has no isolated dark speckle (hard::dark_speckles; the checkered floor is left out, where
// distant squares below a pixel make speckle of their own), and the image equals, within 2 levels on 99.5% of
// the pixels, the image with those lights lowered 0.01 below the ceiling (where no rounding can
// make the ceiling block them). Before the gap, rays ending on the ceiling were blocked or not by
// the last bits of the hit distance: bands of lit and dark speckles on the back wall.
TEST(HardLightOnSurface, CeilingLightsOfTheStressSceneGiveNoSpeckle) {
    const auto file = test::seed_dir() / "valid" / "stress_200_objects.rt";
    const Scene scene = parse_scene_file(file.string()).scene;
    Scene lowered = scene;
    int in_ceiling = 0;
    for (Light& l : lowered.lights) {
        if (l.position.y != 60.0) continue;
        l.position.y -= 0.01;
        ++in_ceiling;
    }
    ASSERT_EQ(in_ceiling, 2);
    RenderSettings s = point_light(1.0);
    s.width = 320;
    s.height = 200;
    s.samples = 5;
    const Image img = hard::render(scene, s);
    hard::dump(img, "stress-radius0");
    std::vector<long long> wall = hard::prim_map(scene, s);
    const long long wall_id = wall[std::size_t(40 * s.width + s.width / 2)];  // above the objects
    for (long long& id : wall) id = id == wall_id ? id : -1;
    EXPECT_GT(std::count(wall.begin(), wall.end(), wall_id), long(s.width) * s.height / 5);
    EXPECT_EQ(hard::dark_speckles(img, wall), 0);
    EXPECT_GE(hard::fraction_within(img, hard::render(lowered, s), 2), 0.995);
}

}  // namespace
}  // namespace rt
