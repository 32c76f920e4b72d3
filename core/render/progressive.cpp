#include "render/progressive.h"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cmath>

#include "base/fork_join.h"
#include "render/kernel_dispatch.h"
#include "render/tile_shading.h"

namespace rt {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint64_t kTileMask = 0xffffffffull;

std::int64_t nanoseconds_since(Clock::time_point start) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - start).count();
}

}  // namespace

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
    std::atomic<int> pass_count{0};  // passes.size(), or fewer once refinement left no pixel open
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
    std::shared_ptr<const ViewBuffers> views;                     // when the job records them
    std::unique_ptr<std::atomic<std::uint32_t>[]> tile_versions;  // grows as each tile's pixels land
    std::atomic<std::uint64_t> version{0};
    std::atomic<int> passes_done{0};
    std::atomic<std::uint64_t> primary_rays{0}, shadow_rays{0};
    std::atomic<std::int64_t> coarse_ns{-1}, finish_ns{-1}, last_pass_ns{0}, pass_start_ns{0};

    // Error-target figures: each tile's from the last pass that measured it, and their sum.
    std::vector<TileErrors> tile_errors;
    mutable std::mutex errors_mutex;
    TileErrors errors;
    bool errors_known = false;
    int refine_steps = 0;

    int planned() const { return pass_count.load(std::memory_order_acquire); }
    bool finished() const { return passes_done.load(std::memory_order_acquire) == planned(); }
};

ProgressiveRenderer::ProgressiveRenderer(int threads, bool background)
    : buffers_(std::make_shared<BufferPool>()) {
    const int n = threads > 0 ? threads : available_threads();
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

std::uint64_t ProgressiveRenderer::restart(std::shared_ptr<const PreparedScene> scene, const Camera& camera,
                                           const RenderSettings& settings, RenderMode mode) {
    LightingSettings reuse;
    int coarse_block = kCoarseBlock;
    bool views = false;
    {
        std::lock_guard lock(mutex_);
        reuse = last_lighting_;
        if (coarse_by_time_) coarse_block = choose_coarse_block(timings_);
        views = record_views_;
    }
    auto job = std::make_shared<FrameJob>(make_frame_job(std::move(scene), camera, settings, &reuse));
    job->interactive = mode == RenderMode::interactive;

    auto state = std::make_shared<JobState>();
    const bool refine = job->lighting.shadow.refines() && mode != RenderMode::interactive;
    state->passes = plan_passes(job->lighting.shadow.samples_per_light(), mode, coarse_block, refine);
    state->pass_count.store(int(state->passes.size()), std::memory_order_relaxed);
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
    if (refine) state->tile_errors.resize(state->tiles.size());
    if (views) state->views = std::make_shared<ViewBuffers>(settings.width, settings.height, state->lights);
    {
        std::lock_guard lock(mutex_);
        job->generation = next_generation_++;
        state->generation = job->generation;
        state->job = job;
        last_lighting_ = job->lighting;
        paused_ = false;
        current_ = state;
        current_generation_.store(job->generation, std::memory_order_release);
    }
    wake_.notify_all();
    return job->generation;
}

bool ProgressiveRenderer::has_work(const JobState& state) const {
    const std::uint64_t t = state.ticket.load(std::memory_order_acquire);
    return (t >> 32) < std::size_t(state.planned()) && (t & kTileMask) < state.tiles.size();
}

void ProgressiveRenderer::work() {
    for (;;) {
        std::shared_ptr<JobState> state;
        std::shared_ptr<const FrameJob> job;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || (!paused_ && current_ && has_work(*current_)); });
            if (stop_) return;
            state = current_;
            job = state->job;
            ++running_;
        }
        run(*state, *job);
        std::lock_guard lock(mutex_);
        if (--running_ == 0) idle_.notify_all();
    }
}

void ProgressiveRenderer::pause() {
    std::unique_lock lock(mutex_);
    paused_ = true;
    current_generation_.store(0, std::memory_order_release);  // no job's: run() returns after its tile
    idle_.wait(lock, [&] { return running_ == 0; });
}

