#include "present/gl_program.h"

#include <stdexcept>

namespace rt {

namespace {

GLuint compile(const GlApi& gl, GLenum kind, const std::string& source, const std::string& name) {
    const char* text = source.c_str();
    const GLuint shader = gl.CreateShader(kind);
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[2048] = {};
        gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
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
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        char log[2048] = {};
        gl.GetProgramInfoLog(program, sizeof log, nullptr, log);
        gl.DeleteProgram(program);
        throw std::runtime_error("shaders " + vertex_name + " and " + fragment_name + " do not link:\n" +
                                 log);
    }
    return program;
}

}  // namespace rt
