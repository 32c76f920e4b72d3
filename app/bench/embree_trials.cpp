#include "embree_trials.h"

#include <time.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "frame_timing.h"
#include "image/image.h"
#include "lighting/prepared_scene.h"
#include "render/progressive.h"
#include "render/render.h"
#include "scenes.h"

namespace rtbench {
namespace {

double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// One scene's trials at 1440x900, 16 seed samples: our frames and every configuration's, with
// their wall-clock and process CPU times.
struct SceneTrials {
    SceneTrials(const BenchScene& bench_scene, std::size_t configs, int threads);
    const BenchScene& scene;
    rt::RenderSettings rs;
    rt::ProgressiveRenderer renderer;
    std::shared_ptr<const rt::PreparedScene> lit;
    std::vector<double> our_ms, our_cpu;
    std::vector<std::unique_ptr<EmbreeScene>> built;  // null: not built, or cannot draw the scene
    std::vector<std::vector<double>> ms, cpu;
    std::vector<rt::Image> images;
};

SceneTrials::SceneTrials(const BenchScene& bench_scene, std::size_t configs, int threads)
    : scene(bench_scene),
      renderer(threads),
      lit(std::make_shared<const rt::PreparedScene>(rt::prepare_scene(scene.parsed, scene.file))),
      built(configs),
      ms(configs),
      cpu(configs),
      images(configs) {
    rs.width = 1440;
    rs.height = 900;
    rs.samples = 16;
    rs.radius = scene.radius;
    rs.sampler = rt::Sampler::seed;
    rs.threads = threads;
}

void time_our_frame(SceneTrials& t) {
    const double start = process_cpu_ms();
    t.our_ms.push_back(
        time_frames(t.renderer, t.lit, t.scene.parsed.scene.camera, t.rs, 1, rt::RenderMode::one_shot, false)
            .ms.median);
    t.our_cpu.push_back(process_cpu_ms() - start);
}

// Configuration k's frame, its times kept when `counted`.
void time_embree_frame(SceneTrials& t, std::size_t k, bool counted) {
    if (!t.built[k]) return;
    const double start = process_cpu_ms();
    const double wall = t.built[k]->render(t.scene.parsed.scene.camera, t.rs, t.images[k]);
    if (!counted) return;
    t.ms[k].push_back(wall);
    t.cpu[k].push_back(process_cpu_ms() - start);
}

// Builds configuration k three times, the median build time into `row`; false when it cannot
// draw the scene (the float renderer draws no textures).
bool build_config(SceneTrials& t, const std::shared_ptr<const rt::PreparedScene>& shapes,
                  const EmbreeConfig& config, std::size_t k, EmbreeTrial& row) {
    std::vector<double> build;
    try {
        for (int i = 0; i < 3; ++i) {
            t.built[k].reset();
            t.built[k] = std::make_unique<EmbreeScene>(shapes, t.rs.threads, config);
            build.push_back(t.built[k]->build_ms());
        }
    } catch (const std::runtime_error&) {
        t.built[k].reset();
        return false;
    }
    row.build_ms = spread_of(build).median;
    return true;
}

// Our row, then a row per configuration that drew the scene, with its image against ours.
void append_rows(const SceneTrials& t, const std::string& name, const std::vector<EmbreeConfig>& configs,
                 const rt::Image& ours, std::vector<EmbreeTrial> rows, std::vector<EmbreeTrial>& out) {
    EmbreeTrial our_row;
    our_row.scene = name;
    our_row.ours = true;
    our_row.frame_ms = spread_of(t.our_ms).median;
    our_row.frame_cpu_ms = spread_of(t.our_cpu).median;
    out.push_back(our_row);
    for (std::size_t k = 0; k < configs.size(); ++k) {
        EmbreeTrial& r = rows[k];
        r.scene = name;
        r.config = configs[k];
        r.frame_ms = spread_of(t.ms[k]).median;
        r.frame_cpu_ms = spread_of(t.cpu[k]).median;
        if (t.images[k].width == 0) continue;  // not drawn
        const rt::ImageDiff d = rt::compare_images(ours, t.images[k]);
        r.rmse = d.rmse;
        r.max_diff = d.max_diff;
        r.differing_pixels = int(d.differing_pixels);
        out.push_back(r);
    }
}

void run_scene_trials(const std::string& name, const std::vector<EmbreeConfig>& configs, int repeats,
                      int threads, std::vector<EmbreeTrial>& out) {
    const BenchScene scene = make_scene(name);
    SceneTrials t(scene, configs.size(), threads);
    time_our_frame(t);  // a warm-up
    t.our_ms.clear(), t.our_cpu.clear();
    const rt::Image ours = t.renderer.converged_image();
    const auto shapes = std::make_shared<const rt::PreparedScene>(
        rt::prepare_scene(scene.parsed, scene.file, rt::AccelMode::shapes_only));
    // A big scene holds one configuration's BVH at a time; a small one holds them all, and their
    // frames take turns.
    const bool together = scene.primitives() <= 100000;
    std::vector<EmbreeTrial> rows(configs.size());
    for (std::size_t k = 0; k < configs.size(); ++k) {
        if (!build_config(t, shapes, configs[k], k, rows[k])) continue;
        time_embree_frame(t, k, false);  // a warm-up
        for (int i = 0; !together && i < repeats; ++i) {
            time_embree_frame(t, k, true);
            time_our_frame(t);
        }
        if (!together) t.built[k].reset();
    }
    for (int i = 0; together && i < repeats; ++i) {
        time_our_frame(t);
        for (std::size_t k = 0; k < configs.size(); ++k) time_embree_frame(t, k, true);
    }
    append_rows(t, name, configs, ours, std::move(rows), out);
}

}  // namespace

std::vector<EmbreeConfig> default_embree_trials() {
    const EmbreeConfig chosen;
    std::vector<EmbreeConfig> out{chosen};
    auto with = [&](auto change) {
        EmbreeConfig c = chosen;
        change(c);
        out.push_back(c);
    };
    with([](EmbreeConfig& c) { c.robust = true; });
    with([](EmbreeConfig& c) { c.quality = EmbreeQuality::low; });
    with([](EmbreeConfig& c) { c.quality = EmbreeQuality::high; });
    with([](EmbreeConfig& c) { c.builtin_spheres = true; });
    for (int width : {8, 4, 1, 0}) with([&](EmbreeConfig& c) { c.width = width; });
    with([](EmbreeConfig& c) { c.float_shading = true; });
    return out;
}

std::vector<EmbreeTrial> run_embree_trials(const std::vector<std::string>& scenes,
                                           const std::vector<EmbreeConfig>& configs, int repeats,
                                           int threads) {
    std::vector<EmbreeTrial> out;
    for (const std::string& name : scenes) run_scene_trials(name, configs, repeats, threads, out);
    return out;
}

std::string embree_trials_table(const std::vector<EmbreeTrial>& trials) {
    std::string md =
        "| scene | Embree configuration | build ms | frame ms | frame CPU ms | image RMSE | max | pixels "
        "differing |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (const EmbreeTrial& t : trials) {
        char row[512];
        if (t.ours)
            std::snprintf(row, sizeof row, "| %s | **ours** (rtpreview, seed) | | %.1f | %.1f | | | |\n",
                          t.scene.c_str(), t.frame_ms, t.frame_cpu_ms);
        else
            std::snprintf(row, sizeof row, "| %s | %s | %.2f | %.1f | %.1f | %.3f | %d | %d |\n",
                          t.scene.c_str(), describe(t.config).c_str(), t.build_ms, t.frame_ms, t.frame_cpu_ms,
                          t.rmse, t.max_diff, t.differing_pixels);
        md += row;
    }
    return md;
}

}  // namespace rtbench
