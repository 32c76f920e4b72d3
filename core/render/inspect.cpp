#include "render/inspect.h"

#include <cmath>

#include "lighting/adaptive_shadow.h"
#include "lighting/shadow_error_estimate.h"
#include "lighting/shadow_query.h"
#include "render/pick.h"

namespace rt {
namespace {

// Refinement's rays at the inspected point, through the shadow queries as the passes cast them.
struct InspectCounter {
    const FrameJob& job;
    const std::vector<LightTerm>& terms;
    const std::vector<Occluders>& occluders;
    std::uint32_t pixel;
    std::vector<LightInspection>& lights;

    bool settles(std::size_t i, bool all_blocked) const {
        return agreement_settles(job.scene->accel, job.lighting.shadow, job.scene->lights[i].position,
                                 terms[i].origin, terms[i].gap, pixel, occluders[i], all_blocked,
                                 lights[i].shadow_rays);
    }
    int count(std::size_t i, const ShadowLut& set, int n, std::uint16_t* strata) const {
        const ShadowQuery query(job.scene->accel, job.lighting.shadow, set, job.scene->lights[i].position, 0,
                                n);
        lights[i].shadow_rays += std::uint64_t(n);
        return query.count_blocked_strata(terms[i].origin, terms[i].gap, pixel, occluders[i], strata);
    }
};

// The shadow state of the inspected point's lights, as the passes hold it.
struct PointShadows {
    std::uint32_t pixel = 0;
    std::vector<LightTerm> terms;
    std::vector<Occluders> occluders;
    std::vector<ShadowRecord> records;
    std::vector<double> levels;
};

// Light i's Phong parts and first samples, settled or counted again with a penumbra set by adaptive
// sampling's rules (integer counts: one pass or slice by slice, the same).
void inspect_first_samples(const FrameJob& job, const SurfaceHit& surface, const Vec3& object_color,
                           std::size_t i, PointShadows& s, LightInspection& l) {
    const PreparedScene& scene = *job.scene;
    const ShadowConfig& config = job.lighting.shadow;
    const LightTerm& term = s.terms[i];
    const PhongParts parts = phong_parts(scene, job.lighting, surface, i);
    l.diffuse = parts.diffuse;
    l.specular = parts.specular;
    l.brightness = job.lighting.brightness[i];
    l.reaches = term.lit;
    if (!term.lit) return;
    l.origin = term.origin;
    l.bias_offset = term.gap;
    s.levels[i] = shadow_levels(object_color, term.weight, l.brightness, scene.lights[i].color);
    const int n = config.samples_per_light();
    const ShadowQuery query(scene.accel, config, scene.lights[i].position, 0, n);
    ShadowRecord& r = s.records[i];
    r.samples = std::uint16_t(n);
    r.blocked = std::uint16_t(
        query.count_blocked(term.origin, term.gap, s.pixel, nullptr, s.occluders[i], &surface, r.strata));
    l.shadow_rays = std::uint64_t(n);
    l.occluders = !s.occluders[i].empty();
    l.blocked = r.blocked, l.samples = n, l.set = "first samples";
    if (!l.occluders) return;  // the whole disc is seen: settled
    r.state = ShadowRecord::first;
    l.settled = false;
    if (!config.adaptive()) return;
    ShadowRecord penumbra;
    const ShadowCount c = settle_shadow(scene.accel, config, scene.lights[i].position, term.origin, term.gap,
                                        s.pixel, s.occluders[i], r.blocked, n, s.levels[i], l.shadow_rays,
                                        config.refines() ? penumbra.strata : nullptr);
    if (!c.penumbra) {
        r.state = ShadowRecord::settled;
        l.settled = true;
        return;
    }
    penumbra.state = ShadowRecord::counted;
    penumbra.samples = std::uint16_t(c.samples);
    penumbra.blocked = std::uint16_t(c.blocked);
    r = penumbra;
    l.blocked = c.blocked, l.samples = c.samples, l.set = "penumbra set";
}

// The refinement steps to the error target, as the passes make them, and their estimates.
void inspect_refinement(const FrameJob& job, PointShadows& s, PixelInspection& in) {
    const ShadowConfig& config = job.lighting.shadow;
    const InspectCounter counter{job, s.terms, s.occluders, s.pixel, in.lights};
    bool done = pixel_done(s.records, s.levels, config.error_target);
    for (int step = 1; step <= kMaxRefineSteps && !done; ++step)
        done = refine_step(config, std::span<ShadowRecord>(s.records), s.levels, counter);
    for (std::size_t i = 0; i < s.records.size(); ++i) {
        LightInspection& l = in.lights[i];
        if (!l.reaches || !l.occluders) continue;
        const ShadowRecord& r = s.records[i];
        if (r.samples != l.samples || r.blocked != l.blocked) l.set = "refined";
        l.blocked = r.blocked, l.samples = r.samples;
        l.settled = r.state == ShadowRecord::settled;
        l.error = std::min(record_error(r, s.levels[i]), 1e30);
    }
    in.error = std::min(pixel_error(s.records, s.levels), 1e30);
}

}  // namespace

PixelInspection inspect_pixel(const FrameJob& job, int x, int y) {
    PixelInspection in;
    in.x = x, in.y = y;
    const PreparedScene& scene = *job.scene;
    const std::size_t lights = scene.lights.size();
    Hit hit;
    if (!trace_pixel(job, x, y, hit)) return in;  // the background
    in.hit = true;
    in.prim = hit.prim;
    in.part = hit.part;
    const SurfaceHit surface = surface_of(job, x, y, hit);
    in.point = surface.point;
    in.normal = surface.normal;
    in.shading_normal = shading_normal(scene, surface);
    in.distance = surface.distance;
    PointShadows s{std::uint32_t(y * job.camera.width + x), std::vector<LightTerm>(lights),
                   std::vector<Occluders>(lights), std::vector<ShadowRecord>(lights),
                   std::vector<double>(lights, 0.0)};
    in.object_color = prepare_lighting(scene, job.lighting, surface, s.terms.data());
    in.lights.resize(lights);
    for (std::size_t i = 0; i < lights; ++i)
        inspect_first_samples(job, surface, in.object_color, i, s, in.lights[i]);
    if (job.lighting.shadow.refines()) inspect_refinement(job, s, in);
    std::vector<double> shadows(lights, 0.0);
    for (std::size_t i = 0; i < lights; ++i)
        shadows[i] = in.lights[i].reaches ? in.lights[i].fraction() : 0.0;
    in.color = combine_lighting(scene, job.lighting, in.object_color, s.terms.data(), shadows.data());
    return in;
}

}  // namespace rt
