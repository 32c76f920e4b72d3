#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/lanes.h"

namespace rt {

CameraBasis make_camera_basis(const Camera& camera, int width, int height) {
    CameraBasis c;
    c.position = camera.position;
    // The parser rejects a zero direction; a scene built in code with one looks down +z rather
    // than filling the image with NaN.
    const double len = glm::length(camera.direction);
    c.forward = len > 0.0 && std::isfinite(len) ? camera.direction / len : Vec3(0, 0, 1);
    const Vec3 world_up = std::abs(c.forward.y) > 0.9999 ? Vec3(0, 0, 1) : Vec3(0, 1, 0);
    c.right = glm::normalize(glm::cross(c.forward, world_up));
    c.up = glm::cross(c.right, c.forward);
    c.tan_x = std::tan(camera.fov_degrees * std::numbers::pi / 360.0);
    c.tan_y = c.tan_x * double(std::max(height, 1)) / double(std::max(width, 1));
    c.width = std::max(width, 1);
    c.height = std::max(height, 1);
    return c;
}

void primary_directions(const CameraBasis& cam, const int* xs, int count, int y, Vec3* out) {
    const double sy = 1.0 - 2.0 * (double(y) + 0.5) / double(cam.height);
    const double up_x = cam.up.x * (sy * cam.tan_y), up_y = cam.up.y * (sy * cam.tan_y),
                 up_z = cam.up.z * (sy * cam.tan_y);
    for (int start = 0; start < count; start += 4) {
        const int n = std::min(4, count - start);
        Lanes4 x;
        for (int k = 0; k < 4; ++k) x[k] = double(xs[start + std::min(k, n - 1)]);
        // primary_ray's arithmetic in glm's order: d = (forward + right s_x) + up s_y, then
        // d (1 / |d|) with |d|^2 = (x^2 + y^2) + z^2.
        const Lanes4 s = (2.0 * (x + 0.5) / double(cam.width) - 1.0) * cam.tan_x;
        const Lanes4 dx = (cam.forward.x + cam.right.x * s) + up_x,
                     dy = (cam.forward.y + cam.right.y * s) + up_y,
                     dz = (cam.forward.z + cam.right.z * s) + up_z;
        const Lanes4 inv_len = 1.0 / sqrt_lanes((dx * dx + dy * dy) + dz * dz);
        for (int k = 0; k < n; ++k)
            out[start + k] = Vec3(dx[k] * inv_len[k], dy[k] * inv_len[k], dz[k] * inv_len[k]);
    }
}

Ray primary_ray(const CameraBasis& cam, int x, int y) {
    Ray ray{cam.position, Vec3(0.0)};
    primary_directions(cam, &x, 1, y, &ray.direction);
    return ray;
}

}  // namespace rt
