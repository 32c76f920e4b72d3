#include "render/render.h"

#include "lighting/lighting_utils.h"
#include "render/parallel.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace rt {

std::vector<Tile> make_tiles(int width, int height, int tile_size) {
    std::vector<Tile> tiles;
    for (int y = 0; y < height; y += tile_size) {
        for (int x = 0; x < width; x += tile_size) {
            tiles.push_back({x, y, std::min(x + tile_size, width), std::min(y + tile_size, height)});
        }
    }
    return tiles;
}

FrameContext make_frame_context(const LitScene& scene, const Camera& camera, const RenderSettings& settings) {
    FrameContext f;
    f.scene = &scene;
    f.lighting = make_lighting_settings(scene, settings.sampler, settings.samples, settings.radius, settings.bias,
                                        settings.brightness);
    f.camera = make_camera_basis(camera, settings.width, settings.height);
    return f;
}

namespace {

// Above this many shapes in a tile's cone, per-ray BVH traversal beats testing them all.
constexpr std::size_t kMaxTileCandidates = 24;

}  // namespace

bool tile_cone(const CameraBasis& camera, const Tile& tile, RayCone& cone) {
    const Vec3 corners[4] = {primary_ray(camera, tile.x0, tile.y0).direction,
                             primary_ray(camera, tile.x1 - 1, tile.y0).direction,
                             primary_ray(camera, tile.x0, tile.y1 - 1).direction,
                             primary_ray(camera, tile.x1 - 1, tile.y1 - 1).direction};
    // The un-normalised directions of the tile's pixels fill the quad between its corner rays,
    // so the cone around the corners holds them all.
    return make_ray_cone(camera.position, corners, 4, kInfinity, cone);
}

bool tile_candidates(const FrameContext& frame, const Tile& tile, std::vector<std::uint32_t>& out) {
    out.clear();
    const Accel& accel = frame.scene->accel;
    RayCone cone;
    if (accel.brute_force || !tile_cone(frame.camera, tile, cone)) return false;
    gather_in_cone(accel, cone, everywhere(), out);
    return out.size() <= kMaxTileCandidates;
}

Vec3 shade_pixel(const FrameContext& frame, int x, int y, RayCounters& counters,
                 const std::vector<std::uint32_t>* candidates) {
    const Ray ray = primary_ray(frame.camera, x, y);
    ++counters.primary;
    Hit hit;
    const Accel& accel = frame.scene->accel;
    const bool found = candidates ? closest_hit_among(accel, *candidates, ray, 0.0, kInfinity, hit)
                                  : closest_hit(accel, ray, 0.0, kInfinity, hit);
    if (!found) return Vec3(0.0);
    const SurfaceHit surface = make_surface_hit(frame.scene->accel, ray, hit);
    return apply_lighting(*frame.scene, frame.lighting, surface, counters.shadow);
}

void render_tile(const FrameContext& frame, const Tile& tile, Image& image, RayCounters& counters) {
    thread_local std::vector<std::uint32_t> candidates;
    const std::vector<std::uint32_t>* culled = tile_candidates(frame, tile, candidates) ? &candidates : nullptr;
    for (int y = tile.y0; y < tile.y1; ++y) {
        for (int x = tile.x0; x < tile.x1; ++x) {
            const Vec3 c = shade_pixel(frame, x, y, counters, culled);
            std::uint8_t* p = image.pixel(x, y);
            p[0] = std::uint8_t(to_byte(c.r));
            p[1] = std::uint8_t(to_byte(c.g));
            p[2] = std::uint8_t(to_byte(c.b));
        }
    }
}

Image render_image(const LitScene& scene, const Camera& camera, const RenderSettings& settings, RenderStats* stats) {
    const auto start = std::chrono::steady_clock::now();
    const FrameContext frame = make_frame_context(scene, camera, settings);
    Image image(settings.width, settings.height);
    const std::vector<Tile> tiles = make_tiles(settings.width, settings.height);
    const int threads = settings.threads > 0 ? settings.threads : hardware_threads();
    struct alignas(64) ThreadCounters {  // one cache line each: no false sharing
        RayCounters rays;
    };
    std::vector<ThreadCounters> per_thread(static_cast<std::size_t>(threads));
    parallel_for(int(tiles.size()), threads, [&](int item, int thread) {
        render_tile(frame, tiles[std::size_t(item)], image, per_thread[std::size_t(thread)].rays);
    });
    if (stats) {
        stats->rays = {};
        for (const auto& c : per_thread) {
            stats->rays.primary += c.rays.primary;
            stats->rays.shadow += c.rays.shadow;
        }
        stats->threads = threads;
        stats->render_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    return image;
}

}  // namespace rt
