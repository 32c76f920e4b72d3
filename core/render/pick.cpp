#include "render/pick.h"

#include <algorithm>
#include <cmath>

#include "accel/traversal.h"

namespace rt {

namespace {

struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
};

// The pixels an object's box can cover, or the whole image when the box reaches behind the camera
// (or the object is a plane, which has no box).
PixelRect screen_bounds(const Accel& accel, const CameraBasis& cam, PrimId prim) {
    const PixelRect all{0, 0, cam.width, cam.height};
    if (prim.kind == ShapeKind::plane || accel.bounded.empty()) return all;
    const Aabb box = bounds_of(accel, prim);
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p((corner & 1) ? box.hi.x : box.lo.x, (corner & 2) ? box.hi.y : box.lo.y,
                     (corner & 4) ? box.hi.z : box.lo.z);
        double px = 0, py = 0;
        if (!project_point(cam, p, px, py)) return all;
        x0 = std::min(x0, px), y0 = std::min(y0, py), x1 = std::max(x1, px), y1 = std::max(y1, py);
    }
    // One pixel of margin: a pixel whose centre is just outside the box's outline can still see it.
    auto clamp_to = [](double v, int hi) { return int(std::clamp(v, 0.0, double(hi))); };
    return {clamp_to(std::floor(x0) - 1, cam.width), clamp_to(std::floor(y0) - 1, cam.height),
            clamp_to(std::ceil(x1) + 1, cam.width), clamp_to(std::ceil(y1) + 1, cam.height)};
}

}  // namespace

bool project_point(const CameraBasis& cam, const Vec3& point, double& px, double& py) {
    const Vec3 d = point - cam.position;
    const double z = glm::dot(d, cam.forward);
    if (!(z > 1e-12 * (1.0 + glm::length(d)))) return false;
    // The inverse of primary_ray: sx = 2 (x + 0.5) / W - 1, sy = 1 - 2 (y + 0.5) / H.
    const double sx = glm::dot(d, cam.right) / (z * cam.tan_x);
    const double sy = glm::dot(d, cam.up) / (z * cam.tan_y);
    px = (sx + 1.0) * 0.5 * cam.width;
    py = (1.0 - sy) * 0.5 * cam.height;
    return std::isfinite(px) && std::isfinite(py);
}

SceneItem pick(const PreparedScene& scene, const Camera& camera, int width, int height, int x, int y,
               double light_radius_px) {
    if (width <= 0 || height <= 0 || x < 0 || y < 0 || x >= width || y >= height) return {};
    const CameraBasis cam = make_camera_basis(camera, width, height);
    const Ray ray = primary_ray(cam, x, y);
    Hit hit;
    const bool found = closest_hit(scene.accel, ray, 0.0, kInfinity, hit);

    // Lights are points: the nearest one (in pixels) drawn within the radius wins over the surface
    // behind it.
    SceneItem best;
    double best_d2 = light_radius_px * light_radius_px;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        double px = 0, py = 0;
        if (!project_point(cam, scene.lights[i].position, px, py)) continue;
        const double dx = px - (x + 0.5), dy = py - (y + 0.5);
        const double d2 = dx * dx + dy * dy;
        const double depth = glm::length(scene.lights[i].position - cam.position);
        if (d2 <= best_d2 && (!found || depth < hit.t)) {
            best = {ItemKind::light, i};
            best_d2 = d2;
        }
    }
    if (best.kind != ItemKind::none) return best;
    return found ? item_of(hit.prim) : SceneItem{};
}

SelectionMask selection_mask(const PreparedScene& scene, const Camera& camera, int width, int height,
                             SceneItem item) {
    SelectionMask mask;
    if (width <= 0 || height <= 0 || !is_object(item.kind) ||
        item.index >= PreparedScene::looks_of_kind(scene, shape_kind(item.kind)).size())
        return mask;
    mask.width = width;
    mask.height = height;
    mask.pixels.assign(std::size_t(width) * std::size_t(height), 0);
    const CameraBasis cam = make_camera_basis(camera, width, height);
    const PrimId prim = prim_of(item);
    const PixelRect r = screen_bounds(scene.accel, cam, prim);
    for (int y = r.y0; y < r.y1; ++y) {
        for (int x = r.x0; x < r.x1; ++x) {
            Hit hit;
            if (closest_hit(scene.accel, primary_ray(cam, x, y), 0.0, kInfinity, hit) && hit.prim == prim)
                mask.pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)] = 255;
        }
    }
    return mask;
}

}  // namespace rt
