// Debian's imgui_impl_opengl3.cpp built with IMGUI_IMPL_OPENGL_LOADER_CUSTOM: the prebuilt copy
// in libimgui.a dlopens libGL.so.1 (its gl3w loader), which cannot reach an OSMesa context.
// This object calls the prototypes of gl_api.h instead (STACK.md §1). The path comes from CMake.
#include "present/gl_api.h"

#include IMGUI_IMPL_OPENGL3_CPP
