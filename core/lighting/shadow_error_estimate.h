// Refinement to an error target: a light's shadow at a pixel estimates its own error from how the
// strata of its samples disagree, and the pixel is counted again with larger sets until its
// estimated error is at most the target or the sets reach kMaxRefineSamples (docs/error-estimate.md
// has the method and its validation). Every decision reads integer counts of deterministic rays,
// so where a pixel stops is a function of the scene and the settings: the progressive renderer,
// which makes one step per pass, and a one-shot frame, which makes them all at once, end with the
// same counts, bit for bit.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

#include "lighting/shadow_sampling.h"

namespace rt {

// The strata estimate's scale and floor (fitted on the seed scenes, docs/error-estimate.md): a
// spiral's strata are spirals of their own, whose fractions scatter about twice as much as the
// whole set errs; and no count of N samples is trusted below the stratified error across an edge,
// kPenumbraErrorScale * N^-3/4 (a few strata agree by chance more often than the error is small).
constexpr double kStrataErrorScale = 0.5;
// A new set's size aims at this share of the pixel's target, so that one step usually suffices.
constexpr double kRefineMargin = 0.7;

// A light's shadow at a pixel while it is refined: `blocked` of `samples` rays, by stratum.
struct ShadowRecord {
    enum State : std::uint8_t {
        first,    // the first samples (the LUT), not yet settled where they agree
        counted,  // a count of a rotated spiral (a refinement or penumbra set)
        settled,  // exact: unlit, no occluder, or proven or rim-checked agreement (error 0)
    };
    std::uint16_t blocked = 0;
    std::uint16_t samples = 1;
    std::uint16_t strata[kStrata] = {};
    State state = settled;

    double fraction() const { return double(blocked) / double(samples); }
    bool agrees() const { return blocked == 0 || blocked == samples; }
};

// The estimated RMS error of a count's blocked fraction: kStrataErrorScale times the standard error
// of the mean of its strata's fractions, never below the floor for its size.
double fraction_error(const std::uint16_t (&strata)[kStrata], int samples);

// The record's estimated error in levels (`levels`: shadow_levels of the light at the pixel): 0
// when settled, infinite for first samples that agree but are not settled yet.
double record_error(const ShadowRecord& r, double levels);

// The pixel's estimated error: the root of the sum of its lights' squares.
double pixel_error(std::span<const ShadowRecord> records, std::span<const double> levels);

// The sampling error a pixel may keep under an error target of `target` levels: its 8-bit value
// rounds by 1/sqrt(12) = 0.29 levels RMS besides, so sqrt(target^2 - 1/12) (0.41 for 0.5), and never
// below target / sqrt(2) (a target within rounding's own error).
double sampling_target(double target);

// Whether a pixel of these records is done at this error target: its estimated sampling error is at
// most sampling_target(target), or no light that it would refine can take a larger set.
bool pixel_done(std::span<const ShadowRecord> records, std::span<const double> levels, double target);

// The size of a new set for a light of estimated error `error` after `samples` samples, aiming at
// `share` levels: the smallest of kRefineSizes above `samples` whose error, scaled by the stratified
// rate (samples / M)^3/4, is at most `share`, else kMaxRefineSamples. For a penumbra whose first
// samples agreed (the rim found it: no estimate yet) pass samples 0 and the floor's error for one
// sample, kPenumbraErrorScale * levels.
int refine_size(int samples, double error, double share);

// One refinement step of a pixel's lights (`records` and `levels` per light). `counter` casts the
// rays: counter.settles(i, all_blocked) settles agreeing first samples of light i (a proof or the
// rim, lighting/adaptive_shadow.h), counter.count(i, set, n, strata) counts light i with the first n
// samples of `set`, adding them to `strata` by stratum. Lights whose first samples agree are
// settled first; then, unless the pixel is under the target already, each light whose error is over
// its share of sampling_target (that / sqrt(uncertain lights)) is counted again with a set of
// refine_size samples (its count replaced). Returns whether the pixel is done (pixel_done).
template <class Counter>
bool refine_step(const ShadowConfig& config, std::span<ShadowRecord> records, std::span<const double> levels,
                 Counter& counter) {
    const double target = sampling_target(config.error_target);
    const std::size_t lights = records.size();
    for (std::size_t i = 0; i < lights; ++i) {
        ShadowRecord& r = records[i];
        // First samples that agree and are not settled stay `first`: a penumbra the rim found.
        if (r.state == ShadowRecord::first && r.agrees() && counter.settles(i, r.blocked == r.samples))
            r.state = ShadowRecord::settled;
    }
    if (pixel_done(records, levels, config.error_target)) return true;
    int uncertain = 0;
    for (std::size_t i = 0; i < lights; ++i) {
        const ShadowRecord& r = records[i];
        uncertain += r.state != ShadowRecord::settled;
    }
    const double root = std::sqrt(double(uncertain)), share = kRefineMargin * target / root;
    for (std::size_t i = 0; i < lights; ++i) {
        ShadowRecord& r = records[i];
        if (r.state == ShadowRecord::settled) continue;
        const bool missed = r.state == ShadowRecord::first && r.agrees();
        const double error = record_error(r, levels[i]);  // infinite when missed
        if (!(error * root > target) || r.samples >= kMaxRefineSamples) continue;
        const int size = missed ? refine_size(0, kPenumbraErrorScale * levels[i], share)
                                : refine_size(r.samples, error, share);
        ShadowRecord next;
        next.state = ShadowRecord::counted;
        next.samples = std::uint16_t(size);
        next.blocked = std::uint16_t(counter.count(i, config.refine_set(size), size, next.strata));
        r = next;
    }
    return pixel_done(records, levels, config.error_target);
}

}  // namespace rt
