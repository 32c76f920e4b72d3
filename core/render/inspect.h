// The pixel inspector: why a pixel looks as it does, with the renderer's own numbers. The pixel's
// primary hit, its surface, each light's Phong terms, its shadow ray origin and offset, and its
// shadow as the renderer counts it (the first samples, adaptive sampling's settlement, refinement
// to the error target), computed for that one pixel by the same functions the passes run, so the
// inspected colour is the rendered pixel's (tests/test_inspect.cpp holds both to the plain
// reference renderer). rt-render --inspect X,Y prints it as JSON; the window's tooltip shows it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/render.h"

namespace rt {

// One light at the inspected pixel.
struct LightInspection {
    bool reaches = false;     // n.l > 0 and the light is on: it adds light and casts shadow rays
    double diffuse = 0.0;     // n.l (with the shading normal)
    double specular = 0.0;    // fast_pow32(max(0, r.v)) * 0.5
    double brightness = 0.0;  // the light's, as the job renders it
    Vec3 origin{0.0};         // of the shadow rays
    double bias_offset =
        0.0;  // how far the origin lies off the surface (and the segments end before the light)
    bool occluders = false;  // some shape can block a shadow ray (else no ray is tested)
    int blocked = 0;         // of `samples` shadow samples of the set that gives the shadow
    int samples = 0;
    std::string set;      // which set: "first samples", "penumbra set", "refined"
    bool settled = true;  // the shadow is exact (no occluder, proven or rim-checked agreement)
    double error = 0.0;   // estimated, in 8-bit levels of the pixel's brightest channel (error target only)
    std::uint64_t shadow_rays = 0;  // cast for this light, as the renderer counts them
    double fraction() const { return samples ? double(blocked) / double(samples) : 0.0; }
};

struct PixelInspection {
    int x = 0, y = 0;
    bool hit = false;
    PrimId prim;
    ShapePart part = ShapePart::side;
    Vec3 point{0.0};
    Vec3 normal{0.0};          // geometric, facing the camera
    Vec3 shading_normal{0.0};  // with the bump map
    double distance = 0.0;     // from the camera
    Vec3 object_color{0.0};    // a unit colour, checker included
    Vec3 color{0.0};           // a unit colour, clamped: what the pixel shows
    double error = 0.0;        // estimated (error target), levels
    std::vector<LightInspection> lights;
};

// Pixel (x, y) of `job`'s image (0 <= x < width, 0 <= y < height of its settings).
PixelInspection inspect_pixel(const FrameJob& job, int x, int y);

}  // namespace rt
