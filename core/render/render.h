// The settings every front end shares, the immutable frame job the workers read, and the
// per-pixel pieces of rendering (primary rays, tiles, candidate culling).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "accel/culling.h"
#include "accel/traversal.h"
#include "image/image.h"
#include "lighting/lighting.h"
#include "render/camera.h"
#include "render/pass_plan.h"
#include "render/settings.h"
#include "render/tile_pools.h"

namespace rt {

struct RayCounters {
    std::uint64_t primary = 0;
    std::uint64_t shadow = 0;
};

struct Tile {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
};

constexpr int kTileSize = 32;

// Tiles covering a width x height image, row by row.
std::vector<Tile> make_tiles(int width, int height, int tile_size = kTileSize);

// An immutable snapshot of everything workers read while they render a frame. An edit makes
// a new job with a higher generation; the old one lives until no worker holds it.
struct FrameJob {
    std::shared_ptr<const PreparedScene> scene;
    LightingSettings lighting;  // holds the shadow LUT (versioned, immutable)
    CameraBasis camera;
    bool interactive = false;  // input is active: coarse passes only
    std::uint64_t generation = 0;
};

// Builds a job. The LUT of `reuse` is kept when the sampler, sample count and light count are
// unchanged (radius, bias and brightness scale unit offsets at sampling time, so they never need
// a new LUT); otherwise a new one is built here, on the caller's thread.
FrameJob make_frame_job(std::shared_ptr<const PreparedScene> scene, const Camera& camera,
                        const RenderSettings& settings, const LightingSettings* reuse = nullptr);

// The cone that holds every primary ray of a tile; false if the tile spans too wide an angle.
bool tile_cone(const CameraBasis& camera, const Tile& tile, RayCone& cone);

// Fills `out` with the bounded shapes that rays of the tile can hit and returns true, or
// returns false when per-ray traversal is the better choice (too many, or too wide a cone).
bool tile_candidates(const FrameJob& job, const Tile& tile, std::vector<std::uint32_t>& out);

// What the primary rays of a tile can hit: the candidates from tile_candidates with their
// camera terms computed once, or (culled false) the whole scene.
struct PrimaryTargets {
    bool culled = false;
    std::vector<std::uint32_t> candidates;
    OriginTerms terms;
};
void find_primary_targets(const FrameJob& job, const Tile& tile, PrimaryTargets& out);

// The targets of a region inside one whose targets (culled) are `parent`: the parent's
// candidates that reach into the region's cone, with no BVH walk.
void narrow_primary_targets(const FrameJob& job, const Tile& region, const PrimaryTargets& parent,
                            PrimaryTargets& out);

// Calls trace(region, targets) for the regions of a tile, with the targets of each. A tile
// whose cone holds too many shapes to share their list is split into quarters, recursively,
// down to kMinSharedRegion pixels or one block of `block` pixels across (their rays traverse
// the BVH). A shared list that is not empty is narrowed for the quarters, down to
// kMinNarrowedRegion pixels, so that a quarter nothing reaches is traced as one empty region:
// its rays beside the shapes test none of them. Region edges stay on the block grid.
constexpr int kMinSharedRegion = 8;
constexpr int kMinNarrowedRegion = 8;
constexpr int kRegionLevels = 4;  // a tile's targets and three levels of quarters at most

template <class Trace>
void trace_primary_regions(const FrameJob& job, const Tile& region, int block, PrimaryTargets* levels,
                           int levels_left, Trace&& trace) {
    const PrimaryTargets& targets = levels[0];
    const int w = region.x1 - region.x0, h = region.y1 - region.y0;
    const int size = w > h ? w : h;
    const bool split =
        levels_left > 1 && size > block &&
        (targets.culled ? !targets.candidates.empty() && size > kMinNarrowedRegion : size > kMinSharedRegion);
    if (!split) {
        trace(region, targets);
        return;
    }
    const int half = (size / 2 + block - 1) / block * block;
    for (int y = region.y0; y < region.y1; y += half) {
        for (int x = region.x0; x < region.x1; x += half) {
            const Tile quarter{x, y, x + half < region.x1 ? x + half : region.x1,
                               y + half < region.y1 ? y + half : region.y1};
            if (targets.culled)
                narrow_primary_targets(job, quarter, targets, levels[1]);
            else
                find_primary_targets(job, quarter, levels[1]);
            trace_primary_regions(job, quarter, block, levels + 1, levels_left - 1, trace);
        }
    }
}

// Whether a tile's rays share gathers from the BVH (the primary candidates of its regions, the
// occluder pools of its shadow rays). A full-resolution tile casts 1024 primary rays with their
// samples, which shared gathers serve. A coarse pass casts one ray per block with one sample:
// in a scene of a few hundred shapes a gather is cheap and often finds a region empty, but in a
// dense one a gather for those few rays walks more of the BVH than the rays would, a set-up
// that grew with the scene (docs/performance.md, "The run of 22 December 2026": rt-bench
// --micro CoarsePass before and after).
// Either way the image is the same.
inline bool shares_gathers(const Pass& pass, const Accel& accel) {
    return pass.block == 1 || accel.bounded.size() <= TilePools::kMaxShapes;
}

// trace(region, targets) for the regions of a tile (trace_primary_regions), or once for the
// whole tile without targets when the pass does not share gathers (shares_gathers).
template <class Trace>
void for_each_primary_region(const FrameJob& job, const Tile& tile, const Pass& pass,
                             PrimaryTargets (&levels)[kRegionLevels], Trace&& trace) {
    if (!shares_gathers(pass, job.scene->accel)) {  // every ray traverses the BVH
        levels[0].culled = false;
        levels[0].candidates.clear();
        trace(tile, levels[0]);
        return;
    }
    find_primary_targets(job, tile, levels[0]);
    trace_primary_regions(job, tile, pass.block, levels, kRegionLevels, trace);
}

// The nearest hit of a primary ray of the region `targets` were found for (the ray of a pixel:
// primary_ray(job.camera, x, y)), testing only those targets. Inline: every pixel calls it, and
// most of its work is the call it makes.
inline bool trace_primary(const FrameJob& job, const Ray& ray, const PrimaryTargets& targets, Hit& hit) {
    const Accel& accel = job.scene->accel;
    return targets.culled
               ? closest_hit_among(accel, targets.candidates, targets.terms, ray, 0.0, kInfinity, hit)
               : closest_hit(accel, ray, 0.0, kInfinity, hit);
}

// The nearest hit of pixel (x, y)'s primary ray in the whole scene (through the BVH), for callers
// that look at single pixels.
bool trace_pixel(const FrameJob& job, int x, int y, Hit& hit);

// The surface seen through pixel (x, y) for a hit found by trace_pixel or trace_primary.
SurfaceHit surface_of(const FrameJob& job, int x, int y, const Hit& hit);
SurfaceHit surface_of(const FrameJob& job, const Ray& ray, const Hit& hit);

struct RenderStats {
    RayCounters rays;
    double render_ms = 0.0;
    int threads = 1;
};

// Renders all samples in one full-resolution pass through the progressive engine.
Image render_image(const PreparedScene& scene, const Camera& camera, const RenderSettings& settings,
                   RenderStats* stats = nullptr);

}  // namespace rt
