#include "lighting/shadow_error_estimate.h"

#include <algorithm>

namespace rt {

double fraction_error(const std::uint16_t (&strata)[kStrata], int samples) {
    // Stratum k holds the samples i < samples with i % kStrata == k.
    int total = 0, used = 0;
    for (int k = 0; k < kStrata; ++k) total += strata[k];
    const double mean = double(total) / double(samples);
    double spread = 0.0;
    for (int k = 0; k < kStrata && k < samples; ++k) {
        const int n = (samples - k + kStrata - 1) / kStrata;
        const double d = double(strata[k]) / double(n) - mean;
        spread += d * d;
        ++used;
    }
    const double of_mean = used > 1 ? std::sqrt(spread / double(used * (used - 1))) : 0.0;
    return std::max(kStrataErrorScale * of_mean, kPenumbraErrorScale * std::pow(double(samples), -0.75));
}

double record_error(const ShadowRecord& r, double levels) {
    if (r.state == ShadowRecord::settled) return 0.0;
    if (r.state == ShadowRecord::first && r.agrees()) return std::numeric_limits<double>::infinity();
    return fraction_error(r.strata, r.samples) * levels;
}

double pixel_error(std::span<const ShadowRecord> records, std::span<const double> levels) {
    double sum = 0.0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const double e = record_error(records[i], levels[i]);
        sum += e * e;
    }
    return std::sqrt(sum);
}

double sampling_target(double target) {
    return std::sqrt(std::max(target * target - 1.0 / 12.0, 0.5 * target * target));
}

bool pixel_done(std::span<const ShadowRecord> records, std::span<const double> levels, double error_target) {
    const double target = sampling_target(error_target);
    if (pixel_error(records, levels) <= target) return true;
    int uncertain = 0;
    for (const ShadowRecord& r : records) uncertain += r.state != ShadowRecord::settled;
    const double root = std::sqrt(double(uncertain));
    for (std::size_t i = 0; i < records.size(); ++i) {
        const ShadowRecord& r = records[i];
        if (r.state != ShadowRecord::settled && record_error(r, levels[i]) * root > target &&
            r.samples < kMaxRefineSamples)
            return false;
    }
    return true;
}

int refine_size(int samples, double error, double share) {
    for (int m : kRefineSizes) {
        if (m <= samples) continue;
        if (error * std::pow(double(std::max(samples, 1)) / double(m), 0.75) <= share) return m;
    }
    return kMaxRefineSamples;
}

}  // namespace rt
