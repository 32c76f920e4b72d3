// The progressive renderer (docs/architecture.md, "The passes"): a persistent worker pool
// renders the passes of the current frame job tile by tile (render/tile_shading.h); restart()
// publishes a new job and workers drop stale work between tiles. The last pass of every job
// leaves exactly the one-shot image.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "render/display_frame.h"
#include "render/pass_plan.h"
#include "render/render.h"
#include "render/views.h"

namespace rt {

// What the renderer reports, read without locks on the hot path.
struct RenderProgress {
    std::uint64_t generation = 0;
    int passes_done = 0;
    int pass_count = 0;
    double converged_fraction = 0.0;  // of the job's work, for a progress bar
    bool converged = false;           // every pass of the current job is done
    double coarse_ms = -1.0;          // restart() to the first pass complete (-1: not yet)
    double elapsed_ms = 0.0;          // restart() to now, or to convergence
    double last_pass_ms = 0.0;
    std::uint64_t primary_rays = 0;
    std::uint64_t shadow_rays = 0;
    double primary_rays_per_s = 0.0;
    double shadow_rays_per_s = 0.0;
    std::uint64_t lut_version = 0;
    bool interactive = false;  // an interactive job: coarse passes only, never the full image
    // Refinement to an error target (lighting/shadow_error_estimate.h): the job's target (0: none) and,
    // once its samples are all counted, its pixels against it (every pixel not uncertain is exact).
    double error_target = 0.0;
    bool errors_known = false;
    std::uint64_t pixels = 0;            // of the image
    std::uint64_t uncertain_pixels = 0;  // with an estimated error (penumbrae)
    std::uint64_t above_target = 0;      // estimated error over the target (refining, or at the cap)
    std::uint64_t open_pixels = 0;       // still being refined
    std::uint64_t unknown_pixels = 0;    // uncertain, with too few samples to estimate their error yet
    double error_rms = 0.0;              // of the other uncertain pixels' estimated errors, levels
    int refine_steps = 0;                // refinement passes done
    int sample_passes = 0;               // the passes that add samples (the plan before refinement)
};

class ProgressiveRenderer {
public:
    // `threads` workers (0: every CPU this process may use). `background` workers run as batch
    // work (Linux SCHED_BATCH): a window's UI thread, woken by input, gets the CPU before them, while
    // they keep their share against other processes.
    explicit ProgressiveRenderer(int threads = 0, bool background = false);
    ~ProgressiveRenderer();
    ProgressiveRenderer(const ProgressiveRenderer&) = delete;
    ProgressiveRenderer& operator=(const ProgressiveRenderer&) = delete;

    // Publishes a new frame job and returns its generation. Builds a new shadow LUT (here, on
    // the caller's thread) only when the sampler, sample count or light count changed.
    std::uint64_t restart(std::shared_ptr<const PreparedScene> scene, const Camera& camera,
                          const RenderSettings& settings, RenderMode mode = RenderMode::progressive);

    // Makes every worker leave the current job and returns once none of them reads its scene,
    // so that the caller may change that scene in place (update_prepared_scene) and restart() with
    // it. Until then no work is done; the image shown stays.
    void pause();

    RenderProgress progress() const;

    // Copies the newest displayable image into `frame` unless it already holds it; returns
    // whether it copied. A job's image becomes displayable once its first pass is complete, so
    // a restart never shows a half-empty frame, and never an older job after a newer one. Only
    // the tiles that changed since `frame` was filled are copied (frame.changed lists them).
    bool fetch_display(DisplayFrame& frame) const;

    // Blocks until the current job has finished every pass (false on timeout).
    bool wait_until_converged(std::optional<std::chrono::milliseconds> timeout = std::nullopt);

    // The current job's image; call after wait_until_converged().
    Image converged_image() const;

    // Called on a worker after each pass with that pass's image, before the next pass starts.
    void set_pass_listener(std::function<void(const DisplayFrame&)> listener);
    // Called on a worker after each pass, with no copy of the image: to wake a window's loop.
    void set_pass_notifier(std::function<void()> notifier);

    // Whether progressive jobs plan their coarse pass from the last passes' times
    // (choose_coarse_block, render/pass_plan.h): rt-preview and rt-bench do; off (the default),
    // every progressive job starts with a coarse pass of kCoarseBlock, as rt-shot's screenshots
    // and the tests need.
    void plan_coarse_pass_by_time(bool on);

    // The LUT the current job renders with (for tests and stats).
    std::shared_ptr<const ShadowLut> current_lut() const;

    // Whether jobs from the next restart() on record the views beside their image (render/views.h):
    // off by default, when a job records nothing and pays nothing.
    void record_views(bool on);
    // The displayed job's views as they are now (null when it records none), and its frame job
    // (for the pixel inspector, render/inspect.h), with their generation.
    std::shared_ptr<const ViewBuffers> views() const;
    std::shared_ptr<const FrameJob> displayed_job() const;

    int threads() const { return int(workers_.size()); }

private:
    struct JobState;
    struct BufferPool;

    void work();
    void run(JobState& state, const FrameJob& job);
    // One tile of a pass (render/tile_shading.h): shade_tile, or refine_tile for a later slice.
    void render_tile(JobState& state, const FrameJob& job, int pass, int tile, RayCounters& rays);
    // Whether the pass measures the pixels against the error target (its samples are all counted).
    static bool measures_errors(const JobState& state, const FrameJob& job, int pass);
    void complete_pass(JobState& state, const FrameJob& job, int pass);
    bool has_work(const JobState& state) const;
    static void copy_display(const JobState& state, DisplayFrame& frame);
    static void copy_changed_tiles(const JobState& state, DisplayFrame& frame);

    std::shared_ptr<BufferPool> buffers_;  // display buffers of finished jobs, for reuse
    mutable std::mutex mutex_;
    std::condition_variable wake_;       // workers: new job, next pass, or stop
    std::condition_variable converged_;  // wait_until_converged
    std::shared_ptr<JobState> current_;
    std::shared_ptr<JobState> displayed_;  // newest job with a complete first pass
    std::atomic<std::uint64_t> current_generation_{0};
    std::uint64_t next_generation_ = 1;
    LightingSettings last_lighting_;  // of the current job, to reuse its LUT
    bool coarse_by_time_ = false;
    bool record_views_ = false;
    PassTimings timings_;
    std::function<void(const DisplayFrame&)> listener_;
    std::function<void()> notifier_;
    bool stop_ = false;
    bool paused_ = false;           // by pause(), until restart()
    int running_ = 0;               // workers inside run()
    std::condition_variable idle_;  // running_ fell to 0
    std::vector<std::thread> workers_;
};

}  // namespace rt
