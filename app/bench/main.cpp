// rt-bench: the speed-against-error report. See docs/performance.md, "Speed against error".
//   rt-bench [--quick] [--out DIR] [--scenes a,b,...] [--sweep-scenes a,b,...] [--no-speed]
//            [--no-sweep] [--sweep-size WxH] [--readme FILE]
//   rt-bench --micro [--benchmark_* ...]   Google Benchmark micro-benchmarks and frame cases
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "cli/options.h"
#include "cli/progress_line.h"
#include "render/kernel_dispatch.h"
#ifdef RT_HAVE_EMBREE
#include "embree_backend.h"
#include "embree_trials.h"
#endif
#include "embree_config.h"
#include "error_target.h"
#include "frame_timing.h"
#include "memory.h"
#include "micro.h"
#include "reference.h"
#include "report.h"
#include "scenes.h"
#include "sweep.h"

namespace {

std::vector<std::string> split(const std::string& s, char separator = ',') {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, separator)) {
        if (!item.empty()) out.push_back(item);
    }
    return out;
}

std::string machine() {
    std::ifstream in("/proc/cpuinfo");
    std::string line, model = "unknown CPU";
    while (std::getline(in, line)) {
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    }
    return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads, " +
           std::string(rt::isa_name(rt::tile_kernels().level)) + " kernels, " +
#if defined(__clang__)
           "clang "
#else
           "gcc "
#endif
           + std::string(__VERSION__);
}

struct Options {
    bool quick = false, speed = true, sweep = true, quiet = false;
    std::string out = "rt-bench-out";
    std::string readme;
    std::vector<std::string> scenes, sweep_scenes, sweep_samplers;
    // The adaptive target's wider sweep (rotated and adaptive rows only) and the error-target check.
    std::vector<std::string> adaptive_scenes, target_scenes;
    double error_target = 0.5;
    std::vector<int> sweep_counts;
    bool adaptive = false;                  // the speed table with adaptive penumbra sampling
    std::string embree;                     // the Embree backend's configuration (--embree)
    std::string embree_trials;              // --embree-trials: configurations to compare, or "default"
    int sweep_width = 0, sweep_height = 0;  // 0: 720x450, or 192x120 with --quick
};

std::vector<std::string> default_sweep_scenes(bool quick) {
    // mixed@r2: a light radius of 2 gives penumbrae wide enough for a sampler's bands to show.
    if (quick) return {"perf_all_objects", "mixed@r2", "spheres_100_1L"};
    std::vector<std::string> names = rtbench::perf_scene_names();
    for (const char* n : {"mixed", "mixed@r2", "spheres_1k_1L", "spheres_1k_4L"}) names.push_back(n);
    return names;
}

// ", Embree: default flags, ..." for the Embree table's title: the configuration it ran.
std::string embree_name([[maybe_unused]] const Options& o) {
#ifdef RT_HAVE_EMBREE
    return "; Embree: " + rtbench::describe(rtbench::parse_embree_config(o.embree));
#else
    return "";
#endif
}

// Every seed scene and the hard ones, less those of `already`.
std::vector<std::string> wider_scenes(const std::vector<std::string>& already) {
    std::vector<std::string> names;
    for (const auto& list : {rtbench::seed_scene_names(), rtbench::hard_scene_names()}) {
        for (const std::string& n : list)
            if (std::find(already.begin(), already.end(), n) == already.end()) names.push_back(n);
    }
    return names;
}

double mib(std::size_t bytes) {
    return double(bytes) / (1024.0 * 1024.0);
}

