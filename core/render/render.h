// One-shot rendering: tiles of the image shaded on a pool of threads.
#pragma once

#include "image/image.h"
#include "lighting/lighting.h"
#include "render/camera.h"

#include <cstdint>

namespace rt {

// The settings one parameter struct gives to every front end (rt-render, rt-preview, rt-shot).
struct RenderSettings {
    int width = 1280;
    int height = 720;
    int samples = 16;
    double radius = 0.6;   // the original's softness 0.3 x 2
    double bias = 0.001;
    double brightness = 1.0;  // scales every light of the file
    Sampler sampler = kDefaultSampler;
    int threads = 0;  // 0 = all hardware threads
};

struct RayCounters {
    std::uint64_t primary = 0;
    std::uint64_t shadow = 0;
};

struct Tile {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
};

constexpr int kTileSize = 32;

// Tiles covering a width x height image, row by row.
std::vector<Tile> make_tiles(int width, int height, int tile_size = kTileSize);

// Everything a worker needs to shade pixels; immutable while a render runs.
struct FrameContext {
    const LitScene* scene = nullptr;
    LightingSettings lighting;
    CameraBasis camera;
};

FrameContext make_frame_context(const LitScene& scene, const Camera& camera, const RenderSettings& settings);

// Linear colour of one pixel (black for a miss). `candidates`, when given, are the only bounded
// shapes the pixel's ray can hit (see tile_candidates); null means search the whole scene.
Vec3 shade_pixel(const FrameContext& frame, int x, int y, RayCounters& counters,
                 const std::vector<std::uint32_t>* candidates = nullptr);

// The cone that holds every primary ray of a tile; false if the tile spans too wide an angle.
bool tile_cone(const CameraBasis& camera, const Tile& tile, RayCone& cone);

// Fills `out` with the bounded shapes that rays of the tile can hit and returns true, or
// returns false when per-ray traversal is the better choice (too many, or reference mode).
bool tile_candidates(const FrameContext& frame, const Tile& tile, std::vector<std::uint32_t>& out);

// Shades one tile into `image` (8-bit, rounded to nearest).
void render_tile(const FrameContext& frame, const Tile& tile, Image& image, RayCounters& counters);

struct RenderStats {
    RayCounters rays;
    double render_ms = 0.0;
    int threads = 1;
};

Image render_image(const LitScene& scene, const Camera& camera, const RenderSettings& settings,
                   RenderStats* stats = nullptr);

}  // namespace rt
