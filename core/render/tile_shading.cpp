#include "render/tile_shading.h"

#include <algorithm>
#include <optional>
#include <span>

#include "lighting/adaptive_shadow.h"
#include "lighting/lighting_utils.h"
#include "lighting/shadow_query.h"
#include "render/tile_pools.h"

namespace rt {
namespace {

std::uint32_t pack_rgba(const Vec3& c) {
    return std::uint32_t(to_byte(c.r)) | std::uint32_t(to_byte(c.g)) << 8 |
           std::uint32_t(to_byte(c.b)) << 16 | 0xff000000u;
}

// Whether this pass completes the first samples of a full-resolution frame with adaptive
// sampling: then every light with occluders is settled (lighting/adaptive_shadow.h).
bool settles_shadows(const Pass& pass, const ShadowConfig& config) {
    return config.adaptive() && pass.block == 1 && pass.end_sample == config.samples_per_light();
}

// shadow_levels of light i at a point of object colour `color` (0 where the light is unlit).
double levels_of(const FrameJob& job, std::size_t i, const LightTerm& t, const Vec3& color) {
    if (!t.lit) return 0.0;
    const LitLight& light = job.scene->lights[i];
    return shadow_levels(color, t.weight, job.lighting.brightness[i], light.color);
}

// settle_shadow for light i at a point of object colour `color`. With `record` (an error target),
// the outcome is also kept there: settled, or the penumbra set's count by stratum.
double settled_shadow(const FrameJob& job, std::size_t i, const LightTerm& t, const Vec3& color,
                      std::uint32_t pixel, const OccluderSpans& occluders, int blocked, int n,
                      std::uint64_t& rays, ShadowRecord* record = nullptr) {
    const LitLight& light = job.scene->lights[i];
    ShadowRecord counted;
    const ShadowCount count = settle_shadow(job.scene->accel, job.lighting.shadow, light.position, t.origin,
                                            t.gap, pixel, occluders, blocked, n, levels_of(job, i, t, color),
                                            rays, record ? counted.strata : nullptr);
    if (record) {
        counted.state = count.penumbra ? ShadowRecord::counted : ShadowRecord::settled;
        counted.blocked = std::uint16_t(count.blocked);
        counted.samples = std::uint16_t(count.samples);
        *record = counted;
    }
    return count.factor();
}

// Counts the rays of refinement steps (lighting/shadow_error_estimate.h) at one pixel through the shadow
// queries, against each light's occluders.
struct TileCounter {
    const FrameJob& job;
    const LightTerm* terms;
    const OccluderSpans* occluders;
    std::uint32_t pixel;
    std::uint64_t& rays;