#ifdef RT_HAVE_EMBREE
// The Embree backend on the same scene and settings (seed, as the independent Embree reference of
// docs/performance.md): its build (median of `build_repeats`), its frames (median of `repeats`, after a
// warm-up when `warm_up`) and its peak RSS from the prepared scene of shapes on, with our prepared scene
// released first (the renderer is parked on an empty scene), and its image against ours (`ours`, the same
// settings).
void measure_embree(rt::ProgressiveRenderer& renderer, const rtbench::BenchScene& scene,
                    const rt::RenderSettings& settings, const rt::Image& ours, int build_repeats, int repeats,
                    bool warm_up, const rtbench::EmbreeConfig& config, rtbench::SpeedRow& r) {
    rt::RenderSettings tiny = settings;
    tiny.width = tiny.height = 8;
    renderer.restart(std::make_shared<const rt::PreparedScene>(), scene.parsed.scene.camera, tiny,
                     rt::RenderMode::one_shot);
    renderer.wait_until_converged();
    rtbench::reset_peak_rss();
    const auto shapes = std::make_shared<const rt::PreparedScene>(
        rt::prepare_scene(scene.parsed, scene.file, rt::AccelMode::shapes_only));
    std::vector<double> build_ms, frame_ms;
    std::unique_ptr<rtbench::EmbreeScene> embree;
    for (int i = 0; i < build_repeats; ++i) {
        embree.reset();
        embree = std::make_unique<rtbench::EmbreeScene>(shapes, renderer.threads(), config);
        build_ms.push_back(embree->build_ms());
    }
    rt::Image image;
    for (int i = warm_up ? -1 : 0; i < repeats; ++i) {
        const double ms = embree->render(scene.parsed.scene.camera, settings, image);
        if (i >= 0) frame_ms.push_back(ms);
    }
    r.embree_measured = true;
    r.embree_peak_mib = mib(rtbench::peak_rss_bytes());
    r.embree_build_ms = rtbench::spread_of(build_ms).median;
    r.reference_ms = rtbench::spread_of(frame_ms).median;
    const rt::ImageDiff d = rt::compare_images(ours, image);
    r.embree_rmse = d.rmse;
    r.embree_max_diff = d.max_diff;
    // The float renderer ("Embree at its best"), its frames after the others'.
    rtbench::EmbreeConfig fast = config;
    fast.float_shading = true;
    build_ms.clear(), frame_ms.clear();
    try {
        for (int i = 0; i < build_repeats; ++i) {
            embree.reset();
            embree = std::make_unique<rtbench::EmbreeScene>(shapes, renderer.threads(), fast);
            build_ms.push_back(embree->build_ms());
        }
    } catch (const std::runtime_error&) {
        return;  // checkers or bump maps, which it does not draw
    }
    for (int i = warm_up ? -1 : 0; i < repeats; ++i) {
        const double ms = embree->render(scene.parsed.scene.camera, settings, image);
        if (i >= 0) frame_ms.push_back(ms);
    }
    const rt::ImageDiff fd = rt::compare_images(ours, image);
    r.embree_float_measured = true;
    r.embree_float_build_ms = rtbench::spread_of(build_ms).median;
    r.embree_float_ms = rtbench::spread_of(frame_ms).median;
    r.embree_float_rmse = fd.rmse;
    r.embree_float_max_diff = fd.max_diff;
    r.embree_float_pixels = int(fd.differing_pixels);
}
#endif

// The speed table's frames of one scene: the default sampler one-shot (`one_shot`, its spread
// and rays per second) and progressive, and seed (the Embree reference's) one-shot, medians of
// `repeats` each.
struct SpeedFrames {
    rtbench::FrameTimes one_shot;
    double progressive_ms = 0.0, seed_ms = 0.0;
};

// The three alternate frame by frame, so all see the same load on a shared machine.
SpeedFrames time_speed_frames(rt::ProgressiveRenderer& renderer,
                              const std::shared_ptr<const rt::PreparedScene>& lit, const rt::Camera& camera,
                              const rt::RenderSettings& rs, const rt::RenderSettings& seed_rs, int repeats,
                              bool warm_up) {
    std::vector<double> default_ms, progressive_ms, seed_ms;
    rtbench::FrameTimes f;
    for (int i = 0; i < repeats; ++i) {
        f = rtbench::time_frames(renderer, lit, camera, rs, 1, rt::RenderMode::one_shot, i == 0 && warm_up);
        default_ms.push_back(f.ms.median);
        progressive_ms.push_back(
            rtbench::time_frames(renderer, lit, camera, rs, 1, rt::RenderMode::progressive).ms.median);
        seed_ms.push_back(rtbench::time_frames(renderer, lit, camera, seed_rs, 1).ms.median);
    }
    f.ms = rtbench::spread_of(default_ms);
    f.primary_per_s = double(f.primary_rays) / (f.ms.median * 1e-3);
    f.shadow_per_s = double(f.shadow_rays) / (f.ms.median * 1e-3);
    return {f, rtbench::spread_of(progressive_ms).median, rtbench::spread_of(seed_ms).median};
}

