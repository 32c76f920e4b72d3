// Degenerate inputs: each scene renders without a crash or a NaN, with the
// outcome written next to it.
#include <gtest/gtest.h>

#include <string>

#include "hard_support.h"

namespace rt {
namespace {

RenderSettings small() {
    RenderSettings s;
    s.width = 81;
    s.height = 61;
    s.samples = 8;
    return s;
}

void expect_finite(const Scene& scene, const char* what, long min_hits = 1) {
    const hard::FiniteScan scan = hard::scan_finite(scene, small());
    EXPECT_EQ(scan.non_finite, 0) << what;
    EXPECT_GE(scan.hits, min_hits) << what;
}

// Every pixel that shows an object has exactly the ambient colour: the light adds nothing.
void expect_ambient_only(const Scene& scene, int ambient_level, const char* what) {
    const Image img = hard::render(scene, small());
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const int v = img.pixel(x, y)[0];
            ASSERT_TRUE(v == 0 || v == ambient_level) << what << " at " << x << "," << y << ": " << v;
        }
}

const char* const kAmbient = "A 0.2 255,255,255\n";  // white objects show 0.2 * 255 -> 51

TEST(HardDegenerate, LightExactlyOnAPlaneLightsNothingAndGivesNoNaN) {
    const Scene s = hard::parse(std::string(kAmbient) +
                                "C 0,4,-6 0,-0.6,1 70\nL 0,0,0 1 255,255,255\npl 0,0,0 0,1,0 255,255,255\n");
    expect_finite(s, "light on plane");
    expect_ambient_only(s, 51, "light on plane");  // n.l = 0 at every point of the plane
}

TEST(HardDegenerate, LightOnASphereSurfaceGivesNoNaN) {
    const Scene s = hard::parse(std::string(kAmbient) +
                                "C 0,0,-6 0,0,1 70\nL 0,0,-1 1 255,255,255\nsp 0,0,0 2 255,255,255\n");
    expect_finite(s, "light on sphere");
    // The pixel under the light (the image centre) sees the light's own point: n.l there is 0/0.
    const Image img = hard::render(s, small());
    EXPECT_GT(img.pixel(40, 30)[0] + img.pixel(41, 30)[0], 0);
}

TEST(HardDegenerate, LightInsideASphereLeavesTheOutsideAndTheFloorAmbient) {
    const Scene s = hard::parse(std::string(kAmbient) +
                                "C 0,2,-8 0,-0.2,1 70\nL 0,1,0 1 255,255,255\nsp 0,1,0 2 255,255,255\n"
                                "pl 0,-1,0 0,1,0 255,255,255\n");
    expect_finite(s, "light inside sphere");
    expect_ambient_only(s, 51, "light inside sphere");
}

TEST(HardDegenerate, LightAtTheCameraShowsNoShadowsOfVisibleObjects) {
    const Scene s = hard::parse(std::string(kAmbient) +
                                "C 0,0,-6 0,0,1 70\nL 0,0,-6 1 255,255,255\nsp 0,0,0 2 255,255,255\n"
                                "sp 1,0.5,3 2 255,255,255\n");
    expect_finite(s, "light at camera");
    // Every visible point sees the light's centre along the primary ray: brighter than ambient.
    RenderSettings r = small();
    r.radius = 0.0;
    const Image img = hard::render(s, r);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const int v = img.pixel(x, y)[0];
            ASSERT_TRUE(v == 0 || v > 51) << x << "," << y;
        }
}

TEST(HardDegenerate, CameraLookingStraightUpOrDownSeesTheObjectInTheCentre) {
    for (const char* c : {"C 0,-5,0 0,1,0 60\n", "C 0,5,0 0,-1,0 60\n"}) {
        const Scene s =
            hard::parse(std::string(kAmbient) + c + "L 3,3,-3 1 255,255,255\nsp 0,0,0 2 255,255,255\n");
        expect_finite(s, c);
        const CameraBasis cam = make_camera_basis(s.camera, 81, 61);
        EXPECT_NEAR(glm::length(cam.right), 1.0, 1e-12);
        EXPECT_NEAR(glm::dot(cam.right, cam.forward), 0.0, 1e-12);
        EXPECT_GT(hard::render(s, small()).pixel(40, 30)[0], 0) << c;
    }
}

