// A current offscreen GL 3.3 core context of the window's size, and the GL entry points that
// reach it. Two providers, both loaded at run time so that rt-shot links no GL library: OSMesa
// (gone from Mesa 25.1 on) and EGL on Mesa's surfaceless platform (no display, no /dev/dri).
#pragma once

#include <memory>
#include <string>

#include "present/gl_api.h"

namespace rt {

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    const GlApi& gl() const { return gl_; }
    virtual const char* provider() const = 0;  // "osmesa" or "egl", as --gl takes it

protected:
    GlApi gl_;
};

// The provider named (`osmesa` or `egl`), or with "" OSMesa when its library loads and EGL
// otherwise. Throws std::runtime_error saying which library could not be loaded (both, when
// neither can) or which step of making the context failed.
std::unique_ptr<HeadlessContext> open_headless_context(const std::string& provider, int width, int height);

}  // namespace rt
