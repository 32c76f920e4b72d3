#include "ui/render_status.h"

#include <cstdio>

#include "doctor/diagnose.h"

namespace rt {
namespace {

double at_target_percent(const RenderProgress& p) {
    return p.pixels ? 100.0 * double(p.pixels - p.above_target) / double(p.pixels) : 100.0;
}

}  // namespace

std::string render_status(const RenderProgress& p) {
    char text[200];
    if (p.interactive) return "coarse (moving)";
    if (p.error_target > 0.0 && p.errors_known) {
        if (!p.converged) {
            const int n = std::snprintf(
                text, sizeof text, "refining (step %d): est. error %.2f levels, %.1f%% of pixels at target",
                p.refine_steps + 1, p.error_rms, at_target_percent(p));
            if (p.unknown_pixels > 0 && n > 0 && std::size_t(n) < sizeof text)
                std::snprintf(text + n, sizeof text - std::size_t(n), " (%s not yet estimated)",
                              with_thousands(p.unknown_pixels).c_str());
        } else if (p.above_target == 0) {
            std::snprintf(text, sizeof text,
                          "converged: est. error <= %g levels (%.2f RMS over %s penumbra pixels)",
                          p.error_target, p.error_rms, with_thousands(p.uncertain_pixels).c_str());
        } else {
            std::snprintf(text, sizeof text,
                          "converged at the cap: est. error %.2f levels, %.2f%% of pixels at target",
                          p.error_rms, at_target_percent(p));
        }
        return text;
    }
    const int passes = p.error_target > 0.0 ? p.sample_passes : p.pass_count;
    std::snprintf(text, sizeof text, "pass %d of %d%s", std::min(p.passes_done, passes), passes,
                  p.converged ? " (converged)" : "");
    return text;
}

std::string render_hint(const RenderProgress& p, const RenderSettings& settings, int lights) {
    if (!p.converged || p.interactive) return "";
    char text[200];
    if (p.error_target > 0.0) {
        if (!p.errors_known || p.above_target == 0) return "";
        std::snprintf(text, sizeof text,
                      "%s pixels stay over the target at %d samples per light: raise the error target",
                      with_thousands(p.above_target).c_str(), kMaxRefineSamples);
        return text;
    }
    const int each = adjust_samples(settings.samples, lights);
    if (settings.radius <= 0.0 || each >= kNoisySamplesPerLight) return "";
    if (lights > 1)
        std::snprintf(text, sizeof text,
                      "noisy shadows: %d lights share %d samples (%d each); raise samples to %d or set an "
                      "error target",
                      lights, settings.samples, each, kHintSamplesPerLight * lights);
    else
        std::snprintf(text, sizeof text,
                      "noisy shadows: %d samples; raise samples to %d or set an error target",
                      settings.samples, kHintSamplesPerLight);
    return text;
}

}  // namespace rt
