#include "render/render.h"

#include <algorithm>
#include <cmath>

#include "render/progressive.h"

namespace rt {
namespace {

// Above this many shapes in a tile's cone, per-ray BVH traversal beats testing them all.
constexpr std::size_t kMaxTileCandidates = 24;

}  // namespace

std::vector<Tile> make_tiles(int width, int height, int tile_size) {
    std::vector<Tile> tiles;
    for (int y = 0; y < height; y += tile_size) {
        for (int x = 0; x < width; x += tile_size) {
            tiles.push_back({x, y, std::min(x + tile_size, width), std::min(y + tile_size, height)});
        }
    }
    return tiles;
}

FrameJob make_frame_job(std::shared_ptr<const PreparedScene> scene, const Camera& camera,
                        const RenderSettings& settings, const LightingSettings* reuse) {
    FrameJob job;
    const int lights = int(scene->lights.size());
    const ShadowConfig* old = reuse ? &reuse->shadow : nullptr;
    // A refinement target of any value uses the same sets.
    if (old && old->lut && old->sampler == settings.sampler && old->adaptive() == settings.adaptive &&
        old->refines() == (settings.error_target > 0.0) && old->samples == std::max(settings.samples, 1) &&
        old->light_count == std::max(lights, 1)) {
        job.lighting.shadow = *old;
        job.lighting.shadow.radius = settings.radius;
        job.lighting.shadow.base_bias = settings.bias;
        job.lighting.shadow.error_target = settings.error_target;
    } else {
        job.lighting.shadow = make_shadow_config(settings.sampler, settings.samples, lights, settings.radius,
                                                 settings.bias, settings.adaptive, settings.error_target);
    }
    for (const LitLight& light : scene->lights)
        job.lighting.brightness.push_back(light.brightness * settings.brightness);
    job.lighting.ambient_ratio = scene->ambient_ratio;
    job.camera = make_camera_basis(camera, settings.width, settings.height);
    job.scene = std::move(scene);
    return job;
}

bool tile_cone(const CameraBasis& camera, const Tile& tile, RayCone& cone) {
    const Vec3 corners[4] = {primary_ray(camera, tile.x0, tile.y0).direction,
                             primary_ray(camera, tile.x1 - 1, tile.y0).direction,
                             primary_ray(camera, tile.x0, tile.y1 - 1).direction,
                             primary_ray(camera, tile.x1 - 1, tile.y1 - 1).direction};
    // The un-normalised directions of the tile's pixels fill the quad between its corner rays,
    // so the cone around the corners holds them all.
    return make_ray_cone(camera.position, corners, 4, kInfinity, cone);
}

bool tile_candidates(const FrameJob& job, const Tile& tile, std::vector<std::uint32_t>& out) {
    out.clear();
    const Accel& accel = job.scene->accel;
    RayCone cone;
    if (!tile_cone(job.camera, tile, cone)) return false;
    return gather_in_cone(accel, cone, everywhere(), out, kMaxTileCandidates);
}

bool trace_pixel(const FrameJob& job, int x, int y, Hit& hit) {
    return closest_hit(job.scene->accel, primary_ray(job.camera, x, y), 0.0, kInfinity, hit);
}

void find_primary_targets(const FrameJob& job, const Tile& tile, PrimaryTargets& out) {
    out.culled = tile_candidates(job, tile, out.candidates);
    if (out.culled) compute_origin_terms(job.scene->accel, out.candidates, job.camera.position, out.terms);
}

void narrow_primary_targets(const FrameJob& job, const Tile& region, const PrimaryTargets& parent,
                            PrimaryTargets& out) {
    const Accel& accel = job.scene->accel;
    out.culled = true;
    out.candidates.clear();
    RayCone cone;
    if (!tile_cone(job.camera, region, cone)) {
        out.candidates = parent.candidates;
    } else {
        for (std::uint32_t pos : parent.candidates)
            if (reaches_into(cone, accel.bounded_balls[pos].ball())) out.candidates.push_back(pos);
    }
    compute_origin_terms(accel, out.candidates, job.camera.position, out.terms);
}

SurfaceHit surface_of(const FrameJob& job, int x, int y, const Hit& hit) {
    return surface_of(job, primary_ray(job.camera, x, y), hit);
}

SurfaceHit surface_of(const FrameJob& job, const Ray& ray, const Hit& hit) {
    return make_surface_hit(job.scene->accel, ray, hit);
}

Image render_image(const PreparedScene& scene, const Camera& camera, const RenderSettings& settings,
                   RenderStats* stats) {
    ProgressiveRenderer renderer(settings.threads);
    // Not owned: the renderer is done with the scene before this function returns.
    const std::shared_ptr<const PreparedScene> view(std::shared_ptr<const PreparedScene>(), &scene);
    renderer.restart(view, camera, settings, RenderMode::one_shot);
    renderer.wait_until_converged();
    const RenderProgress p = renderer.progress();
    if (stats) {
        stats->rays = {p.primary_rays, p.shadow_rays};
        stats->render_ms = p.elapsed_ms;
        stats->threads = renderer.threads();
    }
    return renderer.converged_image();
}

}  // namespace rt
