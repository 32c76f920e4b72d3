#include "render/progressive.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>

#include "lighting/lighting_utils.h"
#include "lighting/shadow_calc.h"
#include "render/parallel.h"
#include "render/tile_pools.h"

namespace rt {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kTileMask = 0xffffffffull;

std::int64_t nanoseconds_since(Clock::time_point start) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
}

std::uint32_t pack_rgba(const Vec3& c) {
    return std::uint32_t(to_byte(c.r)) | std::uint32_t(to_byte(c.g)) << 8 |
           std::uint32_t(to_byte(c.b)) << 16 | 0xff000000u;
}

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

}  // namespace

struct ProgressiveRenderer::TileCache {
    std::vector<OpenPixel> pixels;
    std::vector<std::uint16_t> lights;
    std::vector<KeptPixel> kept;
    std::vector<LightTerm> kept_terms;       // L per kept pixel
    std::vector<KeptOccluders> kept_ranges;  // L per kept pixel
    std::vector<std::uint32_t> kept_occluders;
    // Per light, the union of the open pixels' occluders: a small superset from which each
    // pixel's own set is found again without a BVH traversal.
    std::vector<OccluderPool> occluders;
};

// Recycles display buffers: a fresh 1280x720 buffer costs about 10 ms of page faults on this
// machine kind, more than the whole coarse pass. A buffer returns here when its job is dropped.
struct ProgressiveRenderer::BufferPool : std::enable_shared_from_this<BufferPool> {
    using Pixels = std::atomic<std::uint32_t>;
    static constexpr std::size_t kKept = 4;

    std::mutex mutex;
    std::vector<std::pair<std::size_t, std::unique_ptr<Pixels[]>>> free;

    // A buffer of `size` pixels, contents unspecified (every job's first pass writes them all).
    std::shared_ptr<Pixels[]> take(std::size_t size) {
        std::unique_ptr<Pixels[]> buffer;
        {
            std::lock_guard lock(mutex);
            auto it = std::find_if(free.begin(), free.end(), [&](const auto& f) { return f.first == size; });
            if (it != free.end()) {
                buffer = std::move(it->second);
                free.erase(it);
            }
        }
        if (!buffer) buffer = std::make_unique<Pixels[]>(size);
        return std::shared_ptr<Pixels[]>(buffer.release(), [pool = shared_from_this(), size](Pixels* p) {
            std::lock_guard lock(pool->mutex);
            if (pool->free.size() >= kKept) pool->free.erase(pool->free.begin());
            pool->free.emplace_back(size, std::unique_ptr<Pixels[]>(p));
        });
    }
};

// The mutable side of a job: work counters, per-pixel accumulation and the display buffer.
struct ProgressiveRenderer::JobState {
    std::shared_ptr<const FrameJob> job;
    std::uint64_t generation = 0;
    std::vector<Pass> passes;
    std::vector<Tile> tiles;
    int width = 0, height = 0, lights = 0;
    Clock::time_point start = Clock::now();

    // Work hand-out: the current pass in the high half, the next tile in the low half.
    std::atomic<std::uint64_t> ticket{0};
    std::unique_ptr<std::atomic<int>[]> tiles_done;  // per pass

    // Between full-resolution passes, per tile: the pixels whose shadows are still open.
    bool keeps_pixels = false;
    std::vector<TileCache> caches;
    std::atomic<std::size_t> kept_bytes{0};

    std::shared_ptr<std::atomic<std::uint32_t>[]> rgba;
    std::unique_ptr<std::atomic<std::uint32_t>[]> tile_versions;  // grows as each tile's pixels land
    std::atomic<std::uint64_t> version{0};
    std::atomic<int> passes_done{0};
    std::atomic<std::uint64_t> primary_rays{0}, shadow_rays{0};
    std::atomic<std::int64_t> coarse_ns{-1}, finish_ns{-1}, last_pass_ns{0}, pass_start_ns{0};

