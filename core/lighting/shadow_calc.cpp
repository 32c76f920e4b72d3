#include "lighting/shadow_calc.h"

#include <numbers>

#include "lighting/shadow_ray.h"

namespace rt {

// splitmix64 of the index: nothing geometric goes in, so the turn does not change when the scene
// is scaled or moved, nor between the passes of a frame.
glm::dvec2 hashed_turn(std::uint32_t pixel) {
    std::uint64_t h = std::uint64_t(pixel) * 0x9e3779b97f4a7c15ull + 0x9e3779b97f4a7c15ull;
    h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
    h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
    h ^= h >> 31;
    const double angle = double(h >> 11) * 0x1p-53 * 2.0 * std::numbers::pi;
    return {std::cos(angle), std::sin(angle)};
}

Vec3 shadow_sample_position(const ShadowConfig& config, const Vec3& light_pos, const Vec3& origin, int i,
                            std::uint32_t pixel) {
    return DiscFrame(config, light_pos, origin, pixel).place(config, light_pos, i);
}

double calculate_shadow_factor(const Accel& accel, const Vec3& origin, double gap, const Vec3& light_pos,
                               const ShadowConfig& config, std::uint64_t& shadow_rays, std::uint32_t pixel,
                               double levels) {
    // The first n samples of a set, one is_in_shadow ray each.
    auto count = [&](const ShadowLut& set, int n) {
        const DiscFrame frame(set.sampler, light_pos, origin, pixel);
        int b = 0;
        for (int i = 0; i < n; ++i)
            b += is_in_shadow(accel, origin, frame.place(config.radius, set, light_pos, i), gap);
        shadow_rays += std::uint64_t(n);
        return b;
    };
    const int n = config.samples_per_light();
    const int blocked = count(*config.lut, n);
    if (!config.adaptive()) return double(blocked) / double(n);
    // Adaptive sampling's decision (lighting/adaptive_shadow.h) without occluder lists or proofs: where
    // the renderer proves a disc hidden, its rim is blocked too, so testing the rim settles alike.
    if (blocked == 0 || blocked == n) {
        if (count(*config.rim, kRimSamples) == (blocked == 0 ? 0 : kRimSamples))
            return double(blocked) / double(n);
    }
    const int fine = penumbra_samples(levels, n);
    return double(count(config.penumbra_set(fine), fine)) / double(fine);
}

}  // namespace rt
