#include "lighting/lighting.h"

#include "lighting/lighting_utils.h"
#include "lighting/shadow_calc.h"
#include "texture/bump.h"
#include "texture/checker.h"

namespace rt {
namespace {

using glm::dot;

// The checker hook: which of the two colours the pattern shows at the hit. Not inlined, so that
// the common case (no checker, no bump map) stays a branch in prepare_lighting.
[[gnu::noinline]] bool checker_odd(const Accel& accel, const SurfaceHit& hit) {
    const std::uint32_t i = hit.prim.index;
    switch (hit.prim.kind) {
        case ShapeKind::sphere:
            return checker_sphere(hit.point, accel.spheres[i].center);
        case ShapeKind::plane:
            return checker_plane(hit.point, accel.planes[i].normal);
        case ShapeKind::cylinder: {
            const CylinderShape& c = accel.cylinders[i];
            return checker_body(hit.point, c.center, c.axis, c.radius);
        }
        case ShapeKind::cone:
            break;
    }
    const ConeShape& c = accel.cones[i];
    return checker_body(hit.point, c.center, c.axis, c.radius);
}

// The bump hook: the shading normal tilted by the height map.
[[gnu::noinline]] Vec3 bumped_normal(const LitScene& scene, const SurfaceLook& look, const SurfaceHit& hit) {
    const Accel& accel = scene.accel;
    const std::uint32_t i = hit.prim.index;
    TexCoord uv;
    switch (hit.prim.kind) {
        case ShapeKind::sphere:
            uv = bump_uv_sphere(hit.point, accel.spheres[i].center);
            break;
        case ShapeKind::plane:
            uv = bump_uv_planar(hit.point, hit.normal);
            break;
        case ShapeKind::cylinder:
            uv = bump_uv_planar(hit.point - accel.cylinders[i].center, hit.normal);
            break;
        case ShapeKind::cone:
            uv = bump_uv_planar(hit.point - accel.cones[i].center, hit.normal);
            break;
    }
    return bump_perturb_normal(scene.height_maps[std::size_t(look.bump_map)], uv, hit.normal);
}

Vec3 geometric_normal(const Accel& accel, const Hit& hit, const Vec3& p) {
    const std::uint32_t i = hit.prim.index;
    switch (hit.prim.kind) {
        case ShapeKind::sphere:
            return outward_normal(accel.spheres[i], p);
        case ShapeKind::plane:
            return accel.planes[i].normal;
        case ShapeKind::cylinder:
            return outward_normal(accel.cylinders[i], hit.part, p);
        case ShapeKind::cone:
            break;
    }
    return outward_normal(accel.cones[i], hit.part, p);
}

}  // namespace

LightingSettings make_lighting_settings(const LitScene& scene, Sampler sampler, int samples, double radius,
                                        double base_bias, double brightness_scale) {
    LightingSettings s;
    s.shadow = make_shadow_config(sampler, samples, int(scene.lights.size()), radius, base_bias);
    for (const auto& l : scene.lights) s.brightness.push_back(l.brightness * brightness_scale);
    s.ambient_ratio = scene.ambient_ratio;
    return s;
}

SurfaceHit make_surface_hit(const Accel& accel, const Ray& ray, const Hit& hit) {
    SurfaceHit s;
    s.point = ray.origin + ray.direction * hit.t;
    s.normal = facing(geometric_normal(accel, hit, s.point), ray.direction);
    s.view_dir = -ray.direction;
    s.prim = hit.prim;
    s.part = hit.part;
    return s;
}

Vec3 surface_color(const LitScene& scene, const SurfaceHit& hit) {
    const SurfaceLook& look = scene.look(hit.prim);
    return look.has_checker && checker_odd(scene.accel, hit) ? look.checker_color : look.color;
}

Vec3 shading_normal(const LitScene& scene, const SurfaceHit& hit) {
    const SurfaceLook& look = scene.look(hit.prim);
    return look.bump_map >= 0 ? bumped_normal(scene, look, hit) : hit.normal;
}

Vec3 prepare_lighting(const LitScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                      LightTerm* terms) {
    const Vec3 n = shading_normal(scene, hit);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Vec3 l = glm::normalize(scene.lights[i].position - hit.point);
        const double n_dot_l = dot(n, l);
        LightTerm& term = terms[i];
        term.lit = n_dot_l > 0.0 && settings.brightness[i] > 0.0;
        if (!term.lit) continue;
        const Vec3 r = 2.0 * n_dot_l * n - l;
        term.weight = n_dot_l + fast_pow32(std::max(0.0, dot(r, hit.view_dir))) * 0.5;
        term.origin = shadow_ray_origin(hit.point, hit.normal,
                                        calculate_shadow_bias(settings.shadow.base_bias, n_dot_l,
                                                              scene.bias_unit, scene.coordinate_scale));
    }
    return surface_color(scene, hit);
}

Vec3 combine_lighting(const LitScene& scene, const LightingSettings& settings, const Vec3& color,
                      const LightTerm* terms, const double* shadows) {
    Vec3 direct(0.0);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (!terms[i].lit || shadows[i] >= 1.0) continue;
        direct += terms[i].weight * (1.0 - shadows[i]) * settings.brightness[i] * scene.lights[i].color;
    }
    return clamp_color(color * (settings.ambient_ratio * scene.ambient_color + direct));
}

Vec3 apply_lighting(const LitScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                    std::uint64_t& shadow_rays, std::uint32_t pixel) {
    thread_local std::vector<LightTerm> terms;
    thread_local std::vector<double> shadows;
    terms.resize(scene.lights.size());
    shadows.assign(scene.lights.size(), 0.0);
    const Vec3 color = prepare_lighting(scene, settings, hit, terms.data());
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        if (terms[i].lit) {
            shadows[i] = calculate_shadow_factor(scene.accel, terms[i].origin, scene.lights[i].position,
                                                 settings.shadow, shadow_rays, pixel);
        }
    }
    return combine_lighting(scene, settings, color, terms.data(), shadows.data());
}

}  // namespace rt
