// The Embree renderer a user of Embree would write for our scenes, as rt-bench's "Embree at its
// best" (EmbreeConfig::float_shading): the shapes in flat float arrays of its own, user geometry
// with tight float callbacks, rtcIntersect16 on 4 x 4 pixel blocks, each pixel's shadow samples
// through rtcOccluded16, and its own float Phong shading with the formulas of docs/lighting.md
// (ambient, diffuse, fast_pow32 specular, the seed sampler's disc, the bias along the normal).
// Its images differ from ours by float rounding (docs/performance.md says by how much); it draws
// no checkers or bump maps.
#pragma once

#include <embree3/rtcore.h>

#include <memory>
#include <vector>

#include "image/image.h"
#include "lighting/prepared_scene.h"
#include "render/render.h"

namespace rtbench {

// Flat float arrays, one entry per shape of a kind, and the unit colours by kind.
struct FloatScene {
    struct Sphere {
        float x, y, z, radius_sq;
    };
    struct Plane {
        float px, py, pz, nx, ny, nz;
    };
    struct Cylinder {  // centre, unit axis
        float cx, cy, cz, ax, ay, az, radius_sq, half_height;
    };
    struct Cone {  // apex, unit axis (from the base to the apex), 1 + (radius / height)^2
        float px, py, pz, ax, ay, az, radius_sq, height, k2, slope;
    };
    struct Light {
        float x, y, z, r, g, b;  // its unit colour; the frame gives its brightness
    };
    std::vector<Sphere> spheres;
    std::vector<Plane> planes;
    std::vector<Cylinder> cylinders;
    std::vector<Cone> cones;
    std::vector<float> colors[4];  // r, g, b per shape, by rt::ShapeKind
    std::vector<Light> lights;
    unsigned geometry[4] = {RTC_INVALID_GEOMETRY_ID, RTC_INVALID_GEOMETRY_ID, RTC_INVALID_GEOMETRY_ID,
                            RTC_INVALID_GEOMETRY_ID};  // Embree's id of each kind's geometry
};

// The float copy of `lit`'s shapes, looks and lights, its shapes attached to `scene` (not yet
// committed) as user geometry of `quality`. Throws std::runtime_error for a scene with checkers
// or bump maps.
std::unique_ptr<FloatScene> attach_float_scene(RTCDevice device, RTCScene scene, const rt::PreparedScene& lit,
                                               RTCBuildQuality quality);

// Renders `job` (its camera, lights and settings) into `image` on `threads` threads.
void render_float(const FloatScene& fs, RTCScene scene, const rt::FrameJob& job, int threads,
                  rt::Image& image);

}  // namespace rtbench
