// Precision of intersections: tiny and huge spheres render without holes or
// rings, tangent / parallel / axial / apex / rim rays give no NaN or infinity anywhere in the
// image, and coincident planes do not flicker from pixel to pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "geometry/intersect.h"
#include "hard_support.h"

namespace rt {
namespace {

RenderSettings small(int w = 160, int h = 120) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.samples = 4;
    return s;
}

// Pixels of the image whose centre ray should hit a sphere of radius r at distance `dist`
// straight ahead (with a margin of one pixel either way for rounding at the silhouette).
TEST(HardPrecision, TinySphereFromAHundredUnitsHasNoHolesOrRings) {
    // Radius 1e-4, 100 units away, a field of view that makes it about 120 pixels across.
    const double r = 1e-4, dist = 100.0, fov = 2.0 * std::atan(1.6e-6) * 180.0 / 3.14159265358979323846;
    const std::string text = "A 0.1 255,255,255\nC 0,0,-100 0,0,1 " + std::to_string(fov) +
                             "\nL -10,10,-100 1 255,255,255\nsp 0,0,0 0.0002 255,255,255\n";
    Scene scene = hard::parse(text);
    const RenderSettings s = small(160, 160);
    const Image img = hard::render(scene, s);
    hard::dump(img, "tiny-sphere");
    const CameraBasis cam = make_camera_basis(scene.camera, s.width, s.height);
    const SphereShape sphere = make_shape(scene.spheres[0]);
    long inside = 0, holes = 0, rings = 0;
    for (int y = 1; y + 1 < s.height; ++y) {
        for (int x = 1; x + 1 < s.width; ++x) {
            const Ray ray = primary_ray(cam, x, y);
            // Exact geometry: distance of the centre from the ray line.
            const Vec3 f = sphere.center - ray.origin;
            const Vec3 off = f - ray.direction * glm::dot(f, ray.direction);
            const double miss = glm::length(off) / r;
            if (miss > 0.98) continue;  // leave the silhouette out
            ++inside;
            const int v = hard::grey(img, x, y);
            holes += v == 0;
            // Lambert shading varies smoothly: a neighbour may differ by a few levels, never a jump.
            if (miss > 0.95) continue;  // its neighbours may lie outside
            for (int dx : {-1, 1})
                if (std::abs(v - hard::grey(img, x + dx, y)) > 3 * 24) {
                    ++rings;
                    if (std::getenv("RT_HARD_DUMP"))
                        std::printf("[ info ] ring at %d,%d (%.3f)\n", x, y, miss);
                }
        }
    }
    EXPECT_GT(inside, 7000);
    EXPECT_EQ(holes, 0);
    EXPECT_EQ(rings, 0);
    (void)dist;
}

TEST(HardPrecision, HugeSphereAsAGroundMatchesAPlane) {
    // The top of a sphere of radius 1e6 at y = 0 is a plane to within 0.01 over the 140 units seen.
    const std::string head = "A 0.2 255,255,255\nC 0,2,-10 0,-0.2,1 70\nL -20,30,-10 0.8 255,255,255\n";
    const Scene ground = hard::parse(head + "sp 0,-1000000,0 2000000 200,200,200\nsp 0,1,5 2 200,40,40\n");
    const Scene plane = hard::parse(head + "pl 0,0,0 0,1,0 200,200,200\nsp 0,1,5 2 200,40,40\n");
    const Image a = hard::render(ground, small(320, 200));
    const Image b = hard::render(plane, small(320, 200));
    long holes = 0;
    for (int y = 110; y < 200; ++y)  // well below the horizon
        for (int x = 0; x < 320; ++x) holes += hard::grey(a, x, y) == 0;
    EXPECT_EQ(holes, 0);
    EXPECT_GE(hard::fraction_within(a, b, 3), 0.99);
    EXPECT_EQ(hard::dark_speckles(a, hard::prim_map(ground, small(320, 200))), 0);
}

TEST(HardPrecision, HugeSphereSingleRaysAreExact) {
    // A vertical ray onto the top of the ground sphere, from 2 units up: t = 2 to rounding.
    const SphereShape s = make_shape(Sphere{Vec3(0, -1e6, 0), 2e6, {}, {}});
    double t = 0;
    ASSERT_TRUE(intersect(s, Ray{Vec3(3, 2, 7), Vec3(0, -1, 0)}, 0.0, kInfinity, t));
    EXPECT_NEAR(t, 2.0 + (1e6 - std::sqrt(1e12 - 58.0)), 1e-9);
    // Grazing: a horizontal ray at height 1e-3 leaves the sphere's top... it misses at y = +1e-3.
    EXPECT_FALSE(intersect(s, Ray{Vec3(-100, 1e-3, 0), Vec3(1, 0, 0)}, 0.0, kInfinity, t));
    EXPECT_TRUE(intersect(s, Ray{Vec3(-100, -1e-3, 0), Vec3(1, 0, 0)}, 0.0, kInfinity, t));
}

// Scenes whose primary or shadow rays are tangent, parallel, axial or through an apex or a rim.
struct Degenerate {
    const char* name;
    const char* objects;
    const char* camera;
};
const Degenerate kDegenerate[] = {
    // Rays along the horizontal line y = 1 graze the sphere's top; the light sits on that line too.
    {"tangent to a sphere", "sp 0,0,5 2 255,255,255\nL 0,1,20 1 255,255,255\n", "C 0,1,-5 0,0,1 1"},
    {"tangent, wide view", "sp 0,0,5 2 255,255,255\nL -10,1,5 1 255,255,255\n", "C 0,1,-5 0,0,1 90"},
    // The camera in the plane: every ray is parallel to it.
    {"parallel to a plane", "pl 0,0,0 0,1,0 255,255,255\nsp 0,0,4 1 255,255,255\nL 0,0,-3 1 255,255,255\n",
     "C 0,0,-5 0,0,1 90"},
    {"light in the plane", "pl 0,0,0 0,1,0 255,255,255\nL 3,0,2 1 255,255,255\n", "C 0,3,-5 0,-0.5,1 90"},
    // Looking down a cylinder's and a cone's axis; the centre ray runs along it and through the apex.
    {"along a cylinder axis", "cy 0,0,5 0,0,1 2 4 255,255,255\nL 0,0,-10 1 255,255,255\n",
     "C 0,0,-5 0,0,1 60"},
    {"inside a cylinder, on its axis", "cy 0,0,0 0,0,1 2 40 255,255,255\nL 0,0,5 1 255,255,255\n",
     "C 0,0,0 0,0,1 120"},
    {"along a cone axis, through the apex", "co 0,0,5 0,0,-1 2 4 255,255,255\nL 0,0,-10 1 255,255,255\n",
     "C 0,0,-5 0,0,1 60"},
    {"from the cone's apex", "co 0,0,5 0,0,-1 2 4 255,255,255\nL 0,3,0 1 255,255,255\n", "C 0,0,3 0,0,1 120"},
    {"light at the cone's apex", "co 0,0,5 0,0,1 2 4 255,255,255\nL 0,0,7 1 255,255,255\n",
     "C 0,3,-5 0,-0.4,1 60"},
    // Cap rims seen edge-on: the camera in the plane of the top cap.
    {"cylinder cap rim", "cy 0,0,5 0,1,0 2 2 255,255,255\nL 5,5,0 1 255,255,255\n", "C 0,1,-5 0,0,1 40"},
    {"cone base rim", "co 0,0,5 0,1,0 2 2 255,255,255\nL 5,5,0 1 255,255,255\n", "C 0,-1,-5 0,0,1 40"},
    {"rim, light on the rim", "cy 0,0,5 0,1,0 2 2 255,255,255\nL 1,1,5 1 255,255,255\n",
     "C 0,3,-5 0,-0.4,1 60"},
};

TEST(HardPrecision, DegenerateRaysGiveNoNaNOrInfinityAnywhere) {
    for (const Degenerate& d : kDegenerate) {
        const Scene scene = hard::parse(std::string("A 0.1 255,255,255\n") + d.camera + "\n" + d.objects);
        for (Sampler sampler : {kDefaultSampler, Sampler::seed}) {
            RenderSettings s = small(161, 121);  // odd sizes: a pixel centre on the axis
            s.sampler = sampler;
            s.samples = 16;
            const hard::FiniteScan scan = hard::scan_finite(scene, s);
            EXPECT_EQ(scan.non_finite, 0) << d.name;
            EXPECT_GT(scan.hits, 0) << d.name;
            // And the rendered image exists (no crash) and matches one more render bit for bit.
            EXPECT_EQ(hard::render(scene, s), hard::render(scene, s)) << d.name;
        }
    }
}

// Neighbouring pixels (left and right) that both show a plane but not the same one.
long plane_changes(const Scene& scene, const RenderSettings& settings) {
    const std::vector<long long> ids = hard::prim_map(scene, settings);
    long changes = 0;
    for (int y = 0; y < settings.height; ++y)
        for (int x = 1; x < settings.width; ++x) {
            const long long a = ids[std::size_t(y * settings.width + x)],
                            b = ids[std::size_t(y * settings.width + x - 1)];
            changes += a >= 0 && b >= 0 && a != b;
        }
    return changes;
}

TEST(HardPrecision, CoincidentPlanesDoNotFlicker) {
    // The same plane written through different points on it and with its normal flipped: every
    // pixel must pick the same one of the pair, so the image has no pixel-to-pixel noise.
    struct Pair {
        const char *a, *b;
    };
    const Pair pairs[] = {
        {"pl 0,0,0 0,1,0", "pl 7,0,-3 0,-1,0"},
        {"pl 2,0,0 0.5,1,0", "pl 1.3,0.35,5 -0.5,-1,0"},
        {"pl 2,0,0 0.5,1,0", "pl 0.3,0.85,-2 0.5,1,0"},
        {"pl 0.3,0.85,-2 0.5,1,0", "pl 1.3,0.35,5 0.5,1,0"},
        {"pl 0.1,0.1,0.1 0.3,0.7,-0.2", "pl 0.5,0,0.35 -0.3,-0.7,0.2"},
    };
    for (const Pair& p : pairs) {
        for (bool swap : {false, true}) {
            const std::string first = std::string(swap ? p.b : p.a) + " 255,0,0\n";
            const std::string second = std::string(swap ? p.a : p.b) + " 0,0,255\n";
            const Scene scene = hard::parse(
                "A 0.2 255,255,255\nC 0,5,-10 0,-0.4,1 70\nL -5,10,-5 0.8 255,255,255\n" + first + second);
            EXPECT_EQ(plane_changes(scene, small(320, 200)), 0) << first << second;
            const Image img = hard::render(scene, small(320, 200));
            EXPECT_GT(img.pixel(160, 150)[0], img.pixel(160, 150)[2]) << "the first (red) plane is shown";
        }
    }
}

TEST(HardPrecision, CoincidentPlanesBuiltInCodeDoNotFlicker) {
    // Tilted planes given by two points on them that differ in their last bits (as two files, or
    // an edit, would write the same plane): still one plane per pixel, the same one everywhere.
    std::uint64_t state = 12345;
    auto uniform = [&]() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) * 0x1p-53 * 2.0 - 1.0;
    };
    Scene scene = hard::parse(
        "A 0.2 255,255,255\nC 0,5,-10 0,-0.4,1 70\nL -5,10,-5 0.8 255,255,255\n"
        "pl 0,0,0 0,1,0 255,0,0\npl 0,0,0 0,1,0 0,0,255\n");
    long flickering = 0;
    for (int i = 0; i < 12; ++i) {
        const Vec3 n = glm::normalize(Vec3(0.3 * uniform(), 1.0, 0.3 * uniform()));
        const Vec3 t = glm::normalize(glm::cross(n, Vec3(1, 0, 0)));
        const Vec3 a(uniform(), uniform(), uniform());
        scene.planes[0].point = a;
        scene.planes[0].normal = n;
        scene.planes[1].point = a + t * (3.0 * uniform()) + glm::cross(n, t) * (3.0 * uniform());
        scene.planes[1].normal = i % 2 ? -n : n;
        const long changes = plane_changes(scene, small(320, 200));
        flickering += changes > 0;
        EXPECT_EQ(changes, 0) << "pair " << i;
    }
    EXPECT_EQ(flickering, 0);
}

}  // namespace
}  // namespace rt
