// rt-bench: the speed-against-error report (DESIGN §4). See README, "Speed against error".
//   rt-bench [--quick] [--out DIR] [--scenes a,b,...] [--sweep-scenes a,b,...] [--no-speed]
//            [--no-sweep] [--sweep-size WxH] [--readme FILE]
//   rt-bench --micro [--benchmark_* ...]   Google Benchmark micro-benchmarks and frame cases
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifdef RT_HAVE_EMBREE
#include "embree_backend.h"
#endif
#include "frame_timing.h"
#include "memory.h"
#include "micro.h"
#include "reference.h"
#include "report.h"
#include "scenes.h"
#include "sweep.h"

namespace {

const char* const kUsage =
    "usage: rt-bench [--quick] [--out DIR] [--scenes a,b,...] [--sweep-scenes a,b,...]\n"
    "                [--sweep-size WxH] [--no-speed] [--no-sweep] [--readme FILE]\n"
    "       rt-bench --micro [--benchmark_filter=... and other Google Benchmark options]\n"
    "  --quick          small sizes, one repeat, few scenes (CI; under a minute)\n"
    "  --out DIR        speed_vs_error.csv, speed_vs_error.svg, report.md and the reference cache\n"
    "                   (default rt-bench-out)\n"
    "  --scenes LIST    scenes of the speed table (names: perf_spheres_20, perf_spheres_50,\n"
    "                   perf_all_objects, perf_timing, stress_200_objects, mixed,\n"
    "                   spheres_<100|1k|10k|100k|1M>_<1|2|4>L, the same with _file to write the\n"
    "                   field to a file and parse it; NAME@rR renders NAME with light radius R)\n"
    "  --sweep-scenes LIST  scenes of the speed-against-error sweep\n"
    "  --sweep-size WxH size of the sweep's frames and references (default 720x450; --quick 192x120)\n"
    "  --no-speed, --no-sweep  leave out the speed table or the sweep\n"
    "  --readme FILE    also replace the text between <!-- rt-bench:begin/end --> in FILE\n";

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    std::string item;
    while (std::getline(in, item, ',')) {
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
#if defined(__clang__)
           "clang "
#else
           "gcc "
#endif
           + std::string(__VERSION__);
}

struct Options {
    bool quick = false, speed = true, sweep = true;
    std::string out = "rt-bench-out";
    std::string readme;
    std::vector<std::string> scenes, sweep_scenes;
    int sweep_width = 0, sweep_height = 0;  // 0: 720x450, or 192x120 with --quick
};

std::vector<std::string> default_sweep_scenes(bool quick) {
    // mixed@r2: a light radius of 2 gives penumbrae wide enough for a sampler's bands to show.
    if (quick) return {"perf_all_objects", "mixed@r2", "spheres_100_1L"};
    std::vector<std::string> names = rtbench::perf_scene_names();
    for (const char* n : {"mixed", "mixed@r2", "spheres_1k_1L", "spheres_1k_4L"}) names.push_back(n);
    return names;
}

double mib(std::size_t bytes) {
    return double(bytes) / (1024.0 * 1024.0);
}

#ifdef RT_HAVE_EMBREE
// The Embree backend on the same scene and settings (seed, as the reference of issue 6): its
// build (median of `build_repeats`), its frames (median of `repeats`, after a warm-up when
// `warm_up`) and its peak RSS from the lit scene of shapes on, with our lit scene released
// first (the renderer is parked on an empty scene), and its image against ours (`ours`, the
// same settings).
void measure_embree(rt::ProgressiveRenderer& renderer, const rtbench::BenchScene& scene,
                    const rt::RenderSettings& settings, const rt::Image& ours, int build_repeats, int repeats,
                    bool warm_up, rtbench::SpeedRow& r) {
    rt::RenderSettings tiny = settings;
    tiny.width = tiny.height = 8;
    renderer.restart(std::make_shared<const rt::LitScene>(), scene.parsed.scene.camera, tiny,
                     rt::RenderMode::one_shot);
    renderer.wait_until_converged();
    rtbench::reset_peak_rss();
    const auto shapes = std::make_shared<const rt::LitScene>(
        rt::prepare_scene(scene.parsed, scene.file, rt::AccelMode::shapes_only));
    std::vector<double> build_ms, frame_ms;
    std::unique_ptr<rtbench::EmbreeScene> embree;
    for (int i = 0; i < build_repeats; ++i) {
        embree.reset();
        embree = std::make_unique<rtbench::EmbreeScene>(shapes, renderer.threads());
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
}
#endif

rtbench::SpeedRow measure_speed(rt::ProgressiveRenderer& renderer, const std::string& name, bool quick) {
    rtbench::reset_peak_rss();
    const rtbench::BenchScene scene = rtbench::make_scene(name, quick ? 1 : 5);
    const std::size_t prims = scene.primitives();
    // Builds are cheap for small scenes and slow for big ones: fewer repeats there.
    const int build_repeats = quick ? 1 : (prims > 100000 ? 3 : 9);
    const rtbench::Spread build = rtbench::time_accel_builds(scene.parsed.scene, build_repeats);
    const auto lit = std::make_shared<const rt::LitScene>(rt::prepare_scene(scene.parsed, scene.file));
    rt::RenderSettings rs;
    rs.width = 1440;
    rs.height = 900;
    rs.samples = 16;
    rs.radius = scene.radius;
    const int repeats = quick ? 1 : 5;
    // The default sampler one-shot and progressive, and seed (the Embree reference's) one-shot
    // alternate frame by frame, so all see the same load on a shared machine.
    rt::RenderSettings seed_rs = rs;
    seed_rs.sampler = rt::Sampler::seed;
    std::vector<double> default_ms, progressive_ms, seed_ms;
    rtbench::FrameTimes f;
    for (int i = 0; i < repeats; ++i) {
        const auto& camera = scene.parsed.scene.camera;
        f = rtbench::time_frames(renderer, lit, camera, rs, 1, rt::RenderMode::one_shot, i == 0 && !quick);
        default_ms.push_back(f.ms.median);
        progressive_ms.push_back(
            rtbench::time_frames(renderer, lit, camera, rs, 1, rt::RenderMode::progressive).ms.median);
        seed_ms.push_back(rtbench::time_frames(renderer, lit, camera, seed_rs, 1).ms.median);
    }
    f.ms = rtbench::spread_of(default_ms);
    f.primary_per_s = double(f.primary_rays) / (f.ms.median * 1e-3);
    f.shadow_per_s = double(f.shadow_rays) / (f.ms.median * 1e-3);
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
    r.seed_frame_ms = rtbench::spread_of(seed_ms).median;
    r.progressive_ms = rtbench::spread_of(progressive_ms).median;
    r.reference_ms = rtbench::embree_reference_ms(name);
    r.repeats = repeats;
    r.primary_mrays_s = f.primary_per_s * 1e-6;
    r.shadow_mrays_s = f.shadow_per_s * 1e-6;
    r.peak_mib = peak_mib;
    r.bytes_per_prim = double(rtbench::lit_scene_bytes(*lit)) / double(std::max<std::size_t>(prims, 1));
    r.edit_ms = e.total_ms.median;
    r.coarse_ms = e.coarse_ms.median;
#ifdef RT_HAVE_EMBREE
    measure_embree(renderer, scene, seed_rs, seed_image, build_repeats, repeats, !quick, r);
#endif
    return r;
}

int run(const Options& o) {
    const auto start = std::chrono::steady_clock::now();
    rt::ProgressiveRenderer renderer;
    std::vector<rtbench::SpeedRow> speed;
    std::vector<rtbench::ErrorRow> errors;
    rtbench::SweepOptions sw;
    // Half the speed table's size: penumbrae stay wide enough for bands to show.
    sw.width = 720, sw.height = 450;
    if (o.quick) sw.width = 192, sw.height = 120, sw.repeats = 1;
    if (o.sweep_width > 0) sw.width = o.sweep_width, sw.height = o.sweep_height;
    sw.cache_dir = o.out;
    if (o.speed) {
#ifndef RT_HAVE_EMBREE
        std::cerr << "rt-bench: built without Embree 3 (not found by CMake): no Embree backend, the report "
                     "shows the typed-in reference instead\n";
#endif
        for (const std::string& name : o.scenes) {
            std::cerr << "speed: " << name << "\n";
            speed.push_back(measure_speed(renderer, name, o.quick));
        }
    }
    if (o.sweep) {
        for (const std::string& name : o.sweep_scenes) {
            const rtbench::BenchScene scene = rtbench::make_scene(name);
            const auto lit =
                std::make_shared<const rt::LitScene>(rt::prepare_scene(scene.parsed, scene.file));
            double ref_ms = 0.0;
            const std::vector<rtbench::ErrorRow> rows =
                rtbench::sweep_scene(renderer, scene, lit, sw, &ref_ms);
            std::cerr << "sweep: " << name << " (reference "
                      << (ref_ms > 0 ? std::to_string(int(ref_ms)) + " ms" : "cached") << ")\n";
            errors.insert(errors.end(), rows.begin(), rows.end());
        }
    }
    const std::string where = machine();
    char sizes[160];
    std::snprintf(sizes, sizeof sizes,
                  "speed: 1440x900, 16 samples, %s; sweep: %dx%d, reference %d samples per light",
                  std::string(rt::sampler_name(rt::kDefaultSampler)).c_str(), sw.width, sw.height,
                  rtbench::kReferenceSamples);
    std::string md = "Machine: " + where + ". " + sizes + (o.quick ? " (--quick)" : "") + ".\n\n";
    if (!speed.empty()) {
        md += "### Speed\n\n" + rtbench::speed_table(speed) + "\n";
        md += "### Against Embree 3, same run (seed sampler, 1440x900, 16 samples)\n\n" +
              rtbench::embree_table(speed) + "\n";
    }
    if (!errors.empty()) {
        md += "### Error against time, all sweep scenes (geometric means)\n\n" +
              rtbench::error_table(rtbench::summarize(errors), false) + "\n";
        md +=
            "### Largest |offset| on the unit disc (1 = rim; seed's last ring lies outside for non-square "
            "counts)\n\n" +
            rtbench::disc_table(sw.counts) + "\n";
    }
    std::string full = md;
    if (!errors.empty()) full += "### Error against time, per scene\n\n" + rtbench::error_table(errors, true);
    std::cout << full;
    rtbench::write_text_file(o.out + "/report.md", full);
    if (!errors.empty()) {
        rtbench::write_text_file(o.out + "/speed_vs_error.csv", rtbench::error_csv(errors));
        rtbench::write_text_file(
            o.out + "/speed_vs_error.svg",
            rtbench::error_svg(errors, "RMSE over penumbra pixels against time per frame (" +
                                           std::to_string(sw.width) + "x" + std::to_string(sw.height) +
                                           "), " + where));
    }
    if (!o.readme.empty()) {
        std::ifstream in(o.readme);
        std::stringstream text;
        text << in.rdbuf();
        std::string doc = text.str();
        if (!rtbench::replace_marked_section(doc, md)) {
            std::cerr << "rt-bench: no <!-- rt-bench:begin --> ... <!-- rt-bench:end --> in " << o.readme
                      << "\n";
            return 1;
        }
        rtbench::write_text_file(o.readme, doc);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "rt-bench: " << s << " s; wrote " << o.out << "/speed_vs_error.{csv,svg} and report.md\n";
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1 && std::strcmp(argv[1], "--micro") == 0) {
        argv[1] = argv[0];  // Google Benchmark sees the program name and its own options
        return rtbench::run_micro(argc - 1, argv + 1);
    }
    Options o;
    bool scenes_given = false, sweep_given = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << "rt-bench: " << a << " needs a value\n" << kUsage;
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--quick") {
            o.quick = true;
        } else if (a == "--out") {
            o.out = value();
        } else if (a == "--scenes") {
            o.scenes = split(value());
            scenes_given = true;
        } else if (a == "--sweep-scenes") {
            o.sweep_scenes = split(value());
            sweep_given = true;
        } else if (a == "--sweep-size") {
            const std::string v = value();
            int w = 0, h = 0;
            char x = 0, extra = 0;
            if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 1 || h < 1 ||
                w > 16384 || h > 16384) {
                std::cerr << "rt-bench: --sweep-size: expected WxH, found '" << v << "'\n" << kUsage;
                return 2;
            }
            o.sweep_width = w, o.sweep_height = h;
        } else if (a == "--no-speed") {
            o.speed = false;
        } else if (a == "--no-sweep") {
            o.sweep = false;
        } else if (a == "--readme") {
            o.readme = value();
        } else if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            return 0;
        } else {
            std::cerr << "rt-bench: unknown option '" << a << "'\n" << kUsage;
            return 2;
        }
    }
    if (!scenes_given) o.scenes = o.quick ? rtbench::quick_scene_names() : rtbench::all_scene_names();
    // --scenes alone names the scenes of both parts.
    if (!sweep_given) o.sweep_scenes = scenes_given ? o.scenes : default_sweep_scenes(o.quick);
    try {
        for (const auto* list : {&o.scenes, &o.sweep_scenes}) {
            for (const std::string& n : *list) rtbench::check_scene_name(n);  // unknown names: usage error
        }
    } catch (const std::invalid_argument& e) {
        std::cerr << "rt-bench: " << e.what() << "\n" << kUsage;
        return 2;
    }
    try {
        return run(o);
    } catch (const std::exception& e) {
        std::cerr << "rt-bench: " << e.what() << "\n";
        return 1;
    }
}
