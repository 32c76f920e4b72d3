#include "osmesa_context.h"

#include "present/gl_api.h"

#include <GL/osmesa.h>

#include <stdexcept>

namespace rt {

OsmesaContext::OsmesaContext(int width, int height) : buffer_(std::size_t(width) * std::size_t(height) * 4) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) throw std::runtime_error("OSMesa: cannot create a GL 3.3 core context");
    context_ = ctx;
    if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
        OSMesaDestroyContext(ctx);
        throw std::runtime_error("OSMesa: cannot make the context current");
    }
    // With another GL library bound first every gl* call is a silent no-op (STACK.md §2).
    if (!glGetString(GL_VERSION)) {
        OSMesaDestroyContext(ctx);
        throw std::runtime_error("gl* calls are not bound to libOSMesa (is libGL linked into rt-shot?)");
    }
}

OsmesaContext::~OsmesaContext() {
    if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

}  // namespace rt
