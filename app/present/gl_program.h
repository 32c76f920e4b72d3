// Compiling and linking a GLSL program, with the info log in the error.
#pragma once

#include <string>

#include "present/gl_api.h"

namespace rt {

// A linked program of one vertex and one fragment shader. Throws std::runtime_error naming
// `vertex_name` or `fragment_name` (file names, for the message) with GL's info log.
GLuint link_program(const GlApi& gl, const std::string& vertex_source, const std::string& vertex_name,
                    const std::string& fragment_source, const std::string& fragment_name);

}  // namespace rt
