// rt-bench: speed benchmarks (Google Benchmark). Times come from the renderer's own clocks
// (restart() to a complete pass), reported as manual time; run with --benchmark_repetitions=5
// for medians, one-shot and progressive side by side in one run.
#include <benchmark/benchmark.h>

#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "lighting/lit_scene.h"
#include "render/progressive.h"
#include "scene/parser.h"

namespace {

std::filesystem::path scene_dir() {
    const char* dir = std::getenv("RT_SCENES");
    return dir ? dir : std::filesystem::path(RT_SOURCE_DIR) / "tests" / "seed-scenes";
}

struct LoadedScene {
    std::shared_ptr<const rt::LitScene> scene;
    rt::Camera camera;
};

const LoadedScene& load(const std::string& name) {
    static std::map<std::string, LoadedScene> cache;
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    const auto file = scene_dir() / name;
    const rt::ParsedScene parsed = rt::parse_scene_file(file.string());
    const auto cwd = std::filesystem::current_path();
    std::filesystem::current_path(scene_dir());  // the original's bump paths are relative to it
    LoadedScene loaded{std::make_shared<const rt::LitScene>(rt::prepare_scene(parsed, file.string())),
                       parsed.scene.camera};
    std::filesystem::current_path(cwd);
    return cache.emplace(name, std::move(loaded)).first->second;
}

rt::RenderSettings settings(int width, int height, rt::Sampler sampler) {
    rt::RenderSettings s;
    s.width = width;
    s.height = height;
    s.samples = 16;
    s.sampler = sampler;
    return s;
}

void report_rays(benchmark::State& state, const rt::RenderProgress& p) {
    state.counters["Mrays_primary"] = double(p.primary_rays) * 1e-6;
    state.counters["Mrays_shadow"] = double(p.shadow_rays) * 1e-6;
}

// One full frame: restart() to convergence, in the given mode.
void converged_frame(benchmark::State& state, const std::string& name, int width, int height,
                     rt::Sampler sampler, rt::RenderMode mode) {
    const LoadedScene& s = load(name);
    rt::ProgressiveRenderer renderer;
    const rt::RenderSettings rs = settings(width, height, sampler);
    rt::RenderProgress p;
    for (auto _ : state) {
        renderer.restart(s.scene, s.camera, rs, mode);
        renderer.wait_until_converged();
        p = renderer.progress();
        state.SetIterationTime(p.elapsed_ms * 1e-3);
    }
    report_rays(state, p);
}

// restart() to the complete coarse pass, as a window would show it.
void coarse_pass(benchmark::State& state, const std::string& name) {
    const LoadedScene& s = load(name);
    rt::ProgressiveRenderer renderer;
    std::mutex m;
    std::condition_variable cv;
    int passes = 0;
    renderer.set_pass_listener([&](const rt::DisplayFrame& f) {
        std::lock_guard lock(m);
        passes = f.passes_done;
        cv.notify_all();
    });
    const rt::RenderSettings rs = settings(1280, 720, rt::kDefaultSampler);
    for (auto _ : state) {
        {
            std::lock_guard lock(m);
            passes = 0;
        }
        renderer.restart(s.scene, s.camera, rs, rt::RenderMode::progressive);
        {
            std::unique_lock lock(m);
            cv.wait(lock, [&] { return passes >= 1; });
        }
        state.SetIterationTime(renderer.progress().coarse_ms * 1e-3);
        renderer.wait_until_converged();  // the next restart starts from an idle pool
    }
}

void register_all() {
    using rt::RenderMode;
    using rt::Sampler;
    // Issue 2's comparison with the original: 1440x900, 16 samples, its sampler.
    for (const char* name :
         {"perf/perf_spheres_20.rt", "perf/perf_spheres_50.rt", "perf/perf_all_objects.rt"}) {
        benchmark::RegisterBenchmark((std::string("OneShot_1440x900_seed/") + name).c_str(), converged_frame,
                                     std::string(name), 1440, 900, Sampler::seed, RenderMode::one_shot)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    }
    // Issue 3's progressive targets: 1280x720, 16 samples, the default sampler.
    for (const char* name :
         {"perf/perf_all_objects.rt", "perf/perf_spheres_50.rt", "valid/stress_200_objects.rt"}) {
        for (RenderMode mode : {RenderMode::one_shot, RenderMode::progressive}) {
            const char* label = mode == RenderMode::one_shot ? "OneShot_1280x720/" : "Progressive_1280x720/";
            benchmark::RegisterBenchmark((std::string(label) + name).c_str(), converged_frame,
                                         std::string(name), 1280, 720, rt::kDefaultSampler, mode)
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
        }
    }
    benchmark::RegisterBenchmark("CoarsePass_1280x720/perf/perf_all_objects.rt", coarse_pass,
                                 std::string("perf/perf_all_objects.rt"))
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
