#include "sweep.h"

#include "error_metrics.h"
#include "frame_timing.h"
#include "lighting/adaptive_shadow.h"
#include "lighting/shadow_query.h"
#include "reference.h"

namespace rtbench {
namespace {

// The mean number of shadow rays the renderer casts at a pixel of the mask (the reference's
// penumbra), found again pixel by pixel with the renderer's own decisions: each lit light's
// first samples, and with adaptive sampling what settle_shadow adds where occluders are near.
double mean_penumbra_rays(const rt::FrameJob& job, const std::vector<std::uint8_t>& mask, int width) {
    const rt::PreparedScene& scene = *job.scene;
    const rt::ShadowConfig& config = job.lighting.shadow;
    const int n = config.samples_per_light();
    std::vector<rt::LightTerm> terms(scene.lights.size());
    rt::Occluders occluders;
    std::uint64_t rays = 0, pixels = 0;
    for (std::size_t p = 0; p < mask.size(); ++p) {
        if (!mask[p]) continue;
        const int x = int(p % std::size_t(width)), y = int(p / std::size_t(width));
        rt::Hit hit;
        if (!rt::trace_pixel(job, x, y, hit)) continue;
        ++pixels;
        const rt::SurfaceHit surface = rt::surface_of(job, x, y, hit);
        const rt::Vec3 color = rt::prepare_lighting(scene, job.lighting, surface, terms.data());
        for (std::size_t i = 0; i < terms.size(); ++i) {
            if (!terms[i].lit) continue;
            rays += std::uint64_t(n);
            const rt::Vec3& light = scene.lights[i].position;
            const rt::ShadowQuery query(scene.accel, config, light, 0, n);
            occluders.clear();
            const int blocked = query.count_blocked(terms[i].origin, terms[i].gap, std::uint32_t(p), nullptr,
                                                    occluders, &surface);
            if (config.adaptive() && !occluders.empty())
                rt::settle_shadow(scene.accel, config, light, terms[i].origin, terms[i].gap, std::uint32_t(p),
                                  occluders, blocked, n,
                                  rt::shadow_levels(color, terms[i].weight, job.lighting.brightness[i],
                                                    scene.lights[i].color),
                                  rays);
        }
    }
    return pixels ? double(rays) / double(pixels) : 0.0;
}

}  // namespace

std::vector<std::string> sweep_sampler_names() {
    std::vector<std::string> names;
    for (rt::Sampler s : rt::kAllSamplers) names.emplace_back(rt::sampler_name(s));
    names.emplace_back(kAdaptiveRow);
    return names;
}

std::vector<ErrorRow> sweep_scene(rt::ProgressiveRenderer& renderer, const BenchScene& scene,
                                  const std::shared_ptr<const rt::PreparedScene>& lit,
                                  const SweepOptions& options, double* reference_ms) {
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
    for (const std::string& sampler : options.samplers) {
        for (int count : options.counts) {
            rt::RenderSettings rs = base;
            rs.adaptive = sampler == kAdaptiveRow;
            rs.sampler = rs.adaptive ? rt::kDefaultSampler : *rt::sampler_from_name(sampler);
            rs.samples = count;
            const FrameTimes t = time_frames(renderer, lit, camera, rs, options.repeats,
                                             rt::RenderMode::one_shot, options.repeats > 1);
            const rt::Image image = renderer.converged_image();
            const ErrorStats e = measure_error(ref.rgb, to_float(image.rgb), ref.mask, ref.width, ref.height);
            ErrorRow r;
            r.scene = scene.name;
            r.sampler = sampler;
            r.samples = count;
            r.ms = t.ms.median;
            r.rmse = e.rmse;
            r.max_err = e.max_err;
            r.banding = e.banding;
            r.band_levels = e.band_levels;
            r.rmse_all = e.rmse_all;
            r.penumbra_px = e.mask_pixels;
            r.penumbra_rays = mean_penumbra_rays(rt::make_frame_job(lit, camera, rs), ref.mask, ref.width);
            rows.push_back(r);
        }
    }
    return rows;
}

}  // namespace rtbench
