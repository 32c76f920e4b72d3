#include "error_target.h"

#include <cmath>
#include <cstdio>

#include "error_metrics.h"
#include "frame_timing.h"

namespace rtbench {
namespace {

// The estimate of the first samples alone: a target no pixel is over once its agreeing samples are
// settled (the rim) and a penumbra they missed is counted once (16 samples).
constexpr double kNoTarget = 1e6;

std::string fmt(const char* format, double v) {
    char text[32];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

struct Measured {
    double rmse = 0.0, est = 0.0, rays = 0.0;
    std::size_t above = 0;
};

// One render with views and its figures against the reference.
Measured render_and_measure(rt::ProgressiveRenderer& renderer,
                            const std::shared_ptr<const rt::PreparedScene>& lit, const rt::Camera& camera,
                            const rt::RenderSettings& s, const Reference& ref) {
    renderer.record_views(true);
    renderer.restart(lit, camera, s, rt::RenderMode::one_shot);
    renderer.wait_until_converged();
    renderer.record_views(false);
    const rt::Image image = renderer.converged_image();
    const std::shared_ptr<const rt::ViewBuffers> views = renderer.views();
    Measured m;
    m.rmse = measure_error(ref.rgb, to_float(image.rgb), ref.mask, ref.width, ref.height).rmse;
    m.est = estimated_rmse(*views, ref.mask);
    std::uint64_t rays = 0, pixels = 0;
    for (std::size_t p = 0; p < ref.mask.size(); ++p) {
        if (!ref.mask[p]) continue;
        rays += views->rays[p].load(std::memory_order_relaxed);
        ++pixels;
    }
    m.rays = pixels ? double(rays) / double(pixels) : 0.0;
    m.above = renderer.progress().above_target;
    return m;
}

}  // namespace

double estimated_rmse(const rt::ViewBuffers& views, const std::vector<std::uint8_t>& mask) {
    double sum = 0.0;
    std::size_t n = 0;
    for (std::size_t p = 0; p < mask.size(); ++p) {
        if (!mask[p]) continue;
        for (int k = 0; k < 3; ++k) {
            const double e = std::min(double(views.channel_error[3 * p + std::size_t(k)].load()), 255.0);
            const double r = views.rounding[3 * p + std::size_t(k)].load();
            sum += e * e + r * r;
            ++n;
        }
    }
    return n ? std::sqrt(sum / double(n)) : 0.0;
}

TargetRow measure_error_target(rt::ProgressiveRenderer& renderer, const BenchScene& scene,
                               const std::shared_ptr<const rt::PreparedScene>& lit, const Reference& ref,
                               double target, int repeats) {
    rt::RenderSettings s;
    s.width = ref.width;
    s.height = ref.height;
    s.radius = scene.radius;
    const rt::Camera& camera = scene.parsed.scene.camera;
    TargetRow row;
    row.scene = scene.name;
    for (std::uint8_t m : ref.mask) row.penumbra_px += m != 0;
    row.ms_16 =
        time_frames(renderer, lit, camera, s, repeats, rt::RenderMode::one_shot, repeats > 1).ms.median;
    rt::RenderSettings first = s;
    first.error_target = kNoTarget;
    const Measured m16 = render_and_measure(renderer, lit, camera, first, ref);
    row.rmse_16 = m16.rmse;
    row.est_16 = m16.est;
    rt::RenderSettings refined = s;
    refined.error_target = target;
    row.ms_target =
        time_frames(renderer, lit, camera, refined, repeats, rt::RenderMode::one_shot, repeats > 1).ms.median;
    const Measured mt = render_and_measure(renderer, lit, camera, refined, ref);
    row.rmse_target = mt.rmse;
    row.est_target = mt.est;
    row.rays_per_penumbra_px = mt.rays;
    row.above_target = mt.above;
    return row;
}

std::string error_target_table(const std::vector<TargetRow>& rows, double target) {
    std::string t =
        "| scene | penumbra px | 16 samples ms | RMSE | est. | est. / true | target " + fmt("%.2g", target) +
        " ms | x 16 | RMSE | est. | est. / true | rays per penumbra px | over target | RMSE <= " +
        fmt("%.2g", target) + " |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (const TargetRow& r : rows) {
        if (r.penumbra_px == 0) continue;
        auto ratio = [](double est, double truth) { return truth > 0.0 ? est / truth : 0.0; };
        t += "| " + r.scene + " | " + std::to_string(r.penumbra_px) + " | " + fmt("%.2f", r.ms_16) + " | " +
             fmt("%.2f", r.rmse_16) + " | " + fmt("%.2f", r.est_16) + " | " +
             fmt("%.2f", ratio(r.est_16, r.rmse_16)) + " | " + fmt("%.1f", r.ms_target) + " | " +
             fmt("%.1f", r.ms_target / std::max(r.ms_16, 1e-9)) + " | " + fmt("%.2f", r.rmse_target) + " | " +
             fmt("%.2f", r.est_target) + " | " + fmt("%.2f", ratio(r.est_target, r.rmse_target)) + " | " +
             fmt("%.0f", r.rays_per_penumbra_px) + " | " + std::to_string(r.above_target) + " | " +
             (r.rmse_target <= target ? "yes" : "**no**") + " |\n";
    }
    return t;
}

}  // namespace rtbench