TEST(HardDegenerate, NonUnitDirectionsAreNormalisedToTheSameImage) {
    const std::string tail = "L 3,3,-3 1 255,255,255\nsp 0,0,4 2 255,0,0\n";
    const Scene unit = hard::parse(std::string(kAmbient) +
                                   "C 0,1,-5 0,0,1 60\npl 0,-1,0 0,1,0 255,255,255\n"
                                   "cy 2,0,4 0,1,0 1 2 0,255,0\n" +
                                   tail);
    const Scene scaled = hard::parse(std::string(kAmbient) +
                                     "C 0,1,-5 0,0,0.25 60\npl 0,-1,0 0,0.5,0 255,255,255\n"
                                     "cy 2,0,4 0,0.1,0 1 2 0,255,0\n" +
                                     tail);
    EXPECT_DOUBLE_EQ(glm::length(scaled.camera.direction), 1.0);
    EXPECT_DOUBLE_EQ(glm::length(scaled.planes[0].normal), 1.0);
    EXPECT_EQ(hard::render(unit, small()), hard::render(scaled, small()));
}

TEST(HardDegenerate, ZeroDirectionsAreRejectedWithAClearError) {
    const char* const cases[][2] = {
        {"C 0,0,0 0,0,0 70\n", "4:9: camera direction: expected a non-zero vector"},
        {"C 0,0,-5 0,0,1 70\npl 0,0,0 0,0,0 255,255,255\n", "5:10: plane normal: expected a non-zero vector"},
        {"C 0,0,-5 0,0,1 70\ncy 0,0,0 0,0,0 1 1 255,255,255\n",
         "5:10: cylinder axis: expected a non-zero vector"},
        {"C 0,0,-5 0,0,1 70\nco 0,0,0 0.00000001,0,0 1 1 255,255,255\n",
         "5:10: cone axis: expected a non-zero vector"},
    };
    for (const auto& c : cases) {
        const std::string text =
            std::string(kAmbient) + "L 0,5,0 1 255,255,255\nsp 0,0,9 1 255,255,255\n" + c[0];
        try {
            (void)parse_scene(text, "zero.rt");
            ADD_FAILURE() << "accepted: " << c[0];
        } catch (const SceneError& e) {
            EXPECT_NE(std::string(e.what()).find(std::string("zero.rt:") + c[1]), std::string::npos)
                << e.what();
        }
    }
    // A scene built in code with a zero camera direction still gives finite rays (it looks down +z).
    Camera cam;
    cam.direction = Vec3(0);
    const CameraBasis basis = make_camera_basis(cam, 8, 8);
    EXPECT_EQ(basis.forward, Vec3(0, 0, 1));
    EXPECT_TRUE(hard::finite(primary_ray(basis, 3, 3).direction));
}

TEST(HardDegenerate, FieldOfViewNearZeroAndNear180) {
    for (const char* fov : {"0.000001", "0.01", "179.99", "179.999999"}) {
        const Scene s =
            hard::parse(std::string(kAmbient) + "C 0,0,-5 0,0,1 " + fov +
                        "\nL 3,3,-3 1 255,255,255\nsp 0,0,0 2 255,255,255\npl 0,-1,0 0,1,0 255,255,255\n");
        expect_finite(s, fov);
    }
    // At a tiny field of view every pixel sees the sphere's centre: one uniform colour.
    const Scene narrow = hard::parse(
        std::string(kAmbient) + "C 0,0,-5 0,0,1 0.000001\nL 0,0,-9 1 255,255,255\nsp 0,0,0 2 255,255,255\n");
    const Image img = hard::render(narrow, small());
    for (std::size_t i = 0; i < img.rgb.size(); ++i) ASSERT_EQ(img.rgb[i], img.rgb[0]);
    EXPECT_GT(img.rgb[0], 51);
}

TEST(HardDegenerate, ObjectsOfSizeNearZeroRenderWithoutNaN) {
    const Scene s =
        hard::parse(std::string(kAmbient) +
                    "C 0,0,-2 0,0,1 0.0001\nL 3,3,-3 1 255,255,255\n"
                    "sp 0,0,0 0.000001 255,255,255\ncy 0.0000001,0,0 0,1,0 0.000001 0.000001 255,255,255\n"
                    "co -0.0000001,0,0 0,0,1 0.000001 0.0000001 255,255,255\n"
                    "pl 0,0,1 0,0,1 255,255,255\n");
    expect_finite(s, "tiny objects");
}

}  // namespace
}  // namespace rt
