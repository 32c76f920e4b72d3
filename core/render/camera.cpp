#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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

Ray primary_ray(const CameraBasis& cam, int x, int y) {
    const double sx = 2.0 * (double(x) + 0.5) / double(cam.width) - 1.0;
    const double sy = 1.0 - 2.0 * (double(y) + 0.5) / double(cam.height);
    const Vec3 d = cam.forward + cam.right * (sx * cam.tan_x) + cam.up * (sy * cam.tan_y);
    return Ray{cam.position, glm::normalize(d)};
}

}  // namespace rt
