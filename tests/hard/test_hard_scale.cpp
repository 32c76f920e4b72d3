// Scale invariance of the shadow offset: the same scene scaled by 1e-3 and 1e4,
// or moved 1e5 along each axis, renders the image of scale 1 at the default bias, and a plane lit
// at 1, 5 and 30 degrees shows no acne at any of those scales.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "hard_support.h"

namespace rt {
namespace {

using hard::transformed;

// Objects resting on a plane, so contact shadows are where a wrong offset shows first.
const char* const kContactScene = R"(A 0.1 255,255,255
C 0,6,-18 0,-0.3,1 60
L -10,15,-10 0.8 255,255,255
pl 0,0,0 0,1,0 230,230,230
sp 0,2,0 4 200,60,60
cy -5,1.5,3 0,1,0 2 3 60,200,60
co 5,1.5,2 0,1,0 3 3 60,60,200
sp 2.5,0.5,-3 1 220,220,60
)";

RenderSettings settings_at(double scale) {
    RenderSettings s;
    s.width = 320;
    s.height = 200;
    s.samples = 32;
    s.radius = 0.6 * scale;  // the light's disc is scene geometry; the bias stays the default
    return s;
}

TEST(HardScale, ScaledAndMovedScenesRenderTheImageOfScaleOne) {
    const Scene base = hard::parse(kContactScene);
    const Image reference = hard::render(base, settings_at(1.0));
    struct Case {
        const char* name;
        double scale;
        Vec3 shift;
    };
    const Case cases[] = {
        {"scale 1e-3", 1e-3, Vec3(0)},         {"scale 1e4", 1e4, Vec3(0)},
        {"moved 1e5 x", 1.0, Vec3(1e5, 0, 0)}, {"moved 1e5 y", 1.0, Vec3(0, 1e5, 0)},
        {"moved 1e5 z", 1.0, Vec3(0, 0, 1e5)},
    };
    for (const Case& c : cases) {
        const Scene scene = transformed(base, c.scale, c.shift);
        const Image img = hard::render(scene, settings_at(c.scale));
        EXPECT_GE(hard::fraction_within(img, reference, 1), 0.999) << c.name;
        hard::dump(img, std::string("scale-") + c.name);
        EXPECT_EQ(hard::dark_speckles(img, hard::prim_map(scene, settings_at(c.scale))), 0) << c.name;
    }
}

// A white plane under a light `degrees` above its horizon, seen from above, with two objects
// casting long shadows across it.
Scene grazing_scene(double degrees) {
    const double a = degrees * std::numbers::pi / 180.0;
    const double d = 60.0;
    std::string text = "A 0 255,255,255\nC 0,14,-14 0,-1,1 70\n";
    text += "L " + std::to_string(-d * std::cos(a)) + "," + std::to_string(d * std::sin(a)) +
            ",0 1 255,255,255\n";
    text += "pl 0,0,0 0,1,0 255,255,255\nsp -3,1,2 2 255,255,255\ncy 3,1,-2 0,1,0 1 2 255,255,255\n";
    return hard::parse(text);
}

TEST(HardScale, NoAcneOnAPlaneLitAtGrazingAnglesAtAnyScale) {
    for (double degrees : {1.0, 5.0, 30.0}) {
        const Scene base = grazing_scene(degrees);
        for (double scale : {1e-3, 1.0, 1e4}) {
            for (const Vec3& shift : {Vec3(0), Vec3(1e5, 1e5, 1e5)}) {
                if (scale != 1.0 && shift != Vec3(0)) continue;
                RenderSettings s = settings_at(scale);
                s.samples = 16;
                // Lit plane pixels near mid-grey, so that a dark speckle stands out.
                s.brightness = 0.5 / std::sin(degrees * std::numbers::pi / 180.0);
                for (double bias : {0.001, 0.0}) {  // 0: only the rounding floor holds the offset
                    s.bias = bias;
                    const Scene scene = transformed(base, scale, shift);
                    const Image img = hard::render(scene, s);
                    hard::dump(img, "acne-" + std::to_string(int(degrees)) + "-" + std::to_string(scale) +
                                        "-" + std::to_string(shift.x) + "-" + std::to_string(bias));
                    EXPECT_EQ(hard::dark_speckles(img, hard::prim_map(scene, s)), 0)
                        << degrees << " degrees, scale " << scale << ", shift " << shift.x << ", bias "
                        << bias;
                    // And the plane is lit where nothing can shade it (the near-left corner).
                    EXPECT_GT(hard::grey(img, 8, s.height - 8), 3 * 60) << degrees << " " << scale;
                }
            }
        }
    }
}

}  // namespace
}  // namespace rt