rtbench::SpeedRow measure_speed(rt::ProgressiveRenderer& renderer, const std::string& name, bool quick,
                                bool adaptive, const std::string& embree) {
    rtbench::reset_peak_rss();
    const rtbench::BenchScene scene = rtbench::make_scene(name, quick ? 1 : 5);
    const std::size_t prims = scene.primitives();
    // Builds are cheap for small scenes and slow for big ones: fewer repeats there.
    const int build_repeats = quick ? 1 : (prims > 100000 ? 3 : 9);
    const rtbench::Spread build = rtbench::time_accel_builds(scene.parsed.scene, build_repeats);
    const auto lit = std::make_shared<const rt::PreparedScene>(rt::prepare_scene(scene.parsed, scene.file));
    rt::RenderSettings rs;
    rs.width = 1440;
    rs.height = 900;
    rs.samples = 16;
    rs.radius = scene.radius;
    rs.adaptive = adaptive;
    const int repeats = quick ? 1 : 5;
    rt::RenderSettings seed_rs = rs;
    seed_rs.sampler = rt::Sampler::seed;
    const SpeedFrames frames =
        time_speed_frames(renderer, lit, scene.parsed.scene.camera, rs, seed_rs, repeats, !quick);
    const rtbench::FrameTimes& f = frames.one_shot;
    const double peak_mib = mib(rtbench::peak_rss_bytes());   // before the edits hold two scenes
    const rt::Image seed_image = renderer.converged_image();  // the last frame was seed's
    const rtbench::EditTimes e = rtbench::time_edits(renderer, scene, rs, quick ? 1 : 5);
    rtbench::SpeedRow r;
    r.scene = name;
    r.primitives = prims;
    r.lights = int(scene.parsed.scene.lights.size());
    r.parse_ms = scene.parse_ms;
    r.file_bytes = scene.file_bytes;
    r.build_ms = build.median;
    r.frame_ms = f.ms.median;
    r.frame_min_ms = f.ms.min;
    r.frame_max_ms = f.ms.max;
    r.seed_frame_ms = frames.seed_ms;
    r.progressive_ms = frames.progressive_ms;
    r.reference_ms = rtbench::embree_reference_ms(name);
    r.repeats = repeats;
    r.primary_mrays_s = f.primary_per_s * 1e-6;
    r.shadow_mrays_s = f.shadow_per_s * 1e-6;
    r.peak_mib = peak_mib;
    r.bytes_per_prim = double(rtbench::prepared_scene_bytes(*lit)) / double(std::max<std::size_t>(prims, 1));
    r.edit_ms = e.total_ms.median;
    r.coarse_ms = e.coarse_ms.median;
    r.edit_refitted = e.refitted;
    r.edit_fresh_max_diff = e.fresh_max_diff;
#ifdef RT_HAVE_EMBREE
    measure_embree(renderer, scene, seed_rs, seed_image, build_repeats, repeats, !quick,
                   rtbench::parse_embree_config(embree), r);
#else
    (void)embree;
#endif
    return r;
}

rtbench::SweepOptions sweep_options(const Options& o) {
    rtbench::SweepOptions sw;
    // Half the speed table's size: penumbrae stay wide enough for bands to show.
    sw.width = 720, sw.height = 450;
    if (o.quick) sw.width = 192, sw.height = 120, sw.repeats = 1;
    if (o.sweep_width > 0) sw.width = o.sweep_width, sw.height = o.sweep_height;
    sw.cache_dir = o.out;
    if (!o.sweep_samplers.empty()) sw.samplers = o.sweep_samplers;
    if (!o.sweep_counts.empty()) sw.counts = o.sweep_counts;
    return sw;
}

// Progress counts scenes (they differ in cost, so the time left is a rough guess). On a terminal
// it replaces the line per scene (`step_lines`).
struct BenchProgress {
    BenchProgress(const Options& o, std::chrono::steady_clock::time_point run_start)
        : line("rt-bench", !o.quiet),
          step_lines(!o.quiet && !line.on()),
          steps((o.speed ? o.scenes.size() : 0) +
                (o.sweep ? o.sweep_scenes.size() + o.adaptive_scenes.size() : 0) + o.target_scenes.size()),
          start(run_start) {}
    rt::cli::ProgressLine line;
    const bool step_lines;
    const std::size_t steps;
    const std::chrono::steady_clock::time_point start;
    std::size_t done = 0;
};

