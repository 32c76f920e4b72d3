// Shading one tile of a pass, the work item of the progressive renderer's workers
// (render/progressive.cpp): the tile's primary hits and their shading terms, pools of the
// occluders its shadow rays can meet (render/tile_pools.h), the shadow queries
// (lighting/shadow_query.h), and the colours. The first full-resolution pass keeps the pixels
// whose shadows later slices of samples may change in a TileCache, so that later passes only
// cast their rays (refine_tile).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "lighting/occluders.h"
#include "lighting/shadow_error_estimate.h"
#include "render/pass_plan.h"
#include "render/render.h"
#include "render/views.h"

namespace rt {

// Where a tile's pixels go: the job's display buffer, RGBA8 in one atomic word per pixel.
struct TileOutput {
    std::atomic<std::uint32_t>* rgba = nullptr;
    int width = 0;
    const ViewBuffers* views = nullptr;  // what full-resolution passes record beside the image, if asked

    // Fills the w x h block at (x, y) with one colour.
    void fill(int x, int y, int w, int h, std::uint32_t packed) const {
        std::atomic<std::uint32_t>* row = &rgba[std::size_t(y) * std::size_t(width) + std::size_t(x)];
        if (w == 1 && h == 1) {  // full resolution
            row->store(packed, std::memory_order_relaxed);
            return;
        }
        for (int py = 0; py < h; ++py, row += width) {
            for (int px = 0; px < w; ++px) row[px].store(packed, std::memory_order_relaxed);
        }
    }
};

// Per light of an open pixel: the samples blocked so far, and in the top bit whether the light
// is open (lit, with occluders: later slices may change its shadow). Integer counts make the
// sum independent of how the samples are sliced.
constexpr std::uint16_t kOpenLight = 0x8000;

// Bytes a job may spend keeping open pixels' shading between passes. Within it, later passes
// reuse the shading terms; beyond it, they recompute them from the primary hit (a little
// slower, but a many-light scene must not take hundreds of megabytes: page faults are slow).
constexpr std::size_t kKeptBytesBudget = std::size_t(64) << 20;

// A pixel with at least one open light; the others are final after the first full pass.
struct OpenPixel {
    double t;
    std::uint32_t index;
    ShapeKind kind;
    ShapePart part;
    std::uint32_t pixel;
    std::uint32_t first_light;  // its lights are TileCache::lights[first_light, first_light + L)
    std::int32_t kept;          // its entry in TileCache::kept, or -1
};

struct KeptPixel {
    Vec3 color;
    std::uint32_t first_term;  // its terms are TileCache::kept_terms[first_term, first_term + L)
};

// A kept pixel's occluders of one light: a range of TileCache::kept_occluders, planes first.
struct KeptOccluders {
    std::uint32_t offset;
    std::uint16_t planes;
    std::uint16_t bounded;
};

// What a tile keeps between full-resolution passes: its open pixels, their per-light records and,
// within the job's byte budget, their shading terms and occluders.
struct TileCache {
    std::vector<OpenPixel> pixels;
    std::vector<std::uint16_t> lights;
    // With an error target, per pixel and light (as `lights`): the shadow being refined; per pixel:
    // its estimated error (levels) and whether it is done.
    std::vector<ShadowRecord> records;
    std::vector<float> errors;
    std::vector<std::uint8_t> done;
    std::vector<KeptPixel> kept;
    std::vector<LightTerm> kept_terms;       // L per kept pixel
    std::vector<KeptOccluders> kept_ranges;  // L per kept pixel
    std::vector<std::uint32_t> kept_occluders;
    // Per light, the union of the open pixels' occluders: a small superset from which each
    // pixel's own set is found again without a BVH traversal.
    std::vector<OccluderPool> occluders;
};

// A tile's pixels against the error target once its samples are all counted (else zero): how many
// have an estimated error (a penumbra), how many are over the target, how many are still refined,
// and the sum of their errors' squares.
struct TileErrors {
    std::uint32_t uncertain = 0, above = 0, open = 0;
    // Of the uncertain: those too few samples cannot estimate yet (kUnknownError), which count as
    // above the target and stay out of sum_sq.
    std::uint32_t unknown = 0;
    double sum_sq = 0.0;
    int steps = 0;  // refinement steps a one-shot tile took
    TileErrors& operator+=(const TileErrors& o) {
        uncertain += o.uncertain, above += o.above, open += o.open, unknown += o.unknown, sum_sq += o.sum_sq;
        steps = std::max(steps, o.steps);
        return *this;
    }
};

// Shades a tile from its primary rays (coarse passes, one-shot, the first full pass), keeping the
// open pixels in `cache` when given; `kept_bytes` is what the job's caches hold so far. A one-shot
// pass with an error target refines the tile to the end here.
void shade_tile(const FrameJob& job, const Pass& pass, const Tile& tile, const TileOutput& out,
                TileCache* cache, std::atomic<std::size_t>& kept_bytes, RayCounters& rays,
                TileErrors& errors);

// Adds a later slice of samples, or a refinement step, to the open pixels `cache` kept.
void refine_tile(const FrameJob& job, const Pass& pass, TileCache& cache, const TileOutput& out,
                 RayCounters& rays, TileErrors& errors);

}  // namespace rt
