// Small OpenGL helpers of the scene library (through libepoxy): programs from sources, buffers.
// Internal: include only from hud/scene/*.cpp.
#pragma once

#include <epoxy/gl.h>

#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace hudsim::scene {

// A GL failure (a shader that does not compile, an incomplete framebuffer): a bug or a broken driver.
class GlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Compiles and links a program; throws GlError with the info log and the stage's name.
GLuint make_program(const char* name, const char* vertex_source, const char* fragment_source);

inline void set_uniform(GLuint program, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, m.data());
}
inline void set_uniform(GLuint program, const char* name, const Eigen::Vector3f& v) {
  glUniform3f(glGetUniformLocation(program, name), v.x(), v.y(), v.z());
}
inline void set_uniform(GLuint program, const char* name, float v) { glUniform1f(glGetUniformLocation(program, name), v); }
inline void set_uniform(GLuint program, const char* name, int v) { glUniform1i(glGetUniformLocation(program, name), v); }

}  // namespace hudsim::scene
