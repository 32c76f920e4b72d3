#include "lighting/shadow_sampling.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iterator>
#include <numbers>

#include "base/enum_names.h"

namespace rt {
namespace {

std::atomic<std::uint64_t> next_lut_version{1};

// The formula of the original's lighting document, with its integer ring index.
glm::dvec2 seed_offset(int i, int count) {
    const int grid = std::max(1, int(std::sqrt(double(count))));
    const double angle = 2.0 * std::numbers::pi * double(i % grid) / double(grid);
    const double r = (double(i / grid) + 0.5) / double(grid);
    return {r * std::cos(angle), r * std::sin(angle)};
}

// Golden-angle spiral with equal-area rings: r = sqrt((i + 0.5) / n).
glm::dvec2 fibonacci_offset(int i, int count) {
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    const double r = std::sqrt((double(i) + 0.5) / double(count));
    const double angle = golden_angle * double(i);
    return {r * std::cos(angle), r * std::sin(angle)};
}

// Van der Corput radical inverse in base 2.
double radical_inverse2(std::uint32_t i) {
    i = (i << 16) | (i >> 16);
    i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
    i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
    i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
    i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
    return double(i) * 0x1p-32;
}

// Point i of the n-point Hammersley set, mapped to the disc by Shirley and Chiu's concentric map,
// which keeps the set's stratification (equal areas stay equal).
glm::dvec2 hammersley_offset(int i, int count) {
    const double a = 2.0 * (double(i) + 0.5) / double(count) - 1.0;
    const double b = 2.0 * radical_inverse2(std::uint32_t(i)) + 1.0 / double(count) - 1.0;
    if (a == 0.0 && b == 0.0) return {0.0, 0.0};
    const double quarter = std::numbers::pi / 4.0;
    const bool wide = std::abs(a) > std::abs(b);
    const double r = wide ? a : b;
    const double angle = wide ? quarter * (b / a) : 2.0 * quarter - quarter * (a / b);
    return {r * std::cos(angle), r * std::sin(angle)};
}

// Pairs of opposite points, offsets c + 2k and c + 2k + 1 = -(offset c + 2k), on equal-area rings
// of a golden-angle spiral, after one sample at the centre when the count is odd (c = 1; it takes
// the first ring's area). Every line through the centre splits every pair it does not pass through, so a
// straight shadow edge through the light's centre blocks exactly half of the pairs.
glm::dvec2 symmetric_offset(int i, int count) {
    const int centre = count % 2;
    if (centre && i == 0) return {0.0, 0.0};
    const int k = (i - centre) / 2;
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    const double r = std::sqrt(double(centre + 2 * k + 1) / double(count));
    const double side = (i - centre) % 2 ? -1.0 : 1.0;
    const double angle = golden_angle * double(k);
    return {side * r * std::cos(angle), side * r * std::sin(angle)};
}

}  // namespace

constexpr std::string_view kSamplerNames[] = {"seed", "fibonacci", "rotated", "hammersley", "symmetric"};
static_assert(std::size(kSamplerNames) == std::size(kAllSamplers));

std::string_view sampler_name(Sampler s) {
    return enum_name(kSamplerNames, s);
}

std::optional<Sampler> sampler_from_name(std::string_view name) {
    return enum_from_name<Sampler>(kSamplerNames, name);
}

std::string sampler_names() {
    std::string names;
    for (Sampler s : kAllSamplers) {
        if (!names.empty()) names += ", ";
        names.append("'").append(sampler_name(s)).append("'");
    }
    return names;
}

std::vector<glm::dvec2> make_disc_offsets(Sampler sampler, int count) {
    std::vector<glm::dvec2> offsets(std::size_t(std::max(count, 0)));
    for (int i = 0; i < count; ++i) {
        offsets[std::size_t(i)] = sampler == Sampler::seed         ? seed_offset(i, count)
                                  : sampler == Sampler::hammersley ? hammersley_offset(i, count)
                                  : sampler == Sampler::symmetric  ? symmetric_offset(i, count)
                                                                   : fibonacci_offset(i, count);
    }
    return offsets;
}

int adjust_samples(int samples, int light_count) {
    if (light_count <= 1) return std::max(samples, 1);
    return std::max(1, (samples + light_count - 1) / light_count);
}

ShadowConfig make_shadow_config(Sampler sampler, int samples, int light_count, double radius,
                                double base_bias, bool adaptive, double error_target) {
    ShadowConfig config;
    config.sampler = sampler;
    config.light_count = std::max(light_count, 1);
    config.radius = radius;
    config.base_bias = base_bias;
    config.error_target = error_target;
    set_shadow_samples(config, samples, adaptive);
    return config;
}

namespace {

std::shared_ptr<const ShadowLut> make_lut(Sampler sampler, std::vector<glm::dvec2> offsets) {
    auto lut = std::make_shared<ShadowLut>();
    lut->sampler = sampler;
    lut->offsets = std::move(offsets);
    for (const auto& o : lut->offsets) lut->max_radius = std::max(lut->max_radius, glm::length(o));
    lut->version = next_lut_version.fetch_add(1, std::memory_order_relaxed);
    return lut;
}

// kRimSamples points evenly on the unit circle (turned per pixel like the rotated sampler).
std::vector<glm::dvec2> rim_offsets() {
    std::vector<glm::dvec2> rim;
    for (int i = 0; i < kRimSamples; ++i) {
        const double angle = 2.0 * std::numbers::pi * double(i) / double(kRimSamples);
        rim.push_back({std::cos(angle), std::sin(angle)});
    }
    return rim;
}

}  // namespace

void set_shadow_samples(ShadowConfig& config, int samples, bool adaptive) {
    config.samples = std::max(samples, 1);
    const int count = config.sampler == Sampler::seed ? config.samples : config.samples_per_light();
    config.lut = make_lut(config.sampler, make_disc_offsets(config.sampler, count));
    config.adaptive_sampling = adaptive;
    config.rim = adaptive || config.refines() ? make_lut(Sampler::rotated, rim_offsets()) : nullptr;
    config.penumbra = {};
    config.refine = {};
    if (config.refines()) {
        for (int k = 0; k < kRefineSets; ++k)
            config.refine[std::size_t(k)] =
                make_lut(kPenumbraSampler, make_disc_offsets(kPenumbraSampler, kRefineSizes[k]));
    }
    if (!adaptive) return;
    for (int k = 0; k < kPenumbraSets; ++k)
        config.penumbra[std::size_t(k)] =
            make_lut(kPenumbraSampler, make_disc_offsets(kPenumbraSampler, kPenumbraSizes[k]));
}

int penumbra_samples(double levels, int samples_per_light) {
    // levels * scale * M^-3/4 <= target  <=>  M >= (levels * scale / target)^(4/3)
    const double needed =
        std::pow(std::max(levels, 0.0) * kPenumbraErrorScale / kPenumbraTargetLevels, 4.0 / 3.0);
    for (int m : kPenumbraSizes)
        if (m >= needed && m >= 4 * samples_per_light) return m;
    return kMaxPenumbraSamples;
}

}  // namespace rt
