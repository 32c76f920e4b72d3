// Soft-shadow configuration: sample count, light radius, bias, and the unit-disc offset table
// (LUT) that every shadow ray reads. A LUT is immutable once made and carries a version, so a
// renderer can hold on to the one it started with while the UI makes a new one.
#pragma once

#include <algorithm>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rt {

enum class Sampler {
    seed,        // the original's formula: points on spokes, disc fixed in world XY
    fibonacci,   // golden-angle spiral, every point inside the disc, disc facing the hit point
    rotated,     // the spiral turned per pixel by an angle hashed from the pixel's index (DiscFrame)
    hammersley,  // Hammersley (0,2)-set through the concentric map: low discrepancy, no spiral
    symmetric,   // point-symmetric pairs on the spiral (and the centre for odd counts), turned per pixel
};

// Chosen by rt-bench's speed-against-error sweep (README): the same error as fibonacci at equal
// time, about 2.8x below seed at 16 samples, and no bands (the error of neighbouring pixels is
// uncorrelated).
constexpr Sampler kDefaultSampler = Sampler::rotated;

// The sampler of adaptive sampling's penumbra set (kept when it measured best in the sweep).
constexpr Sampler kPenumbraSampler = Sampler::rotated;

constexpr Sampler kAllSamplers[] = {Sampler::seed, Sampler::fibonacci, Sampler::rotated, Sampler::hammersley,
                                    Sampler::symmetric};

// Samplers whose disc is turned per pixel by a hashed angle (DiscFrame, lighting/shadow_calc.h).
constexpr bool turns_per_pixel(Sampler s) {
    return s == Sampler::rotated || s == Sampler::symmetric;
}

std::string_view sampler_name(Sampler s);
std::optional<Sampler> sampler_from_name(std::string_view name);
// "'seed', 'fibonacci', ..." for error messages and help texts.
std::string sampler_names();

struct ShadowLut {
    Sampler sampler = kDefaultSampler;
    std::vector<glm::dvec2> offsets;  // unit-disc offsets (seed: some lie outside for non-square counts)
    double max_radius = 0.0;          // largest |offset|: every sample lies within it of the light
    std::uint64_t version = 0;        // unique per LUT made in this process
};

// Unit-disc offsets of a sampler for `count` samples.
std::vector<glm::dvec2> make_disc_offsets(Sampler sampler, int count);

// Samples each light gets: ceil(samples / lights), at least 1 (the original's adjust_samples).
int adjust_samples(int samples, int light_count);

// Adaptive penumbra sampling (lighting/adaptive_shadow.h) tests kRimSamples points on the disc's
// rim where a light's first samples agree, and counts a penumbra with penumbra_samples(n) points
// instead of its n first ones: 16 per first sample, between 256 and kMaxPenumbraSamples.
constexpr int kRimSamples = 16;
constexpr int kMaxPenumbraSamples = 1024;
inline int penumbra_samples(int samples_per_light) {
    const int n = 32 * samples_per_light;
    return n < 256 ? 256 : n > kMaxPenumbraSamples ? kMaxPenumbraSamples : n;
}

struct ShadowConfig {
    Sampler sampler = kDefaultSampler;
    int samples = 16;  // per pixel, shared between the lights
    int light_count = 1;
    double radius = 0.6;  // of the light disc, world units
    double base_bias = 0.001;
    std::shared_ptr<const ShadowLut> lut;
    // Adaptive sampling: the rim and penumbra sets (rotated, on the unit disc), null when off.
    std::shared_ptr<const ShadowLut> rim, penumbra;

    int samples_per_light() const { return adjust_samples(samples, light_count); }
    bool adaptive() const { return penumbra != nullptr; }
    // Every sample of every set lies within this distance of the light (up to rounding).
    double reach() const { return radius * (adaptive() ? std::max(lut->max_radius, 1.0) : lut->max_radius); }
};

// Makes a config with its LUT built (and the adaptive sets when `adaptive`).
ShadowConfig make_shadow_config(Sampler sampler, int samples, int light_count, double radius,
                                double base_bias, bool adaptive = false);

// Sets the sample count (at least 1) and builds the matching LUT. The seed sampler keeps the
// original's table of `samples` entries, of which each light reads the first samples_per_light();
// the others build a table of exactly samples_per_light() entries so every light sees a full disc.
// With `adaptive`, also builds the rim and penumbra sets for the sample count.
void set_shadow_samples(ShadowConfig& config, int samples, bool adaptive = false);

}  // namespace rt
