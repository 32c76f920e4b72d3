// rt-bench --micro: Google Benchmark cases. Frame times come from the renderer's own clocks
// (restart() to a complete pass), reported as manual time; run with --benchmark_repetitions=5
// for medians, one-shot and progressive side by side in one run. Micro-benchmarks: fast_pow32
// against std::pow, ray-primitive tests, and BVH any-hit against a linear scan by object count
// (what kBvhThreshold is chosen from).
#include "micro.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>

#include "accel/culling.h"
#include "accel/traversal.h"
#include "lighting/lighting_utils.h"
#include "lighting/prepared_scene.h"
#include "render/progressive.h"
#include "scene/parser.h"
#include "scenes.h"

namespace {

struct LoadedScene {
    std::shared_ptr<const rt::PreparedScene> scene;
    rt::Camera camera;
};

const LoadedScene& load(const std::string& name) {
    static std::map<std::string, LoadedScene> cache;
    auto it = cache.find(name);
    if (it != cache.end()) return it->second;
    if (!name.ends_with(".rt")) {  // one of rt-bench's generated scenes
        const rtbench::BenchScene made = rtbench::make_scene(name);
        LoadedScene loaded{
            std::make_shared<const rt::PreparedScene>(rt::prepare_scene(made.parsed, made.file)),
            made.parsed.scene.camera};
        return cache.emplace(name, std::move(loaded)).first->second;
    }
    const auto file = rtbench::seed_scene_dir() / name;
    const rt::ParsedScene parsed = rt::parse_scene_file(file.string());
    const auto cwd = std::filesystem::current_path();
    std::filesystem::current_path(rtbench::seed_scene_dir());  // the original's bump paths are relative to it
    LoadedScene loaded{std::make_shared<const rt::PreparedScene>(rt::prepare_scene(parsed, file.string())),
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
    // The comparison with the original C program: 1440x900, 16 samples, its sampler.
    for (const char* name :
         {"perf/perf_spheres_20.rt", "perf/perf_spheres_50.rt", "perf/perf_all_objects.rt"}) {
        for (Sampler sampler : {Sampler::seed, rt::kDefaultSampler}) {
            const std::string label =
                std::string("OneShot_1440x900_") + std::string(rt::sampler_name(sampler)) + "/";
            benchmark::RegisterBenchmark((label + name).c_str(), converged_frame, std::string(name), 1440,
                                         900, sampler, RenderMode::one_shot)
                ->UseManualTime()
                ->Unit(benchmark::kMillisecond);
        }
    }
    // The progressive targets: 1280x720, 16 samples, the default sampler.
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
    // The coarse pass should cost its rays, not grow with the scene.
    for (const char* name :
         {"perf/perf_all_objects.rt", "spheres_10k_1L", "spheres_100k_1L", "spheres_1M_1L"}) {
        benchmark::RegisterBenchmark((std::string("CoarsePass_1280x720/") + name).c_str(), coarse_pass,
                                     std::string(name))
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    }
}

// Inputs in [0, 1], as fast_pow32 sees them (max(0, r.v) of unit vectors).
std::vector<double> pow_inputs() {
    std::vector<double> v(4096);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (double& x : v) x = u(rng);
    return v;
}

void BM_FastPow32(benchmark::State& state) {
    const std::vector<double> in = pow_inputs();
    double worst = 0.0;
    for (double x : in) {
        const double exact = std::pow(x, 32.0);
        if (exact > 1e-300) worst = std::max(worst, std::abs(rt::fast_pow32(x) - exact) / exact);
    }
    for (auto _ : state) {
        double sum = 0.0;
        for (double x : in) sum += rt::fast_pow32(x);
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(in.size()));
    state.counters["max_rel_err"] = worst;
}
BENCHMARK(BM_FastPow32);

void BM_StdPow32(benchmark::State& state) {
    const std::vector<double> in = pow_inputs();
    for (auto _ : state) {
        double sum = 0.0;
        for (double x : in) sum += std::pow(x, 32.0);
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(in.size()));
}
BENCHMARK(BM_StdPow32);

// Rays from around the origin toward a unit-sized shape at (0, 0, 5): about half hit.
std::vector<rt::Ray> shape_rays() {
    std::vector<rt::Ray> rays(1024);
    std::mt19937_64 rng(2);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (rt::Ray& r : rays) {
        r.origin = rt::Vec3(u(rng), u(rng), 0.0);
        r.direction = glm::normalize(rt::Vec3(u(rng) * 0.3, u(rng) * 0.3, 1.0));
    }
    return rays;
}

template <class Shape, class Test>
void run_shape(benchmark::State& state, const Shape& shape, Test test) {
    const std::vector<rt::Ray> rays = shape_rays();
    std::int64_t hits = 0;
    for (auto _ : state) {
        for (const rt::Ray& r : rays) hits += test(shape, r);
    }
    benchmark::DoNotOptimize(hits);
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(rays.size()));
}

// A ray's test against a sphere or plane, and against a shape whose test also says the part hit.
constexpr auto kHit = [](const auto& s, const rt::Ray& r) {
    double t;
    return rt::intersect(s, r, 0.0, rt::kInfinity, t);
};
constexpr auto kHitWithPart = [](const auto& s, const rt::Ray& r) {
    double t;
    rt::ShapePart part;
    return rt::intersect(s, r, 0.0, rt::kInfinity, t, part);
};

void BM_RaySphere(benchmark::State& state) {
    run_shape(state, rt::make_shape(rt::Sphere{rt::Vec3(0, 0, 5), 2.0, {}, {}}), kHit);
}
BENCHMARK(BM_RaySphere);

void BM_RayPlane(benchmark::State& state) {
    run_shape(state, rt::make_shape(rt::Plane{rt::Vec3(0, 0, 5), glm::normalize(rt::Vec3(0, 1, -1)), {}, {}}),
              kHit);
}
BENCHMARK(BM_RayPlane);

// A cylinder or cone (Shape) of diameter 1.5 and height 2 on a tilted axis, 5 ahead of the rays.
template <class Shape>
void run_tilted(benchmark::State& state) {
    run_shape(state,
              rt::make_shape(Shape{rt::Vec3(0, 0, 5), glm::normalize(rt::Vec3(1, 1, 0)), 1.5, 2.0, {}, {}}),
              kHitWithPart);
}

void BM_RayCylinder(benchmark::State& state) {
    run_tilted<rt::Cylinder>(state);
}
BENCHMARK(BM_RayCylinder);

void BM_RayCone(benchmark::State& state) {
    run_tilted<rt::Cone>(state);
}
BENCHMARK(BM_RayCone);

// Any-hit through the BVH (arg 1) or a linear scan (arg 0) over N spheres of a field, for shadow
// rays from the plane toward the light: the crossover picks kBvhThreshold.
void BM_AnyHit(benchmark::State& state) {
    const std::size_t n = std::size_t(state.range(0));
    const rt::Scene scene = rtbench::make_sphere_field(n, 1, 7);
    rt::Accel accel = rt::build_accel(scene);
    accel.use_bvh = state.range(1) != 0;
    std::vector<rt::Ray> rays(1024);
    std::vector<double> lengths(rays.size());
    std::mt19937_64 rng(3);
    const double side = 3.0 * std::sqrt(double(n));
    std::uniform_real_distribution<double> u(-0.5 * side, 0.5 * side);
    for (std::size_t i = 0; i < rays.size(); ++i) {
        rays[i].origin = rt::Vec3(u(rng), 1e-3, u(rng));
        const rt::Vec3 to = scene.lights[0].position - rays[i].origin;
        lengths[i] = glm::length(to);
        rays[i].direction = to / lengths[i];
    }
    std::int64_t blocked = 0;
    for (auto _ : state) {
        for (std::size_t i = 0; i < rays.size(); ++i) blocked += rt::any_hit(accel, rays[i], 0.0, lengths[i]);
    }
    benchmark::DoNotOptimize(blocked);
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(rays.size()));
    state.SetLabel(accel.use_bvh ? "bvh" : "linear");
}
BENCHMARK(BM_AnyHit)->ArgsProduct({{1, 2, 3, 4, 5, 6, 8, 12, 16, 24, 32, 64, 256}, {0, 1}});

}  // namespace

int rtbench::run_micro(int argc, char** argv) {
    register_all();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
