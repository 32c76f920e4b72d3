// The x86-64 code levels the hot code is compiled for (docs/dispatch.md) and the process's
// choice among them, which every layer's table of entry points follows: the BVH builders
// (accel/bvh_dispatch.cpp) and the tile kernels (render/kernel_dispatch.h). A fact about the CPU,
// it lives in the bottom layer with the threading and memory utilities.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace rt {

// x86-64 levels as GCC's -march names them: base is x86-64 (SSE2), avx2 x86-64-v3 (AVX2, FMA,
// BMI1/2, F16C, LZCNT, MOVBE; its copy is built without FMA). An AVX-512 level (x86-64-v4) did
// not pay (docs/dispatch.md).
enum class IsaLevel { base, avx2 };

// "base" or "avx2": the names of RT_ISA and of rt-render's --stats.
std::string_view isa_name(IsaLevel level);
std::optional<IsaLevel> parse_isa(std::string_view name);

// The levels this build has a copy for and this CPU runs, lowest first ("base" always).
std::vector<IsaLevel> available_isa_levels();

// The level whose copies run: the highest available unless use_isa_level chose another.
IsaLevel isa_level();

// Makes every table follow `level` from its next call on (tests, RT_ISA); false, and nothing
// changes, when the level is not available. Images and trees are the same at every level.
bool use_isa_level(IsaLevel level);

}  // namespace rt
