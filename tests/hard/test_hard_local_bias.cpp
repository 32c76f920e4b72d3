// The shadow offset follows a local length: a ground sphere of radius 1e6
// under unit and 1e-3 spheres shows their shadows as a ground plane does, at several scales and
// offsets, and the offset of a hit grows with its distance from the camera only.
#include <gtest/gtest.h>

#include <string>

#include "hard_support.h"
#include "lighting/shadow_calc.h"

namespace rt {
namespace {

using hard::transformed;

// Three unit spheres and three of diameter 2e-3 resting on the ground at y = 0, which is a plane
// or the top of a sphere of radius 1e6 (within 2.5e-4 of the plane where the camera looks).
Scene ground_scene(bool sphere_ground, const std::string& camera) {
    std::string text = "A 0.1 255,255,255\n" + camera + "\nL -8,12,-6 0.8 255,255,255\n";
    text += sphere_ground ? "sp 0,-1000000,0 2000000 230,230,230\n" : "pl 0,0,0 0,1,0 230,230,230\n";
    text += "sp 0,1,0 2 200,60,60\nsp 2.5,0.5,-2 1 60,200,60\nsp -2.5,0.5,-1 1 60,60,200\n";
    text += "sp 0,0.001,-4 0.002 200,200,60\nsp 0.004,0.001,-4.002 0.002 200,60,200\n";
    text += "sp -0.003,0.0005,-4.003 0.001 60,200,200\n";
    return hard::parse(text);
}

// The unit spheres from a few units away, and the small ones from 2 cm.
const char* const kFarCamera = "C 0,3,-12 0,-0.2,1 60";
const char* const kNearCamera = "C 0.01,0.012,-4.02 -0.4,-0.5,1 60";

RenderSettings settings_at(double scale) {
    RenderSettings s;
    s.width = 320;
    s.height = 200;
    s.samples = 32;
    s.radius = 0.05 * scale;  // a small light, so that the 2e-3 spheres cast a shadow core too
    return s;
}

// Metric: a sphere ground gives the plane ground's image, at most 0.2% of the pixels differing by
// more than 2 levels (the bounding-box unit offset the rays by 13 units there, and every shadow
// of the small spheres vanished: 3.3% of the pixels differed, by up to 65 levels).
TEST(HardLocalBias, HugeGroundSphereShadowsLikeAPlane) {
    for (const char* camera : {kFarCamera, kNearCamera}) {
        for (double scale : {1e-3, 1.0, 1e3}) {
            for (const Vec3& shift : {Vec3(0), Vec3(1e5, 0, -1e5)}) {
                if (scale != 1.0 && shift != Vec3(0)) continue;
                const RenderSettings s = settings_at(scale);
                const Image plane = hard::render(transformed(ground_scene(false, camera), scale, shift), s);
                const Image sphere = hard::render(transformed(ground_scene(true, camera), scale, shift), s);
                const std::string name = std::string(camera == kFarCamera ? "far" : "near") + "-" +
                                         std::to_string(scale) + "-" + std::to_string(shift.x);
                hard::dump(plane, "ground-plane-" + name);
                hard::dump(sphere, "ground-sphere-" + name);
                EXPECT_GE(hard::fraction_within(sphere, plane, 2), 0.998) << name;
            }
        }
    }
}

// The shadows are there at all: the unit spheres and the small ones darken the ground (more than
// 2% of the pixels of each view lie more than 20 levels below the image without them).
TEST(HardLocalBias, SmallSpheresCastShadowsOnTheHugeSphere) {
    for (const char* camera : {kFarCamera, kNearCamera}) {
        Scene scene = ground_scene(true, camera);
        Scene bare = scene;
        bare.spheres.resize(1);  // the ground alone
        const Image with = hard::render(scene, settings_at(1.0)),
                    without = hard::render(bare, settings_at(1.0));
        long darker = 0;
        for (int y = 0; y < with.height; ++y)
            for (int x = 0; x < with.width; ++x)
                darker += hard::grey(with, x, y) + 3 * 20 < hard::grey(without, x, y) &&
                          hard::grey(without, x, y) > 0;
        EXPECT_GT(darker, long(with.width) * with.height / 50) << camera;
    }
}

// The local length: the offset is proportional to the hit's distance from the camera (the primary
// ray's t) and to nothing else, so it scales with the scene and ignores where the scene lies.
TEST(HardLocalBias, OffsetFollowsTheDistanceFromTheCamera) {
    EXPECT_DOUBLE_EQ(calculate_shadow_bias(0.001, 1.0, bias_unit_at(kBiasReferenceDistance)), 0.001);
    EXPECT_DOUBLE_EQ(calculate_shadow_bias(0.001, 0.0, bias_unit_at(kBiasReferenceDistance)), 0.003);
    EXPECT_DOUBLE_EQ(calculate_shadow_bias(0.001, 1.0, bias_unit_at(2e-3 * kBiasReferenceDistance)), 2e-6);
    EXPECT_DOUBLE_EQ(calculate_shadow_bias(0.001, 1.0, bias_unit_at(1e4 * kBiasReferenceDistance)), 10.0);
    // The rounding floor, for the magnitude of the coordinates alone.
    EXPECT_DOUBLE_EQ(calculate_shadow_bias(0.0, 1.0, bias_unit_at(1.0), 1e5), 64.0 * 0x1p-52 * 1e5);
}

}  // namespace
}  // namespace rt
