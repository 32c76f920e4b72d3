// The pinhole camera of the .rt format: a horizontal field of view, rays through pixel centres
// (docs/lighting.md, "From the camera to the hit").
#pragma once

#include "geometry/ray.h"

namespace rt {

struct CameraBasis {
    Vec3 position{0.0};
    Vec3 forward{0.0, 0.0, 1.0};
    Vec3 right{-1.0, 0.0, 0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double tan_x = 1.0;  // tan(fov / 2)
    double tan_y = 1.0;  // tan_x * height / width
    int width = 1;
    int height = 1;
};

// right = normalize(dir x (0,1,0)), or normalize(dir x (0,0,1)) when |dir.y| > 0.9999 (looking
// straight up or down); up = right x dir. Looking down +z, screen right is -x.
CameraBasis make_camera_basis(const Camera& camera, int width, int height);

// The ray through the centre of pixel (x, y); y = 0 is the top row.
Ray primary_ray(const CameraBasis& cam, int x, int y);
// The unit directions of primary_ray for pixels (xs[i], y), i < count: four per SIMD block.
void primary_directions(const CameraBasis& cam, const int* xs, int count, int y, Vec3* out);

}  // namespace rt
