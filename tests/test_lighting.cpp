// The lighting module: samplers, LUT, bias, shadow factors with known answers, fast_pow32.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

#include "accel/traversal.h"
#include "lighting/lighting.h"
#include "lighting/lighting_utils.h"
#include "lighting/shadow_calc.h"
#include "lighting/shadow_query.h"
#include "lighting/shadow_ray.h"
#include "test_support.h"

namespace rt {
namespace {

TEST(FastPow32, MatchesStdPow) {
    for (double x = 0.0; x <= 1.0; x += 1.0 / 1024) {
        EXPECT_NEAR(fast_pow32(x), std::pow(x, 32.0), 1e-15 + 1e-14 * std::pow(x, 32.0)) << x;
    }
    EXPECT_EQ(fast_pow32(1.0), 1.0);
    EXPECT_EQ(fast_pow32(0.0), 0.0);
    EXPECT_DOUBLE_EQ(fast_pow32(0.5), std::ldexp(1.0, -32));
}

TEST(ClampColor, ClampsEachChannel) {
    EXPECT_EQ(clamp_color(Vec3(-0.5, 0.25, 3.0)), Vec3(0.0, 0.25, 1.0));
    EXPECT_EQ(to_byte(0.5), 128);  // 127.5 + 0.5 rounds up
    EXPECT_EQ(to_byte(1.0 / 255.0 * 0.49), 0);
    EXPECT_EQ(to_byte(2.0), 255);
    EXPECT_EQ(to_byte(-1.0), 0);
}

TEST(ShadowBias, OriginalFormula) {
    EXPECT_DOUBLE_EQ(calculate_shadow_bias(0.001, 1.0), 0.001);
    EXPECT_DOUBLE_EQ(calculate_shadow_bias(0.001, 0.0), 0.003);
    EXPECT_DOUBLE_EQ(calculate_shadow_bias(0.001, -0.5), 0.002);
    EXPECT_DOUBLE_EQ(calculate_shadow_bias(0.01, 0.75), 0.01 * 1.5);
}

TEST(ShadowBias, OriginHoldsAtLargeCoordinates) {
    const Vec3 p(1e7, 0, 0), n(0, 1, 0);
    const Vec3 o = shadow_ray_origin(p, n, 0.0);
    EXPECT_GT(o.y, 0.0);  // never zero, even with no bias
    EXPECT_EQ(shadow_ray_origin(Vec3(0), n, 0.001), Vec3(0, 0.001, 0));
}

// The seed sampler: grid = max(1, (int)sqrt(S)), angle = 2 pi (i % grid) / grid,
// r = (i / grid + 0.5) / grid with integer division.
TEST(SeedSampler, ReproducesTheFormula) {
    for (int s : {1, 2, 3, 4, 9, 10, 16, 64}) {
        const auto lut = make_disc_offsets(Sampler::seed, s);
        ASSERT_EQ(int(lut.size()), s);
        const int grid = std::max(1, int(std::sqrt(double(s))));
        for (int i = 0; i < s; ++i) {
            const double angle = 2.0 * std::numbers::pi * (i % grid) / grid;
            const double r = (i / grid + 0.5) / grid;
            EXPECT_DOUBLE_EQ(lut[i].x, r * std::cos(angle)) << "S=" << s << " i=" << i;
            EXPECT_DOUBLE_EQ(lut[i].y, r * std::sin(angle)) << "S=" << s << " i=" << i;
        }
    }
}

TEST(SeedSampler, KnownValues) {
    const auto lut16 = make_disc_offsets(Sampler::seed, 16);  // 4 rings x 4 spokes
    EXPECT_DOUBLE_EQ(lut16[0].x, 0.125);
    EXPECT_DOUBLE_EQ(lut16[15].y, -0.875);
    EXPECT_NEAR(lut16[15].x, 0.0, 1e-15);
    const auto lut10 = make_disc_offsets(Sampler::seed, 10);  // the last ring lies outside the disc
    EXPECT_NEAR(glm::length(lut10[9]), 3.5 / 3.0, 1e-15);
    const auto lut1 = make_disc_offsets(Sampler::seed, 1);
    EXPECT_EQ(lut1[0], glm::dvec2(0.5, 0.0));
}

TEST(FibonacciSampler, EveryPointInsideTheDiscAndDeterministic) {
    for (int s : {1, 2, 3, 7, 16, 64, 257, 1024}) {
        const auto a = make_disc_offsets(Sampler::fibonacci, s);
        const auto b = make_disc_offsets(Sampler::fibonacci, s);
        ASSERT_EQ(int(a.size()), s);
        EXPECT_EQ(a, b);
        for (const auto& p : a) EXPECT_LT(glm::length(p), 1.0);
    }
}

TEST(FibonacciSampler, EqualAreaRings) {
    // Half of the points lie within radius sqrt(1/2): the pattern is uniform over the area.
    const auto lut = make_disc_offsets(Sampler::fibonacci, 64);
    int inner = 0;
    for (const auto& p : lut) inner += glm::length(p) < std::sqrt(0.5);
    EXPECT_EQ(inner, 32);
}

TEST(AdjustSamples, CeilOfSamplesPerLight) {
    EXPECT_EQ(adjust_samples(16, 1), 16);
    EXPECT_EQ(adjust_samples(16, 2), 8);
    EXPECT_EQ(adjust_samples(16, 3), 6);
    EXPECT_EQ(adjust_samples(16, 5), 4);
    EXPECT_EQ(adjust_samples(16, 16), 1);
    EXPECT_EQ(adjust_samples(16, 17), 1);
    EXPECT_EQ(adjust_samples(0, 1), 1);
}

TEST(ShadowConfig, SetShadowSamplesRegeneratesTheLut) {
    ShadowConfig c = make_shadow_config(Sampler::fibonacci, 16, 3, 0.6, 0.001);
    EXPECT_EQ(c.lut->offsets.size(), 6u);  // a full disc for each light's share
    const auto first = c.lut;
    set_shadow_samples(c, 32);
    EXPECT_NE(c.lut, first);
    EXPECT_GT(c.lut->version, first->version);
    EXPECT_EQ(c.lut->offsets.size(), 11u);
    EXPECT_EQ(first->offsets.size(), 6u);  // the old LUT is untouched for whoever still holds it

    ShadowConfig seed = make_shadow_config(Sampler::seed, 16, 3, 0.6, 0.001);
    EXPECT_EQ(seed.lut->offsets.size(), 16u);  // the original reads a prefix of the 16-entry table
    EXPECT_EQ(seed.samples_per_light(), 6);
}

TEST(ShadowSamples, SeedDiscLiesInWorldXY) {
    const ShadowConfig c = make_shadow_config(Sampler::seed, 16, 1, 0.6, 0.001);
    const Vec3 light(1, 2, 3);
    const Vec3 s = shadow_sample_position(c, light, Vec3(0, 100, 0), 0);
    EXPECT_EQ(s, light + Vec3(0.125 * 0.6, 0, 0));
}

TEST(ShadowSamples, FibonacciDiscFacesThePoint) {
    const ShadowConfig c = make_shadow_config(Sampler::fibonacci, 64, 1, 2.0, 0.001);
    const Vec3 light(3, 5, -2), p(-1, 0, 4);
    const Vec3 axis = glm::normalize(light - p);
    for (int i = 0; i < 64; ++i) {
        const Vec3 off = shadow_sample_position(c, light, p, i) - light;
        EXPECT_NEAR(glm::dot(off, axis), 0.0, 1e-12);
        EXPECT_LT(glm::length(off), 2.0);
    }
}

// A point at the origin under a disc light of radius R at height D, with an optional sphere
// occluder on the axis at height d.
double factor(const Scene& scene, Sampler sampler, int samples, double radius, double height) {
    const Accel accel = build_accel(scene);
    const ShadowConfig c = make_shadow_config(sampler, samples, 1, radius, 0.001);
    std::uint64_t rays = 0;
    const double f = calculate_shadow_factor(accel, Vec3(0), 0.0, Vec3(0, height, 0), c, rays);
    EXPECT_EQ(rays, std::uint64_t(samples));
    return f;
}

// A light of radius 2 ten units above the origin, and the shadow factor at the origin with one
// more shape in the scene.
struct AxisSetup {
    double light_height = 10.0;
    double radius = 2.0;
    template <class Shape>
    double factor_with(const Shape& shape, Sampler sampler, int samples) const {
        Scene s;
        s.lights.push_back(Light{Vec3(0, light_height, 0), 1.0, {255, 255, 255}});
        if constexpr (std::is_same_v<Shape, Sphere>)
            s.spheres.push_back(shape);
        else
            s.planes.push_back(shape);
        return factor(s, sampler, samples, radius, light_height);
    }
};

TEST(ShadowFactor, NoOccluderIsLit) {
    const AxisSetup a;
    const Sphere aside{Vec3(50, 5, 0), 2.0, {}, {}};  // off to the side
    EXPECT_EQ(a.factor_with(aside, Sampler::fibonacci, 64), 0.0);
    EXPECT_EQ(a.factor_with(aside, Sampler::seed, 16), 0.0);
}

TEST(ShadowFactor, OccluderCoveringTheDiscIsFullShadow) {
    const AxisSetup a;
    EXPECT_EQ(a.factor_with(Plane{Vec3(0, 5, 0), Vec3(0, 1, 0), {}, {}}, Sampler::fibonacci, 64), 1.0);
    EXPECT_EQ(a.factor_with(Sphere{Vec3(0, 5, 0), 8.0, {}, {}}, Sampler::seed, 16), 1.0);
}

TEST(ShadowFactor, OccluderBehindTheLightDoesNotCount) {
    const AxisSetup a;
    EXPECT_EQ(a.factor_with(Plane{Vec3(0, 12, 0), Vec3(0, 1, 0), {}, {}}, Sampler::fibonacci, 64), 0.0);
}

TEST(ShadowFactor, OnAxisSphereBlocksTheKnownFraction) {
    // A ray to the disc point at radius rho passes the sphere centre (height d) at distance
    // d rho / sqrt(rho^2 + D^2); it is blocked when that is below the sphere radius a, i.e. for
    // rho < a D / sqrt(d^2 - a^2). Over a uniform disc of radius R the blocked fraction is
    // (rho_c / R)^2; a sampler with N points gets it within about 1/N.
    const double D = 10.0, R = 2.0, d = 5.0, a = 0.6;
    const double rho_c = a * D / std::sqrt(d * d - a * a);
    const double expected = (rho_c / R) * (rho_c / R);
    Scene s;
    s.lights.push_back(Light{Vec3(0, D, 0), 1.0, {255, 255, 255}});
    s.spheres.push_back(Sphere{Vec3(0, d, 0), 2 * a, {}, {}});
    for (int n : {64, 256, 1024}) {
        EXPECT_NEAR(factor(s, Sampler::fibonacci, n, R, D), expected, 1.0 / n + 1e-12) << n;
    }
}

// The renderer's shadow query, its occluders gathered through the BVH, counts what is_in_shadow
// finds ray by ray against every shape.
TEST(ShadowFactor, SameAnswerThroughTheBvhAndRayByRay) {
    Scene s;
    s.lights.push_back(Light{Vec3(0, 10, 0), 1.0, {255, 255, 255}});
    for (int i = 0; i < 40; ++i) {
        s.spheres.push_back(Sphere{Vec3((i % 7) - 3.0, 3.0 + (i % 5), (i / 7) - 3.0), 0.7, {}, {}});
    }
    s.planes.push_back(Plane{Vec3(0, 9.5, 0), glm::normalize(Vec3(0.3, 1, 0)), {}, {}});
    const Accel bvh = build_accel(s);
    ASSERT_TRUE(bvh.use_bvh);
    const ShadowConfig c = make_shadow_config(Sampler::fibonacci, 64, 1, 1.5, 0.001);
    const Vec3 light(0, 10, 0);
    const ShadowQuery query(bvh, c, light, 0, 64);
    Occluders found;
    int shadowed = 0;
    for (int x = -10; x <= 10; ++x) {
        for (int z = -10; z <= 10; ++z) {
            const Vec3 p(x * 0.4, 0.0, z * 0.4);
            const int expected = test::blocked_ray_by_ray(bvh, p, light, c, 64);
            EXPECT_EQ(query.count_blocked(p, 0.0, 0, nullptr, found), expected);
            shadowed += expected > 0;
        }
    }
    EXPECT_GT(shadowed, 100);
}

TEST(IsInShadow, SegmentBoundedByTheTarget) {
    Scene s;
    s.spheres.push_back(Sphere{Vec3(0, 5, 0), 2.0, {}, {}});
    const Accel accel = build_accel(s);
    EXPECT_TRUE(is_in_shadow(accel, Vec3(0), Vec3(0, 10, 0), 0.0));
    EXPECT_FALSE(is_in_shadow(accel, Vec3(0), Vec3(0, 3.9, 0), 0.0));  // target in front of the sphere
    EXPECT_FALSE(is_in_shadow(accel, Vec3(0), Vec3(0), 0.0));          // degenerate segment counts as lit
    // The segment ends `gap` before the target: a target on the sphere's surface is not blocked
    // by it, one just beyond the gap is.
    EXPECT_FALSE(is_in_shadow(accel, Vec3(0), Vec3(0, 4, 0), 1e-3));
    EXPECT_TRUE(is_in_shadow(accel, Vec3(0), Vec3(0, 4.002, 0), 1e-3));
    EXPECT_FALSE(is_in_shadow(accel, Vec3(0), Vec3(0, 0.0005, 0), 1e-3));  // within the gap: lit
}

// apply_lighting at the first hit of `ray` in `scene`, with 16 samples of `sampler` on lights
// of `radius`; the shadow rays it cast are added to `shadow_rays`.
Vec3 lighting_at(const Scene& scene, const Ray& ray, Sampler sampler, double radius,
                 std::uint64_t& shadow_rays) {
    ParsedScene parsed;
    parsed.scene = scene;
    const PreparedScene lit = prepare_scene(parsed, "test.rt");
    const LightingSettings settings = make_lighting_settings(lit, sampler, 16, radius, 0.001);
    Hit hit;
    EXPECT_TRUE(closest_hit(lit.accel, ray, 0, kInfinity, hit));
    return apply_lighting(lit, settings, make_surface_hit(lit.accel, ray, hit), shadow_rays);
}

// One sphere lit from the camera side: the lit centre has diffuse 1 and specular 0.5.
TEST(ApplyLighting, PhongTermsAtAKnownPoint) {
    Scene s;
    s.ambient = {0.2, {255, 255, 255}};
    s.lights.push_back(Light{Vec3(0, 0, -10), 0.5, {255, 255, 255}});
    s.spheres.push_back(Sphere{Vec3(0, 0, 0), 2.0, {255, 0, 128}, {}});
    std::uint64_t shadow_rays = 0;
    const Vec3 c = lighting_at(s, Ray{Vec3(0, 0, -5), Vec3(0, 0, 1)}, Sampler::fibonacci, 0.0, shadow_rays);
    // object * (0.2 + (1 + 0.5) * 0.5) = object * 0.95
    EXPECT_NEAR(c.r, 0.95, 1e-12);
    EXPECT_NEAR(c.g, 0.0, 1e-12);
    EXPECT_NEAR(c.b, 128.0 / 255.0 * 0.95, 1e-12);
    EXPECT_EQ(shadow_rays, 16u);
}

// prepare_lighting shades four hits per SIMD block; each lane must give the scalar formulas'
// result bit for bit: normalize, the Phong terms, calculate_shadow_bias and shadow_ray_origin.
TEST(PrepareLighting, EveryLaneEqualsTheScalarFormulas) {
    ParsedScene parsed;
    Scene& s = parsed.scene;
    s.ambient = {0.2, {255, 255, 255}};
    s.lights.push_back(Light{Vec3(3, 9, -4), 0.7, {255, 255, 255}});
    s.lights.push_back(Light{Vec3(-8, 2, 5), 0.0, {255, 200, 100}});  // off: never lit
    s.lights.push_back(Light{Vec3(1e4, -3e3, 2e3), 1.0, {90, 255, 40}});
    s.spheres.push_back(Sphere{Vec3(0, 0, 0), 2.0, {255, 0, 128}, {}});
    const PreparedScene lit = prepare_scene(parsed, "test.rt");
    const LightingSettings settings = make_lighting_settings(lit, Sampler::rotated, 16, 0.6, 0.001);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<SurfaceHit> hits;
    for (int i = 0; i < 7; ++i) {  // a whole block and a part block
        SurfaceHit h;
        const double scale = i == 3 ? 1e13 : 10.0;  // one far point: its rounding floor wins
        h.point = scale * Vec3(u(rng), u(rng), u(rng));
        h.normal = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
        if (i == 3) h.normal = glm::normalize(-h.point);  // facing the lights
        h.view_dir = glm::normalize(Vec3(u(rng), u(rng), u(rng)));
        h.prim = {ShapeKind::sphere, 0};
        hits.push_back(h);
    }
    const std::size_t lights = lit.lights.size();
    std::vector<LightTerm> terms(hits.size() * lights);
    std::vector<Vec3> colors(hits.size());
    prepare_lighting(lit, settings, hits, terms.data(), colors.data());
    int lit_terms = 0;
    for (std::size_t h = 0; h < hits.size(); ++h) {
        EXPECT_EQ(colors[h], lit.sphere_looks[0].color());
        for (std::size_t i = 0; i < lights; ++i) {
            const SurfaceHit& hit = hits[h];
            const Vec3 l = glm::normalize(lit.lights[i].position - hit.point);
            const double n_dot_l = glm::dot(hit.normal, l);
            const LightTerm& t = terms[h * lights + i];
            ASSERT_EQ(t.lit, n_dot_l > 0.0 && settings.brightness[i] > 0.0) << h << " " << i;
            if (!t.lit) continue;
            ++lit_terms;
            const Vec3 r = 2.0 * n_dot_l * hit.normal - l;
            EXPECT_EQ(t.weight, n_dot_l + fast_pow32(std::max(0.0, glm::dot(r, hit.view_dir))) * 0.5);
            const double bias = calculate_shadow_bias(settings.shadow.base_bias, n_dot_l,
                                                      bias_unit_at(hit.distance), lit.coordinate_scale);
            EXPECT_EQ(t.origin, shadow_ray_origin(hit.point, hit.normal, bias)) << h << " " << i;
            EXPECT_EQ(t.gap, shadow_offset(hit.point, bias)) << h << " " << i;
        }
    }
    EXPECT_GE(lit_terms, 4);
}

// combine_lighting, four hits per SIMD block: each lane must give the scalar formula's colour,
// with unlit and wholly shadowed lights adding nothing (their weights need not be set).
TEST(CombineLighting, EveryLaneEqualsTheScalarFormula) {
    ParsedScene parsed;
    Scene& s = parsed.scene;
    s.ambient = {0.3, {255, 240, 200}};
    s.lights.push_back(Light{Vec3(3, 9, -4), 0.7, {255, 255, 255}});
    s.lights.push_back(Light{Vec3(-8, 2, 5), 0.9, {255, 200, 100}});
    s.spheres.push_back(Sphere{Vec3(0, 0, 0), 2.0, {255, 0, 128}, {}});
    const PreparedScene lit = prepare_scene(parsed, "test.rt");
    const LightingSettings settings = make_lighting_settings(lit, Sampler::rotated, 16, 0.6, 0.001);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::size_t hits = 7, lights = 2;
    std::vector<Vec3> colors;
    std::vector<LightTerm> terms(hits * lights);
    std::vector<double> shadows(hits * lights);
    for (std::size_t h = 0; h < hits; ++h) {
        colors.push_back(Vec3(u(rng), u(rng), u(rng)));
        for (std::size_t i = 0; i < lights; ++i) {
            LightTerm& t = terms[h * lights + i];
            t.lit = (h + i) % 3 != 0;
            t.weight = t.lit ? 4.0 * u(rng) : std::nan("");  // bright enough to clamp some channels
            shadows[h * lights + i] = h == 2 ? 1.0 : u(rng);
        }
    }
    std::vector<Vec3> out(hits);
    combine_lighting(lit, settings, colors, terms.data(), shadows.data(), out.data());
    int clamped = 0;
    for (std::size_t h = 0; h < hits; ++h) {
        Vec3 direct(0.0);
        for (std::size_t i = 0; i < lights; ++i) {
            const LightTerm& t = terms[h * lights + i];
            const double shade = shadows[h * lights + i];
            if (!t.lit || shade >= 1.0) continue;
            direct += t.weight * (1.0 - shade) * settings.brightness[i] * lit.lights[i].color;
        }
        const Vec3 raw = colors[h] * (settings.ambient_ratio * lit.ambient_color + direct);
        EXPECT_EQ(out[h], clamp_color(raw)) << h;
        clamped += raw != clamp_color(raw);
    }
    EXPECT_GT(clamped, 0);
}

TEST(ApplyLighting, BackFacingLightCastsNoShadowRays) {
    Scene s;
    s.ambient = {0.1, {255, 255, 255}};
    s.lights.push_back(Light{Vec3(0, 0, 10), 1.0, {255, 255, 255}});  // behind the sphere
    s.spheres.push_back(Sphere{Vec3(0, 0, 0), 2.0, {255, 255, 255}, {}});
    std::uint64_t shadow_rays = 0;
    const Vec3 c = lighting_at(s, Ray{Vec3(0, 0, -5), Vec3(0, 0, 1)}, Sampler::seed, 0.6, shadow_rays);
    EXPECT_EQ(shadow_rays, 0u);
    EXPECT_NEAR(c.r, 0.1, 1e-15);  // ambient only
}

TEST(ApplyLighting, LightsSplitTheSamples) {
    Scene s;
    s.ambient = {0.0, {0, 0, 0}};
    for (int i = 0; i < 3; ++i) s.lights.push_back(Light{Vec3(i, 10, -10), 0.3, {255, 255, 255}});
    s.planes.push_back(Plane{Vec3(0, 0, 0), Vec3(0, 1, 0), {200, 200, 200}, {}});
    std::uint64_t shadow_rays = 0;
    lighting_at(s, Ray{Vec3(0, 5, -5), glm::normalize(Vec3(0, -1, 1))}, Sampler::fibonacci, 0.6, shadow_rays);
    EXPECT_EQ(shadow_rays, 18u);  // ceil(16 / 3) = 6 per light
}

}  // namespace
}  // namespace rt