void step(BenchProgress& p, const char* part, const std::string& name) {
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - p.start).count();
    p.line.update(std::string(part) + " " + std::to_string(p.done + 1) + " of " + std::to_string(p.steps) +
                      " (" + name + ")",
                  double(p.done) / double(p.steps), ms);
    ++p.done;
}

std::shared_ptr<const rt::PreparedScene> prepared_scene(const rtbench::BenchScene& scene) {
    return std::make_shared<const rt::PreparedScene>(rt::prepare_scene(scene.parsed, scene.file));
}

// What one run measured, part by part.
struct BenchResults {
    std::vector<rtbench::SpeedRow> speed;
    std::vector<rtbench::ErrorRow> errors;         // the sweep's
    std::vector<rtbench::ErrorRow> adaptive_rows;  // the sweep's and the wider adaptive sweep's
    std::vector<rtbench::TargetRow> targets;
};

std::vector<rtbench::SpeedRow> run_speed(rt::ProgressiveRenderer& renderer, const Options& o,
                                         BenchProgress& p) {
#ifndef RT_HAVE_EMBREE
    std::cerr << "rt-bench: built without Embree 3 (not found by CMake): no Embree backend, the report "
                 "shows the typed-in reference instead\n";
#endif
    std::vector<rtbench::SpeedRow> rows;
    for (const std::string& name : o.scenes) {
        step(p, "speed", name);
        if (p.step_lines) std::cerr << "speed: " << name << "\n";
        rows.push_back(measure_speed(renderer, name, o.quick, o.adaptive, o.embree));
    }
    return rows;
}

// `rows`, then the rows of the sweep `sw` of each of `scenes` (the progress step `what`).
std::vector<rtbench::ErrorRow> sweep_scenes(rt::ProgressiveRenderer& renderer,
                                            const std::vector<std::string>& scenes,
                                            const rtbench::SweepOptions& sw, BenchProgress& p,
                                            const char* what, std::vector<rtbench::ErrorRow> rows) {
    for (const std::string& name : scenes) {
        step(p, what, name);
        const rtbench::BenchScene scene = rtbench::make_scene(name);
        double ref_ms = 0.0;
        const std::vector<rtbench::ErrorRow> more =
            rtbench::sweep_scene(renderer, scene, prepared_scene(scene), sw, &ref_ms);
        if (p.step_lines)
            std::cerr << what << ": " << name << " (reference "
                      << (ref_ms > 0 ? std::to_string(int(ref_ms)) + " ms" : "cached") << ")\n";
        rows.insert(rows.end(), more.begin(), more.end());
    }
    return rows;
}

std::vector<rtbench::ErrorRow> run_sweep(rt::ProgressiveRenderer& renderer, const Options& o,
                                         const rtbench::SweepOptions& sw, BenchProgress& p) {
    return sweep_scenes(renderer, o.sweep_scenes, sw, p, "sweep", {});
}

// The adaptive target on scenes it was not tuned on: the default 16 samples and adaptive rows,
// after `rows` (the sweep's).
std::vector<rtbench::ErrorRow> run_adaptive_sweep(rt::ProgressiveRenderer& renderer, const Options& o,
                                                  const rtbench::SweepOptions& sw, BenchProgress& p,
                                                  std::vector<rtbench::ErrorRow> rows) {
    rtbench::SweepOptions wide = sw;
    wide.samplers = {std::string(rt::sampler_name(rt::kDefaultSampler)), rtbench::kAdaptiveRow};
    wide.counts = {4, 9, 16, 25};
    return sweep_scenes(renderer, o.sweep ? o.adaptive_scenes : std::vector<std::string>{}, wide, p,
                        "adaptive", std::move(rows));
}

