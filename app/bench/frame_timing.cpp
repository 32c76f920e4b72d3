#include "frame_timing.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>

#include "image/image.h"
#include "lighting/prepared_scene.h"
#include "scene/scene_visit.h"

namespace rtbench {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The edited object: the first sphere, else the first bounded object, else the first plane.
rt::SceneItem edited_item(const rt::Scene& s) {
    return !s.spheres.empty()     ? rt::SceneItem{rt::ItemKind::sphere, 0}
           : !s.cylinders.empty() ? rt::SceneItem{rt::ItemKind::cylinder, 0}
           : !s.cones.empty()     ? rt::SceneItem{rt::ItemKind::cone, 0}
                                  : rt::SceneItem{rt::ItemKind::plane, 0};
}

// Moves the edited object by `step` along one axis.
void move_item(rt::Scene& s, rt::SceneItem item, double step) {
    if (item.kind == rt::ItemKind::plane) {
        if (!s.planes.empty()) s.planes[0].point.y += step;  // a scene of no objects: no move
        return;
    }
    rt::with_element(s, item, [&](auto& object) {
        if constexpr (requires { object.center; }) object.center.x += step;
    });
}

// The largest difference between `renderer`'s converged picture and that of a fresh build of
// `after`, the scene it shows.
int fresh_build_max_diff(rt::ProgressiveRenderer& renderer, const BenchScene& scene, const rt::Scene& after,
                         const rt::RenderSettings& settings) {
    const rt::Image edited_image = renderer.converged_image();
    const auto fresh = std::make_shared<const rt::PreparedScene>(
        rt::prepare_scene({after, scene.parsed.bump_references, {}}, scene.file));
    renderer.restart(fresh, after.camera, settings, rt::RenderMode::progressive);
    renderer.wait_until_converged();
    return rt::compare_images(edited_image, renderer.converged_image()).max_diff;
}

}  // namespace

Spread spread_of(std::vector<double> v) {
    if (v.empty()) return {};
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    return {median, v.front(), v.back()};
}

FrameTimes time_frames(rt::ProgressiveRenderer& renderer,
                       const std::shared_ptr<const rt::PreparedScene>& scene, const rt::Camera& camera,
                       const rt::RenderSettings& settings, int repeats, rt::RenderMode mode, bool warm_up) {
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
    const rt::Scene& original = scene.parsed.scene;
    const rt::SceneItem item = edited_item(original);
    rt::Scene before = original, after = original;
    auto lit = std::make_shared<rt::PreparedScene>(rt::prepare_scene(scene.parsed, scene.file));
    std::vector<double> update, coarse, total;
    EditTimes out;
    for (int i = 0; i < repeats; ++i) {
        move_item(after, item, i % 2 ? -0.25 : 0.25);  // back and forth: the scene stays the same on average
        // An edit lands while the previous picture is still refining, as in the preview.
        const auto start = std::chrono::steady_clock::now();
        renderer.pause();
        out.refitted = rt::update_prepared_scene(*lit, before, after, {item});
        if (!out.refitted) {
            const rt::ParsedScene edited{after, scene.parsed.bump_references, {}};
            lit = std::make_shared<rt::PreparedScene>(rt::prepare_scene(edited, scene.file));
        }
        const double updated = ms_since(start);
        const std::uint64_t generation =
            renderer.restart(lit, after.camera, settings, rt::RenderMode::progressive);
        {
            std::unique_lock lock(m);
            cv.wait(lock, [&] { return shown >= generation; });
        }
        const double shown_ms = ms_since(start);  // our clock: the listener may run before coarse_ms is set
        update.push_back(updated);
        coarse.push_back(shown_ms - updated);
        total.push_back(shown_ms);
        before = after;
    }
    renderer.wait_until_converged();
    renderer.set_pass_listener({});
    out.fresh_max_diff = fresh_build_max_diff(renderer, scene, after, settings);
    out.update_ms = spread_of(update);
    out.coarse_ms = spread_of(coarse);
    out.total_ms = spread_of(total);
    return out;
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
