// The Render section's status line and hint, in words that say what the image on screen is: a
// coarse picture while the view moves, the passes of the samples, the refinement toward the error
// target with its estimated error, and "converged" only once the full-resolution image is final.
#pragma once

#include <string>

#include "render/progressive.h"

namespace rt {

// "coarse (moving)", "pass 2 of 3", "refining (step 2): est. error 1.3 levels, 93.1% of pixels at
// target", "converged: est. error <= 0.5 levels (0.31 RMS over 5,210 penumbra pixels)", "converged
// at the cap: ...", or "pass 2 of 2 (converged)".
std::string render_status(const RenderProgress& p);

// What to raise when the converged image is noisier than it need be, else "": lights sharing too
// few samples without an error target (e.g. 16 samples over 5 lights), or pixels left over the
// target at the cap. `settings`: the document's, `lights`: the scene's light count.
std::string render_hint(const RenderProgress& p, const RenderSettings& settings, int lights);

// Fewer samples per light than this leave a penumbra visibly noisy (at 4 the sweep's penumbrae err
// by 5 levels RMS at the default sampler, docs/performance.md "Speed against error"); the hint asks for
// kHintSamplesPerLight each (2.5 levels).
constexpr int kNoisySamplesPerLight = 8, kHintSamplesPerLight = 16;

}  // namespace rt
