// How a frame job is split into passes: coarse blocks first, then slices of the shadow samples.
#pragma once

#include <vector>

namespace rt {

enum class RenderMode {
    one_shot,     // one full-resolution pass with every sample (rt-render's default)
    progressive,  // a coarse pass, then full-resolution passes adding slices of the samples
    interactive,  // input is active: coarse passes at reduced resolution only
};

// One pass over the image: pixels in blocks of `block` x `block` share one primary ray (1 is
// full resolution); each pixel adds samples [first_sample, end_sample) of every light's LUT.
struct Pass {
    int block = 1;
    int first_sample = 0;
    int end_sample = 1;
    bool operator==(const Pass&) const = default;
};

// Passes of a job. Progressive: one ray per 8x8 block with one sample, then full-resolution
// slices [0,16), [16,64), [64,256), ... up to samples_per_light: one shadow packet first, then
// slices that grow fourfold (few passes: each costs a sweep over the open pixels). With 16
// samples or fewer the full-resolution pass is the one-shot pass. Interactive: blocks of 8, 4
// and 2 with one sample. One-shot: a single full-resolution pass with every sample.
std::vector<Pass> plan_passes(int samples_per_light, RenderMode mode);

}  // namespace rt
