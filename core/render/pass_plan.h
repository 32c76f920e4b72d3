// How a frame job is split into passes: coarse blocks first, then slices of the shadow samples.
#pragma once

#include <vector>

#include "lighting/shadow_sampling.h"

namespace rt {

enum class RenderMode {
    one_shot,     // one full-resolution pass with every sample (rt-render's default)
    progressive,  // a coarse pass, then full-resolution passes adding slices of the samples
    interactive,  // input is active: coarse passes at reduced resolution only
};

// One pass over the image: pixels in blocks of `block` x `block` share one primary ray (1 is
// full resolution); each pixel adds samples [first_sample, end_sample) of every light's LUT. A
// refinement pass (refine_step > 0, after every sample) takes step `refine_step` toward the error
// target (lighting/shadow_error_estimate.h) at the pixels not yet under it.
struct Pass {
    int block = 1;
    int first_sample = 0;
    int end_sample = 1;
    int refine_step = 0;
    bool operator==(const Pass&) const = default;
};

// Passes of a job. Progressive: one ray per `coarse_block` x `coarse_block` block with one
// sample (none when coarse_block is 0), then full-resolution slices [0,16), [16,64), [64,256),
// ... up to samples_per_light: one shadow packet first, then slices that grow fourfold (few
// passes: each costs a sweep over the open pixels). With 16 samples or fewer the
// full-resolution pass is the one-shot pass. Interactive: blocks of 8, 4 and 2 with one sample.
// One-shot: a single full-resolution pass with every sample. With `refine` (an error target), a
// progressive plan ends with kMaxRefineSteps refinement passes (a job ends with the first that
// leaves no pixel open); a one-shot pass refines each tile to the end itself.
constexpr int kCoarseBlock = 8;
std::vector<Pass> plan_passes(int samples_per_light, RenderMode mode, int coarse_block = kCoarseBlock,
                              bool refine = false);

// What a renderer measured of its last passes (-1: nothing yet), to plan the next coarse pass.
struct PassTimings {
    double coarse_ms = -1.0;  // the last coarse pass (a job's first pass of blocks > 1)
    int coarse_block = 0;     // its block size
    double full_ms = -1.0;    // the last first full-resolution pass (samples [0, 16) or all)
};

// The coarse block of the next progressive job. A coarse pass is there to show something
// before the full pass can, and costs a full pass's fixed part (a sweep over every tile and
// pixel of the image) for 1/64 of its rays: when the full pass takes under kNoCoarseBelowMs it
// is left out (the full image comes within a display frame or so anyway), and when the coarse
// pass, scaled to a block size by its rays, would take more than kCoarseShare of the full pass,
// its blocks grow to 16. Nothing measured yet: kCoarseBlock.
constexpr double kNoCoarseBelowMs = 12.0, kCoarseShare = 0.05;
int choose_coarse_block(const PassTimings& last);

}  // namespace rt
