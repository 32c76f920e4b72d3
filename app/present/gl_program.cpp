#include "present/gl_program.h"

#include <stdexcept>

namespace rt {

namespace {

// The info log of a shader or program whose compile or link `status` is false ("" when true).
template <class GetStatus, class GetLog>
std::string failure_log(GLuint object, GLenum status, GetStatus get_status, GetLog get_log) {
    GLint ok = GL_FALSE;
    get_status(object, status, &ok);
    if (ok == GL_TRUE) return {};
    char log[2048] = {};
    get_log(object, sizeof log, nullptr, log);
    return log[0] ? log : "(no log)";
}

GLuint compile(const GlApi& gl, GLenum kind, const std::string& source, const std::string& name) {
    const char* text = source.c_str();
    const GLuint shader = gl.CreateShader(kind);
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    if (const std::string log = failure_log(shader, GL_COMPILE_STATUS, gl.GetShaderiv, gl.GetShaderInfoLog);
        !log.empty()) {
        gl.DeleteShader(shader);
        throw std::runtime_error("shader " + name + " does not compile:\n" + log);
    }
    return shader;
}

}  // namespace

GLuint link_program(const GlApi& gl, const std::string& vertex_source, const std::string& vertex_name,
                    const std::string& fragment_source, const std::string& fragment_name) {
    const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex_source, vertex_name);
    GLuint fs = 0;
    try {
        fs = compile(gl, GL_FRAGMENT_SHADER, fragment_source, fragment_name);
    } catch (...) {
        gl.DeleteShader(vs);
        throw;
    }
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, vs);
    gl.AttachShader(program, fs);
    gl.LinkProgram(program);
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    if (const std::string log = failure_log(program, GL_LINK_STATUS, gl.GetProgramiv, gl.GetProgramInfoLog);
        !log.empty()) {
        gl.DeleteProgram(program);
        throw std::runtime_error("shaders " + vertex_name + " and " + fragment_name + " do not link:\n" +
                                 log);
    }
    return program;
}

}  // namespace rt
