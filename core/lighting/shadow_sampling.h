// Soft-shadow configuration: sample count, light radius, bias, and the unit-disc offset table
// (LUT) that every shadow ray reads. A LUT is immutable once made and carries a version, so a
// renderer can hold on to the one it started with while the UI makes a new one.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <iterator>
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

// Chosen by rt-bench's speed-against-error sweep (docs/performance.md): the same error as fibonacci at equal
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
// rim where a light's first samples agree, and counts a penumbra again with one of the penumbra
// sets: rotated spirals of kPenumbraSizes samples. The sizes grow by 1.33x to 2x, so that a
// penumbra pays at most about 1.5x the rays its error target asks for (powers of two alone paid up
// to 2x), and beyond 16 they fill whole packets of 16 rays (ShadowPacket).
constexpr int kRimSamples = 16;
constexpr int kPenumbraSizes[] = {8, 16, 32, 48, 64, 96, 128, 192, 256, 384, 512, 768, 1024};
constexpr int kPenumbraSets = int(std::size(kPenumbraSizes));
constexpr int kMinPenumbraSamples = kPenumbraSizes[0],
              kMaxPenumbraSamples = kPenumbraSizes[kPenumbraSets - 1];

// The penumbra set's size for a light whose shadow moves the pixel by `levels` (8-bit levels of
// its largest channel) at a point with `samples_per_light` first samples: the smallest set whose
// error, about kPenumbraErrorScale * levels * M^-3/4 levels RMS for a stratified set of M samples
// across an edge (fitted to rt-bench's sweep), stays below kPenumbraTargetLevels, and never fewer
// than 4 per first sample. A dim light's or dark object's penumbra needs fewer rays for the same
// error in the image.
constexpr double kPenumbraErrorScale = 0.15, kPenumbraTargetLevels = 0.25;
int penumbra_samples(double levels, int samples_per_light);

// Refinement to an error target (lighting/shadow_error_estimate.h) counts a light again with rotated
// spirals of kRefineSizes samples, each replacing the last count, up to kMaxRefineSamples per
// light. The sizes step by 1.33x to 1.5x, so that a count lands near the size its estimate asks for.
constexpr int kRefineSizes[] = {16,  24,  32,  48,   64,   96,   128,  192, 256,
                                384, 512, 768, 1024, 1536, 2048, 3072, 4096};
constexpr int kRefineSets = int(std::size(kRefineSizes));
constexpr int kMaxRefineSamples = kRefineSizes[kRefineSets - 1];
// Every pixel is done within this many refinement steps: each step that does not end a pixel gives
// one of its lights a larger set.
constexpr int kMaxRefineSteps = kRefineSets + 1;
// A count's error is estimated from how its strata differ: sample i belongs to stratum i % kStrata.
constexpr int kStrata = 4;

struct ShadowConfig {
    Sampler sampler = kDefaultSampler;
    int samples = 16;  // per pixel, shared between the lights
    int light_count = 1;
    double radius = 0.6;  // of the light disc, world units
    double base_bias = 0.001;
    std::shared_ptr<const ShadowLut> lut;
    // Adaptive sampling (lighting/adaptive_shadow.h) and its penumbra sets, null when off; the rim
    // set (on the unit disc, turned per pixel) with adaptive sampling or an error target.
    bool adaptive_sampling = false;
    std::shared_ptr<const ShadowLut> rim;
    std::array<std::shared_ptr<const ShadowLut>, kPenumbraSets> penumbra;
    // Refinement to an error target: the estimated shadow error every pixel is refined to, in 8-bit
    // levels (0: none), and the sets of kRefineSizes samples (null without a target).
    double error_target = 0.0;
    std::array<std::shared_ptr<const ShadowLut>, kRefineSets> refine;

    int samples_per_light() const { return adjust_samples(samples, light_count); }
    bool adaptive() const { return adaptive_sampling; }
    bool refines() const { return error_target > 0.0; }
    // The penumbra set of `count` samples (one of kPenumbraSizes, as penumbra_samples gives).
    const ShadowLut& penumbra_set(int count) const {
        std::size_t k = 0;
        while (kPenumbraSizes[k] < count) ++k;
        return *penumbra[k];
    }
    // The refinement set of `count` samples (one of kRefineSizes).
    const ShadowLut& refine_set(int count) const {
        std::size_t k = 0;
        while (kRefineSizes[k] < count) ++k;
        return *refine[k];
    }
    // Every sample of every set lies within this distance of the light (up to rounding).
    double reach() const {
        // The rim set is there with adaptive sampling or an error target, whose sets reach the rim.
        return radius * (rim ? std::max(lut->max_radius, 1.0) : lut->max_radius);
    }
};

// Makes a config with its LUT built (and the adaptive sets when `adaptive`, the refinement sets and
// the rim when `error_target` > 0).
ShadowConfig make_shadow_config(Sampler sampler, int samples, int light_count, double radius,
                                double base_bias, bool adaptive = false, double error_target = 0.0);

// Sets the sample count (at least 1) and builds the matching LUT. The seed sampler keeps the
// original's table of `samples` entries, of which each light reads the first samples_per_light();
// the others build a table of exactly samples_per_light() entries so every light sees a full disc.
// With `adaptive`, also builds the rim and penumbra sets for the sample count; with
// config.refines(), the rim and the refinement sets.
void set_shadow_samples(ShadowConfig& config, int samples, bool adaptive = false);

}  // namespace rt
