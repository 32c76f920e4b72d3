// rt-render: renders a .rt scene to a PNG, headless, with the core only.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <string>
#include <utility>

#include "base/fork_join.h"
#include "cli/progress_line.h"
#include "doctor/diagnose.h"
#include "inspect_json.h"
#include "lighting/prepared_scene.h"
#include "options.h"
#include "render/kernel_dispatch.h"
#include "render/progressive.h"
#include "scene/parser.h"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

struct Outcome {
    rt::Image image;
    rt::RenderStats stats;
    rt::RenderProgress progress;
    double coarse_ms = -1.0;
    int passes = 1;
    std::uint64_t lut_version = 0;
};

// Renders the one-shot image, or through the preview's pass sequence, optionally writing every
// pass's image.
Outcome render(const rt::RenderOptions& o, std::shared_ptr<const rt::PreparedScene> scene,
               const rt::Camera& camera) {
    rt::ProgressiveRenderer renderer(o.settings.threads);
    renderer.record_views(o.view.kind != rt::ViewKind::image);
    std::mutex error_mutex;
    std::string error;  // a failed pass write, reported once rendering is done
    if (!o.dump_passes_dir.empty()) {
        std::filesystem::create_directories(o.dump_passes_dir);
        renderer.set_pass_listener([&](const rt::DisplayFrame& frame) {
            char name[32];
            std::snprintf(name, sizeof name, "pass-%03d.png", frame.passes_done - 1);
            try {
                rt::write_png_atomic((std::filesystem::path(o.dump_passes_dir) / name).string(),
                                     rt::to_image(frame));
            } catch (const std::exception& e) {
                std::lock_guard lock(error_mutex);
                if (error.empty()) error = e.what();
            }
        });
    }
    renderer.restart(std::move(scene), camera, o.settings,
                     o.progressive ? rt::RenderMode::progressive : rt::RenderMode::one_shot);
    rt::cli::ProgressLine line("rt-render", !o.quiet);
    while (!renderer.wait_until_converged(std::chrono::milliseconds(200))) {
        const rt::RenderProgress p = renderer.progress();
        line.update("pass " + std::to_string(std::min(p.passes_done + 1, p.pass_count)) + " of " +
                        std::to_string(p.pass_count),
                    p.converged_fraction, p.elapsed_ms);
    }
    if (!error.empty()) throw std::runtime_error(error);
    const rt::RenderProgress p = renderer.progress();
    Outcome out;
    out.image = renderer.converged_image();
    if (o.view.kind != rt::ViewKind::image) {
        rt::DisplayFrame frame;
        renderer.fetch_display(frame);
        rt::ViewScale scale;
        frame.rgba = rt::view_rgba(renderer.views().get(), o.view, frame.rgba, nullptr, scale);
        out.image = rt::to_image(frame);
    }
    out.progress = p;
    out.stats = {{p.primary_rays, p.shadow_rays}, p.elapsed_ms, renderer.threads()};
    out.coarse_ms = p.coarse_ms;
    out.passes = p.pass_count;
    out.lut_version = p.lut_version;
    return out;
}

