// rt-render: renders a .rt scene to a PNG, headless, with the core only.
#include "options.h"
#include "lighting/lit_scene.h"
#include "scene/parser.h"

#include <chrono>
#include <cstdio>
#include <iostream>

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void print_stats(const rt::RenderOptions& o, const rt::RenderStats& stats, double parse_ms, double build_ms,
                 const rt::LitScene& scene) {
    const rt::RenderSettings& s = o.settings;
    std::printf(
        "{\"render_ms\":%.3f,\"build_ms\":%.3f,\"parse_ms\":%.3f,\"primary_rays\":%llu,\"shadow_rays\":%llu,"
        "\"width\":%d,\"height\":%d,\"samples\":%d,\"threads\":%d,\"sampler\":\"%s\",\"radius\":%g,"
        "\"bias\":%g,\"objects\":%zu,\"lights\":%zu,\"bvh_nodes\":%zu,\"bvh_used\":%s}\n",
        stats.render_ms, build_ms, parse_ms, static_cast<unsigned long long>(stats.rays.primary),
        static_cast<unsigned long long>(stats.rays.shadow), s.width, s.height, s.samples, stats.threads,
        std::string(rt::sampler_name(s.sampler)).c_str(), s.radius, s.bias,
        scene.accel.bounded.size() + scene.accel.planes.size(), scene.lights.size(), scene.accel.bvh.nodes.size(),
        scene.accel.use_bvh ? "true" : "false");
}

}  // namespace

int main(int argc, char** argv) {
    rt::RenderOptions options;
    try {
        options = rt::parse_render_options(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const rt::UsageError& e) {
        std::cerr << "rt-render: " << e.what() << "\nTry 'rt-render --help'.\n";
        return 2;
    }
    if (options.help) {
        std::cout << rt::kRenderUsage;
        return 0;
    }
    try {
        const auto t0 = Clock::now();
        const rt::ParsedScene parsed = rt::parse_scene_file(options.scene_path);
        const double parse_ms = ms_since(t0);
        const auto t1 = Clock::now();
        const rt::LitScene scene = rt::prepare_scene(parsed, options.scene_path);
        const double build_ms = ms_since(t1);
        rt::RenderStats stats;
        const rt::Image image = rt::render_image(scene, parsed.scene.camera, options.settings, &stats);
        rt::write_png_atomic(options.output_path, image);
        if (options.stats) print_stats(options, stats, parse_ms, build_ms, scene);
    } catch (const rt::SceneError& e) {
        std::cerr << "Error\n" << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "Error\n" << e.what() << "\n";
        return 1;
    }
    return 0;
}
