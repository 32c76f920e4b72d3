#include "present/shader_dir.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace rt {

namespace {

namespace fs = std::filesystem;

constexpr const char* kShaderFiles[] = {"present.vert", "present.frag", "selection.frag"};

bool has_shaders(const fs::path& dir) {
    std::error_code ec;
    for (const char* file : kShaderFiles) {
        if (!fs::is_regular_file(dir / file, ec)) return false;
    }
    return true;
}

fs::path exe_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::string find_shader_dir(const std::string& override_dir) {
    std::vector<fs::path> tried;
    if (!override_dir.empty()) {
        // An explicit folder is the only candidate: silently falling back would hide a typo.
        tried.push_back(override_dir);
    } else {
        if (const fs::path dir = exe_dir(); !dir.empty()) tried.push_back(dir / "shaders");
        tried.push_back(SHADER_DIR);
    }
    for (const fs::path& dir : tried) {
        if (has_shaders(dir)) return dir.string();
    }
    std::string message = "shaders not found (present.vert, present.frag, selection.frag); tried:";
    for (const fs::path& dir : tried) message += "\n  " + dir.string();
    throw std::runtime_error(message);
}

}  // namespace rt