void print_stats(const rt::RenderOptions& o, const Outcome& out, double parse_ms, double build_ms,
                 const rt::PreparedScene& scene) {
    const rt::RenderSettings& s = o.settings;
    const rt::RenderProgress& p = out.progress;
    std::printf(
        "{\"render_ms\":%.3f,\"build_ms\":%.3f,\"parse_ms\":%.3f,\"primary_rays\":%llu,\"shadow_rays\":%llu,"
        "\"width\":%d,\"height\":%d,\"samples\":%d,\"threads\":%d,\"sampler\":\"%s\",\"adaptive\":%s,"
        "\"error_target\":%g,\"error_rms\":%.4f,\"uncertain_pixels\":%llu,\"above_target\":%llu,"
        "\"refine_steps\":%d,\"radius\":%g,"
        "\"bias\":%g,\"objects\":%zu,\"lights\":%zu,\"bvh_nodes\":%zu,\"bvh_used\":%s,\"mode\":\"%s\","
        "\"passes\":%d,\"coarse_ms\":%.3f,\"cpus\":%d,\"isa\":\"%s\"}\n",
        out.stats.render_ms, build_ms, parse_ms, static_cast<unsigned long long>(out.stats.rays.primary),
        static_cast<unsigned long long>(out.stats.rays.shadow), s.width, s.height, s.samples,
        out.stats.threads, std::string(rt::sampler_name(s.sampler)).c_str(), s.adaptive ? "true" : "false",
        s.error_target, p.error_rms, static_cast<unsigned long long>(p.uncertain_pixels),
        static_cast<unsigned long long>(p.above_target), p.refine_steps, s.radius, s.bias,
        scene.accel.bounded.size() + scene.accel.planes.size(), scene.lights.size(),
        scene.accel.bvh.nodes.size(), scene.accel.use_bvh ? "true" : "false",
        o.progressive ? "progressive" : "one_shot", out.passes, out.coarse_ms, rt::available_threads(),
        std::string(rt::isa_name(rt::tile_kernels().level)).c_str());
}

// The scene doctor's warnings as rt-render prints them, grouped by kind (doctor/diagnose.h): a
// field of a million tiny spheres says so in four lines, as the window's Scene panel lists them.
std::string warnings(const rt::RenderOptions& o, const rt::ParsedScene& parsed) {
    const rt::RenderSettings& s = o.settings;
    const rt::DiagnoseSettings settings{s.width, s.height, s.radius, s.bias, s.sampler, s.samples};
    std::string text;
    for (const rt::FindingGroup& g : rt::diagnose_grouped(parsed, settings)) {
        for (const rt::Finding& f : g.examples) text += rt::format_finding(o.scene_path, f) + "\n";
        if (!g.summary.empty()) text += rt::format_summary(o.scene_path, g) + "\n";
    }
    return text;
}

}  // namespace

int main(int argc, char** argv) {
    return rt::cli::run_with_options(
        "rt-render", argc, argv, rt::parse_render_options, [](rt::RenderOptions& options) {
            const auto t0 = Clock::now();
            rt::ParsedScene parsed = rt::parse_scene_file(options.scene_path);
            const double parse_ms = ms_since(t0);
            for (const std::string& set : options.sets) {
                if (const std::string error = rt::set_parameter(options.settings, parsed.scene, set);
                    !error.empty())
                    throw rt::cli::UsageError("--set " + error);
            }
            // The warnings are found before the prepared scene is prepared from the parsed scene, which it
            // frees on the way (a million objects never hold both), and printed after it: a scene
            // error (a bump map that does not load) stays the first line.
            const std::string found = options.no_warnings ? std::string() : warnings(options, parsed);
            const rt::Camera camera = parsed.scene.camera;
            // Kept for --inspect's names and lines (prepare_scene frees the parsed scene).
            const rt::ScenePlaces places = options.inspect.empty() ? rt::ScenePlaces{} : parsed.places;
            const auto t1 = Clock::now();
            const auto scene = std::make_shared<const rt::PreparedScene>(
                rt::prepare_scene(std::move(parsed), options.scene_path));
            const double build_ms = ms_since(t1);
            std::cerr << found;
            if (options.check) return 0;
            if (!options.inspect.empty()) {
                const rt::FrameJob job = rt::make_frame_job(scene, camera, options.settings);
                for (const rt::RenderOptions::Pixel& p : options.inspect)
                    std::cout << rt::inspection_json(rt::inspect_pixel(job, p.x, p.y), places) << "\n";
                if (options.output_path.empty()) return 0;
            }
            const Outcome out = render(options, scene, camera);
            rt::write_image(options.output_path, out.image);
            if (options.stats) print_stats(options, out, parse_ms, build_ms, *scene);
            return 0;
        });
}
