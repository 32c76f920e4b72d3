// The Render section's words (app/ui/render_status.h): "converged" only for a final image, the
// coarse passes of a drag said as such, and a hint naming the setting to raise.
#include <gtest/gtest.h>

#include "ui/render_status.h"

namespace rt {
namespace {

RenderProgress passes(int done, int count, bool converged) {
    RenderProgress p;
    p.passes_done = done, p.pass_count = count, p.converged = converged;
    return p;
}

TEST(RenderStatus, ConvergedOnlyWhenTheFinalPassLanded) {
    EXPECT_EQ(render_status(passes(1, 3, false)), "pass 1 of 3");
    EXPECT_EQ(render_status(passes(3, 3, true)), "pass 3 of 3 (converged)");
}

// An interactive job ends after its coarse passes: its "converged" is no final image.
TEST(RenderStatus, ADragIsCoarse) {
    RenderProgress p = passes(3, 3, true);
    p.interactive = true;
    EXPECT_EQ(render_status(p), "coarse (moving)");
    EXPECT_EQ(render_hint(p, RenderSettings{}, 5), "");
}

TEST(RenderStatus, RefiningThenConvergedToTheTarget) {
    RenderProgress p = passes(2, 4, false);
    p.error_target = 0.5, p.errors_known = true, p.sample_passes = 2, p.refine_steps = 1;
    p.pixels = 1000, p.above_target = 70, p.uncertain_pixels = 5210, p.error_rms = 1.25;
    EXPECT_EQ(render_status(p), "refining (step 2): est. error 1.25 levels, 93.0% of pixels at target");
    p.unknown_pixels = 3120;
    EXPECT_EQ(
        render_status(p),
        "refining (step 2): est. error 1.25 levels, 93.0% of pixels at target (3,120 not yet estimated)");
    p.unknown_pixels = 0;
    p.converged = true, p.above_target = 0, p.error_rms = 0.31;
    EXPECT_EQ(render_status(p), "converged: est. error <= 0.5 levels (0.31 RMS over 5,210 penumbra pixels)");
    EXPECT_EQ(render_hint(p, RenderSettings{}, 5), "");
    p.above_target = 12;
    EXPECT_EQ(render_status(p), "converged at the cap: est. error 0.31 levels, 98.80% of pixels at target");
    EXPECT_EQ(render_hint(p, RenderSettings{}, 5),
              "12 pixels stay over the target at 4096 samples per light: raise the error target");
}

// 16 samples over 5 lights (stress_200_objects) are 4 each: the hint says what to raise.
TEST(RenderStatus, HintForLightsSharingTooFewSamples) {
    RenderSettings s;
    s.samples = 16, s.radius = 0.6;
    const RenderProgress done = passes(3, 3, true);
    EXPECT_EQ(
        render_hint(done, s, 5),
        "noisy shadows: 5 lights share 16 samples (4 each); raise samples to 80 or set an error target");
    EXPECT_EQ(render_hint(done, s, 2), "");  // 8 each
    s.samples = 4;
    EXPECT_EQ(render_hint(done, s, 1),
              "noisy shadows: 4 samples; raise samples to 16 or set an error target");
    s.radius = 0.0;  // hard shadows: nothing to sample
    EXPECT_EQ(render_hint(done, s, 1), "");
    EXPECT_EQ(render_hint(passes(1, 3, false), RenderSettings{.samples = 4}, 1), "");  // not yet converged
}

}  // namespace
}  // namespace rt
