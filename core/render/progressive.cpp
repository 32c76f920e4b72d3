#include "render/progressive.h"

#include "lighting/lighting_utils.h"
#include "render/parallel.h"

#include <algorithm>

namespace rt {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kTileMask = 0xffffffffull;

std::int64_t nanoseconds_since(Clock::time_point start) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
}

std::uint32_t pack_rgba(const Vec3& c) {
    return std::uint32_t(to_byte(c.r)) | std::uint32_t(to_byte(c.g)) << 8 | std::uint32_t(to_byte(c.b)) << 16 |
           0xff000000u;
}

// A primary hit as the pixel cache keeps it between full-resolution passes.
struct CachedHit {
    double t;
    std::uint32_t index;
    ShapeKind kind;
    ShapePart part;
};

}  // namespace

std::vector<Pass> plan_passes(int samples_per_light, RenderMode mode) {
    const int k = std::max(samples_per_light, 1);
    switch (mode) {
        case RenderMode::one_shot: return {Pass{1, 0, k}};
        case RenderMode::interactive: return {Pass{8, 0, 1}, Pass{4, 0, 1}, Pass{2, 0, 1}};
        case RenderMode::progressive: break;
    }
    std::vector<Pass> passes{Pass{8, 0, 1}};
    for (int first = 0; first < k;) {
        const int end = std::min(k, first == 0 ? 1 : 2 * first);
        passes.push_back(Pass{1, first, end});
        first = end;
    }
    return passes;
}

Image to_image(const DisplayFrame& frame) {
    Image image(frame.width, frame.height);
    for (std::size_t i = 0; i < frame.rgba.size(); ++i) {
        image.rgb[3 * i + 0] = std::uint8_t(frame.rgba[i]);
        image.rgb[3 * i + 1] = std::uint8_t(frame.rgba[i] >> 8);
        image.rgb[3 * i + 2] = std::uint8_t(frame.rgba[i] >> 16);
    }
    return image;
}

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

    // Between full-resolution passes: each pixel's primary hit and, per light, the blocked
    // samples so far. Integer counts make the sum independent of how samples are sliced.
    bool keeps_pixels = false;
    std::unique_ptr<CachedHit[]> hits;
    std::unique_ptr<std::uint16_t[]> blocked;

    std::unique_ptr<std::atomic<std::uint32_t>[]> rgba;
    std::atomic<std::uint64_t> version{0};
    std::atomic<int> passes_done{0};
    std::atomic<std::uint64_t> primary_rays{0}, shadow_rays{0};
    std::atomic<std::int64_t> coarse_ns{-1}, finish_ns{-1}, last_pass_ns{0}, pass_start_ns{0};

    bool finished() const { return passes_done.load(std::memory_order_acquire) == int(passes.size()); }
};

ProgressiveRenderer::ProgressiveRenderer(int threads) {
    const int n = threads > 0 ? threads : hardware_threads();
    for (int i = 0; i < n; ++i) workers_.emplace_back([this] { work(); });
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
    state->keeps_pixels =
        std::count_if(state->passes.begin(), state->passes.end(), [](const Pass& p) { return p.block == 1; }) > 1;
    state->rgba = std::make_unique<std::atomic<std::uint32_t>[]>(std::size_t(settings.width) * settings.height);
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
    RayCounters rays;
    // Generation check between tiles: a restart makes every worker drop this job.
    while (current_generation_.load(std::memory_order_acquire) == job.generation) {
        const std::uint64_t t = state.ticket.fetch_add(1, std::memory_order_acq_rel);
        const std::size_t pass = t >> 32, tile = t & kTileMask;
        if (pass >= state.passes.size() || tile >= state.tiles.size()) break;  // wait for the next pass
        render_tile(state, job, int(pass), int(tile), rays);
        if (state.tiles_done[pass].fetch_add(1, std::memory_order_acq_rel) + 1 == int(state.tiles.size())) {
            complete_pass(state, job, int(pass));
        }
    }
    state.primary_rays.fetch_add(rays.primary, std::memory_order_relaxed);
    state.shadow_rays.fetch_add(rays.shadow, std::memory_order_relaxed);
}