std::vector<rtbench::TargetRow> run_error_targets(rt::ProgressiveRenderer& renderer, const Options& o,
                                                  const rtbench::SweepOptions& sw, BenchProgress& p) {
    std::vector<rtbench::TargetRow> targets;
    for (const std::string& name : o.target_scenes) {
        step(p, "error target", name);
        const rtbench::BenchScene scene = rtbench::make_scene(name);
        const auto lit = prepared_scene(scene);
        rt::RenderSettings base;
        base.width = sw.width, base.height = sw.height, base.radius = scene.radius;
        const rtbench::Reference ref =
            rtbench::cached_converged_reference(o.out, scene.name, lit, scene.parsed.scene.camera, base);
        targets.push_back(
            rtbench::measure_error_target(renderer, scene, lit, ref, o.error_target, sw.repeats));
        if (p.step_lines) std::cerr << "error target: " << name << "\n";
    }
    return targets;
}

// --embree-trials: its table, measured now (nothing without Embree).
std::string embree_trials_section([[maybe_unused]] const Options& o, [[maybe_unused]] int threads) {
#ifdef RT_HAVE_EMBREE
    if (o.embree_trials.empty()) return "";
    std::vector<rtbench::EmbreeConfig> configs = rtbench::default_embree_trials();
    if (o.embree_trials != "default") {
        configs.clear();
        for (const std::string& c : split(o.embree_trials, ';'))
            configs.push_back(rtbench::parse_embree_config(c));
    }
    const std::vector<std::string> scenes = o.scenes.empty() ? rtbench::perf_scene_names() : o.scenes;
    return "### Embree configurations, same run (seed sampler, 1440x900, 16 samples)\n\n" +
           rtbench::embree_trials_table(
               rtbench::run_embree_trials(scenes, configs, o.quick ? 1 : 5, threads)) +
           "\n";
#else
    return "";
#endif
}

// The report's tables as --readme puts them in a file (the per-scene error table stays out).
std::string report_markdown(const Options& o, const rtbench::SweepOptions& sw, const BenchResults& r,
                            const std::string& where, int threads) {
    char sizes[160];
    std::snprintf(sizes, sizeof sizes,
                  "speed: 1440x900, 16 samples, %s; sweep: %dx%d, reference %d samples per light",
                  std::string(rt::sampler_name(rt::kDefaultSampler)).c_str(), sw.width, sw.height,
                  rtbench::kReferenceSamples);
    std::string md = "Machine: " + where + ". " + sizes + (o.quick ? " (--quick)" : "") + ".\n\n";
    if (!r.speed.empty()) {
        md += "### Speed\n\n" + rtbench::speed_table(r.speed) + "\n";
        md += "### Against Embree 3, same run (seed sampler, 1440x900, 16 samples" + embree_name(o) +
              ")\n\n" + rtbench::embree_table(r.speed) + "\n";
    }
    md += embree_trials_section(o, threads);
    if (!r.adaptive_rows.empty()) {
        md +=
            "### Adaptive penumbra sampling against its target (RMSE <= 0.5 within 1.5x the default "
            "16-sample frame), the sweep's scenes and every other seed and hard scene\n\n" +
            rtbench::adaptive_table(r.adaptive_rows) + "\n";
    }
    if (!r.targets.empty()) {
        char title[160];
        std::snprintf(title, sizeof title,
                      "### Refinement to an error target of %g levels, and the estimated error against the "
                      "true one\n\n",
                      o.error_target);
        md += title + rtbench::error_target_table(r.targets, o.error_target) + "\n";
    }
    if (!r.errors.empty()) {
        md += "### Error against time, all sweep scenes (geometric means)\n\n" +
              rtbench::error_table(rtbench::summarize(r.errors), false) + "\n";
        md +=
            "### Largest |offset| on the unit disc (1 = rim; seed's last ring lies outside for non-square "
            "counts)\n\n" +
            rtbench::disc_table(sw.counts) + "\n";
    }
    return md;
}

// Prints the full report and writes it, with the sweep's CSV and SVG, into --out.
void write_report(const Options& o, const rtbench::SweepOptions& sw,
                  const std::vector<rtbench::ErrorRow>& errors, const std::string& md,
                  const std::string& where) {
    std::string full = md;
    if (!errors.empty()) full += "### Error against time, per scene\n\n" + rtbench::error_table(errors, true);
    std::cout << full;
    rtbench::write_text_file(o.out + "/report.md", full);
    if (errors.empty()) return;
    rtbench::write_text_file(o.out + "/speed_vs_error.csv", rtbench::error_csv(errors));
    rtbench::write_text_file(o.out + "/speed_vs_error.svg",
                             rtbench::error_svg(errors, "RMSE over penumbra pixels against time per frame (" +
                                                            std::to_string(sw.width) + "x" +
                                                            std::to_string(sw.height) + "), " + where));
}

