// The entry points of one level's copy of the hot code (render/kernel_dispatch.h). This file is
// compiled with rtcore (the base level) and again with each level's copy of the hot sources
// (CMakeLists.txt, RT_ISA_COPIES), where RT_ISA_LEVEL names the level and the copy's own
// shade_tile and refine_tile are the ones taken here.
#include "render/kernel_dispatch.h"

#ifndef RT_ISA_LEVEL
#define RT_ISA_LEVEL base
#endif
#define RT_KERNELS_NAME(level) RT_KERNELS_NAME_(level)
#define RT_KERNELS_NAME_(level) rt_tile_kernels_##level

// A C name, so that the build keeps exactly this symbol global in a copy's object.
extern "C" const rt::TileKernels RT_KERNELS_NAME(RT_ISA_LEVEL) = {rt::IsaLevel::RT_ISA_LEVEL, &rt::shade_tile,
                                                                  &rt::refine_tile};