void ProgressiveRenderer::run(JobState& state, const FrameJob& job) {
    // Generation check between tiles: a restart makes every worker drop this job.
    while (current_generation_.load(std::memory_order_acquire) == job.generation) {
        const std::uint64_t t = state.ticket.fetch_add(1, std::memory_order_acq_rel);
        const std::size_t pass = t >> 32, tile = t & kTileMask;
        if (pass >= std::size_t(state.planned()) || tile >= state.tiles.size())
            break;  // wait for the next pass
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
    const TileOutput out{state.rgba.get(), state.width, state.views.get()};
    const TileKernels& kernels = tile_kernels();
    TileErrors errors;
    if (pass.block == 1 && (pass.first_sample > 0 || pass.refine_step > 0)) {
        kernels.refine_tile(job, pass, state.caches[std::size_t(tile_index)], out, rays, errors);
    } else {
        TileCache* cache =
            pass.block == 1 && state.keeps_pixels ? &state.caches[std::size_t(tile_index)] : nullptr;
        kernels.shade_tile(job, pass, state.tiles[std::size_t(tile_index)], out, cache, state.kept_bytes,
                           rays, errors);
    }
    if (measures_errors(state, job, pass_index)) state.tile_errors[std::size_t(tile_index)] = errors;
    state.tile_versions[std::size_t(tile_index)].fetch_add(1, std::memory_order_release);
    state.version.fetch_add(1, std::memory_order_release);
}

bool ProgressiveRenderer::measures_errors(const JobState& state, const FrameJob& job, int pass) {
    const Pass& p = state.passes[std::size_t(pass)];
    return !state.tile_errors.empty() && p.block == 1 &&
           (p.refine_step > 0 || p.end_sample == job.lighting.shadow.samples_per_light());
}

void ProgressiveRenderer::complete_pass(JobState& state, const FrameJob& job, int pass) {
    const std::int64_t now = nanoseconds_since(state.start);
    const std::int64_t duration = now - state.pass_start_ns.load(std::memory_order_relaxed);
    state.last_pass_ns.store(duration, std::memory_order_relaxed);
    state.pass_start_ns.store(now, std::memory_order_relaxed);
    if (pass == 0) state.coarse_ns.store(now, std::memory_order_relaxed);
    if (measures_errors(state, job, pass)) {
        TileErrors sum;
        for (const TileErrors& e : state.tile_errors) sum += e;
        {
            std::lock_guard lock(state.errors_mutex);
            state.errors = sum;
            state.errors_known = true;
            state.refine_steps = std::max(state.passes[std::size_t(pass)].refine_step, sum.steps);
        }
        // Refinement ends with the first pass that leaves no pixel open.
        if (sum.open == 0) state.pass_count.store(pass + 1, std::memory_order_release);
    }
    const bool last = pass + 1 == state.planned();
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
        const Pass& done = state.passes[std::size_t(pass)];
        if (pass == 0 && done.block > 1) {
            timings_.coarse_ms = double(duration) * 1e-6;
            timings_.coarse_block = done.block;
        }
        if (done.block == 1 && done.first_sample == 0) timings_.full_ms = double(duration) * 1e-6;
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
    p.passes_done = state->passes_done.load(std::memory_order_acquire);
    p.pass_count = state->planned();
    p.converged = p.passes_done == p.pass_count;
    p.interactive = state->job && state->job->interactive;
    p.sample_passes = int(std::count_if(state->passes.begin(), state->passes.end(),
                                        [](const Pass& pass) { return pass.refine_step == 0; }));
    p.pixels = std::uint64_t(state->width) * std::uint64_t(state->height);
    if (state->job) p.error_target = state->job->lighting.shadow.error_target;
    {
        std::lock_guard lock(state->errors_mutex);
        p.errors_known = state->errors_known;
        p.uncertain_pixels = state->errors.uncertain;
        p.above_target = state->errors.above;
        p.open_pixels = state->errors.open;
        const std::uint32_t estimated = state->errors.uncertain - state->errors.unknown;
        p.unknown_pixels = state->errors.unknown;
        p.error_rms = estimated ? std::sqrt(state->errors.sum_sq / double(estimated)) : 0.0;
        p.refine_steps = state->refine_steps;
    }
    // Work fraction: each pass weighs its rays (blocks) times its samples; refinement, which weighs
    // nothing there, by the pixels done.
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
    if (!p.converged && p.errors_known && p.pixels > 0)
        p.converged_fraction = 1.0 - double(p.open_pixels) / double(p.pixels);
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
                frame.rgba[row + std::size_t(x)] =
                    state.rgba[row + std::size_t(x)].load(std::memory_order_relaxed);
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

void ProgressiveRenderer::plan_coarse_pass_by_time(bool on) {
    std::lock_guard lock(mutex_);
    coarse_by_time_ = on;
}

void ProgressiveRenderer::record_views(bool on) {
    std::lock_guard lock(mutex_);
    record_views_ = on;
}

std::shared_ptr<const ViewBuffers> ProgressiveRenderer::views() const {
    std::lock_guard lock(mutex_);
    return displayed_ ? displayed_->views : nullptr;
}

std::shared_ptr<const FrameJob> ProgressiveRenderer::displayed_job() const {
    std::lock_guard lock(mutex_);
    return displayed_ ? displayed_->job : nullptr;
}

std::shared_ptr<const ShadowLut> ProgressiveRenderer::current_lut() const {
    std::lock_guard lock(mutex_);
    return current_ && current_->job ? current_->job->lighting.shadow.lut : nullptr;
}

}  // namespace rt