// --readme: the text between its markers becomes `md`. False when the file has no markers.
bool update_marked_file(const std::string& path, const std::string& md) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    std::string doc = text.str();
    if (!rtbench::replace_marked_section(doc, md)) {
        std::cerr << "rt-bench: no <!-- rt-bench:begin --> ... <!-- rt-bench:end --> in " << path << "\n";
        return false;
    }
    rtbench::write_text_file(path, doc);
    return true;
}

int run(const Options& o) {
    const auto start = std::chrono::steady_clock::now();
    rt::ProgressiveRenderer renderer;
    renderer.plan_coarse_pass_by_time(true);  // as rt-preview plans them
    const rtbench::SweepOptions sw = sweep_options(o);
    BenchProgress progress(o, start);
    BenchResults r;
    if (o.speed) r.speed = run_speed(renderer, o, progress);
    if (o.sweep) r.errors = run_sweep(renderer, o, sw, progress);
    r.adaptive_rows = run_adaptive_sweep(renderer, o, sw, progress, r.errors);
    r.targets = run_error_targets(renderer, o, sw, progress);
    const std::string where = machine();
    const std::string md = report_markdown(o, sw, r, where, renderer.threads());
    progress.line.clear();  // before the report is printed
    write_report(o, sw, r.errors, md, where);
    if (!o.readme.empty() && !update_marked_file(o.readme, md)) return 1;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.quiet)
        std::cerr << "rt-bench: " << s << " s; wrote " << o.out
                  << "/speed_vs_error.{csv,svg} and report.md\n";
    return 0;
}

std::string join(const std::vector<std::string>& names) {
    std::string t;
    for (const std::string& n : names) t += (t.empty() ? "" : ",") + n;
    return t;
}

// --sweep-samplers: names from sweep_sampler_names().
std::vector<std::string> parse_samplers(const std::string& v) {
    const std::vector<std::string> known = rtbench::sweep_sampler_names(), names = split(v);
    for (const std::string& n : names) {
        if (std::find(known.begin(), known.end(), n) == known.end())
            throw rt::cli::UsageError("--sweep-samplers: expected names from " + join(known) + ", found '" +
                                      n + "'");
    }
    if (names.empty()) throw rt::cli::UsageError("--sweep-samplers: expected a list, found ''");
    return names;
}

// --sweep-counts: sample counts in [1, 4096].
std::vector<int> parse_counts(const std::string& v) {
    std::vector<int> counts;
    for (const std::string& n : split(v)) {
        int c = 0;
        const auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), c);
        if (ec != std::errc() || end != n.data() + n.size() || c < 1 || c > 4096)
            throw rt::cli::UsageError("--sweep-counts: expected integers in [1, 4096], found '" + n + "'");
        counts.push_back(c);
    }
    if (counts.empty()) throw rt::cli::UsageError("--sweep-counts: expected a list, found ''");
    return counts;
}

// --sweep-size WxH, each side 1..16384.
void parse_size(const std::string& v, Options& o) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 1 || h < 1 ||
        w > 16384 || h > 16384)
        throw rt::cli::UsageError("--sweep-size: expected WxH (each 1..16384), found '" + v + "'");
    o.sweep_width = w, o.sweep_height = h;
}

// Which options were given, for the defaults that depend on them.
struct GivenOptions {
    bool scenes = false, sweep_scenes = false, adaptive_scenes = false, target_scenes = false;
    bool no_speed = false, no_sweep = false;
    std::string write_scene;  // --write-scene NAME:FILE
};

// The options are added in the order --help lists them: the scenes, the sweep and the checks
// that follow it, the parts and the Embree backend, the outputs.

