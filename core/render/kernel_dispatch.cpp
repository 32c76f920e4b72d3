#include "render/kernel_dispatch.h"

#include <atomic>

// One table per level (render/kernel_table.cpp); CMake defines RT_KERNELS_AVX2 when the build
// has that level's copy.
extern "C" const rt::TileKernels rt_tile_kernels_base;
#ifdef RT_KERNELS_AVX2
extern "C" const rt::TileKernels rt_tile_kernels_avx2;
#endif

namespace rt {
namespace {

constexpr IsaLevel kLevels[] = {IsaLevel::base, IsaLevel::avx2};

// The level's kernels when the build has them and this CPU runs them (the check includes the
// OS saving the AVX registers), else null.
const TileKernels* kernels_of(IsaLevel level) {
    switch (level) {
        case IsaLevel::base:
            return &rt_tile_kernels_base;
        case IsaLevel::avx2:
#ifdef RT_KERNELS_AVX2
            if (__builtin_cpu_supports("x86-64-v3")) return &rt_tile_kernels_avx2;
#endif
            return nullptr;
    }
    return nullptr;
}

const TileKernels* best_kernels() {
    static const TileKernels* const best = kernels_of(available_isa_levels().back());
    return best;
}

std::atomic<const TileKernels*> chosen{nullptr};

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
        if (kernels_of(level)) levels.push_back(level);
    }
    return levels;
}

const TileKernels& tile_kernels() {
    const TileKernels* k = chosen.load(std::memory_order_acquire);
    return k ? *k : *best_kernels();
}

bool use_isa_level(IsaLevel level) {
    const TileKernels* k = kernels_of(level);
    if (k) chosen.store(k, std::memory_order_release);
    return k != nullptr;
}

}  // namespace rt
