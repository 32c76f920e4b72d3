// The GL API the presenter and ImGui's OpenGL3 backend call: plain 3.3 core prototypes. No
// loader and no GL library here; the executable links the one library that resolves them
// (libOSMesa for rt-shot, libOpenGL for rt-preview), never both (STACK.md §2).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
