// The apex of a cone seen along its axis: where the normal is undefined the
// point shades like its neighbourhood, with no one-pixel dot, at several scales and offsets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/intersect.h"
#include "hard_support.h"

namespace rt {
namespace {

using hard::transformed;

// The normal near and at the apex is a side normal: at the side's angle to the axis (slope 1/2:
// n.axis = 1 / sqrt(5)), whatever tiny offset from the apex rounding leaves in the hit point.
TEST(HardConeApex, NormalNearTheApexIsASideNormal) {
    const ConeShape c = make_shape(Cone{Vec3(0, 0, 0), Vec3(0, 1, 0), 2.0, 2.0, {}, {}});  // apex (0,1,0)
    for (const Vec3& off : {Vec3(0), Vec3(0, 1e-17, 0), Vec3(0, -1e-17, 0), Vec3(1e-17, -2e-17, 3e-17),
                            Vec3(-1e-300, 0, 0), Vec3(0.3, -0.6, 0)}) {
        const Vec3 n = outward_normal(c, ShapePart::side, c.apex + off);
        EXPECT_NEAR(glm::length(n), 1.0, 1e-15);
        EXPECT_NEAR(glm::dot(n, c.axis), 1.0 / std::sqrt(5.0), 1e-15)
            << off.x << "," << off.y << "," << off.z;
    }
}

// A cone pointing at the camera, whose forward ray (the centre pixel of an odd-sized image)
// passes through the apex. Metric (neighbourhood range): the apex pixel's grey level lies within
// the range of its 8 neighbours', widened by 2 levels (a neighbour ring samples the side's normals
// every 45 degrees; the apex may take one between them). Before, the apex's normal came out along
// the axis: with the light on the axis it showed 255 against 115 all around.
TEST(HardConeApex, ApexSeenAlongTheAxisShadesLikeItsNeighbourhood) {
    const char* const lights[] = {"0,0,-30", "6,4,-12", "-9,-3,-5", "0,12,-2"};
    for (const char* light : lights) {
        const Scene base = hard::parse(std::string("A 0.1 255,255,255\nC 0,0,-12 0,0,1 20\nL ") + light +
                                       " 0.9 255,255,255\nco 0,0,0 0,0,-1 6 6 230,230,230\n");
        for (const auto& [scale, shift] : {std::pair{1.0, Vec3(0)}, std::pair{1e-3, Vec3(0)},
                                           std::pair{1e4, Vec3(0)}, std::pair{1.0, Vec3(1e5, 1e5, -1e5)}}) {
            RenderSettings s;
            s.width = s.height = 101;  // the centre pixel's ray is the camera's forward ray
            s.samples = 4;
            s.radius = 0.0;
            const Image img = hard::render(transformed(base, scale, shift), s);
            const int apex = hard::grey(img, 50, 50);
            int lo = 3 * 255, hi = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    if (!dx && !dy) continue;
                    lo = std::min(lo, hard::grey(img, 50 + dx, 50 + dy));
                    hi = std::max(hi, hard::grey(img, 50 + dx, 50 + dy));
                }
            ASSERT_GT(hi, 3 * 30) << light;  // the cone is lit there
            EXPECT_GE(apex, lo - 2 * 3) << light << " scale " << scale << " shift " << shift.x;
            EXPECT_LE(apex, hi + 2 * 3) << light << " scale " << scale << " shift " << shift.x;
        }
    }
}

}  // namespace
}  // namespace rt
