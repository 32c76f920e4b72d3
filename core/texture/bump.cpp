// Bump mapping, exactly as the original miniRT program perturbs the shading normal.
#include "texture/bump.h"

#include <cmath>
#include <glm/geometric.hpp>

#include "texture/checker.h"

namespace rt {

namespace {

// floor(t * size) mod size, possibly negative (HeightMap::at wraps those). fmod first keeps the
// float-to-int conversion in range; non-finite coordinates fall back to texel 0.
int texel_index(double t, int size) {
    const double x = std::floor(t * double(size));
    if (!std::isfinite(x)) return 0;
    return static_cast<int>(std::fmod(x, double(size)));
}

bool usable(const HeightMap& map) {
    return map.width > 0 && map.height > 0 &&
           map.heights.size() == std::size_t(map.width) * std::size_t(map.height);
}

}  // namespace

TexCoord bump_uv_sphere(const Vec3& point, const Vec3& center) {
    const glm::dvec2 uv = sphere_uv(point, center);
    return {uv.x, uv.y};
}

TexCoord bump_uv_planar(const Vec3& local, const Vec3& normal) {
    const Vec3 t = get_tangent(normal);
    return {0.5 * glm::dot(local, t), 0.5 * glm::dot(local, glm::cross(normal, t))};
}

Vec3 bump_perturb_normal(const HeightMap& map, TexCoord uv, const Vec3& normal) {
    if (!usable(map)) return normal;
    const int px = texel_index(uv.u, map.width);
    const int py = texel_index(uv.v, map.height);
    const double h = map.at(px, py);
    const double du = map.at(px + 1, py) - h;
    const double dv = map.at(px, py + 1) - h;
    if (du == 0.0 && dv == 0.0) return normal;  // flat: keep the normal bit-exact, no renormalising drift

    const Vec3 t = get_tangent(normal);
    const Vec3 b = glm::cross(normal, t);
    const Vec3 perturbed = normal + t * du + b * dv;
    const double len = glm::length(perturbed);
    if (!(len > 0.0) || !std::isfinite(len)) return normal;  // degenerate: keep the geometric normal
    return glm::normalize(perturbed);
}

}  // namespace rt