void add_scene_options(rt::cli::Parser& parser, Options& o, GivenOptions& given) {
    parser.flag("quick", "small sizes, one repeat, few scenes (CI; under a minute)", o.quick);
    parser.text("out", "DIR", "folder of the report files and the reference cache (default rt-bench-out)",
                o.out);
    parser.add({"scenes", 0, "LIST",
                "comma-separated scenes of the speed table (and of the sweep unless --sweep-scenes): "
                "perf_spheres_20, perf_spheres_50, perf_all_objects, perf_timing, stress_200_objects, "
                "mixed, spheres_<100|1k|10k|100k|1M>_<1|2|4>L (with _file: written to a file and "
                "parsed from it); NAME@rR renders NAME with light radius R",
                [&](const std::string& v) { o.scenes = split(v), given.scenes = true; }});
    parser.add({"sweep-scenes", 0, "LIST", "scenes of the speed-against-error sweep",
                [&](const std::string& v) { o.sweep_scenes = split(v), given.sweep_scenes = true; }});
}

void add_sweep_options(rt::cli::Parser& parser, Options& o, GivenOptions& given) {
    parser.add({"sweep-size", 0, "WxH",
                "size of the sweep's frames and references (default 720x450; --quick 192x120)",
                [&](const std::string& v) { parse_size(v, o); }});
    parser.add({"sweep-samplers", 0, "LIST",
                "samplers of the sweep (default all: " + join(rtbench::sweep_sampler_names()) +
                    "; adaptive is " + std::string(rt::sampler_name(rt::kDefaultSampler)) +
                    " with adaptive penumbra sampling)",
                [&](const std::string& v) { o.sweep_samplers = parse_samplers(v); }});
    parser.add({"sweep-counts", 0, "LIST", "sample counts of the sweep (default 1,4,9,16,25,64,256)",
                [&](const std::string& v) { o.sweep_counts = parse_counts(v); }});
    parser.flag("adaptive", "the speed table with adaptive penumbra sampling", o.adaptive);
    parser.add({"adaptive-scenes", 0, "LIST",
                "more scenes for the adaptive target's table, with the default sampler's and adaptive rows "
                "only (default: every other seed scene and the hard ones: " +
                    join(rtbench::hard_scene_names()) + ")",
                [&](const std::string& v) { o.adaptive_scenes = split(v), given.adaptive_scenes = true; }});
    parser.add({"target-scenes", 0, "LIST",
                "scenes of the error-target check (default: the sweep's, every seed scene and the hard ones)",
                [&](const std::string& v) { o.target_scenes = split(v), given.target_scenes = true; }});
    parser.add({"error-target", 0, "E", "the error target checked, in levels (default 0.5)",
                [&](const std::string& v) {
                    o.error_target = rt::cli::real_value("--error-target", v, rt::param::error_target.hard);
                    if (!(o.error_target > 0.0))
                        throw rt::cli::UsageError("--error-target: expected a number > 0, found '" + v + "'");
                }});
}

void add_part_options(rt::cli::Parser& parser, Options& o, GivenOptions& given) {
    parser.flag("no-speed", "leave out the speed table", given.no_speed);
    parser.flag("no-sweep", "leave out the sweep", given.no_sweep);
    parser.text("embree", "WORDS",
                "the Embree backend's configuration: robust, low|medium|high, builtin|user, 1|4|8|16|stream, "
                "float (default: default flags, medium, user, 16: the fastest whose images equal ours; "
                "the Embree table also shows the float renderer, 'Embree at its best')",
                o.embree);
    parser.text(
        "embree-trials", "LIST",
        "also compare Embree configurations (WORDS;WORDS;... or 'default': each choice of the default "
        "changed) on --scenes (default the perf scenes)",
        o.embree_trials);
}

void add_output_options(rt::cli::Parser& parser, Options& o, GivenOptions& given) {
    parser.text("readme", "FILE",
                "also replace the text between <!-- rt-bench:begin/end --> in FILE (docs/performance.md)",
                o.readme);
    parser.text("write-scene", "NAME:FILE",
                "write the sphere field NAME (spheres_<N>_<L>L, rounded as its _file scene) to FILE and exit",
                given.write_scene);
    parser.flag("quiet", "no progress and no line per scene on stderr", o.quiet);
    parser.epilogue(
        "--micro (first) runs the Google Benchmark cases instead; the options after it are\n"
        "Google Benchmark's (--benchmark_filter=REGEX, --benchmark_repetitions=N, ...).\n"
        "Scenes: $RT_SCENES, else the installed share/rtpreview/bench, else the source tree's\n"
        "tests/seed-scenes.\n\n"
        "Exit status: 0 on success, 1 on an error, 2 on a usage error.\n");
}

