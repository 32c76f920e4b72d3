#include "present/gl_api.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace rt {

GlApi load_gl_api(GlLoader loader) {
    GlApi gl;
    std::string missing;
#define RT_GL_LOAD(type, name)                            \
    gl.name = reinterpret_cast<type>(loader("gl" #name)); \
    if (!gl.name) missing += std::string(missing.empty() ? "" : ", ") + "gl" #name;
    RT_GL_FUNCTIONS(RT_GL_LOAD)
#undef RT_GL_LOAD
    if (!missing.empty()) throw std::runtime_error("the GL library has no " + missing);

    const char* version = reinterpret_cast<const char*>(gl.GetString(GL_VERSION));
    if (!version)
        throw std::runtime_error("gl* calls do not reach a current GL context (GL_VERSION is null)");
    int major = 0, minor = 0;
    if (std::sscanf(version, "%d.%d", &major, &minor) != 2 || major * 10 + minor < 33)
        throw std::runtime_error(std::string("expected a GL 3.3 context, found GL_VERSION '") + version +
                                 "'");
    return gl;
}

}  // namespace rt