    bool finished() const { return passes_done.load(std::memory_order_acquire) == int(passes.size()); }
};

ProgressiveRenderer::ProgressiveRenderer(int threads, bool background) : buffers_(std::make_shared<BufferPool>()) {
    const int n = threads > 0 ? threads : hardware_threads();
    for (int i = 0; i < n; ++i) {
        workers_.emplace_back([this, background] {
            // Needs no privilege; failing it only costs the window some smoothness.
            const sched_param batch{};
            if (background) (void)pthread_setschedparam(pthread_self(), SCHED_BATCH, &batch);
            work();
        });
    }
}

ProgressiveRenderer::~ProgressiveRenderer() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
}

std::uint64_t ProgressiveRenderer::restart(std::shared_ptr<const LitScene> scene, const Camera& camera,
                                           const RenderSettings& settings, RenderMode mode) {
    LightingSettings reuse;
    {
        std::lock_guard lock(mutex_);
        reuse = last_lighting_;
    }
    auto job = std::make_shared<FrameJob>(make_frame_job(std::move(scene), camera, settings, &reuse));
    job->interactive = mode == RenderMode::interactive;

    auto state = std::make_shared<JobState>();
    state->passes = plan_passes(job->lighting.shadow.samples_per_light(), mode);
    state->width = settings.width;
    state->height = settings.height;
    state->lights = int(job->scene->lights.size());
    state->tiles = make_tiles(settings.width, settings.height);
    state->tiles_done = std::make_unique<std::atomic<int>[]>(state->passes.size());
    state->keeps_pixels = std::count_if(state->passes.begin(), state->passes.end(),
                                        [](const Pass& p) { return p.block == 1; }) > 1;
    if (state->keeps_pixels) state->caches.resize(state->tiles.size());
    state->rgba = buffers_->take(std::size_t(settings.width) * std::size_t(settings.height));
    state->tile_versions = std::make_unique<std::atomic<std::uint32_t>[]>(state->tiles.size());
    {
        std::lock_guard lock(mutex_);
        job->generation = next_generation_++;
        state->generation = job->generation;
        state->job = job;
        last_lighting_ = job->lighting;
        current_ = state;
        current_generation_.store(job->generation, std::memory_order_release);
    }
    wake_.notify_all();
    return job->generation;
}

bool ProgressiveRenderer::has_work(const JobState& state) const {
    const std::uint64_t t = state.ticket.load(std::memory_order_acquire);
    return (t >> 32) < state.passes.size() && (t & kTileMask) < state.tiles.size();
}

void ProgressiveRenderer::work() {
    for (;;) {
        std::shared_ptr<JobState> state;
        std::shared_ptr<const FrameJob> job;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || (current_ && has_work(*current_)); });
            if (stop_) return;
            state = current_;
            job = state->job;
        }
        run(*state, *job);
    }
}

void ProgressiveRenderer::run(JobState& state, const FrameJob& job) {
    // Generation check between tiles: a restart makes every worker drop this job.
    while (current_generation_.load(std::memory_order_acquire) == job.generation) {
        const std::uint64_t t = state.ticket.fetch_add(1, std::memory_order_acq_rel);
        const std::size_t pass = t >> 32, tile = t & kTileMask;
        if (pass >= state.passes.size() || tile >= state.tiles.size()) break;  // wait for the next pass
        RayCounters rays;
        render_tile(state, job, int(pass), int(tile), rays);
        // Counted before the tile is: once a pass completes, its rays are all in the totals.
        state.primary_rays.fetch_add(rays.primary, std::memory_order_relaxed);
        state.shadow_rays.fetch_add(rays.shadow, std::memory_order_relaxed);
        if (state.tiles_done[pass].fetch_add(1, std::memory_order_acq_rel) + 1 == int(state.tiles.size())) {
            complete_pass(state, job, int(pass));
        }
    }
}

