#include "sweep.h"

#include "error_metrics.h"
#include "frame_timing.h"
#include "reference.h"

namespace rtbench {

std::vector<ErrorRow> sweep_scene(rt::ProgressiveRenderer& renderer, const BenchScene& scene,
                                  const std::shared_ptr<const rt::LitScene>& lit, const SweepOptions& options,
                                  double* reference_ms) {
    rt::RenderSettings base;
    base.width = options.width;
    base.height = options.height;
    base.radius = scene.radius;
    const rt::Camera& camera = scene.parsed.scene.camera;
    const int ref_samples = options.reference_samples > 0 ? options.reference_samples : kReferenceSamples;
    const Reference ref =
        options.cache_dir.empty()
            ? render_converged_reference(lit, camera, base, ref_samples)
            : cached_converged_reference(options.cache_dir, scene.name, lit, camera, base, ref_samples);
    if (reference_ms) *reference_ms = ref.build_ms;

    std::vector<ErrorRow> rows;
    for (rt::Sampler sampler : rt::kAllSamplers) {
        for (int count : options.counts) {
            rt::RenderSettings rs = base;
            rs.sampler = sampler;
            rs.samples = count;
            const FrameTimes t = time_frames(renderer, lit, camera, rs, options.repeats,
                                             rt::RenderMode::one_shot, options.repeats > 1);
            const rt::Image image = renderer.converged_image();
            const ErrorStats e = measure_error(ref.rgb, to_float(image.rgb), ref.mask, ref.width, ref.height);
            ErrorRow r;
            r.scene = scene.name;
            r.sampler = std::string(rt::sampler_name(sampler));
            r.samples = count;
            r.ms = t.ms.median;
            r.rmse = e.rmse;
            r.max_err = e.max_err;
            r.banding = e.banding;
            r.band_levels = e.band_levels;
            r.rmse_all = e.rmse_all;
            r.penumbra_px = e.mask_pixels;
            rows.push_back(r);
        }
    }
    return rows;
}

}  // namespace rtbench
