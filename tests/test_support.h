// Shared helpers of the test suite: paths of the seed scenes and one-call rendering.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "image/image.h"
#include "lighting/prepared_scene.h"
#include "lighting/shadow_calc.h"
#include "lighting/shadow_ray.h"
#include "render/render.h"
#include "scene/parser.h"

namespace rt::test {

// The whole contents of a file ("" when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Writes `text` over `path` as an editor does: a new file renamed over the old one (a watcher
// sees the whole new text or the old, never a part).
inline void write_by_rename(const std::string& path, const std::string& text) {
    std::ofstream(path + ".new") << text;
    std::filesystem::rename(path + ".new", path);
}

// A fixture with a fresh, empty folder `dir_` for each test, removed afterwards.
class TempDirTest : public ::testing::Test {
protected:
    void SetUp() override {
        std::string pattern = (std::filesystem::temp_directory_path() / "rt-test-XXXXXX").string();
        ASSERT_NE(mkdtemp(pattern.data()), nullptr);
        dir_ = pattern;
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    std::filesystem::path dir_;
};

// What a program run through the shell left: its exit code (-1 when a signal ended it), its
// stdout and its stderr.
struct ProcessRun {
    int exit_code = -1;
    std::string out, err;
};

// Runs the shell command line `command` in the folder `cwd`, its stdout and stderr going to
// out.txt and err.txt in `dir`.
inline ProcessRun run_in(const std::filesystem::path& cwd, const std::string& command,
                         const std::filesystem::path& dir) {
    const std::string cmd = "cd '" + cwd.string() + "' && " + command + " >'" + (dir / "out.txt").string() +
                            "' 2>'" + (dir / "err.txt").string() + "'";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir / "out.txt"), slurp(dir / "err.txt")};
}

inline std::filesystem::path source_dir() {
    return RT_SOURCE_DIR;
}
inline std::filesystem::path seed_dir() {
    return source_dir() / "tests" / "seed-scenes";
}

// Every valid seed scene: valid/, perf/ and the top-level legacy scenes, sorted.
inline std::vector<std::filesystem::path> valid_seed_scenes() {
    std::vector<std::filesystem::path> out;
    for (const auto& dir : {seed_dir() / "valid", seed_dir() / "perf", seed_dir()}) {
        for (const auto& e : std::filesystem::directory_iterator(dir)) {
            if (e.path().extension() == ".rt") out.push_back(e.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The name of a test instantiated for one seed scene: the file's stem, with '_' for what gtest
// does not allow in a name.
inline std::string scene_test_name(const ::testing::TestParamInfo<std::filesystem::path>& info) {
    std::string name = info.param.stem().string();
    for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return name;
}

// A scene file prepared for rendering, with its camera. Bump paths resolve against the seed-scene
// folder (the working directory the original's scenes expect).
struct LoadedScene {
    Camera camera;
    std::shared_ptr<const PreparedScene> lit;
};

inline LoadedScene load_scene(const std::filesystem::path& file) {
    const ParsedScene parsed = parse_scene_file(file.string());
    const std::filesystem::path cwd = std::filesystem::current_path();
    std::filesystem::current_path(seed_dir());
    LoadedScene loaded{parsed.scene.camera, nullptr};
    try {
        loaded.lit = std::make_shared<const PreparedScene>(prepare_scene(parsed, file.string()));
    } catch (...) {
        std::filesystem::current_path(cwd);
        throw;
    }
    std::filesystem::current_path(cwd);
    return loaded;
}

// Renders a scene file (see load_scene).
inline Image render_file(const std::filesystem::path& file, const RenderSettings& settings) {
    const LoadedScene scene = load_scene(file);
    return render_image(*scene.lit, scene.camera, settings);
}

// Blocked samples [0, n) of a light seen from `origin`, ray by ray against every shape
// (is_in_shadow): what the renderer's shadow queries must count.
inline int blocked_ray_by_ray(const Accel& accel, const Vec3& origin, const Vec3& light,
                              const ShadowConfig& config, int n, std::uint32_t pixel = 0) {
    int blocked = 0;
    for (int i = 0; i < n; ++i)
        blocked += is_in_shadow(accel, origin, shadow_sample_position(config, light, origin, i, pixel), 0.0);
    return blocked;
}

}  // namespace rt::test
