#include "lighting/lighting.h"

#include <algorithm>
#include <cstring>

#include "geometry/lanes.h"
#include "lighting/adaptive_shadow.h"
#include "lighting/lighting_utils.h"
#include "lighting/shadow_calc.h"
#include "lighting/shadow_error_estimate.h"
#include "lighting/shadow_ray.h"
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
[[gnu::noinline]] Vec3 bumped_normal(const PreparedScene& scene, const SurfaceLook& look,
                                     const SurfaceHit& hit) {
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

// What one light adds at a point before its shadow is known, for one hit (V = Vec3) or four (V =
// Lanes3, lane by lane): the steps of apply_lighting up to the shadow ray, in glm's arithmetic and
// order (normalize is v * (1 / |v|), dot is (x + y) + z), so that every lane gives the one hit's
// bits. n: the shading normal, g: the geometric normal facing the ray (the shadow origin moves
// along it), p: the point, v: the unit direction toward the camera, distance: the point's distance
// from the camera.
template <class V, class T>
struct PhongTerm {
    T n_dot_l;   // the diffuse term where > 0; elsewhere the light does not reach the surface
    T specular;  // fast_pow32(max(0, r.v)) * 0.5
    T weight;    // n.l + specular: what the light adds unshadowed, before its brightness and colour
    V origin;    // of the shadow rays
    T gap;       // shadow_offset: how far the origin lies off the surface
};

template <class V, class T>
auto phong_term(const V& n, const V& g, const V& p, const V& v, const T& distance, const Vec3& light,
                double base_bias, const PreparedScene& scene) {
    T lx = light.x - p.x, ly = light.y - p.y, lz = light.z - p.z;  // l = normalize(light - p)
    const T inv_len = 1.0 / sqrt_lanes((lx * lx + ly * ly) + lz * lz);
    lx = lx * inv_len, ly = ly * inv_len, lz = lz * inv_len;
    const T n_dot_l = (n.x * lx + n.y * ly) + n.z * lz;
    const T two_n_dot_l = 2.0 * n_dot_l;  // r = 2 (n.l) n - l, the reflected light
    const T rx = two_n_dot_l * n.x - lx, ry = two_n_dot_l * n.y - ly, rz = two_n_dot_l * n.z - lz;
    const T r_dot_v = (rx * v.x + ry * v.y) + rz * v.z;
    const T specular = fast_pow32(0.0 < r_dot_v ? r_dot_v : 0.0) * 0.5;  // std::max(0.0, r.v)
    const T bias = calculate_shadow_bias(base_bias, n_dot_l, bias_unit_at(distance), scene.coordinate_scale);
    const T gap = shadow_offset(p, bias);  // the origin is shadow_ray_origin(p, g, bias)
    return PhongTerm<V, T>{n_dot_l, specular, n_dot_l + specular, moved_along(p, g, gap), gap};
}

}  // namespace

LightingSettings make_lighting_settings(const PreparedScene& scene, Sampler sampler, int samples,
                                        double radius, double base_bias, double brightness_scale) {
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
    s.distance = hit.t;  // the ray's direction is unit
    s.prim = hit.prim;
    s.part = hit.part;
    return s;
}

namespace {

// surface_color, inlined into prepare_lighting's loop: out of line (where GCC left it once looks
// kept bytes) it cost 1% of a frame's instructions (callgrind, perf_spheres_20).
[[gnu::always_inline]] inline Vec3 color_at(const PreparedScene& scene, const SurfaceHit& hit) {
    const SurfaceLook& look = scene.look(hit.prim);
    return SurfaceLook::unit(look.has_checker && checker_odd(scene.accel, hit) ? look.checker_rgb : look.rgb);
}

}  // namespace

Vec3 surface_color(const PreparedScene& scene, const SurfaceHit& hit) {
    return color_at(scene, hit);
}

PhongParts phong_parts(const PreparedScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                       std::size_t light) {
    const auto term =
        phong_term(shading_normal(scene, hit), hit.normal, hit.point, hit.view_dir, hit.distance,
                   scene.lights[light].position, settings.shadow.base_bias, scene);
    return {term.n_dot_l, term.specular};
}

Vec3 shading_normal(const PreparedScene& scene, const SurfaceHit& hit) {
    const SurfaceLook& look = scene.look(hit.prim);
    return look.bump_map >= 0 ? bumped_normal(scene, look, hit) : hit.normal;
}

