#include "frame_timing.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>

#include "lighting/lit_scene.h"

namespace rtbench {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

Spread spread_of(std::vector<double> v) {
    if (v.empty()) return {};
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return {median, v.front(), v.back()};
}

FrameTimes time_frames(rt::ProgressiveRenderer& renderer, const std::shared_ptr<const rt::LitScene>& scene,
                       const rt::Camera& camera, const rt::RenderSettings& settings, int repeats,
                       rt::RenderMode mode, bool warm_up) {
    FrameTimes out;
    std::vector<double> ms;
    for (int i = warm_up ? -1 : 0; i < repeats; ++i) {
        renderer.restart(scene, camera, settings, mode);
        renderer.wait_until_converged();
        const rt::RenderProgress p = renderer.progress();
        if (i < 0) continue;
        ms.push_back(p.elapsed_ms);
        out.primary_rays = p.primary_rays;
        out.shadow_rays = p.shadow_rays;
    }
    out.ms = spread_of(ms);
    if (out.ms.median > 0.0) {
        out.primary_per_s = double(out.primary_rays) / (out.ms.median * 1e-3);
        out.shadow_per_s = double(out.shadow_rays) / (out.ms.median * 1e-3);
    }
    return out;
}

EditTimes time_edits(rt::ProgressiveRenderer& renderer, const BenchScene& scene,
                     const rt::RenderSettings& settings, int repeats) {
    std::mutex m;
    std::condition_variable cv;
    std::uint64_t shown = 0;  // newest generation with a complete first pass
    renderer.set_pass_listener([&](const rt::DisplayFrame& f) {
        std::lock_guard lock(m);
        if (f.passes_done >= 1) shown = std::max(shown, f.generation);
        cv.notify_all();
    });
    rt::ParsedScene edited = scene.parsed;
    std::vector<double> rebuild, coarse, total;
    for (int i = 0; i < repeats; ++i) {
        const double step = (i % 2 ? -0.25 : 0.25);  // back and forth: the scene stays the same on average
        rt::Scene& s = edited.scene;
        if (!s.spheres.empty()) {
            s.spheres[0].center.x += step;
        } else if (!s.cylinders.empty()) {
            s.cylinders[0].center.x += step;
        } else if (!s.cones.empty()) {
            s.cones[0].center.x += step;
        } else if (!s.planes.empty()) {
            s.planes[0].point.y += step;
        }
        // An edit lands while the previous picture is still refining, as in the preview.
        const auto start = std::chrono::steady_clock::now();
        auto lit = std::make_shared<const rt::LitScene>(rt::prepare_scene(edited, scene.file));
        const double built = ms_since(start);
        const std::uint64_t generation =
            renderer.restart(lit, s.camera, settings, rt::RenderMode::progressive);
        {
            std::unique_lock lock(m);
            cv.wait(lock, [&] { return shown >= generation; });
        }
        const double shown_ms = ms_since(start);  // our clock: the listener may run before coarse_ms is set
        rebuild.push_back(built);
        coarse.push_back(shown_ms - built);
        total.push_back(shown_ms);
    }
    renderer.wait_until_converged();
    renderer.set_pass_listener({});
    return {spread_of(rebuild), spread_of(coarse), spread_of(total)};
}

Spread time_accel_builds(const rt::Scene& scene, int repeats) {
    std::vector<double> ms;
    for (int i = 0; i < std::max(repeats, 1); ++i) {
        const auto start = std::chrono::steady_clock::now();
        const rt::Accel accel = rt::build_accel(scene);
        ms.push_back(ms_since(start));
    }
    return spread_of(ms);
}

}  // namespace rtbench
