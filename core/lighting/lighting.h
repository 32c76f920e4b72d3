// Phong lighting with soft shadows: the module rtpreview exists for (DESIGN §2).
#pragma once

#include "lighting/lighting_utils.h"
#include "lighting/lit_scene.h"
#include "lighting/shadow_calc.h"
#include "lighting/shadow_config.h"

#include <cstdint>
#include <vector>

namespace rt {

// What the lighting sliders set: shadows, the brightness of each light, the ambient ratio.
struct LightingSettings {
    ShadowConfig shadow;
    std::vector<double> brightness;  // one per light
    double ambient_ratio = 0.0;
};

// Settings that reproduce the file: its brightnesses scaled by `brightness_scale`, its ambient.
LightingSettings make_lighting_settings(const LitScene& scene, Sampler sampler, int samples, double radius,
                                        double base_bias, double brightness_scale = 1.0);

// A primary-ray hit as apply_lighting needs it.
struct SurfaceHit {
    Vec3 point{0.0};
    Vec3 normal{0.0};     // unit, facing the incoming ray
    Vec3 view_dir{0.0};   // unit, from the point toward the camera
    PrimId prim;
    ShapePart part = ShapePart::side;
};

SurfaceHit make_surface_hit(const Accel& accel, const Ray& ray, const Hit& hit);

// The two hooks of apply_lighting: the object's colour at the hit (checkerboard) and the
// shading normal (bump map); without a checker or a bump map they cost one branch each.
Vec3 surface_color(const LitScene& scene, const SurfaceHit& hit);
Vec3 shading_normal(const LitScene& scene, const SurfaceHit& hit);

// apply_lighting with the shadow factor of light i supplied by `shadow(i, origin, light_pos)`
// (0 lit .. 1 in shadow): the one-shot renderer computes all samples at once, the progressive
// one a slice per pass, and both share every other operation, so their results are identical.
template <class ShadowFactor>
Vec3 apply_lighting_with(const LitScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                         ShadowFactor&& shadow_factor);

// Colour of a hit point, linear and clamped to [0,1]. Adds the shadow rays cast to `shadow_rays`.
Vec3 apply_lighting(const LitScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                    std::uint64_t& shadow_rays);

template <class ShadowFactor>
Vec3 apply_lighting_with(const LitScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                         ShadowFactor&& shadow_factor) {
    const Vec3 color = surface_color(scene, hit);
    const Vec3 n = shading_normal(scene, hit);
    Vec3 direct(0.0);
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const LitLight& light = scene.lights[i];
        const Vec3 l = glm::normalize(light.position - hit.point);
        const double n_dot_l = glm::dot(n, l);
        if (n_dot_l <= 0.0 || settings.brightness[i] <= 0.0) continue;  // no light, no shadow ray
        const double bias = calculate_shadow_bias(settings.shadow.base_bias, n_dot_l);
        const Vec3 origin = shadow_ray_origin(hit.point, hit.normal, bias);
        const double shadow = shadow_factor(int(i), origin, light.position);
        if (shadow >= 1.0) continue;
        const Vec3 r = 2.0 * n_dot_l * n - l;
        const double specular = fast_pow32(std::max(0.0, glm::dot(r, hit.view_dir))) * 0.5;
        direct += (n_dot_l + specular) * (1.0 - shadow) * settings.brightness[i] * light.color;
    }
    return clamp_color(color * (settings.ambient_ratio * scene.ambient_color + direct));
}

}  // namespace rt
