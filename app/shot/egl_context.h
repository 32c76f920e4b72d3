// An offscreen GL 3.3 core context from EGL on Mesa's surfaceless platform
// (EGL_PLATFORM_SURFACELESS_MESA): a pbuffer of the image size, no display and no GPU device
// needed. libEGL.so.1 (glvnd) is loaded at run time and dispatches to Mesa's llvmpipe.
#pragma once

#include <string>

#include "headless_context.h"

namespace rt {

// Loads libEGL.so.1 once; false, with dlerror's text in `error`, when it cannot be loaded.
bool load_egl(std::string& error);

class EglContext final : public HeadlessContext {
public:
    // Creates the display, pbuffer and context and makes them current; load_egl() must have
    // succeeded. Throws std::runtime_error naming the EGL step that failed and its error code.
    EglContext(int width, int height);
    ~EglContext() override;
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;
    const char* provider() const override { return "egl"; }

private:
    void release();

    void* display_ = nullptr;  // EGLDisplay, EGLSurface, EGLContext: kept opaque here
    void* surface_ = nullptr;
    void* context_ = nullptr;
};

}  // namespace rt
