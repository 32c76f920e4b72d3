#include "embree_trials.h"

#include <time.h>

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "frame_timing.h"
#include "image/image.h"
#include "lighting/lit_scene.h"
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
    for (const std::string& name : scenes) {
        const BenchScene scene = make_scene(name);
        rt::RenderSettings rs;
        rs.width = 1440;
        rs.height = 900;
        rs.samples = 16;
        rs.radius = scene.radius;
        rs.sampler = rt::Sampler::seed;
        rs.threads = threads;
        const rt::Camera& camera = scene.parsed.scene.camera;
        rt::ProgressiveRenderer renderer(threads);
        const auto lit = std::make_shared<const rt::LitScene>(rt::prepare_scene(scene.parsed, scene.file));
        EmbreeTrial our_row;
        our_row.scene = name;
        our_row.ours = true;
        std::vector<double> our_ms, our_cpu;
        auto our_frame = [&] {
            const double start = process_cpu_ms();
            our_ms.push_back(
                time_frames(renderer, lit, camera, rs, 1, rt::RenderMode::one_shot, false).ms.median);
            our_cpu.push_back(process_cpu_ms() - start);
        };
        our_frame();  // a warm-up
        our_ms.clear(), our_cpu.clear();
        const rt::Image ours = renderer.converged_image();
        const auto shapes = std::make_shared<const rt::LitScene>(
            rt::prepare_scene(scene.parsed, scene.file, rt::AccelMode::shapes_only));
        // A big scene holds one configuration's BVH at a time; a small one holds them all, and
        // their frames take turns.
        const bool together = scene.primitives() <= 100000;
        std::vector<std::unique_ptr<EmbreeScene>> built(configs.size());
        std::vector<std::vector<double>> ms(configs.size()), cpu(configs.size());
        std::vector<rt::Image> images(configs.size());
        auto frame = [&](std::size_t k, bool counted) {
            if (!built[k]) return;  // a configuration that cannot draw this scene
            const double start = process_cpu_ms();
            const double wall = built[k]->render(camera, rs, images[k]);
            if (!counted) return;
            ms[k].push_back(wall);
            cpu[k].push_back(process_cpu_ms() - start);
        };
        std::vector<EmbreeTrial> rows(configs.size());
        for (std::size_t k = 0; k < configs.size(); ++k) {
            std::vector<double> build;
            try {
                for (int i = 0; i < 3; ++i) {
                    built[k].reset();
                    built[k] = std::make_unique<EmbreeScene>(shapes, threads, configs[k]);
                    build.push_back(built[k]->build_ms());
                }
            } catch (const std::runtime_error&) {  // the float renderer draws no textures
                built[k].reset();
                continue;
            }
            rows[k].build_ms = spread_of(build).median;
            frame(k, false);  // a warm-up
            for (int i = 0; !together && i < repeats; ++i) {
                frame(k, true);
                our_frame();
            }
            if (!together) built[k].reset();
        }
        for (int i = 0; together && i < repeats; ++i) {
            our_frame();
            for (std::size_t k = 0; k < configs.size(); ++k) frame(k, true);
        }
        our_row.frame_ms = spread_of(our_ms).median;
        our_row.frame_cpu_ms = spread_of(our_cpu).median;
        out.push_back(our_row);
        for (std::size_t k = 0; k < configs.size(); ++k) {
            EmbreeTrial& t = rows[k];
            t.scene = name;
            t.config = configs[k];
            t.frame_ms = spread_of(ms[k]).median;
            t.frame_cpu_ms = spread_of(cpu[k]).median;
            if (images[k].width == 0) continue;  // not drawn
            const rt::ImageDiff d = rt::compare_images(ours, images[k]);
            t.rmse = d.rmse;
            t.max_diff = d.max_diff;
            t.differing_pixels = int(d.differing_pixels);
            out.push_back(t);
        }
    }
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