void prepare_lighting(const PreparedScene& scene, const LightingSettings& settings,
                      std::span<const SurfaceHit> hits, LightTerm* terms, Vec3* colors) {
    const std::size_t lights = scene.lights.size();
    for (std::size_t start = 0; start < hits.size(); start += 4) {
        const std::size_t count = std::min<std::size_t>(4, hits.size() - start);
        // The block's hits lane by lane (spare lanes repeat the last hit): shading normal n,
        // facing normal g, point p, view direction v, then the distance.
        alignas(32) double in[13][4];  // transposed through memory: cheaper than lane inserts
        for (std::size_t k = 0; k < 4; ++k) {
            const SurfaceHit& hit = hits[start + std::min(k, count - 1)];
            const Vec3 n = shading_normal(scene, hit);
            if (k < count) colors[start + k] = color_at(scene, hit);
            const Vec3* rows[4] = {&n, &hit.normal, &hit.point, &hit.view_dir};
            for (int v = 0; v < 4; ++v) {
                in[3 * v][k] = rows[v]->x;
                in[3 * v + 1][k] = rows[v]->y;
                in[3 * v + 2][k] = rows[v]->z;
            }
            in[12][k] = hit.distance;
        }
        auto lanes3 = [&](int row) {
            return Lanes3{load_lanes(in[row]), load_lanes(in[row + 1]), load_lanes(in[row + 2])};
        };
        const Lanes3 n = lanes3(0), g = lanes3(3), p = lanes3(6), v = lanes3(9);
        const Lanes4 distance = load_lanes(in[12]);
        for (std::size_t i = 0; i < lights; ++i) {
            const auto term =
                phong_term(n, g, p, v, distance, scene.lights[i].position, settings.shadow.base_bias, scene);
            const bool bright = settings.brightness[i] > 0.0;
            alignas(32) double out[5][4];
            alignas(32) std::int64_t lit_lanes[4];
            const Mask4 lit = term.n_dot_l > 0.0;
            std::memcpy(out[0], &term.weight, sizeof term.weight);
            std::memcpy(out[1], &term.origin.x, sizeof term.origin.x);
            std::memcpy(out[2], &term.origin.y, sizeof term.origin.y);
            std::memcpy(out[3], &term.origin.z, sizeof term.origin.z);
            std::memcpy(out[4], &term.gap, sizeof term.gap);
            std::memcpy(lit_lanes, &lit, sizeof lit);
            for (std::size_t k = 0; k < count; ++k) {
                LightTerm& t = terms[(start + k) * lights + i];
                t.lit = lit_lanes[k] != 0 && bright;
                if (!t.lit) continue;
                t.weight = out[0][k];
                t.origin = Vec3(out[1][k], out[2][k], out[3][k]);
                t.gap = out[4][k];
            }
        }
    }
}

Vec3 prepare_lighting(const PreparedScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                      LightTerm* terms) {
    Vec3 color;
    prepare_lighting(scene, settings, std::span(&hit, 1), terms, &color);
    return color;
}

void combine_lighting(const PreparedScene& scene, const LightingSettings& settings,
                      std::span<const Vec3> colors, const LightTerm* terms, const double* shadows,
                      Vec3* out) {
    const std::size_t lights = scene.lights.size();
    const Vec3 ambient = settings.ambient_ratio * scene.ambient_color;
    for (std::size_t start = 0; start < colors.size(); start += 4) {
        const std::size_t count = std::min<std::size_t>(4, colors.size() - start);
        Lanes4 r{}, g{}, b{};  // the direct light, lane by lane (spare lanes repeat the last hit)
        for (std::size_t i = 0; i < lights; ++i) {
            Lanes4 weight{}, shadow{};
            for (std::size_t k = 0; k < 4; ++k) {
                const std::size_t at = (start + std::min(k, count - 1)) * lights + i;
                const bool adds = terms[at].lit && !(shadows[at] >= 1.0);  // unlit weights are not set
                weight[k] = adds ? terms[at].weight : 0.0;
                shadow[k] = adds ? shadows[at] : 0.0;
            }
            // The scalar order: ((w (1 - s)) brightness) colour. A lane that adds nothing adds
            // exactly +0 (its weight is 0) to a sum of terms that are all >= 0: no change.
            const Lanes4 f = weight * (1.0 - shadow) * settings.brightness[i];
            const Vec3& c = scene.lights[i].color;
            r += f * c.r;
            g += f * c.g;
            b += f * c.b;
        }
        Lanes4 cr, cg, cb;
        for (std::size_t k = 0; k < 4; ++k) {
            const Vec3& c = colors[start + std::min(k, count - 1)];
            cr[k] = c.r, cg[k] = c.g, cb[k] = c.b;
        }
        // clamp_color: glm's min(max(x, 0), 1).
        auto clamp01 = [](Lanes4 x) {
            x = x < 0.0 ? 0.0 : x;
            return 1.0 < x ? 1.0 : x;
        };
        const Lanes4 lr = clamp01(cr * (ambient.r + r)), lg = clamp01(cg * (ambient.g + g)),
                     lb = clamp01(cb * (ambient.b + b));
        for (std::size_t k = 0; k < count; ++k) out[start + k] = Vec3(lr[k], lg[k], lb[k]);
    }
}

Vec3 combine_lighting(const PreparedScene& scene, const LightingSettings& settings, const Vec3& color,
                      const LightTerm* terms, const double* shadows) {
    Vec3 lit;
    combine_lighting(scene, settings, std::span(&color, 1), terms, shadows, &lit);
    return lit;
}

