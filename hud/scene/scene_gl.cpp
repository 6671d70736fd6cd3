#include "hud/scene/scene_gl.h"

#include <vector>

namespace hudsim::scene {

namespace {
GLuint compile(GLenum stage, const char* name, const char* source) {
  GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(static_cast<std::size_t>(n) + 1, '\0');
    glGetShaderInfoLog(s, n, nullptr, log.data());
    glDeleteShader(s);
    throw GlError(std::string("scene shader '") + name + "' (" + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                  ") does not compile: " + log.data());
  }
  return s;
}
}  // namespace

GLuint make_program(const char* name, const char* vertex_source, const char* fragment_source) {
  const GLuint vs = compile(GL_VERTEX_SHADER, name, vertex_source);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, name, fragment_source);
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint n = 0;
    glGetProgramiv(p, GL_INFO_LOG_LENGTH, &n);
    std::vector<char> log(static_cast<std::size_t>(n) + 1, '\0');
    glGetProgramInfoLog(p, n, nullptr, log.data());
    glDeleteProgram(p);
    throw GlError(std::string("scene program '") + name + "' does not link: " + log.data());
  }
  return p;
}

}  // namespace hudsim::scene