void ProgressiveRenderer::render_tile(JobState& state, const FrameJob& job, int pass_index, int tile_index,
                                      RayCounters& rays) {
    const Pass& pass = state.passes[std::size_t(pass_index)];
    if (pass.block == 1 && pass.first_sample > 0) {
        refine_tile(state, job, pass, state.caches[std::size_t(tile_index)], rays);
    } else {
        TileCache* cache =
            pass.block == 1 && state.keeps_pixels ? &state.caches[std::size_t(tile_index)] : nullptr;
        shade_tile(state, job, pass, state.tiles[std::size_t(tile_index)], cache, rays);
    }
    state.tile_versions[std::size_t(tile_index)].fetch_add(1, std::memory_order_release);
    state.version.fetch_add(1, std::memory_order_release);
}

namespace {

// Sorts and deduplicates a list of indices.
void make_set(std::vector<std::uint32_t>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

// A primary hit of a tile, shaded up to its shadows.
struct TileHit {
    int x, y;  // the pixel shaded (a block's centre in coarse passes)
    int bx, by, bw, bh;
    Hit hit;
    std::uint32_t first_term;  // its terms are terms[first_term, first_term + L)
};

}  // namespace

// In three steps: the primary hits of the whole tile with their shading terms; per light, pools
// of the occluders the shadow rays of the tile, or of its quarters, could meet (most points see
// most lights past a few shapes or none, and then need no cone or BVH walk of their own); then
// each point's own occluders and shadow rays.
void ProgressiveRenderer::shade_tile(JobState& state, const FrameJob& job, const Pass& pass, const Tile& tile,
                                     TileCache* cache, RayCounters& rays) {
    const LitScene& scene = *job.scene;
    const Accel& accel = scene.accel;
    const ShadowConfig& shadow = job.lighting.shadow;
    const std::size_t lights = std::size_t(state.lights);
    const int k = shadow.samples_per_light();
    thread_local PrimaryTargets region_targets[kRegionLevels];  // a region's, then its quarters', ...
    thread_local std::vector<TileHit> hits;
    thread_local std::vector<SurfaceHit> surfaces;  // per hit, then shaded together
    thread_local std::vector<Vec3> colors;          // per hit: the object's colour
    thread_local std::vector<LightTerm> terms;
    thread_local std::vector<std::uint16_t> leaves;     // per hit: TilePools::leaf_of its block
    thread_local std::vector<const Vec3*> origins;      // of one light, per hit: null where unlit
    thread_local std::vector<TilePools> pools;          // per light
    thread_local std::vector<double> blocked_fraction;  // per hit and light
    thread_local std::vector<Occluders> occluders;      // per light, of the current pixel
    hits.clear();
    surfaces.clear();
    const int cols = (tile.x1 - tile.x0 + pass.block - 1) / pass.block;
    const int rows = (tile.y1 - tile.y0 + pass.block - 1) / pass.block;
    if (terms.size() < std::size_t(cols * rows) * lights) terms.resize(std::size_t(cols * rows) * lights);
    pools.resize(lights);
    occluders.resize(lights);
    if (cache) cache->occluders.resize(lights);
    const int slice = pass.end_sample - pass.first_sample;
    const std::size_t kept_size = sizeof(KeptPixel) + lights * (sizeof(LightTerm) + sizeof(KeptOccluders));
    std::size_t kept_bytes = 0;

    auto fill = [&](const TileHit& h, std::uint32_t packed) {
        std::atomic<std::uint32_t>* row =
            &state.rgba[std::size_t(h.by) * std::size_t(state.width) + std::size_t(h.bx)];
        if (h.bw == 1 && h.bh == 1) {  // full resolution
            row->store(packed, std::memory_order_relaxed);
            return;
        }
        for (int py = 0; py < h.bh; ++py, row += state.width) {
            for (int px = 0; px < h.bw; ++px) row[px].store(packed, std::memory_order_relaxed);
        }
    };
    const std::uint32_t background = pack_rgba(Vec3(0.0));
    int row_x[kTileSize];  // a region row's block centres and their primary rays
    Vec3 row_directions[kTileSize];
    for_each_primary_region(
        job, tile, pass.block, region_targets, [&](const Tile& region, const PrimaryTargets& targets) {
            if (targets.culled && targets.candidates.empty() && accel.planes.empty()) {
                // Nothing in the region's cone: every ray misses.
                const int blocks = ((region.x1 - region.x0 + pass.block - 1) / pass.block) *
                                   ((region.y1 - region.y0 + pass.block - 1) / pass.block);
                rays.primary += std::uint64_t(blocks);
                fill(TileHit{0, 0, region.x0, region.y0, region.x1 - region.x0, region.y1 - region.y0, {}, 0},
                     background);
                return;
            }
            for (int by = region.y0; by < region.y1; by += pass.block) {
                // A block is shaded at its centre pixel; full resolution is a block of one.
                const int bh = std::min(pass.block, region.y1 - by), y = by + bh / 2;
                int row = 0;
                for (int bx = region.x0; bx < region.x1; bx += pass.block)
                    row_x[row++] = bx + std::min(pass.block, region.x1 - bx) / 2;
                primary_directions(job.camera, row_x, row, y, row_directions);
                row = 0;
                for (int bx = region.x0; bx < region.x1; bx += pass.block, ++row) {
                    TileHit h;
                    h.bx = bx;
                    h.by = by;
                    h.bw = std::min(pass.block, region.x1 - bx);
                    h.bh = bh;
                    h.x = row_x[row];
                    h.y = y;
                    ++rays.primary;
                    const Ray ray{job.camera.position, row_directions[row]};
                    if (!trace_primary(job, ray, targets, h.hit)) {
                        fill(h, background);
                        continue;
                    }
                    h.first_term = std::uint32_t(hits.size() * lights);  // room for every block's
                    surfaces.push_back(surface_of(job, ray, h.hit));
                    hits.push_back(h);
                }
            }
        });
    colors.resize(hits.size());
    prepare_lighting(scene, job.lighting, surfaces, terms.data(), colors.data());
    leaves.resize(hits.size());
    for (std::size_t j = 0; j < hits.size(); ++j)
        leaves[j] = TilePools::leaf_of((hits[j].bx - tile.x0) / pass.block,
                                       (hits[j].by - tile.y0) / pass.block, cols);
    for (std::size_t i = 0; i < lights && !accel.brute_force; ++i) {
        origins.resize(hits.size());
        for (std::size_t j = 0; j < hits.size(); ++j) {
            const LightTerm& term = terms[hits[j].first_term + i];
            origins[j] = term.lit ? &term.origin : nullptr;
        }
        pools[i].build(accel, shadow, scene.lights[i].position, cols, rows, leaves, origins);
    }

    blocked_fraction.assign(hits.size() * lights, 0.0);
    if (!cache && !accel.brute_force) {
        // Nothing to keep for later passes: the shadows light by light, in tight loops over
        // the hits.
        Occluders& o = occluders[0];
        for (std::size_t i = 0; i < lights; ++i) {
            const TilePools& tile_pools = pools[i];
            const Vec3& light_pos = scene.lights[i].position;
            for (std::size_t j = 0; j < hits.size(); ++j) {
                const LightTerm& t = terms[j * lights + i];
                if (!t.lit) continue;
                rays.shadow += std::uint64_t(slice);  // samples resolved by culling count too
                if (tile_pools.sees_whole_light(j)) continue;
                if (tile_pools.has_pool(j))
                    gather_occluders_among(accel, t.origin, light_pos, shadow, *tile_pools.pool_of(j), o);
                else
                    gather_occluders(accel, t.origin, light_pos, shadow, o);
                if (o.empty()) continue;
                const std::uint32_t pixel = std::uint32_t(hits[j].y * state.width + hits[j].x);
                blocked_fraction[j * lights + i] =
                    double(count_blocked_by(accel, o.planes, o.bounded, t.origin, light_pos, shadow,
                                            pass.first_sample, pass.end_sample, pixel)) /
                    double(slice);
            }
        }
    } else {  // per hit, keeping what later passes need
        for (std::size_t hit_index = 0; hit_index < hits.size(); ++hit_index) {
            const TileHit& h = hits[hit_index];
            const LightTerm* t = terms.data() + h.first_term;
            const std::uint32_t pixel = std::uint32_t(h.y * state.width + h.x);
            const std::size_t first_light = cache ? cache->lights.size() : 0;
            bool open_pixel = false;
            std::size_t occluder_count = 0;
            for (std::size_t i = 0; i < lights; ++i) {
                std::uint16_t record = 0;
                Occluders& o = occluders[i];
                o.planes.clear();
                o.bounded.clear();
                if (t[i].lit) {
                    int blocked = 0;
                    bool open = true;
                    if (accel.brute_force) {  // the reference: every ray against every shape
                        blocked = count_blocked_samples(accel, t[i].origin, scene.lights[i].position, shadow,
                                                        pass.first_sample, pass.end_sample, pixel);
                    } else {
                        const TilePools& tile_pools = pools[i];
                        if (!tile_pools.has_pool(hit_index))
                            gather_occluders(accel, t[i].origin, scene.lights[i].position, shadow, o);
                        else if (!tile_pools.sees_whole_light(hit_index))
                            gather_occluders_among(accel, t[i].origin, scene.lights[i].position, shadow,
                                                   *tile_pools.pool_of(hit_index), o);
                        open = !o.empty();
                        if (open)  // the call alone costs more than most lit points' whole shading
                            blocked = count_blocked_by(accel, o.planes, o.bounded, t[i].origin,
                                                       scene.lights[i].position, shadow, pass.first_sample,
                                                       pass.end_sample, pixel);
                    }
                    blocked_fraction[hit_index * lights + i] = double(blocked) / double(slice);
                    // Samples resolved by culling count as shadow rays too, as in the one-shot.
                    rays.shadow += std::uint64_t(open || !cache ? slice : k);
                    record = std::uint16_t(blocked | (open ? kOpenLight : 0));
                    open_pixel = open_pixel || open;
                    if (cache && open) {
                        OccluderPool& pool = cache->occluders[i];
                        pool.planes.insert(pool.planes.end(), o.planes.begin(), o.planes.end());
                        pool.bounded.insert(pool.bounded.end(), o.bounded.begin(), o.bounded.end());
                        occluder_count += o.planes.size() + o.bounded.size();
                    }
                }
                if (cache) cache->lights.push_back(record);
            }
            if (cache && open_pixel) {
                OpenPixel open{
                    h.hit.t, h.hit.prim.index, h.hit.prim.kind, h.hit.part, pixel, std::uint32_t(first_light),
                    -1};
                const std::size_t bytes = kept_size + occluder_count * sizeof(std::uint32_t);
                const bool short_lists = occluder_count < 0xffff;
                if (!accel.brute_force && short_lists &&
                    state.kept_bytes.load(std::memory_order_relaxed) + kept_bytes + bytes <=
                        kKeptBytesBudget) {
                    kept_bytes += bytes;
                    open.kept = std::int32_t(cache->kept.size());
                    cache->kept.push_back({colors[hit_index], std::uint32_t(cache->kept_terms.size())});
                    cache->kept_terms.insert(cache->kept_terms.end(), t, t + lights);
                    for (const Occluders& o : occluders) {
                        cache->kept_ranges.push_back({std::uint32_t(cache->kept_occluders.size()),
                                                      std::uint16_t(o.planes.size()),
                                                      std::uint16_t(o.bounded.size())});
                        cache->kept_occluders.insert(cache->kept_occluders.end(), o.planes.begin(),
                                                     o.planes.end());
                        cache->kept_occluders.insert(cache->kept_occluders.end(), o.bounded.begin(),
                                                     o.bounded.end());
                    }
                }
                cache->pixels.push_back(open);
            } else if (cache) {
                cache->lights.resize(first_light);
            }
        }
    }
    // The colours, four hits per SIMD block (colors holds the objects' and then the lit ones).
    combine_lighting(scene, job.lighting, colors, terms.data(), blocked_fraction.data(), colors.data());
    for (std::size_t j = 0; j < hits.size(); ++j) fill(hits[j], pack_rgba(colors[j]));
    if (cache) {
        for (OccluderPool& pool : cache->occluders) {
            make_set(pool.planes);
            make_set(pool.bounded);
            set_pool_balls(accel, pool);
        }
        state.kept_bytes.fetch_add(kept_bytes, std::memory_order_relaxed);
    }
}

void ProgressiveRenderer::refine_tile(JobState& state, const FrameJob& job, const Pass& pass,
                                      TileCache& cache, RayCounters& rays) {
    const LitScene& scene = *job.scene;
    const Accel& accel = scene.accel;
    const ShadowConfig& shadow = job.lighting.shadow;
    const std::size_t lights = std::size_t(state.lights);
    // Per open pixel: its terms, shadows and colour, combined four pixels per SIMD block.
    thread_local std::vector<LightTerm> all_terms;
    thread_local std::vector<double> all_shadows;
    thread_local std::vector<Vec3> colors;
    thread_local Occluders occluders;
    all_terms.resize(cache.pixels.size() * lights);
    all_shadows.resize(cache.pixels.size() * lights);
    colors.resize(cache.pixels.size());
    for (std::size_t pixel_index = 0; pixel_index < cache.pixels.size(); ++pixel_index) {
        const OpenPixel& p = cache.pixels[pixel_index];
        LightTerm* terms = all_terms.data() + pixel_index * lights;
        double* shadows = all_shadows.data() + pixel_index * lights;
        Vec3& base = colors[pixel_index];
        const KeptPixel* kept = p.kept >= 0 ? &cache.kept[std::size_t(p.kept)] : nullptr;
        if (kept) {
            base = kept->color;
            std::copy_n(cache.kept_terms.begin() + kept->first_term, lights, terms);
        } else {  // over the budget: recompute the shading from the primary hit
            Hit hit;
            hit.t = p.t;
            hit.prim = {p.kind, p.index};
            hit.part = p.part;
            const int x = int(p.pixel % std::uint32_t(state.width)),
                      y = int(p.pixel / std::uint32_t(state.width));
            base = prepare_lighting(scene, job.lighting, surface_of(job, x, y, hit), terms);
        }
        for (std::size_t i = 0; i < lights; ++i) {
            std::uint16_t& record = cache.lights[p.first_light + i];
            if (record & kOpenLight) {
                const Vec3& origin = terms[i].origin;
                const Vec3& light_pos = scene.lights[i].position;
                int blocked;
                if (accel.brute_force) {
                    blocked = count_blocked_samples(accel, origin, light_pos, shadow, pass.first_sample,
                                                    pass.end_sample, p.pixel);
                } else if (kept) {
                    const KeptOccluders& r = cache.kept_ranges[kept->first_term + i];
                    const std::uint32_t* occ = cache.kept_occluders.data() + r.offset;
                    blocked =
                        count_blocked_by(accel, {occ, r.planes}, {occ + r.planes, r.bounded}, origin,
                                         light_pos, shadow, pass.first_sample, pass.end_sample, p.pixel);
                } else {
                    gather_occluders_among(accel, origin, light_pos, shadow, cache.occluders[i], occluders);
                    blocked = count_blocked_by(accel, occluders.planes, occluders.bounded, origin, light_pos,
                                               shadow, pass.first_sample, pass.end_sample, p.pixel);
                }
                record = std::uint16_t(record + blocked);
                rays.shadow += std::uint64_t(pass.end_sample - pass.first_sample);
            }
            shadows[i] = terms[i].lit ? double(record & ~kOpenLight) / double(pass.end_sample) : 0.0;
        }
    }
    combine_lighting(scene, job.lighting, colors, all_terms.data(), all_shadows.data(), colors.data());
    for (std::size_t pixel_index = 0; pixel_index < cache.pixels.size(); ++pixel_index)
        state.rgba[cache.pixels[pixel_index].pixel].store(pack_rgba(colors[pixel_index]),
                                                          std::memory_order_relaxed);
}

void ProgressiveRenderer::complete_pass(JobState& state, const FrameJob& job, int pass) {
    const std::int64_t now = nanoseconds_since(state.start);
    state.last_pass_ns.store(now - state.pass_start_ns.load(std::memory_order_relaxed),
                             std::memory_order_relaxed);
    state.pass_start_ns.store(now, std::memory_order_relaxed);
    if (pass == 0) state.coarse_ns.store(now, std::memory_order_relaxed);
    const bool last = pass + 1 == int(state.passes.size());
    if (last) state.finish_ns.store(now, std::memory_order_relaxed);

    if (listener_) {
        DisplayFrame frame;
        copy_display(state, frame);
        frame.passes_done = pass + 1;
        listener_(frame);
    }
    if (notifier_) notifier_();
    if (last) std::vector<TileCache>().swap(state.caches);  // every tile is done: nobody reads them
    {
        std::lock_guard lock(mutex_);
        state.passes_done.store(pass + 1, std::memory_order_release);
        state.ticket.store(std::uint64_t(pass + 1) << 32, std::memory_order_release);
        if (pass == 0 && current_ && current_->generation == job.generation) displayed_ = current_;
    }
    wake_.notify_all();
    if (last) converged_.notify_all();
}

RenderProgress ProgressiveRenderer::progress() const {
    std::shared_ptr<JobState> state;
    {
        std::lock_guard lock(mutex_);
        state = current_;
    }
    RenderProgress p;
    if (!state) return p;
    p.generation = state->generation;
    p.pass_count = int(state->passes.size());
    p.passes_done = state->passes_done.load(std::memory_order_acquire);
    p.converged = p.passes_done == p.pass_count;
    // Work fraction: each pass weighs its rays (blocks) times its samples.
    double total = 0.0, done = 0.0;
    for (std::size_t i = 0; i < state->passes.size(); ++i) {
        const Pass& pass = state->passes[i];
        const double weight = double(pass.end_sample - pass.first_sample) / double(pass.block * pass.block);
        total += weight;
        const double tiles = double(state->tiles.size());
        const double finished = std::min(tiles, double(state->tiles_done[i].load(std::memory_order_relaxed)));
        done += weight * finished / tiles;
    }
    p.converged_fraction = p.converged ? 1.0 : done / total;
    const std::int64_t finish = state->finish_ns.load(std::memory_order_relaxed);
    const std::int64_t coarse = state->coarse_ns.load(std::memory_order_relaxed);
    p.elapsed_ms = double(finish >= 0 ? finish : nanoseconds_since(state->start)) * 1e-6;
    p.coarse_ms = coarse >= 0 ? double(coarse) * 1e-6 : -1.0;
    p.last_pass_ms = double(state->last_pass_ns.load(std::memory_order_relaxed)) * 1e-6;
    p.primary_rays = state->primary_rays.load(std::memory_order_relaxed);
    p.shadow_rays = state->shadow_rays.load(std::memory_order_relaxed);
    if (p.elapsed_ms > 0.0) {
        p.primary_rays_per_s = double(p.primary_rays) / (p.elapsed_ms * 1e-3);
        p.shadow_rays_per_s = double(p.shadow_rays) / (p.elapsed_ms * 1e-3);
    }
    if (state->job && state->job->lighting.shadow.lut)
        p.lut_version = state->job->lighting.shadow.lut->version;
    return p;
}

void ProgressiveRenderer::copy_display(const JobState& state, DisplayFrame& frame) {
    const std::size_t pixels = std::size_t(state.width) * std::size_t(state.height);
    frame.width = state.width;
    frame.height = state.height;
    frame.generation = state.generation;
    frame.version = state.version.load(std::memory_order_acquire);
    frame.passes_done = state.passes_done.load(std::memory_order_acquire);
    frame.tile_versions.resize(state.tiles.size());
    // Each tile's version is read before its pixels: a tile that lands during the copy is
    // copied again by the next fetch.
    for (std::size_t t = 0; t < state.tiles.size(); ++t)
        frame.tile_versions[t] = state.tile_versions[t].load(std::memory_order_acquire);
    frame.rgba.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) frame.rgba[i] = state.rgba[i].load(std::memory_order_relaxed);
    frame.changed.assign(1, ImageRegion{0, 0, state.width, state.height});
}