namespace {

// Refinement's rays one at a time against every shape (is_in_shadow), as the reference casts them:
// where the renderer proves a disc hidden or seen, the rim agrees, so testing it settles alike.
struct RayByRayCounter {
    const Accel& accel;
    const ShadowConfig& config;
    const PreparedScene& scene;
    const LightTerm* terms;
    std::uint32_t pixel;
    std::uint64_t& rays;

    int count(std::size_t i, const ShadowLut& set, int n, std::uint16_t* strata) const {
        const Vec3& light = scene.lights[i].position;
        const DiscFrame frame(set.sampler, light, terms[i].origin, pixel);
        int blocked = 0;
        for (int k = 0; k < n; ++k) {
            const bool b =
                is_in_shadow(accel, terms[i].origin, frame.place(config.radius, set, light, k), terms[i].gap);
            blocked += b;
            if (strata) strata[k % kStrata] += std::uint16_t(b);
        }
        rays += std::uint64_t(n);
        return blocked;
    }
    bool settles(std::size_t i, bool all_blocked) const {
        return count(i, *config.rim, kRimSamples, nullptr) == (all_blocked ? kRimSamples : 0);
    }
};

// The shadows of a point's lights refined to the settings' error target (lighting/shadow_error_estimate.h),
// ray by ray: the first samples by stratum (settled or counted again by adaptive sampling's rules
// when it is on), then the refinement steps until the point is done.
void refined_shadows(const PreparedScene& scene, const LightingSettings& settings, const Vec3& color,
                     const LightTerm* terms, std::uint32_t pixel, std::uint64_t& rays, double* shadows) {
    const ShadowConfig& config = settings.shadow;
    const std::size_t lights = scene.lights.size();
    std::vector<ShadowRecord> records(lights);
    std::vector<double> levels(lights, 0.0);
    const RayByRayCounter counter{scene.accel, config, scene, terms, pixel, rays};
    const int n = config.samples_per_light();
    for (std::size_t i = 0; i < lights; ++i) {
        if (!terms[i].lit) continue;
        const LitLight& light = scene.lights[i];
        levels[i] = shadow_levels(color, terms[i].weight, settings.brightness[i], light.color);
        ShadowRecord& r = records[i];
        r.state = ShadowRecord::first;
        r.samples = std::uint16_t(n);
        r.blocked = std::uint16_t(counter.count(i, *config.lut, n, r.strata));
        if (!config.adaptive()) continue;
        if (r.agrees() && counter.settles(i, r.blocked == n)) {
            r.state = ShadowRecord::settled;
            continue;
        }
        const int fine = penumbra_samples(levels[i], n);
        ShadowRecord penumbra;
        penumbra.state = ShadowRecord::counted;
        penumbra.samples = std::uint16_t(fine);
        penumbra.blocked = std::uint16_t(counter.count(i, config.penumbra_set(fine), fine, penumbra.strata));
        r = penumbra;
    }
    bool done = pixel_done(records, levels, config.error_target);
    for (int step = 1; step <= kMaxRefineSteps && !done; ++step)
        done = refine_step(config, std::span<ShadowRecord>(records), levels, counter);
    for (std::size_t i = 0; i < lights; ++i) shadows[i] = terms[i].lit ? records[i].fraction() : 0.0;
}

}  // namespace

Vec3 apply_lighting(const PreparedScene& scene, const LightingSettings& settings, const SurfaceHit& hit,
                    std::uint64_t& shadow_rays, std::uint32_t pixel) {
    const Vec3 color = surface_color(scene, hit);  // the checker hook
    const Vec3 n = shading_normal(scene, hit);     // the bump hook
    const std::size_t lights = scene.lights.size();
    std::vector<LightTerm> terms(lights);
    for (std::size_t i = 0; i < lights; ++i) {
        const LitLight& light = scene.lights[i];
        const auto term = phong_term(n, hit.normal, hit.point, hit.view_dir, hit.distance, light.position,
                                     settings.shadow.base_bias, scene);
        // A light behind the surface (n.l <= 0) or turned off adds nothing and casts no shadow ray.
        terms[i] = {term.n_dot_l > 0.0 && settings.brightness[i] > 0.0, term.weight, term.origin, term.gap};
    }
    std::vector<double> shadows(lights, 0.0);
    if (settings.shadow.refines())
        refined_shadows(scene, settings, color, terms.data(), pixel, shadow_rays, shadows.data());
    Vec3 direct(0.0);
    for (std::size_t i = 0; i < lights; ++i) {
        const LitLight& light = scene.lights[i];
        const LightTerm& term = terms[i];
        if (!term.lit) continue;
        const double shadow =
            settings.shadow.refines()
                ? shadows[i]
                : calculate_shadow_factor(
                      scene.accel, term.origin, term.gap, light.position, settings.shadow, shadow_rays, pixel,
                      shadow_levels(color, term.weight, settings.brightness[i], light.color));
        direct += term.weight * (1.0 - shadow) * settings.brightness[i] * light.color;
    }
    return clamp_color(color * (settings.ambient_ratio * scene.ambient_color + direct));
}

}  // namespace rt