    bool settles(std::size_t i, bool all_blocked) const {
        return agreement_settles(job.scene->accel, job.lighting.shadow, job.scene->lights[i].position,
                                 terms[i].origin, terms[i].gap, pixel, occluders[i], all_blocked, rays);
    }
    int count(std::size_t i, const ShadowLut& set, int n, std::uint16_t* strata) const {
        const ShadowQuery query(job.scene->accel, job.lighting.shadow, set, job.scene->lights[i].position, 0,
                                n);
        rays += std::uint64_t(n);
        return query.count_blocked_strata(terms[i].origin, terms[i].gap, pixel, occluders[i], strata);
    }
};

// Sorts and deduplicates a list of indices.
void make_set(std::vector<std::uint32_t>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

// A primary hit of a tile, shaded up to its shadows.
struct TileHit {
    int x, y;            // the pixel shaded (a block's centre in coarse passes)
    int bx, by, bw, bh;  // the block it fills
    Hit hit;
};

// One thread's working memory for the tiles it shades, kept from tile to tile so that its vectors
// keep their capacity. Per hit j and light i, terms and shadows are at j * lights + i.
struct TileScratch {
    PrimaryTargets region_targets[kRegionLevels];  // a region's, then its quarters', ...
    std::vector<TileHit> hits;
    std::vector<SurfaceHit> surfaces;   // per hit, shaded together
    std::vector<Vec3> colors;           // per hit: the object's colour, then the lit one
    std::vector<LightTerm> terms;       // per hit and light
    std::vector<double> shadows;        // per hit and light: the blocked fraction of the samples
    std::vector<std::uint16_t> leaves;  // per hit: TilePools::leaf_of its block
    std::vector<const Vec3*> origins;   // of one light, per hit: null where unlit
    std::vector<TilePools> pools;       // per light
    std::vector<Occluders> occluders;   // per light, of the current hit
    Occluders found;                    // of the current hit and light
    // Refinement to an error target: per light of the current pixel, its levels and occluders; the
    // pixels a pass changes; the cache a one-shot frame keeps for one tile.
    std::vector<double> levels;
    std::vector<OccluderSpans> spans;
    std::vector<std::uint32_t> refined;
    TileCache own_cache;
    std::vector<std::uint64_t> hit_rays;  // per hit or refined pixel, with views: the pass's shadow rays
};

TileScratch& tile_scratch() {
    thread_local TileScratch scratch;
    return scratch;
}

// Stage 1 for a region whose rays traverse the BVH: strips of up to four block rows, traced in
// packets of 4 x 4 blocks (accel/traversal.h, closest_hits: each ray's hit as closest_hit finds
// it), their hits then taken in the order of the rows, as trace_primary's would be.
void trace_in_packets(const FrameJob& job, const Pass& pass, const Tile& region, const TileOutput& out,
                      TileScratch& s, RayCounters& rays) {
    constexpr int kSide = 4;
    static_assert(kSide * kSide == kPacketRays);
    const std::uint32_t background = pack_rgba(Vec3(0.0));
    int xs[kTileSize];
    Vec3 directions[kSide][kTileSize];
    Hit hits[kSide][kTileSize];
    bool found[kSide][kTileSize];
    int cols = 0;
    for (int bx = region.x0; bx < region.x1; bx += pass.block)
        xs[cols++] = bx + std::min(pass.block, region.x1 - bx) / 2;
    for (int strip = region.y0; strip < region.y1; strip += kSide * pass.block) {
        int ys[kSide], rows_here = 0;
        for (int by = strip; by < region.y1 && rows_here < kSide; by += pass.block, ++rows_here) {
            ys[rows_here] = by + std::min(pass.block, region.y1 - by) / 2;
            primary_directions(job.camera, xs, cols, ys[rows_here], directions[rows_here]);
        }
        for (int c0 = 0; c0 < cols; c0 += kSide) {
            const int cols_here = std::min(kSide, cols - c0);
            Vec3 packet[kPacketRays];
            Hit packet_hits[kPacketRays];
            int n = 0;
            for (int r = 0; r < rows_here; ++r) {
                for (int c = c0; c < c0 + cols_here; ++c) packet[n++] = directions[r][c];
            }
            const unsigned hit_bits =
                closest_hits(job.scene->accel, job.camera.position, packet, n, 0.0, kInfinity, packet_hits);
            n = 0;
            for (int r = 0; r < rows_here; ++r) {
                for (int c = c0; c < c0 + cols_here; ++c, ++n) {
                    hits[r][c] = packet_hits[n];
                    found[r][c] = (hit_bits >> n) & 1;
                }
            }
        }
        for (int r = 0; r < rows_here; ++r) {
            const int by = strip + r * pass.block, bh = std::min(pass.block, region.y1 - by);
            for (int c = 0; c < cols; ++c) {
                const int bx = region.x0 + c * pass.block;
                TileHit h{xs[c], ys[r], bx, by, std::min(pass.block, region.x1 - bx), bh, hits[r][c]};
                ++rays.primary;
                if (!found[r][c]) {
                    out.fill(h.bx, h.by, h.bw, h.bh, background);
                    continue;
                }
                s.surfaces.push_back(surface_of(job, {job.camera.position, directions[r][c]}, h.hit));
                s.hits.push_back(h);
            }
        }
    }
}

// Stage 1, primary hits: traces the tile's primary rays (one per block of the pass), fills the
// blocks that miss with the background, and shades the hits up to their shadows.
void trace_tile_hits(const FrameJob& job, const Pass& pass, const Tile& tile, const TileOutput& out,
                     TileScratch& s, RayCounters& rays) {
    s.hits.clear();
    s.surfaces.clear();
    const bool no_planes = job.scene->accel.planes.empty();
    const std::uint32_t background = pack_rgba(Vec3(0.0));
    int row_x[kTileSize];  // a region row's block centres and their primary rays
    Vec3 row_directions[kTileSize];
    for_each_primary_region(
        job, tile, pass, s.region_targets, [&](const Tile& region, const PrimaryTargets& targets) {
            if (targets.culled && targets.candidates.empty() && no_planes) {  // nothing in the region's cone
                const int blocks = ((region.x1 - region.x0 + pass.block - 1) / pass.block) *
                                   ((region.y1 - region.y0 + pass.block - 1) / pass.block);
                rays.primary += std::uint64_t(blocks);
                out.fill(region.x0, region.y0, region.x1 - region.x0, region.y1 - region.y0, background);
                return;
            }
            if (!targets.culled) {  // the rays traverse the BVH: in packets of 4 x 4 blocks
                trace_in_packets(job, pass, region, out, s, rays);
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
                    TileHit h{row_x[row], y, bx, by, std::min(pass.block, region.x1 - bx), bh, {}};
                    ++rays.primary;
                    const Ray ray{job.camera.position, row_directions[row]};
                    if (!trace_primary(job, ray, targets, h.hit)) {
                        out.fill(h.bx, h.by, h.bw, h.bh, background);
                        continue;
                    }
                    s.surfaces.push_back(surface_of(job, ray, h.hit));
                    s.hits.push_back(h);
                }
            }
        });
    const std::size_t terms = s.hits.size() * job.scene->lights.size();
    if (s.terms.size() < terms) s.terms.resize(terms);
    s.colors.resize(s.hits.size());
    prepare_lighting(*job.scene, job.lighting, s.surfaces, s.terms.data(), s.colors.data());
}

// Stage 2, light pools: per light, pools of the occluders that the shadow rays of the tile, or of
// its quarters, could meet. Most points see most lights past a few shapes or none, and then need
// no cone or BVH walk of their own.
void build_light_pools(const FrameJob& job, const Pass& pass, const Tile& tile, TileScratch& s) {
    const PreparedScene& scene = *job.scene;
    const std::size_t lights = scene.lights.size();
    const int cols = (tile.x1 - tile.x0 + pass.block - 1) / pass.block;
    const int rows = (tile.y1 - tile.y0 + pass.block - 1) / pass.block;
    s.pools.resize(lights);
    s.leaves.resize(s.hits.size());
    for (std::size_t j = 0; j < s.hits.size(); ++j)
        s.leaves[j] = TilePools::leaf_of((s.hits[j].bx - tile.x0) / pass.block,
                                         (s.hits[j].by - tile.y0) / pass.block, cols);
    s.origins.resize(s.hits.size());
    const bool shared = shares_gathers(pass, scene.accel);
    for (std::size_t i = 0; i < lights; ++i) {
        for (std::size_t j = 0; j < s.hits.size(); ++j) {
            const LightTerm& term = s.terms[j * lights + i];
            // Without shared pools, each lit point gathers its own occluders (pool_of is null).
            s.origins[j] = term.lit && shared ? &term.origin : nullptr;
        }
        s.pools[i].build(scene.accel, job.lighting.shadow, scene.lights[i].position, cols, rows, s.leaves,
                         s.origins);
    }
}

// Stage 3 without a cache (one-shot and coarse passes): the shadows light by light, in tight
// loops over the hits. With kViews, each hit's shadow rays are also counted (s.hit_rays).
template <bool kViews>
void shadows_light_by_light(const FrameJob& job, const Pass& pass, int width, TileScratch& s,
                            RayCounters& rays) {
    const PreparedScene& scene = *job.scene;
    const std::size_t lights = scene.lights.size();
    const int samples = pass.end_sample - pass.first_sample;
    const std::size_t hits = s.hits.size();
    const bool settle = settles_shadows(pass, job.lighting.shadow);
    std::uint64_t shadow_rays = 0;  // samples resolved by culling count too
    for (std::size_t i = 0; i < lights; ++i) {
        const Vec3& light_pos = scene.lights[i].position;
        const ShadowQuery query(scene.accel, job.lighting.shadow, light_pos, pass.first_sample,
                                pass.end_sample);
        const TilePools& pools = s.pools[i];
        for (std::size_t j = 0; j < hits; ++j) {
            const LightTerm& t = s.terms[j * lights + i];
            if (!t.lit) continue;
            [[maybe_unused]] const std::uint64_t before = shadow_rays;
            shadow_rays += std::uint64_t(samples);
            const std::uint32_t pixel = std::uint32_t(s.hits[j].y * width + s.hits[j].x);
            const PoolView* pool = pools.pool_of(j);
            const int blocked = query.count_blocked(t.origin, t.gap, pixel, pool, s.found, &s.surfaces[j]);
            // s.found holds this point's occluders unless its pool was empty.
            if (settle && !(pool && pool->empty()) && !s.found.empty()) {
                s.shadows[j * lights + i] =
                    settled_shadow(job, i, t, s.colors[j], pixel, s.found, blocked, samples, shadow_rays);
            } else if (blocked > 0) {
                s.shadows[j * lights + i] = double(blocked) / double(samples);
            }
            if constexpr (kViews) s.hit_rays[j] += shadow_rays - before;
        }
    }
    rays.shadow += shadow_rays;
}

// The job's budget for kept pixels: what its tiles have added so far, and this tile's share.
struct KeptBudget {
    const std::atomic<std::size_t>& job;
    std::size_t tile = 0;
    bool take(std::size_t bytes) {
        if (job.load(std::memory_order_relaxed) + tile + bytes > kKeptBytesBudget) return false;
        tile += bytes;
        return true;
    }
};

// Keeps an open pixel: always its hit and its lights' records (already in cache.lights from
// first_light on), and within the budget its colour, terms and occluders, so that later passes
// need not recompute them. Its occluders join the cache's per-light pools either way.
void keep_open_pixel(const TileHit& h, std::uint32_t pixel, std::size_t first_light, const Vec3& color,
                     std::span<const LightTerm> terms, std::span<const Occluders> occluders, TileCache& cache,
                     KeptBudget& budget) {
    std::size_t occluder_count = 0;
    for (std::size_t i = 0; i < occluders.size(); ++i) {
        const Occluders& o = occluders[i];
        OccluderPool& pool = cache.occluders[i];
        pool.planes.insert(pool.planes.end(), o.planes.begin(), o.planes.end());
        pool.bounded.insert(pool.bounded.end(), o.bounded.begin(), o.bounded.end());
        occluder_count += o.planes.size() + o.bounded.size();
    }
    OpenPixel open{h.hit.t, h.hit.prim.index, h.hit.prim.kind, h.hit.part, pixel, std::uint32_t(first_light),
                   -1};
    const std::size_t bytes = sizeof(KeptPixel) + terms.size() * (sizeof(LightTerm) + sizeof(KeptOccluders)) +
                              occluder_count * sizeof(std::uint32_t);
    if (occluder_count < 0xffff && budget.take(bytes)) {  // short lists: their counts fit 16 bits
        open.kept = std::int32_t(cache.kept.size());
        cache.kept.push_back({color, std::uint32_t(cache.kept_terms.size())});
        cache.kept_terms.insert(cache.kept_terms.end(), terms.begin(), terms.end());
        for (const Occluders& o : occluders) {
            cache.kept_ranges.push_back({std::uint32_t(cache.kept_occluders.size()),
                                         std::uint16_t(o.planes.size()), std::uint16_t(o.bounded.size())});
            cache.kept_occluders.insert(cache.kept_occluders.end(), o.planes.begin(), o.planes.end());
            cache.kept_occluders.insert(cache.kept_occluders.end(), o.bounded.begin(), o.bounded.end());
        }
    }
    cache.pixels.push_back(open);
}

// With an error target, at the end of the first samples (the last pass that adds some): whether
// each kept pixel is under the target already, and its estimated error.
void evaluate_pixel(const FrameJob& job, TileCache& cache, std::size_t k, const Vec3& color,
                    const LightTerm* terms, TileScratch& s, const ViewBuffers* views);

// Stage 3 with a cache (the first full-resolution pass of a progressive job): the shadows hit by
// hit, keeping the open pixels (some light has occluders: a later slice of samples may change
// its shadow). The others are final after this pass. With an error target, a kept light's record
// gathers its samples by stratum, and a light that adaptive sampling counted again with a
// penumbra set stays open with that count.
void shadows_keeping_open_pixels(const FrameJob& job, const Pass& pass, const TileOutput& out, TileScratch& s,
                                 TileCache& cache, KeptBudget& budget, RayCounters& rays) {
    const int width = out.width;
    const PreparedScene& scene = *job.scene;
    const std::size_t lights = scene.lights.size();
    const int slice = pass.end_sample - pass.first_sample, all = job.lighting.shadow.samples_per_light();
    const bool settle = settles_shadows(pass, job.lighting.shadow);
    const bool refining = job.lighting.shadow.refines(), last = pass.end_sample == all;
    s.occluders.resize(lights);
    cache.occluders.resize(lights);
    for (std::size_t j = 0; j < s.hits.size(); ++j) {
        const LightTerm* t = s.terms.data() + j * lights;
        const std::uint32_t pixel = std::uint32_t(s.hits[j].y * width + s.hits[j].x);
        const std::size_t first_light = cache.lights.size();
        const std::uint64_t rays_before = rays.shadow;
        bool open_pixel = false;
        for (std::size_t i = 0; i < lights; ++i) {
            Occluders& found = s.occluders[i];
            found.clear();
            std::uint16_t record = 0;
            ShadowRecord shadow;  // with an error target: settled unless kept open below
            if (t[i].lit) {
                const ShadowQuery query(scene.accel, job.lighting.shadow, scene.lights[i].position,
                                        pass.first_sample, pass.end_sample);
                const int blocked =
                    query.count_blocked(t[i].origin, t[i].gap, pixel, s.pools[i].pool_of(j), found,
                                        &s.surfaces[j], refining ? shadow.strata : nullptr);
                s.shadows[j * lights + i] = double(blocked) / double(slice);
                shadow.blocked = std::uint16_t(blocked);
                shadow.samples = std::uint16_t(slice);
                if (settle && !found.empty()) {  // this first pass is also the last: settled now
                    s.shadows[j * lights + i] =
                        settled_shadow(job, i, t[i], s.colors[j], pixel, found, blocked, slice, rays.shadow,
                                       refining ? &shadow : nullptr);
                    if (shadow.state == ShadowRecord::settled) found.clear();  // else refined further
                } else if (!found.empty()) {
                    shadow.state = ShadowRecord::first;
                }
                const bool open = !found.empty();
                // A light that is final now counts all its samples as shadow rays, as in the one-shot.
                rays.shadow += std::uint64_t(open ? slice : all);
                record = std::uint16_t(blocked | (open ? kOpenLight : 0));
                open_pixel = open_pixel || open;
            }
            cache.lights.push_back(record);
            if (refining) cache.records.push_back(shadow);
        }
        if (!s.hit_rays.empty()) s.hit_rays[j] = rays.shadow - rays_before;
        if (!open_pixel) {
            cache.lights.resize(first_light);
            if (refining) cache.records.resize(first_light);
            continue;
        }
        keep_open_pixel(s.hits[j], pixel, first_light, s.colors[j], {t, lights}, s.occluders, cache, budget);
        if (!refining) continue;
        cache.errors.push_back(0.0f);
        cache.done.push_back(0);
        if (last) evaluate_pixel(job, cache, cache.pixels.size() - 1, s.colors[j], t, s, out.views);
    }
}

// What a full-resolution pass records beside the image (render/views.h): each hit's shading
// normal, lights and rays.
[[gnu::noinline]] void record_hit_views(const FrameJob& job, const TileOutput& out, const TileScratch& s) {
    const std::size_t lights = job.scene->lights.size();
    for (std::size_t j = 0; j < s.hits.size(); ++j) {
        const Vec3 n = shading_normal(*job.scene, s.surfaces[j]);
        out.views->write(std::uint32_t(s.hits[j].y * out.width + s.hits[j].x), &n,
                         s.terms.data() + j * lights, s.shadows.data() + j * lights, s.hit_rays[j]);
    }
}

// Stage 4, combine: the colours, four hits per SIMD block, into the display buffer.
void combine_tile(const FrameJob& job, const TileOutput& out, TileScratch& s) {
    if (!s.hit_rays.empty()) record_hit_views(job, out, s);  // before the terms' colours are lit
    combine_lighting(*job.scene, job.lighting, s.colors, s.terms.data(), s.shadows.data(), s.colors.data());
    for (std::size_t j = 0; j < s.hits.size(); ++j) {
        const TileHit& h = s.hits[j];
        out.fill(h.bx, h.by, h.bw, h.bh, pack_rgba(s.colors[j]));
    }
    if (!s.hit_rays.empty())
        for (std::size_t j = 0; j < s.hits.size(); ++j)
            out.views->write_color(std::uint32_t(s.hits[j].y * out.width + s.hits[j].x), s.colors[j]);
}

// The cache's per-light pools as refine_tile reads them: sets, with their balls.
void finish_cache_pools(const Accel& accel, TileCache& cache) {
    for (OccluderPool& pool : cache.occluders) {
        make_set(pool.planes);
        make_set(pool.bounded);
        set_pool_balls(accel, pool);
    }
}

// A kept pixel's occluders of light i.
OccluderSpans kept_spans(const TileCache& cache, const KeptPixel& kept, std::size_t i) {
    const KeptOccluders& r = cache.kept_ranges[kept.first_term + i];
    const std::uint32_t* occ = cache.kept_occluders.data() + r.offset;
    return {{occ, r.planes}, {occ + r.planes, r.bounded}};
}

// An open pixel's object colour and terms: what the cache kept, or (over the budget) recomputed
// from its primary hit, whose surface `surface` then receives.
Vec3 open_pixel_terms(const FrameJob& job, int width, const OpenPixel& p, const TileCache& cache,
                      LightTerm* terms, std::optional<SurfaceHit>& surface) {
    if (p.kept >= 0) {
        const KeptPixel& kept = cache.kept[std::size_t(p.kept)];
        std::copy_n(cache.kept_terms.begin() + kept.first_term, job.scene->lights.size(), terms);
        return kept.color;
    }
    Hit hit;
    hit.t = p.t;
    hit.prim = {p.kind, p.index};
    hit.part = p.part;
    const int x = int(p.pixel % std::uint32_t(width)), y = int(p.pixel / std::uint32_t(width));
    surface = surface_of(job, x, y, hit);
    return prepare_lighting(*job.scene, job.lighting, *surface, terms);
}

// The pixel's estimated error per channel: each unsettled light's fraction error times the levels
// its whole shadow moves that channel.
Vec3 channel_errors(const FrameJob& job, std::span<const ShadowRecord> records, const LightTerm* terms,
                    const Vec3& color) {
    Vec3 sum(0.0);
    for (std::size_t i = 0; i < records.size(); ++i) {
        if (!terms[i].lit) continue;
        const double e = record_error(records[i], 1.0);
        const LitLight& light = job.scene->lights[i];
        const Vec3 levels = 255.0 * terms[i].weight * job.lighting.brightness[i] * (color * light.color);
        sum += (e * levels) * (e * levels);
    }
    return glm::sqrt(sum);
}

// The pixel's estimated error from its records, and whether it is done; recorded for the views.
void note_error(const FrameJob& job, TileCache& cache, std::size_t k, std::span<const ShadowRecord> records,
                const LightTerm* terms, const Vec3& color, const TileScratch& s, const ViewBuffers* views) {
    const double error = pixel_error(records, s.levels);
    cache.errors[k] = float(std::min(error, double(kUnknownError)));
    if (views) views->write_error(cache.pixels[k].pixel, error, channel_errors(job, records, terms, color));
}

void evaluate_pixel(const FrameJob& job, TileCache& cache, std::size_t k, const Vec3& color,
                    const LightTerm* terms, TileScratch& s, const ViewBuffers* views) {
    const std::size_t lights = job.scene->lights.size();
    s.levels.resize(lights);
    for (std::size_t i = 0; i < lights; ++i) s.levels[i] = levels_of(job, i, terms[i], color);
    const std::span<const ShadowRecord> records(cache.records.data() + cache.pixels[k].first_light, lights);
    cache.done[k] = pixel_done(records, s.levels, job.lighting.shadow.error_target);
    note_error(job, cache, k, records, terms, color, s, views);
}

// One open pixel after the pass's slice: its terms, shadows and object colour, with the slice's
// blocked samples added to its open lights' records (and with an error target to their strata).
void refine_pixel(const FrameJob& job, const Pass& pass, const TileOutput& out, std::size_t k,
                  TileCache& cache, LightTerm* terms, double* shadows, Vec3& color, TileScratch& s,
                  RayCounters& rays) {
    const int width = out.width;
    const PreparedScene& scene = *job.scene;
    const std::size_t lights = scene.lights.size();
    const OpenPixel& p = cache.pixels[k];
    const bool settle = settles_shadows(pass, job.lighting.shadow);
    const bool refining = job.lighting.shadow.refines();
    const KeptPixel* kept = p.kept >= 0 ? &cache.kept[std::size_t(p.kept)] : nullptr;
    std::optional<SurfaceHit> surface;  // recomputed when not kept
    color = open_pixel_terms(job, width, p, cache, terms, surface);
    Occluders& found = s.found;
    for (std::size_t i = 0; i < lights; ++i) {
        std::uint16_t& record = cache.lights[p.first_light + i];
        ShadowRecord* shadow = refining ? &cache.records[p.first_light + i] : nullptr;
        if (record & kOpenLight) {
            const ShadowQuery query(scene.accel, job.lighting.shadow, scene.lights[i].position,
                                    pass.first_sample, pass.end_sample);
            std::uint16_t* strata = shadow ? shadow->strata : nullptr;
            int blocked;
            if (kept) {
                const OccluderSpans spans = kept_spans(cache, *kept, i);
                blocked =
                    strata ? query.count_blocked_strata(terms[i].origin, terms[i].gap, p.pixel, spans, strata)
                           : query.count_blocked_among(terms[i].origin, terms[i].gap, p.pixel, spans);
            } else {
                const PoolView pool = cache.occluders[i];
                blocked = query.count_blocked(terms[i].origin, terms[i].gap, p.pixel, &pool, found, &*surface,
                                              strata);
            }
            record = std::uint16_t(record + blocked);
            rays.shadow += std::uint64_t(query.samples());
            if (shadow) {
                shadow->blocked = std::uint16_t(record & ~kOpenLight);
                shadow->samples = std::uint16_t(pass.end_sample);
            }
            if (settle) {  // the last pass: its first samples are all counted
                const OccluderSpans occluders = kept ? kept_spans(cache, *kept, i) : OccluderSpans(found);
                shadows[i] = settled_shadow(job, i, terms[i], color, p.pixel, occluders, record & ~kOpenLight,
                                            pass.end_sample, rays.shadow, shadow);
                continue;
            }
        }
        shadows[i] = terms[i].lit ? double(record & ~kOpenLight) / double(pass.end_sample) : 0.0;
    }
    if (refining && pass.end_sample == job.lighting.shadow.samples_per_light())
        evaluate_pixel(job, cache, k, color, terms, s, out.views);
}

// The occluders of an open pixel's unsettled lights for a refinement step: kept, or found again
// among the cache's pools.
void open_pixel_occluders(const FrameJob& job, const OpenPixel& p, const TileCache& cache,
                          const LightTerm* terms, const std::optional<SurfaceHit>& surface, TileScratch& s,
                          OccluderSpans* spans) {
    const PreparedScene& scene = *job.scene;
    const std::size_t lights = scene.lights.size();
    s.occluders.resize(lights);
    for (std::size_t i = 0; i < lights; ++i) {
        spans[i] = {};
        if (cache.records[p.first_light + i].state == ShadowRecord::settled) continue;
        if (p.kept >= 0) {
            spans[i] = kept_spans(cache, cache.kept[std::size_t(p.kept)], i);
            continue;
        }
        const ShadowQuery query(scene.accel, job.lighting.shadow, scene.lights[i].position, 0, 0);
        const PoolView pool = cache.occluders[i];
        Occluders& found = s.occluders[i];
        found.clear();
        query.find_occluders(terms[i].origin, &pool, found);
        drop_own_shape(scene.accel, surface->prim, surface->point, surface->normal, terms[i].origin,
                       terms[i].gap, scene.lights[i].position, job.lighting.shadow.reach(), found);
        spans[i] = found;
    }
}

// A refinement step (lighting/shadow_error_estimate.h) at an open pixel that is not done: its records
// counted again where the target asks, its shadows and colour from them.
void refine_step_pixel(const FrameJob& job, const TileOutput& out, std::size_t k, TileCache& cache,
                       LightTerm* terms, double* shadows, Vec3& color, TileScratch& s, RayCounters& rays) {
    const int width = out.width;
    const std::size_t lights = job.scene->lights.size();
    const OpenPixel& p = cache.pixels[k];
    std::optional<SurfaceHit> surface;
    color = open_pixel_terms(job, width, p, cache, terms, surface);
    s.spans.resize(lights);
    open_pixel_occluders(job, p, cache, terms, surface, s, s.spans.data());
    s.levels.resize(lights);
    for (std::size_t i = 0; i < lights; ++i) s.levels[i] = levels_of(job, i, terms[i], color);
    const std::span<ShadowRecord> records(cache.records.data() + p.first_light, lights);
    TileCounter counter{job, terms, s.spans.data(), p.pixel, rays.shadow};
    cache.done[k] = refine_step(job.lighting.shadow, records, s.levels, counter);
    note_error(job, cache, k, records, terms, color, s, out.views);
    for (std::size_t i = 0; i < lights; ++i) shadows[i] = terms[i].lit ? records[i].fraction() : 0.0;
}

// The cache's pixels against the error target.
TileErrors cache_errors(const TileCache& cache, double error_target) {
    const double target = sampling_target(error_target);
    TileErrors e;
    for (std::size_t k = 0; k < cache.errors.size(); ++k) {
        const double error = cache.errors[k];
        e.uncertain += error > 0.0;
        e.above += error > target;
        e.open += !cache.done[k];
        if (error >= kUnknownError) {
            ++e.unknown;  // a sentinel, not a size: an RMS over it would read 1e30 levels
        } else {
            e.sum_sq += error * error;
        }
    }
    return e;
}

// Refines the open pixels of `cache` by one pass: a slice of samples, or a refinement step at the
// pixels not yet done. Writes their colours.
void refine_cache(const FrameJob& job, const Pass& pass, TileCache& cache, const TileOutput& out,
                  RayCounters& rays, TileScratch& s) {
    const std::size_t lights = job.scene->lights.size(), pixels = cache.pixels.size();
    s.terms.resize(pixels * lights);
    s.shadows.resize(pixels * lights);
    s.colors.resize(pixels);
    s.refined.clear();  // the pixels this pass changes
    s.hit_rays.clear();
    for (std::size_t k = 0; k < pixels; ++k) {
        if (pass.refine_step > 0 && cache.done[k]) continue;
        const std::size_t at = s.refined.size();
        s.refined.push_back(std::uint32_t(k));
        LightTerm* terms = s.terms.data() + at * lights;
        double* shadows = s.shadows.data() + at * lights;
        const std::uint64_t before = rays.shadow;
        if (pass.refine_step > 0)
            refine_step_pixel(job, out, k, cache, terms, shadows, s.colors[at], s, rays);
        else
            refine_pixel(job, pass, out, k, cache, terms, shadows, s.colors[at], s, rays);
        if (out.views) out.views->write(cache.pixels[k].pixel, nullptr, terms, shadows, rays.shadow - before);
    }
    const std::span<Vec3> colors(s.colors.data(), s.refined.size());
    combine_lighting(*job.scene, job.lighting, colors, s.terms.data(), s.shadows.data(), colors.data());
    for (std::size_t at = 0; at < s.refined.size(); ++at) {
        const std::uint32_t pixel = cache.pixels[s.refined[at]].pixel;
        out.rgba[pixel].store(pack_rgba(colors[at]), std::memory_order_relaxed);
        if (out.views) out.views->write_color(pixel, colors[at]);
    }
}

// Empties a cache, keeping its vectors' capacity.
void clear_cache(TileCache& cache) {
    cache.pixels.clear();
    cache.lights.clear();
    cache.records.clear();
    cache.errors.clear();
    cache.done.clear();
    cache.kept.clear();
    cache.kept_terms.clear();
    cache.kept_ranges.clear();
    cache.kept_occluders.clear();
    for (OccluderPool& pool : cache.occluders) pool.clear();
}

// A one-shot frame with an error target: the tile's open pixels kept in a cache of its own and
// refined to the end here, as a progressive job does pass by pass.
[[gnu::noinline]] void shade_and_refine(const FrameJob& job, const Pass& pass, const TileOutput& out,
                                        TileScratch& s, RayCounters& rays, TileErrors& errors) {
    TileCache& cache = s.own_cache;
    clear_cache(cache);
    const std::atomic<std::size_t> none{0};
    KeptBudget budget{none};
    shadows_keeping_open_pixels(job, pass, out, s, cache, budget, rays);
    combine_tile(job, out, s);
    finish_cache_pools(job.scene->accel, cache);
    int steps = 0;
    while (steps < kMaxRefineSteps && std::find(cache.done.begin(), cache.done.end(), 0) != cache.done.end())
        refine_cache(job, Pass{1, pass.end_sample, pass.end_sample, ++steps}, cache, out, rays, s);
    errors = cache_errors(cache, job.lighting.shadow.error_target);
    errors.steps = steps;
}

}  // namespace

void shade_tile(const FrameJob& job, const Pass& pass, const Tile& tile, const TileOutput& out,
                TileCache* cache, std::atomic<std::size_t>& kept_bytes, RayCounters& rays,
                TileErrors& errors) {
    TileScratch& s = tile_scratch();
    trace_tile_hits(job, pass, tile, out, s, rays);
    build_light_pools(job, pass, tile, s);
    s.shadows.assign(s.hits.size() * job.scene->lights.size(), 0.0);
    const bool views = out.views && pass.block == 1;  // the views are of the full-resolution image
    if (views)
        s.hit_rays.assign(s.hits.size(), 0);
    else
        s.hit_rays.clear();
    const ShadowConfig& config = job.lighting.shadow;
    if (!cache && pass.block == 1 && config.refines())
        return shade_and_refine(job, pass, out, s, rays, errors);
    KeptBudget budget{kept_bytes};
    if (cache)
        shadows_keeping_open_pixels(job, pass, out, s, *cache, budget, rays);
    else if (views)
        shadows_light_by_light<true>(job, pass, out.width, s, rays);
    else
        shadows_light_by_light<false>(job, pass, out.width, s, rays);
    combine_tile(job, out, s);
    if (cache) {
        finish_cache_pools(job.scene->accel, *cache);
        kept_bytes.fetch_add(budget.tile, std::memory_order_relaxed);
        if (config.refines() && pass.end_sample == config.samples_per_light())
            errors = cache_errors(*cache, config.error_target);
    }
}

void refine_tile(const FrameJob& job, const Pass& pass, TileCache& cache, const TileOutput& out,
                 RayCounters& rays, TileErrors& errors) {
    refine_cache(job, pass, cache, out, rays, tile_scratch());
    const ShadowConfig& config = job.lighting.shadow;
    if (config.refines() && (pass.refine_step > 0 || pass.end_sample == config.samples_per_light()))
        errors = cache_errors(cache, config.error_target);
}

}  // namespace rt
