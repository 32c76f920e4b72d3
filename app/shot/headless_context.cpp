#include "headless_context.h"

#include <stdexcept>

#include "egl_context.h"
#include "osmesa_context.h"

namespace rt {

std::unique_ptr<HeadlessContext> open_headless_context(const std::string& provider, int width, int height) {
    std::string osmesa_error, egl_error;
    if (provider == "osmesa") {
        if (!load_osmesa(osmesa_error)) throw std::runtime_error("--gl osmesa: " + osmesa_error);
        return std::make_unique<OsmesaContext>(width, height);
    }
    if (provider == "egl") {
        if (!load_egl(egl_error)) throw std::runtime_error("--gl egl: " + egl_error);
        return std::make_unique<EglContext>(width, height);
    }
    if (load_osmesa(osmesa_error)) return std::make_unique<OsmesaContext>(width, height);
    if (load_egl(egl_error)) return std::make_unique<EglContext>(width, height);
    throw std::runtime_error("no headless GL: neither OSMesa (" + osmesa_error + ") nor EGL (" + egl_error +
                             ") can be loaded; install libosmesa6 or libegl1 with libegl-mesa0");
}

}  // namespace rt
