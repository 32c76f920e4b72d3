#include "base/isa_level.h"

#include <atomic>

// CMake defines RT_KERNELS_AVX2 when the build has that level's copy of the hot code.

namespace rt {
namespace {

constexpr IsaLevel kLevels[] = {IsaLevel::base, IsaLevel::avx2};

// Whether the build has the level's copy and this CPU runs it (the check includes the OS
// saving the AVX registers).
bool available(IsaLevel level) {
    switch (level) {
        case IsaLevel::base:
            return true;
        case IsaLevel::avx2:
#ifdef RT_KERNELS_AVX2
            return __builtin_cpu_supports("x86-64-v3");
#else
            return false;
#endif
    }
    return false;
}

std::atomic<int> chosen{-1};  // a level chosen by use_isa_level, or -1

}  // namespace

std::string_view isa_name(IsaLevel level) {
    return level == IsaLevel::avx2 ? "avx2" : "base";
}

std::optional<IsaLevel> parse_isa(std::string_view name) {
    for (IsaLevel level : kLevels) {
        if (name == isa_name(level)) return level;
    }
    return std::nullopt;
}

std::vector<IsaLevel> available_isa_levels() {
    std::vector<IsaLevel> levels;
    for (IsaLevel level : kLevels) {
        if (available(level)) levels.push_back(level);
    }
    return levels;
}

IsaLevel isa_level() {
    static const IsaLevel best = available_isa_levels().back();
    const int c = chosen.load(std::memory_order_acquire);
    return c < 0 ? best : IsaLevel(c);
}

bool use_isa_level(IsaLevel level) {
    if (!available(level)) return false;
    chosen.store(int(level), std::memory_order_release);
    return true;
}

}  // namespace rt