// --write-scene NAME:FILE.
void write_scene_file(const std::string& v) {
    const std::size_t colon = v.find(':');
    if (colon == std::string::npos)
        throw rt::cli::UsageError("--write-scene: expected NAME:FILE, found '" + v + "'");
    try {
        rtbench::write_field_file(v.substr(0, colon), v.substr(colon + 1));
    } catch (const std::invalid_argument& e) {
        throw rt::cli::UsageError(std::string("--write-scene: ") + e.what());
    }
}

// The scene lists not given: --scenes alone names the scenes of every part.
void default_scene_lists(Options& o, const GivenOptions& given) {
    if (!given.scenes) o.scenes = o.quick ? rtbench::quick_scene_names() : rtbench::all_scene_names();
    if (!given.sweep_scenes) o.sweep_scenes = given.scenes ? o.scenes : default_sweep_scenes(o.quick);
    if (!given.adaptive_scenes)
        o.adaptive_scenes =
            given.scenes || o.quick ? std::vector<std::string>{} : wider_scenes(o.sweep_scenes);
    if (!given.target_scenes) {
        o.target_scenes = o.quick ? std::vector<std::string>{"perf_spheres_20"} : o.sweep_scenes;
        if (!given.scenes && !o.quick) {
            const std::vector<std::string> more = wider_scenes(o.target_scenes);
            o.target_scenes.insert(o.target_scenes.end(), more.begin(), more.end());
        }
    }
    if (given.no_sweep) o.adaptive_scenes.clear(), o.target_scenes.clear();
}

// Unknown Embree words and scene names are usage errors before anything runs, with or without
// Embree; only the scene lists that run are checked (a name without making its scene).
void check_names(const Options& o) {
    try {
        (void)rtbench::parse_embree_config(o.embree);
        for (const std::string& c : split(o.embree_trials, ';'))
            if (c != "default") (void)rtbench::parse_embree_config(c);
        for (const auto* list : {o.speed ? &o.scenes : nullptr, o.sweep ? &o.sweep_scenes : nullptr,
                                 &o.adaptive_scenes, &o.target_scenes}) {
            for (const std::string& n : list ? *list : std::vector<std::string>{})
                rtbench::check_scene_name(n);
        }
    } catch (const std::invalid_argument& e) {
        throw rt::cli::UsageError(e.what());
    }
}

int bench_main(int argc, char** argv) {
    Options o;
    GivenOptions given;
    rt::cli::Parser parser(
        "rt-bench", "[options]",
        "Measures the renderer: a speed table (frame, build and edit times, rays per second, memory)\n"
        "and the speed-against-error sweep of the shadow samplers; writes report.md,\n"
        "speed_vs_error.csv and speed_vs_error.svg and prints the report.");
    add_scene_options(parser, o, given);
    add_sweep_options(parser, o, given);
    add_part_options(parser, o, given);
    add_output_options(parser, o, given);
    const std::vector<std::string> positional = parser.parse(argc, argv);
    if (const std::string info = parser.info(); !info.empty()) {
        std::cout << info;
        return 0;
    }
    if (!positional.empty())
        throw rt::cli::UsageError("expected no arguments, found '" + positional[0] + "'");
    if (!given.write_scene.empty()) {
        write_scene_file(given.write_scene);
        return 0;
    }
    o.speed = !given.no_speed, o.sweep = !given.no_sweep;
    default_scene_lists(o, given);
    check_names(o);
    return run(o);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "--micro") == 0) {
#ifdef RT_HAVE_BENCHMARK
        argv[1] = argv[0];  // Google Benchmark sees the program name and its own options
        return rtbench::run_micro(argc - 1, argv + 1);
#else
        std::cerr << "rt-bench: --micro: this rt-bench was built without Google Benchmark\n";
        return 2;
#endif
    }
    return rt::cli::run_program("rt-bench", [&] { return bench_main(argc, argv); });
}
