// Runtime dispatch of the hot kernels (docs/dispatch.md): the portable build holds a copy of the
// per-ray code for each x86-64 level it was built with, and the renderer calls the entry points
// of the highest level this CPU runs: one indirect call per tile, direct calls below it. With
// RT_NATIVE there is one level only, the machine's own.
#pragma once

#include "base/isa_level.h"
#include "render/tile_shading.h"

namespace rt {

// The entry points of one level's copy of the hot code (render/kernel_table.cpp).
struct TileKernels {
    IsaLevel level = IsaLevel::base;
    decltype(&rt::shade_tile) shade_tile = nullptr;
    decltype(&rt::refine_tile) refine_tile = nullptr;
};

// The kernels the renderer calls: those of the chosen level (base/isa_level.h: the highest
// available unless use_isa_level chose another).
const TileKernels& tile_kernels();

}  // namespace rt
