#include "scenes.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "cli/data_dir.h"
#include "scene/writer.h"

namespace rtbench {
namespace {

// The folder whose scenes/textures the generated scenes' bump paths resolve against.
std::filesystem::path data_dir() {
    const std::filesystem::path installed = rt::cli::installed_data_dir();
    return installed.empty() ? std::filesystem::path(RT_SOURCE_DIR) : installed;
}

std::filesystem::path perf_dir() {
    return seed_scene_dir() / "perf";
}

const char* const kFieldSizes[] = {"100", "1k", "10k", "100k", "1M"};

std::size_t parse_count(const std::string& s) {
    if (s.empty()) throw std::invalid_argument("empty sphere count");
    std::size_t mul = 1;
    std::string digits = s;
    if (s.back() == 'k') mul = 1000, digits.pop_back();
    if (s.back() == 'M') mul = 1000000, digits.pop_back();
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        throw std::invalid_argument("bad sphere count '" + s + "'");
    return std::stoul(digits) * mul;
}

rt::Color8 random_color(std::mt19937_64& rng) {
    std::uniform_int_distribution<int> c(40, 255);
    return {c(rng), c(rng), c(rng)};
}

}  // namespace

std::filesystem::path seed_scene_dir() {
    if (const char* dir = std::getenv("RT_SCENES")) return dir;
    const std::filesystem::path installed = rt::cli::installed_data_dir();
    return installed.empty() ? std::filesystem::path(RT_SOURCE_DIR) / "tests" / "seed-scenes"
                             : installed / "bench";
}

std::vector<std::string> perf_scene_names() {
    return {"perf_spheres_20", "perf_spheres_50", "perf_all_objects", "perf_timing"};
}

std::vector<std::string> all_scene_names() {
    std::vector<std::string> names = perf_scene_names();
    names.push_back("stress_200_objects");
    names.push_back("mixed");
    for (const char* n : kFieldSizes) {
        for (const char* l : {"1L", "4L"}) names.push_back(std::string("spheres_") + n + "_" + l);
    }
    names.push_back("spheres_1M_1L_file");  // the 1M field as a 43 MB file: the parse is timed
    // The Embree comparison: fields under two lights of the perf scenes' radius.
    names.push_back("spheres_1k_2L@r0.6");
    names.push_back("spheres_10k_2L@r0.6");
    return names;
}

double embree_reference_ms(const std::string& name) {
    // The independent Embree 3 renderer with 16-wide shadow packets, seed LUT, radius 0.6
    // (docs/performance.md). Its sphere fields are its own, not these generated ones.
    if (name == "perf_spheres_20") return 27.0;
    if (name == "perf_spheres_50") return 28.0;
    if (name == "perf_all_objects") return 96.0;
    if (name == "spheres_1k_2L@r0.6") return 231.0;
    if (name == "spheres_10k_2L@r0.6") return 165.0;
    return 0.0;
}

std::vector<std::string> quick_scene_names() {
    std::vector<std::string> names = perf_scene_names();
    names.push_back("mixed");
    names.push_back("spheres_100_4L");  // four lights on the small field: the 1k field with four is slow
    names.push_back("spheres_1k_1L");
    return names;
}

rt::Scene make_sphere_field(std::size_t spheres, int lights, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // About one sphere per 9 square units: the field's side grows as sqrt(N).
    const double side = 3.0 * std::sqrt(double(std::max<std::size_t>(spheres, 1)));
    rt::Scene s;
    s.ambient = {0.15, {255, 255, 255}};
    const rt::Vec3 eye(0.0, 0.55 * side + 2.0, -0.85 * side - 2.0);
    s.camera = {eye, glm::normalize(rt::Vec3(0.0, 0.0, 0.05 * side) - eye), 70.0};
    const double height = 0.6 * side + 8.0;
    const int count = std::max(lights, 1);
    for (int i = 0; i < count; ++i) {
        // One light off to the side, or two or four over the quadrants sharing the brightness.
        const double a = 0.8 + 1.5707963267948966 * i;
        const rt::Vec3 pos = count == 1
                                 ? rt::Vec3(0.3 * side, height, -0.25 * side)
                                 : rt::Vec3(0.35 * side * std::cos(a), height, 0.35 * side * std::sin(a));
        s.lights.push_back({pos, count == 1 ? 0.9 : 0.35, {255, 255, 255}});
    }
    s.planes.push_back({rt::Vec3(0.0), rt::Vec3(0.0, 1.0, 0.0), {200, 200, 200}, {}});
    s.spheres.reserve(spheres);
    for (std::size_t i = 0; i < spheres; ++i) {
        const double r = 0.5 + 0.5 * unit(rng);
        const double x = (unit(rng) - 0.5) * side, z = (unit(rng) - 0.5) * side;
        const double y = r + 2.0 * unit(rng) * unit(rng);  // most rest on the plane, some float
        s.spheres.push_back({rt::Vec3(x, y, z), 2.0 * r, random_color(rng), {}});
    }
    return s;
}

rt::Scene make_mixed_scene() {
    rt::Scene s;
    s.ambient = {0.15, {255, 255, 255}};
    s.camera = {rt::Vec3(0.0, 7.0, -26.0), glm::normalize(rt::Vec3(0.0, -0.25, 1.0)), 64.0};
    s.lights.push_back({rt::Vec3(-12.0, 18.0, -12.0), 0.7, {255, 235, 215}});
    s.lights.push_back({rt::Vec3(14.0, 11.0, -8.0), 0.45, {170, 195, 255}});
    rt::ObjectOptions checker;
    checker.checker = rt::Color8{60, 64, 80};
    rt::ObjectOptions bump;
    bump.bump_path = "textures/bump_stone_noise.xpm";
    s.planes.push_back({rt::Vec3(0.0), rt::Vec3(0.0, 1.0, 0.0), {235, 235, 235}, checker});
    s.spheres.push_back({rt::Vec3(-6.0, 3.5, 6.0), 7.0, {215, 60, 50}, {}});
    s.spheres.push_back({rt::Vec3(4.0, 2.0, -1.0), 4.0, {235, 190, 90}, bump});
    s.spheres.push_back({rt::Vec3(-1.0, 0.9, -6.0), 1.8, {245, 245, 245}, checker});
    s.cylinders.push_back({rt::Vec3(1.5, 4.0, 11.0), rt::Vec3(0.0, 1.0, 0.0), 3.2, 8.0, {70, 140, 215}, {}});
    s.cylinders.push_back({rt::Vec3(-13.0, 1.0, -2.0),
                           glm::normalize(rt::Vec3(1.0, 0.0, 0.4)),
                           2.0,
                           5.0,
                           {200, 120, 210},
                           bump});
    s.cones.push_back({rt::Vec3(9.0, 3.0, 7.0), rt::Vec3(0.0, 1.0, 0.0), 5.0, 6.0, {90, 195, 115}, checker});
    s.cones.push_back(
        {rt::Vec3(-9.0, 2.0, -9.0), glm::normalize(rt::Vec3(0.3, 1.0, 0.0)), 3.0, 4.0, {230, 150, 60}, {}});
    return s;
}

std::vector<std::string> hard_scene_names() {
    return {"room_inside", "small_spheres", "light_near_occluder"};
}

rt::Scene make_hard_scene(const std::string& name) {
    rt::Scene s;
    s.ambient = {0.1, {255, 255, 255}};
    const rt::Color8 wall{220, 215, 205};
    if (name == "room_inside") {
        // A room 12 wide, 6 high and 16 deep, the camera by the front wall, a light under the ceiling.
        s.camera = {rt::Vec3(0.0, 3.0, -7.5), glm::normalize(rt::Vec3(0.0, -0.12, 1.0)), 80.0};
        s.lights.push_back({rt::Vec3(0.5, 5.0, 1.5), 0.85, {255, 245, 225}});
        s.planes.push_back({rt::Vec3(0.0), rt::Vec3(0, 1, 0), wall, {}});
        s.planes.push_back({rt::Vec3(0.0, 6.0, 0.0), rt::Vec3(0, -1, 0), wall, {}});
        s.planes.push_back({rt::Vec3(-6.0, 0.0, 0.0), rt::Vec3(1, 0, 0), {200, 170, 160}, {}});
        s.planes.push_back({rt::Vec3(6.0, 0.0, 0.0), rt::Vec3(-1, 0, 0), {160, 180, 200}, {}});
        s.planes.push_back({rt::Vec3(0.0, 0.0, 8.0), rt::Vec3(0, 0, -1), wall, {}});
        s.spheres.push_back({rt::Vec3(-2.5, 1.0, 2.0), 2.0, {200, 60, 50}, {}});
        s.spheres.push_back({rt::Vec3(2.8, 0.7, 4.5), 1.4, {60, 150, 210}, {}});
        s.spheres.push_back({rt::Vec3(1.0, 3.6, 2.5), 0.8, {240, 200, 80}, {}});
        s.cylinders.push_back({rt::Vec3(-4.0, 2.0, 6.0), rt::Vec3(0, 1, 0), 1.0, 4.0, {150, 200, 120}, {}});
        s.cylinders.push_back({rt::Vec3(3.0, 1.5, 0.5), rt::Vec3(0, 1, 0), 0.4, 3.0, {180, 130, 200}, {}});
        s.cones.push_back({rt::Vec3(0.0, 1.0, 5.5), rt::Vec3(0, 1, 0), 1.6, 2.0, {230, 140, 70}, {}});
    } else if (name == "small_spheres") {
        s.camera = {rt::Vec3(0.0, 6.0, -14.0), glm::normalize(rt::Vec3(0.0, -0.35, 1.0)), 60.0};
        s.lights.push_back({rt::Vec3(-3.0, 12.0, -2.0), 0.9, {255, 255, 255}});
        s.planes.push_back({rt::Vec3(0.0), rt::Vec3(0, 1, 0), wall, {}});
        std::mt19937_64 rng(0x5a11);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (int i = 0; i < 300; ++i) {
            const rt::Vec3 c((unit(rng) - 0.5) * 12.0, 0.3 + 3.0 * unit(rng), (unit(rng) - 0.5) * 10.0);
            s.spheres.push_back({c, 0.15 + 0.2 * unit(rng), random_color(rng), {}});
        }
    } else if (name == "light_near_occluder") {
        s.camera = {rt::Vec3(0.0, 8.0, -22.0), glm::normalize(rt::Vec3(0.0, -0.4, 1.0)), 60.0};
        s.lights.push_back({rt::Vec3(4.2, 7.6, -1.0), 0.9, {255, 255, 255}});
        s.planes.push_back({rt::Vec3(0.0), rt::Vec3(0, 1, 0), wall, {}});
        s.spheres.push_back({rt::Vec3(0.0, 4.0, 0.0), 8.0, {200, 80, 70}, {}});
        s.cylinders.push_back({rt::Vec3(-7.0, 1.5, 3.0), rt::Vec3(0, 1, 0), 1.2, 3.0, {90, 160, 210}, {}});
    } else {
        throw std::invalid_argument("unknown scene '" + name + "'");
    }
    return s;
}

std::vector<std::string> seed_scene_names() {
    std::vector<std::string> names;
    for (const std::filesystem::path& dir : {seed_scene_dir() / "valid", seed_scene_dir()}) {
        std::error_code ec;
        for (const auto& e : std::filesystem::directory_iterator(dir, ec))
            if (e.path().extension() == ".rt") names.push_back(e.path().stem().string());
    }
    for (const std::string& n : perf_scene_names()) names.push_back(n);
    std::sort(names.begin(), names.end());
    return names;
}

rt::Scene round_sphere_field(rt::Scene field) {
    auto thousandths = [](double v) { return std::round(v * 1000.0) / 1000.0; };
    for (rt::Sphere& s : field.spheres) {
        s.center = {thousandths(s.center.x), thousandths(s.center.y), thousandths(s.center.z)};
        s.diameter = thousandths(s.diameter);
    }
    return field;
}

namespace {

// What a scene name asks for (see make_scene).
struct SceneRequest {
    enum Kind { seed_file, mixed, hard, field } kind = field;
    std::filesystem::path file;        // seed_file
    std::filesystem::path bumps_from;  // what its bump paths are relative to, if not the file
    std::size_t spheres = 0;           // field
    int lights = 1;
    bool written = false;  // field through a file
    double radius = 0.0;   // 0: the scene's own
};

// "NAME@rR": the scene with light radius R (softer shadows, wider penumbrae); 0 without "@r".
double radius_suffix(const std::string& full_name) {
    const std::size_t at = full_name.find("@r");
    if (at == std::string::npos) return 0.0;
    const std::string text = full_name.substr(at + 2);
    char* end = nullptr;
    const double radius = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !(radius > 0.0 && radius <= 1e6))
        throw std::invalid_argument("bad radius in '" + full_name + "'");
    return radius;
}

// The scenes with names of their own: the perf scenes, the stress scene, mixed, the hard ones and
// any other seed scene.
bool named_scene(const std::string& name, SceneRequest& r) {
    for (const std::string& perf : perf_scene_names()) {
        if (name == perf) {
            r.kind = SceneRequest::seed_file;
            r.file = perf_dir() / (name + ".rt");
            return true;
        }
    }
    if (name == "stress_200_objects") {
        r.kind = SceneRequest::seed_file;
        r.file = perf_dir().parent_path() / "valid" / (name + ".rt");
        r.bumps_from = perf_dir().parent_path() / (name + ".rt");  // its maps are in seed-scenes/textures
        return true;
    }
    if (name == "mixed") {
        r.kind = SceneRequest::mixed;
        return true;
    }
    for (const std::string& hard : hard_scene_names()) {
        if (name == hard) {
            r.kind = SceneRequest::hard;
            return true;
        }
    }
    // Another seed scene: valid/NAME.rt or NAME.rt; its bump maps are in seed-scenes/textures.
    if (name.empty() || name.find('/') != std::string::npos || name.find('.') != std::string::npos)
        return false;
    for (const std::filesystem::path& file :
         {seed_scene_dir() / "valid" / (name + ".rt"), seed_scene_dir() / (name + ".rt")}) {
        if (!std::filesystem::exists(file)) continue;
        r.kind = SceneRequest::seed_file;
        r.file = file;
        r.bumps_from = seed_scene_dir() / (name + ".rt");
        return true;
    }
    return false;
}

// spheres_<N>_<L>L, and with _file written to a file and parsed from it.
bool sphere_field(const std::string& name, SceneRequest& r) {
    static const std::string kPrefix = "spheres_", kFile = "_file";
    std::string field = name;
    if (field.ends_with(kFile)) {
        r.written = true;
        field.resize(field.size() - kFile.size());
    }
    const std::size_t sep = field.rfind('_');
    if (field.rfind(kPrefix, 0) == 0 && sep > kPrefix.size() && field.size() == sep + 3 &&
        field.back() == 'L' && (field[sep + 1] == '1' || field[sep + 1] == '2' || field[sep + 1] == '4')) {
        r.kind = SceneRequest::field;
        r.spheres = parse_count(field.substr(kPrefix.size(), sep - kPrefix.size()));
        r.lights = field[sep + 1] - '0';
        return true;
    }
    return false;
}

SceneRequest request_of(const std::string& full_name) {
    SceneRequest r;
    r.radius = radius_suffix(full_name);
    const std::string name = full_name.substr(0, full_name.find("@r"));
    if (named_scene(name, r) || sphere_field(name, r)) return r;
    throw std::invalid_argument("unknown scene '" + full_name + "'");
}

// The field a request names, with a seed of its own per size and light count.
rt::Scene make_field(const SceneRequest& r) {
    return make_sphere_field(r.spheres, r.lights, 0x5eed0000u + r.spheres * 8 + std::size_t(r.lights));
}

// Parses a file `repeats` times; the scene and the median time.
rt::ParsedScene parse_timed(const std::string& file, int repeats, double& median_ms) {
    rt::ParsedScene parsed;
    std::vector<double> ms;
    for (int i = 0; i < std::max(repeats, 1); ++i) {
        const auto start = std::chrono::steady_clock::now();
        parsed = rt::parse_scene_file(file);
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(ms.begin(), ms.end());
    median_ms = ms[ms.size() / 2];
    return parsed;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

void write_field_file(const std::string& name, const std::filesystem::path& path) {
    const SceneRequest r = request_of(name);
    if (r.kind != SceneRequest::field) throw std::invalid_argument("'" + name + "' is not a sphere field");
    write_file(path, rt::write_scene(round_sphere_field(make_field(r))));
}

void check_scene_name(const std::string& name) {
    (void)request_of(name);
}

BenchScene make_scene(const std::string& name, int parse_repeats) {
    const SceneRequest r = request_of(name);
    BenchScene b;
    b.name = name;
    switch (r.kind) {
        case SceneRequest::seed_file:
            b.file = (r.bumps_from.empty() ? r.file : r.bumps_from).string();
            b.parsed = parse_timed(r.file.string(), parse_repeats, b.parse_ms);
            b.file_bytes = std::filesystem::file_size(r.file);
            break;
        case SceneRequest::mixed:
            b.parsed.scene = make_mixed_scene();
            b.file = (data_dir() / "scenes" / "mixed.rt").string();  // bump paths: scenes/textures
            break;
        case SceneRequest::hard:
            b.parsed.scene = make_hard_scene(name.substr(0, name.find("@r")));
            b.file = (data_dir() / "scenes" / "hard.rt").string();
            b.radius = name.rfind("room_inside", 0) == 0     ? 1.2
                       : name.rfind("small_spheres", 0) == 0 ? 1.5
                                                             : 1.0;
            break;
        case SceneRequest::field: {
            rt::Scene field = make_field(r);
            const std::string base = name.substr(0, name.find("@r"));
            b.file = (data_dir() / "scenes" / (base + ".rt")).string();
            if (r.written) {
                // A file of this process's own: written, parsed (timed) and removed again.
                const std::filesystem::path path =
                    std::filesystem::temp_directory_path() /
                    ("rt-bench-" + std::to_string(getpid()) + "-" + base + ".rt");
                const std::string text = rt::write_scene(round_sphere_field(std::move(field)));
                write_file(path, text);
                try {
                    b.parsed = parse_timed(path.string(), parse_repeats, b.parse_ms);
                } catch (...) {
                    std::filesystem::remove(path);
                    throw;
                }
                std::filesystem::remove(path);
                b.file_bytes = text.size();
            } else {
                b.parsed.scene = std::move(field);
            }
            // The light's disc keeps the angular size it has in perf_all_objects (0.6 at ~45 units).
            const double side = 3.0 * std::sqrt(double(std::max<std::size_t>(r.spheres, 1)));
            b.radius = 0.6 * (0.6 * side + 8.0) / 45.0;
            break;
        }
    }
    if (r.radius > 0.0) b.radius = r.radius;
    return b;
}

}  // namespace rtbench