void ProgressiveRenderer::render_tile(JobState& state, const FrameJob& job, int pass_index, int tile_index,
                                      RayCounters& rays) {
    const Pass& pass = state.passes[std::size_t(pass_index)];
    const Tile& tile = state.tiles[std::size_t(tile_index)];
    const LitScene& scene = *job.scene;
    const ShadowConfig& shadow = job.lighting.shadow;
    thread_local std::vector<std::uint32_t> candidates;
    const std::vector<std::uint32_t>* culled = tile_candidates(job, tile, candidates) ? &candidates : nullptr;
    const int slice = pass.end_sample - pass.first_sample;

    for (int by = tile.y0; by < tile.y1; by += pass.block) {
        for (int bx = tile.x0; bx < tile.x1; bx += pass.block) {
            const int bw = std::min(pass.block, tile.x1 - bx), bh = std::min(pass.block, tile.y1 - by);
            // A block is shaded at its centre pixel; full resolution is a block of one.
            const int x = bx + bw / 2, y = by + bh / 2;
            const std::size_t pixel = std::size_t(y) * std::size_t(state.width) + std::size_t(x);
            Hit hit;
            bool found;
            if (pass.block > 1 || pass.first_sample == 0 || !state.keeps_pixels) {
                found = trace_primary(job, x, y, culled, hit);
                ++rays.primary;
                if (pass.block == 1 && state.keeps_pixels) {
                    state.hits[pixel] = {found ? hit.t : kInfinity, hit.prim.index, hit.prim.kind, hit.part};
                    std::fill_n(&state.blocked[pixel * std::size_t(state.lights)], state.lights, 0);
                }
            } else {
                const CachedHit& c = state.hits[pixel];
                found = c.t < kInfinity;
                hit.t = c.t;
                hit.prim = {c.kind, c.index};
                hit.part = c.part;
            }
            Vec3 color(0.0);
            if (found) {
                const SurfaceHit surface = surface_of(job, x, y, hit);
                color = apply_lighting_with(scene, job.lighting, surface, [&](int light, const Vec3& o, const Vec3& lp) {
                    const int b = count_blocked_samples(scene.accel, o, lp, shadow, pass.first_sample, pass.end_sample);
                    rays.shadow += std::uint64_t(slice);
                    if (pass.block > 1 || !state.keeps_pixels) return double(b) / double(slice);
                    std::uint16_t& total = state.blocked[pixel * std::size_t(state.lights) + std::size_t(light)];
                    total = std::uint16_t(total + b);
                    return double(total) / double(pass.end_sample);
                });
            }
            const std::uint32_t packed = pack_rgba(color);
            for (int py = by; py < by + bh; ++py) {
                for (int px = bx; px < bx + bw; ++px) {
                    state.rgba[std::size_t(py) * std::size_t(state.width) + std::size_t(px)].store(
                        packed, std::memory_order_relaxed);
                }
            }
        }
    }
    state.version.fetch_add(1, std::memory_order_release);
}

void ProgressiveRenderer::complete_pass(JobState& state, const FrameJob& job, int pass) {
    const std::int64_t now = nanoseconds_since(state.start);
    state.last_pass_ns.store(now - state.pass_start_ns.load(std::memory_order_relaxed), std::memory_order_relaxed);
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
    const std::size_t pixels = std::size_t(state.width) * std::size_t(state.height);
    const Pass& next = last ? state.passes.back() : state.passes[std::size_t(pass) + 1];
    if (!last && state.keeps_pixels && next.block == 1 && next.first_sample == 0) {
        // Allocated only now: interactive restarts never pay for it; the first full pass fills it.
        state.hits = std::make_unique_for_overwrite<CachedHit[]>(pixels);
        state.blocked = std::make_unique_for_overwrite<std::uint16_t[]>(pixels * std::size_t(state.lights));
    }
    if (last) {  // every tile is done: nobody reads the accumulation any more
        state.hits.reset();
        state.blocked.reset();
    }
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
    if (state->job && state->job->lighting.shadow.lut) p.lut_version = state->job->lighting.shadow.lut->version;
    return p;
}

void ProgressiveRenderer::copy_display(const JobState& state, DisplayFrame& frame) {
    const std::size_t pixels = std::size_t(state.width) * std::size_t(state.height);
    frame.width = state.width;
    frame.height = state.height;
    frame.generation = state.generation;
    frame.version = state.version.load(std::memory_order_acquire);
    frame.passes_done = state.passes_done.load(std::memory_order_acquire);
    frame.rgba.resize(pixels);
    for (std::size_t i = 0; i < pixels; ++i) frame.rgba[i] = state.rgba[i].load(std::memory_order_relaxed);
}

bool ProgressiveRenderer::fetch_display(DisplayFrame& frame) const {
    std::shared_ptr<JobState> state;
    {
        std::lock_guard lock(mutex_);
        state = displayed_;
    }
    if (!state) return false;
    if (frame.generation == state->generation && frame.version == state->version.load(std::memory_order_acquire) &&
        frame.passes_done == state->passes_done.load(std::memory_order_acquire)) {
        return false;
    }
    copy_display(*state, frame);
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

std::shared_ptr<const ShadowLut> ProgressiveRenderer::current_lut() const {
    std::lock_guard lock(mutex_);
    return current_ && current_->job ? current_->job->lighting.shadow.lut : nullptr;
}

}  // namespace rt
