#include "egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "shared_library.h"

namespace rt {

namespace {

constexpr const char* kEglLibrary = "libEGL.so.1";

// The EGL functions we call, from the library loaded at run time (no -lEGL).
struct EglLibrary {
    PFNEGLGETPROCADDRESSPROC get_proc_address = nullptr;
    PFNEGLGETERRORPROC get_error = nullptr;
    PFNEGLQUERYSTRINGPROC query_string = nullptr;
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
    PFNEGLINITIALIZEPROC initialize = nullptr;
    PFNEGLBINDAPIPROC bind_api = nullptr;
    PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
    PFNEGLCREATEPBUFFERSURFACEPROC create_pbuffer_surface = nullptr;
    PFNEGLCREATECONTEXTPROC create_context = nullptr;
    PFNEGLMAKECURRENTPROC make_current = nullptr;
    PFNEGLDESTROYSURFACEPROC destroy_surface = nullptr;
    PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
    PFNEGLRELEASETHREADPROC release_thread = nullptr;
};

EglLibrary g_egl;  // filled once by load_egl; the library stays loaded

// glvnd's eglGetProcAddress returns core GL functions too (EGL_KHR_get_all_proc_addresses):
// dispatch stubs that reach the context current on this thread.
void* egl_proc_address(const char* name) {
    return reinterpret_cast<void*>(g_egl.get_proc_address(name));
}

bool has_extension(const char* extensions, const char* name) {
    const std::size_t n = std::strlen(name);
    for (const char* p = extensions; p && (p = std::strstr(p, name)); p += n) {
        if ((p == extensions || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    }
    return false;
}

[[noreturn]] void fail(const char* step) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04X", unsigned(g_egl.get_error()));
    throw std::runtime_error(std::string("EGL: ") + step + " failed (error " + code + ")");
}

}  // namespace

bool load_egl(std::string& error) {
    if (g_egl.get_proc_address) return true;
    return load_shared_library(kEglLibrary, g_egl, error, [](EglLibrary& l, const auto& symbol) {
        symbol(l.get_proc_address, "eglGetProcAddress");
        symbol(l.get_error, "eglGetError");
        symbol(l.query_string, "eglQueryString");
        symbol(l.initialize, "eglInitialize");
        symbol(l.bind_api, "eglBindAPI");
        symbol(l.choose_config, "eglChooseConfig");
        symbol(l.create_pbuffer_surface, "eglCreatePbufferSurface");
        symbol(l.create_context, "eglCreateContext");
        symbol(l.make_current, "eglMakeCurrent");
        symbol(l.destroy_surface, "eglDestroySurface");
        symbol(l.destroy_context, "eglDestroyContext");
        symbol(l.release_thread, "eglReleaseThread");
        // An extension function: only eglGetProcAddress has it.
        l.get_platform_display =
            reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(l.get_proc_address("eglGetPlatformDisplayEXT"));
    });
}

EglContext::EglContext(int width, int height) {
    try {
        const char* client = g_egl.query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!g_egl.get_platform_display || !has_extension(client, "EGL_MESA_platform_surfaceless"))
            throw std::runtime_error("EGL: no surfaceless platform (EGL_MESA_platform_surfaceless)");
        display_ = g_egl.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        EGLint major = 0, minor = 0;
        if (!display_ || !g_egl.initialize(display_, &major, &minor)) fail("eglInitialize (surfaceless)");
        if (!g_egl.bind_api(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");

        const EGLint config_attributes[] = {EGL_SURFACE_TYPE,
                                            EGL_PBUFFER_BIT,
                                            EGL_RENDERABLE_TYPE,
                                            EGL_OPENGL_BIT,
                                            EGL_RED_SIZE,
                                            8,
                                            EGL_GREEN_SIZE,
                                            8,
                                            EGL_BLUE_SIZE,
                                            8,
                                            EGL_ALPHA_SIZE,
                                            8,
                                            EGL_NONE};
        EGLConfig config = nullptr;
        EGLint configs = 0;
        if (!g_egl.choose_config(display_, config_attributes, &config, 1, &configs) || configs < 1)
            fail("eglChooseConfig (RGBA8 pbuffer, desktop GL)");

        const EGLint surface_attributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
        surface_ = g_egl.create_pbuffer_surface(display_, config, surface_attributes);
        if (surface_ == EGL_NO_SURFACE) fail("eglCreatePbufferSurface");

        const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                             3,
                                             EGL_CONTEXT_MINOR_VERSION,
                                             3,
                                             EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                             EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                             EGL_NONE};
        context_ = g_egl.create_context(display_, config, EGL_NO_CONTEXT, context_attributes);
        if (context_ == EGL_NO_CONTEXT) fail("eglCreateContext (GL 3.3 core)");
        if (!g_egl.make_current(display_, surface_, surface_, context_)) fail("eglMakeCurrent");
        gl_ = load_gl_api(egl_proc_address);
    } catch (...) {
        release();
        throw;
    }
}

EglContext::~EglContext() {
    release();
}

void EglContext::release() {
    if (!display_) return;
    g_egl.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_ != EGL_NO_CONTEXT) g_egl.destroy_context(display_, context_);
    if (surface_ != EGL_NO_SURFACE) g_egl.destroy_surface(display_, surface_);
    // The display stays initialised (the next context reuses it): terminating it makes Mesa
    // unload its driver, whose allocations LeakSanitizer could then no longer name for
    // tests/lsan.supp. The process ends soon after anyway.
    g_egl.release_thread();
    display_ = surface_ = context_ = nullptr;
}

}  // namespace rt
