#include "osmesa_context.h"

#include <stdexcept>

#include "shared_library.h"

namespace rt {

namespace {

// The part of OSMesa's C interface we use, with the values of Mesa's GL/osmesa.h (its ABI). Declared
// here rather than included, so that the build does not need the header either: distributions
// drop it together with the library.
using OSMesaContextHandle = struct osmesa_context*;
constexpr int kOsmesaFormat = 0x22, kOsmesaDepthBits = 0x30, kOsmesaStencilBits = 0x31;
constexpr int kOsmesaProfile = 0x33, kOsmesaCoreProfile = 0x34;
constexpr int kOsmesaContextMajorVersion = 0x36, kOsmesaContextMinorVersion = 0x37;
constexpr const char* kOsmesaLibrary = "libOSMesa.so.8";

struct OsmesaLibrary {
    OSMesaContextHandle (*create_context_attribs)(const int* attributes, OSMesaContextHandle share) = nullptr;
    GLboolean (*make_current)(OSMesaContextHandle, void* buffer, GLenum type, GLsizei width,
                              GLsizei height) = nullptr;
    void (*destroy_context)(OSMesaContextHandle) = nullptr;
    void (*(*get_proc_address)(const char* name))() = nullptr;
};

OsmesaLibrary g_osmesa;  // filled once by load_osmesa; the library stays loaded

void* osmesa_proc_address(const char* name) {
    return reinterpret_cast<void*>(g_osmesa.get_proc_address(name));
}

}  // namespace

bool load_osmesa(std::string& error) {
    if (g_osmesa.get_proc_address) return true;
    return load_shared_library(kOsmesaLibrary, g_osmesa, error, [](OsmesaLibrary& l, const auto& symbol) {
        symbol(l.create_context_attribs, "OSMesaCreateContextAttribs");
        symbol(l.make_current, "OSMesaMakeCurrent");
        symbol(l.destroy_context, "OSMesaDestroyContext");
        symbol(l.get_proc_address, "OSMesaGetProcAddress");
    });
}

OsmesaContext::OsmesaContext(int width, int height) : buffer_(std::size_t(width) * std::size_t(height) * 4) {
    const int attributes[] = {kOsmesaFormat,
                              GL_RGBA,
                              kOsmesaDepthBits,
                              24,
                              kOsmesaStencilBits,
                              8,
                              kOsmesaProfile,
                              kOsmesaCoreProfile,
                              kOsmesaContextMajorVersion,
                              3,
                              kOsmesaContextMinorVersion,
                              3,
                              0};
    OSMesaContextHandle context = g_osmesa.create_context_attribs(attributes, nullptr);
    if (!context) throw std::runtime_error("OSMesa: cannot create a GL 3.3 core context");
    context_ = context;
    try {
        if (!g_osmesa.make_current(context, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
            throw std::runtime_error("OSMesa: cannot make a " + std::to_string(width) + "x" +
                                     std::to_string(height) + " context current");
        gl_ = load_gl_api(osmesa_proc_address);
    } catch (...) {
        g_osmesa.destroy_context(context);
        throw;
    }
}

OsmesaContext::~OsmesaContext() {
    g_osmesa.destroy_context(static_cast<OSMesaContextHandle>(context_));
}

}  // namespace rt
