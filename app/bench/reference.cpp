#include "reference.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "lighting/shadow_query.h"

namespace rtbench {
namespace {

rt::RenderSettings check_settings(const rt::RenderSettings& settings) {
    rt::RenderSettings s = settings;
    s.samples = 1;
    s.sampler = rt::Sampler::hammersley;
    return s;
}

constexpr char kMagic[8] = {'R', 'T', 'R', 'E', 'F', '0', '1', '\n'};

template <class T>
void put(std::ofstream& out, const T& v) {
    out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
bool get(std::ifstream& in, T& v) {
    return bool(in.read(reinterpret_cast<char*>(&v), sizeof v));
}

}  // namespace

Reference render_converged_reference(const std::shared_ptr<const rt::PreparedScene>& scene,
                                     const rt::Camera& camera, const rt::RenderSettings& settings,
                                     int samples_per_light) {
    const auto start = std::chrono::steady_clock::now();
    const int lights = std::max<int>(1, int(scene->lights.size()));
    rt::RenderSettings rs = settings;
    rs.sampler = rt::Sampler::hammersley;
    rs.samples = samples_per_light * lights;  // shared by the lights: each gets samples_per_light
    const rt::FrameJob job = rt::make_frame_job(scene, camera, rs);
    const int n = job.lighting.shadow.samples_per_light();

    Reference ref;
    ref.width = rs.width;
    ref.height = rs.height;
    ref.rgb.assign(std::size_t(rs.width) * std::size_t(rs.height) * 3, 0.0f);
    ref.mask.assign(std::size_t(rs.width) * std::size_t(rs.height), 0);
    auto rows = [&](int first, int step) {
        std::vector<rt::LightTerm> terms(scene->lights.size());
        std::vector<double> shadows(scene->lights.size());
        rt::Occluders occluders;
        for (int y = first; y < rs.height; y += step) {
            for (int x = 0; x < rs.width; ++x) {
                rt::Hit hit;
                if (!rt::trace_pixel(job, x, y, hit)) continue;  // background: black
                const rt::Vec3 base =
                    rt::prepare_lighting(*scene, job.lighting, rt::surface_of(job, x, y, hit), terms.data());
                bool penumbra = false;
                for (std::size_t i = 0; i < terms.size(); ++i) {
                    shadows[i] = 0.0;
                    if (!terms[i].lit) continue;
                    const rt::ShadowQuery query(scene->accel, job.lighting.shadow, scene->lights[i].position,
                                                0, n);
                    const int blocked =
                        query.count_blocked(terms[i].origin, terms[i].gap, 0, nullptr, occluders);
                    shadows[i] = double(blocked) / double(n);
                    penumbra = penumbra || (blocked > 0 && blocked < n);
                }
                const rt::Vec3 c =
                    rt::combine_lighting(*scene, job.lighting, base, terms.data(), shadows.data());
                const std::size_t p = std::size_t(y) * std::size_t(rs.width) + std::size_t(x);
                for (int k = 0; k < 3; ++k) ref.rgb[p * 3 + std::size_t(k)] = float(c[k] * 255.0);
                ref.mask[p] = penumbra ? 1 : 0;
            }
        }
    };
    const int threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(rows, t, threads);
    rows(0, threads);
    for (auto& t : pool) t.join();
    ref.check = rt::render_image(*scene, camera, check_settings(settings));
    ref.build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return ref;
}

Reference cached_converged_reference(const std::string& dir, const std::string& scene_name,
                                     const std::shared_ptr<const rt::PreparedScene>& scene,
                                     const rt::Camera& camera, const rt::RenderSettings& settings,
                                     int samples_per_light) {
    char key[256];
    std::snprintf(key, sizeof key, "%s-%dx%d-r%.6g-b%.6g-k%.6g-s%d.bin", scene_name.c_str(), settings.width,
                  settings.height, settings.radius, settings.bias, settings.brightness, samples_per_light);
    const std::filesystem::path path = std::filesystem::path(dir) / "ref-cache" / key;
    const std::size_t pixels = std::size_t(settings.width) * std::size_t(settings.height);
    {
        std::ifstream in(path, std::ios::binary);
        char magic[8];
        Reference ref;
        if (in && in.read(magic, 8) && std::equal(magic, magic + 8, kMagic) && get(in, ref.width) &&
            get(in, ref.height) && ref.width == settings.width && ref.height == settings.height) {
            ref.rgb.resize(pixels * 3);
            ref.mask.resize(pixels);
            ref.check = rt::Image(ref.width, ref.height);
            in.read(reinterpret_cast<char*>(ref.rgb.data()), std::streamsize(ref.rgb.size() * sizeof(float)));
            in.read(reinterpret_cast<char*>(ref.mask.data()), std::streamsize(ref.mask.size()));
            in.read(reinterpret_cast<char*>(ref.check.rgb.data()), std::streamsize(ref.check.rgb.size()));
            // The renderer may have changed since: its 1-sample image must still be the same.
            if (in && ref.check == rt::render_image(*scene, camera, check_settings(settings))) return ref;
        }
    }
    Reference ref = render_converged_reference(scene, camera, settings, samples_per_light);
    std::filesystem::create_directories(path.parent_path());
    const std::filesystem::path tmp = path.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out.write(kMagic, 8);
        put(out, ref.width);
        put(out, ref.height);
        out.write(reinterpret_cast<const char*>(ref.rgb.data()),
                  std::streamsize(ref.rgb.size() * sizeof(float)));
        out.write(reinterpret_cast<const char*>(ref.mask.data()), std::streamsize(ref.mask.size()));
        out.write(reinterpret_cast<const char*>(ref.check.rgb.data()), std::streamsize(ref.check.rgb.size()));
        if (!out) return ref;  // an unwritable cache only costs time
    }
    std::filesystem::rename(tmp, path);
    return ref;
}

}  // namespace rtbench
