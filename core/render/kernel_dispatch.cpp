#include "render/kernel_dispatch.h"

// One table per level (render/kernel_table.cpp); CMake defines RT_KERNELS_AVX2 when the build
// has that level's copy.
extern "C" const rt::TileKernels rt_tile_kernels_base;
#ifdef RT_KERNELS_AVX2
extern "C" const rt::TileKernels rt_tile_kernels_avx2;
#endif

namespace rt {

const TileKernels& tile_kernels() {
#ifdef RT_KERNELS_AVX2
    if (isa_level() == IsaLevel::avx2) return rt_tile_kernels_avx2;
#endif
    return rt_tile_kernels_base;
}

}  // namespace rt
