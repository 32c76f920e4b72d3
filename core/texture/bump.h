// Bump mapping of the original miniRT program: a height map tilts the shading normal.
#pragma once

#include "scene/scene.h"
#include "texture/height_map.h"

namespace rt {

struct TexCoord {
    double u = 0.0, v = 0.0;
};

// Sphere: the checker's (u, v) in [0,1], one wrap around the sphere.
TexCoord bump_uv_sphere(const Vec3& point, const Vec3& center);

// Other objects: `local` = P - C (cylinder, cone) or P (plane); with T = get_tangent(normal),
// uv = 0.5 * (local . T, local . (normal x T)): the texture repeats every 2 world units.
TexCoord bump_uv_planar(const Vec3& local, const Vec3& normal);

// n' = normalize(n + T du + B dv), T = get_tangent(n), B = n x T, with forward differences
// du = h(px+1, py) - h(px, py), dv = h(px, py+1) - h(px, py) at px = floor(u W) mod W,
// py = floor(v H) mod H.
Vec3 bump_perturb_normal(const HeightMap& map, TexCoord uv, const Vec3& normal);

}  // namespace rt
