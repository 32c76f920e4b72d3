// The BVH builder of one level's copy of the hot code (accel/bvh_dispatch.cpp calls it). This
// file is compiled with rtcore (the base level) and again with each level's copy of the hot
// sources (CMakeLists.txt, RT_ISA_COPIES), where RT_ISA_LEVEL names the level and the copy's own
// build_bvh_here is the one taken here.
#include "accel/bvh.h"

#ifndef RT_ISA_LEVEL
#define RT_ISA_LEVEL base
#endif
#define RT_BUILDER_NAME(level) RT_BUILDER_NAME_(level)
#define RT_BUILDER_NAME_(level) rt_bvh_builder_##level

// A C name, so that the build keeps exactly this symbol global in a copy's object.
extern "C" const rt::BvhBuilder RT_BUILDER_NAME(RT_ISA_LEVEL) = {&rt::build_bvh_here};
