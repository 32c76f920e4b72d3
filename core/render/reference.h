// The plain renderer that the fast one is checked against: for every pixel, the camera's primary
// ray tested against every shape, then apply_lighting, whose shadow rays are tested one at a time
// against every shape (is_in_shadow per LUT sample per light). No BVH, pools, caches, tiles or
// lanes: the image the optimised renderer (render_image, the progressive passes) must reproduce.
// It costs pixels x (shapes + lights x samples x shapes) ray tests: use it on small images.
#pragma once

#include "render/render.h"

namespace rt {

// The same image as render_image(scene, camera, settings) should give (settings.threads unused).
Image render_reference(const PreparedScene& scene, const Camera& camera, const RenderSettings& settings);

// What the reference computes at pixel (x, y), for the pixel inspector's tests: its own closest
// hit, and per light the Phong terms written out with glm (n.l, r = 2 (n.l) n - l, the specular
// fast_pow32(max(0, r.v)) * 0.5), the shadow offset and calculate_shadow_factor's blocked fraction
// (without an error target), and the pixel's colour from apply_lighting.
struct ReferencePixel {
    bool hit = false;
    PrimId prim;
    Vec3 point{0.0}, normal{0.0};
    double distance = 0.0;
    std::vector<double> diffuse, specular, offset, shadow;
    Vec3 color{0.0};
};
ReferencePixel reference_pixel(const PreparedScene& scene, const Camera& camera,
                               const RenderSettings& settings, int x, int y);

}  // namespace rt
