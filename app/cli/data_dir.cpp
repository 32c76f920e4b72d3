#include "cli/data_dir.h"

#include <system_error>

namespace rt::cli {

std::filesystem::path executable_dir() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::filesystem::path() : exe.parent_path();
}

std::filesystem::path installed_data_dir() {
    const std::filesystem::path bin = executable_dir();
    if (bin.empty()) return {};
    // RT_BIN_TO_DATA: the install's data folder relative to its bin folder ("../share/rtpreview").
    const std::filesystem::path data = (bin / RT_BIN_TO_DATA).lexically_normal();
    std::error_code ec;
    return std::filesystem::is_directory(data, ec) ? data : std::filesystem::path();
}

}  // namespace rt::cli
