// The plain renderer that the fast one is checked against: for every pixel, the camera's primary
// ray tested against every shape, then apply_lighting, whose shadow rays are tested one at a time
// against every shape (is_in_shadow per LUT sample per light). No BVH, pools, caches, tiles or
// lanes: the image the optimised renderer (render_image, the progressive passes) must reproduce.
// It costs pixels x (shapes + lights x samples x shapes) ray tests: use it on small images.
#pragma once

#include "render/render.h"

namespace rt {

// The same image as render_image(scene, camera, settings) should give (settings.threads unused).
Image render_reference(const LitScene& scene, const Camera& camera, const RenderSettings& settings);

}  // namespace rt
