// Runtime dispatch of the hot kernels (docs/dispatch.md): the portable build holds a copy of the
// per-ray code for each x86-64 level it was built with, and the renderer calls the entry points
// of the highest level this CPU runs: one indirect call per tile, direct calls below it. With
// RT_NATIVE there is one level only, the machine's own.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "accel/bvh.h"
#include "render/tile_shading.h"

namespace rt {

// x86-64 levels as GCC's -march names them: base is x86-64 (SSE2), avx2 x86-64-v3 (AVX2, FMA,
// BMI1/2, F16C, LZCNT, MOVBE; its copy is built without FMA). An AVX-512 level (x86-64-v4) did
// not pay (docs/dispatch.md).
enum class IsaLevel { base, avx2 };

// "base" or "avx2": the names of RT_ISA and of rt-render's --stats.
std::string_view isa_name(IsaLevel level);
std::optional<IsaLevel> parse_isa(std::string_view name);

// The entry points of one level's copy of the hot code (render/kernel_table.cpp).
struct TileKernels {
    IsaLevel level = IsaLevel::base;
    decltype(&rt::shade_tile) shade_tile = nullptr;
    decltype(&rt::refine_tile) refine_tile = nullptr;
    decltype(&rt::build_bvh_here) build_bvh = nullptr;  // not per ray, but 4-wide box arithmetic
};

// The levels this build has a copy for and this CPU runs, lowest first ("base" always).
std::vector<IsaLevel> available_isa_levels();

// The kernels the renderer calls: those of the highest available level unless use_isa_level
// chose another.
const TileKernels& tile_kernels();

// Makes the renderer call `level`'s kernels from its next tile on (tests, RT_ISA); false, and
// nothing changes, when the level is not available. Images are the same at every level.
bool use_isa_level(IsaLevel level);

}  // namespace rt
