// Picking: which scene item the camera ray through a pixel sees, found with the renderer's own
// primary ray and closest-hit query, and the pixel mask of one object for the selection overlay.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lighting/prepared_scene.h"
#include "render/camera.h"
#include "scene/scene_item.h"

namespace rt {

// Where a world point lands on the screen, in pixel units (pixel (x, y) has its centre at
// x + 0.5, y + 0.5); false when the point is not in front of the camera.
bool project_point(const CameraBasis& camera, const Vec3& point, double& px, double& py);

// The item seen through pixel (x, y) of a width x height image: a light whose projected centre
// lies within `light_radius_px` pixels and in front of the nearest surface, else the object the
// pixel's primary ray hits first, else none.
SceneItem pick(const PreparedScene& scene, const Camera& camera, int width, int height, int x, int y,
               double light_radius_px = 0.0);

// One byte per pixel (row 0 at the top): 255 where the pixel's primary ray hits `item` first,
// else 0. Only pixels inside the object's projected bounds are traced (planes: all of them).
// Lights, the camera and the ambient give an empty mask.
struct SelectionMask {
    int width = 0, height = 0;
    std::vector<std::uint8_t> pixels;
    bool empty() const { return pixels.empty(); }
};

SelectionMask selection_mask(const PreparedScene& scene, const Camera& camera, int width, int height,
                             SceneItem item);

}  // namespace rt
