// Phong lighting with soft shadows: the module rtpreview exists for (docs/lighting.md has its
// formulas). apply_lighting is the original's function, one hit and one shadow ray at a time;
// the renderer runs the same arithmetic as prepare_lighting and combine_lighting, four hits at a
// time with its shadows counted in between.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "lighting/prepared_scene.h"
#include "lighting/shadow_sampling.h"

namespace rt {

// What the lighting sliders set: shadows, the brightness of each light, the ambient ratio.
struct LightingSettings {
    ShadowConfig shadow;
    std::vector<double> brightness;  // one per light
    double ambient_ratio = 0.0;
};

// Settings that reproduce the file: its brightnesses scaled by `brightness_scale`, its ambient.
LightingSettings make_lighting_settings(const PreparedScene& scene, Sampler sampler, int samples,
                                        double radius, double base_bias, double brightness_scale = 1.0);

// A primary-ray hit as apply_lighting needs it.
struct SurfaceHit {
    Vec3 point{0.0};
    Vec3 normal{0.0};       // unit, facing the incoming ray
    Vec3 view_dir{0.0};     // unit, from the point toward the camera
    double distance = 0.0;  // from the camera: the local length of the shadow offset (bias_unit_at)
    PrimId prim;
    ShapePart part = ShapePart::side;
};

SurfaceHit make_surface_hit(const Accel& accel, const Ray& ray, const Hit& hit);

// The two hooks of apply_lighting: the object's colour at the hit (checkerboard) and the
// shading normal (bump map); without a checker or a bump map they cost one branch each.
Vec3 surface_color(const PreparedScene& scene, const SurfaceHit& hit);
Vec3 shading_normal(const PreparedScene& scene, const SurfaceHit& hit);

// What one light adds at a hit point before its shadow is known: the Phong weight
// n.l + specular and the origin of the shadow rays. Unlit lights (n.l <= 0 or brightness 0)
// add nothing and cast no shadow ray.
struct LightTerm {
    bool lit = false;
    double weight = 0.0;
    Vec3 origin{0.0};
    double gap = 0.0;  // the origin's offset off the surface; the shadow segments end as far before the light
};

// The two parts of a light's Phong weight at a hit (the pixel inspector's numbers, render/inspect.h):
// the diffuse term n.l (the light reaches the surface where it is > 0) and the specular term
// fast_pow32(max(0, r.v)) * 0.5, by the very arithmetic prepare_lighting runs.
struct PhongParts {
    double diffuse = 0.0, specular = 0.0;
};
PhongParts phong_parts(const PreparedScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                       std::size_t light);

// apply_lighting in two halves, so a progressive renderer can keep the first and redo only the
// second as shadow samples arrive. prepare_lighting fills one term per light and returns the
// object colour; combine_lighting adds the lights with their shadow factors (0 lit .. 1 in
// shadow) exactly as apply_lighting does, so both paths give identical results (both halves
// share apply_lighting's formula templates; tests hold every lane to them bit for bit).
Vec3 prepare_lighting(const PreparedScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                      LightTerm* terms);
// The same for many hits: terms[h * lights + i] and colors[h] for hits[h]. The per-light
// arithmetic runs four hits per SIMD block (a tile's hits are shaded together).
void prepare_lighting(const PreparedScene& scene, const LightingSettings& settings,
                      std::span<const SurfaceHit> hits, LightTerm* terms, Vec3* colors);
Vec3 combine_lighting(const PreparedScene& scene, const LightingSettings& settings, const Vec3& color,
                      const LightTerm* terms, const double* shadows);
// The same for many hits: out[h] from colors[h] and the terms and shadows at h * lights, four
// hits per SIMD block; out may be colors.data().
void combine_lighting(const PreparedScene& scene, const LightingSettings& settings,
                      std::span<const Vec3> colors, const LightTerm* terms, const double* shadows, Vec3* out);

// Colour of a hit point seen through `pixel` (the rotated sampler turns its disc by it, see
// DiscFrame), a unit colour clamped to [0,1]: the object colour (checker hook) times the ambient
// light plus, for each light that faces the shading normal (bump hook), (n.l + specular)
// (1 - shadow factor) brightness colour. The shadow factor is calculate_shadow_factor's, one
// is_in_shadow ray per sample against every shape: the reference form. Adds the shadow rays cast
// to `shadow_rays`.
Vec3 apply_lighting(const PreparedScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                    std::uint64_t& shadow_rays, std::uint32_t pixel = 0);

}  // namespace rt
