#include "hud/scene/scene_present.h"

#include <algorithm>

#include "hud/scene/scene_gl.h"

namespace hudsim::scene {

namespace {
// One triangle over the whole viewport; the image's row 0 is its top.
const char* kVertex = R"(#version 330 core
out vec2 uv;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  uv = vec2((p.x + 1.0) * 0.5, 1.0 - (p.y + 1.0) * 0.5);
  gl_Position = vec4(p, 0.0, 1.0);
})";
const char* kFragment = R"(#version 330 core
in vec2 uv;
uniform sampler2D image;
out vec4 colour;
void main() { colour = vec4(texture(image, uv).rgb, 1.0); })";
}  // namespace

ScreenPresenter::ScreenPresenter() {
  program_ = make_program("screen", kVertex, kFragment);
  glGenVertexArrays(1, &vao_);
  glGenTextures(1, &texture_);
}

ScreenPresenter::~ScreenPresenter() {
  if (texture_) glDeleteTextures(1, &texture_);
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (program_) glDeleteProgram(program_);
}

void ScreenPresenter::present(const cv::Mat& bgr, cv::Size drawable) {
  if (bgr.empty() || bgr.type() != CV_8UC3 || drawable.width <= 0 || drawable.height <= 0) return;
  // The state this draw changes, restored at the end.
  GLint program = 0, vao = 0, texture = 0, fbo = 0, active = 0, unpack = 4, viewport[4] = {};
  glGetIntegerv(GL_CURRENT_PROGRAM, &program);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  glActiveTexture(GL_TEXTURE0);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &fbo);
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack);
  glGetIntegerv(GL_VIEWPORT, viewport);
  const GLboolean depth = glIsEnabled(GL_DEPTH_TEST), blend = glIsEnabled(GL_BLEND), cull = glIsEnabled(GL_CULL_FACE);

  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const cv::Mat image = bgr.isContinuous() ? bgr : bgr.clone();
  if (texture_size_ != image.size()) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.cols, image.rows, 0, GL_BGR, GL_UNSIGNED_BYTE, image.data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    texture_size_ = image.size();
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, image.cols, image.rows, GL_BGR, GL_UNSIGNED_BYTE, image.data);
  }
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glDisable(GL_DEPTH_TEST), glDisable(GL_BLEND), glDisable(GL_CULL_FACE);
  glViewport(0, 0, drawable.width, drawable.height);
  glClearColor(0.f, 0.f, 0.f, 1.f);
  glClear(GL_COLOR_BUFFER_BIT);
  // Letterbox: the largest rectangle of the image's aspect, centred.
  const double scale = std::min(double(drawable.width) / image.cols, double(drawable.height) / image.rows);
  const int w = std::max(1, int(image.cols * scale)), h = std::max(1, int(image.rows * scale));
  glViewport((drawable.width - w) / 2, (drawable.height - h) / 2, w, h);
  glUseProgram(program_);
  set_uniform(program_, "image", 0);
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);

  glBindVertexArray(static_cast<GLuint>(vao));
  glUseProgram(static_cast<GLuint>(program));
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
  glActiveTexture(static_cast<GLenum>(active));
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(fbo));
  glPixelStorei(GL_UNPACK_ALIGNMENT, unpack);
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  if (depth) glEnable(GL_DEPTH_TEST);
  if (blend) glEnable(GL_BLEND);
  if (cull) glEnable(GL_CULL_FACE);
}

}  // namespace hudsim::scene