void ProgressiveRenderer::copy_changed_tiles(const JobState& state, DisplayFrame& frame) {
    frame.version = state.version.load(std::memory_order_acquire);
    frame.passes_done = state.passes_done.load(std::memory_order_acquire);
    frame.changed.clear();
    for (std::size_t t = 0; t < state.tiles.size(); ++t) {
        const std::uint32_t v = state.tile_versions[t].load(std::memory_order_acquire);
        if (v == frame.tile_versions[t]) continue;
        frame.tile_versions[t] = v;
        const Tile& tile = state.tiles[t];
        for (int y = tile.y0; y < tile.y1; ++y) {
            const std::size_t row = std::size_t(y) * std::size_t(state.width);
            for (int x = tile.x0; x < tile.x1; ++x)
                frame.rgba[row + std::size_t(x)] = state.rgba[row + std::size_t(x)].load(std::memory_order_relaxed);
        }
        frame.changed.push_back({tile.x0, tile.y0, tile.x1 - tile.x0, tile.y1 - tile.y0});
    }
}

bool ProgressiveRenderer::fetch_display(DisplayFrame& frame) const {
    std::shared_ptr<JobState> state;
    {
        std::lock_guard lock(mutex_);
        state = displayed_;
    }
    if (!state) return false;
    const bool same_job = frame.generation == state->generation && frame.width == state->width &&
                          frame.height == state->height && frame.tile_versions.size() == state->tiles.size();
    if (same_job && frame.version == state->version.load(std::memory_order_acquire) &&
        frame.passes_done == state->passes_done.load(std::memory_order_acquire)) {
        return false;
    }
    if (same_job) {
        copy_changed_tiles(*state, frame);
    } else {
        copy_display(*state, frame);
    }
    return true;
}

bool ProgressiveRenderer::wait_until_converged(std::optional<std::chrono::milliseconds> timeout) {
    std::unique_lock lock(mutex_);
    auto done = [&] { return current_ && current_->finished(); };
    if (!timeout) {
        converged_.wait(lock, done);
        return true;
    }
    return converged_.wait_for(lock, *timeout, done);
}

Image ProgressiveRenderer::converged_image() const {
    std::shared_ptr<JobState> state;
    {
        std::lock_guard lock(mutex_);
        state = current_;
    }
    DisplayFrame frame;
    if (state) copy_display(*state, frame);
    return to_image(frame);
}

void ProgressiveRenderer::set_pass_listener(std::function<void(const DisplayFrame&)> listener) {
    std::lock_guard lock(mutex_);
    listener_ = std::move(listener);
}

void ProgressiveRenderer::set_pass_notifier(std::function<void()> notifier) {
    std::lock_guard lock(mutex_);
    notifier_ = std::move(notifier);
}

std::shared_ptr<const ShadowLut> ProgressiveRenderer::current_lut() const {
    std::lock_guard lock(mutex_);
    return current_ && current_->job ? current_->job->lighting.shadow.lut : nullptr;
}

}  // namespace rt
