// Puts a finished view image (BGR, e.g. SceneRenderer's frame with the HUD composited) on the
// screen: uploads it as a texture and draws it over the current context's default framebuffer
// (a window's, e.g. SDL's), letterboxed to keep its aspect. For `hudsim play`; the renderer itself
// stays offscreen, so the window shows exactly the pixels `hudsim run --frames` writes.
// Needs a current GL 3.3 core context for its whole life. Leaves the GL state it found (program,
// vertex array, texture, framebuffer bindings, viewport, depth test, blending, culling).
#pragma once

#include <opencv2/core.hpp>

namespace hudsim::scene {

class ScreenPresenter {
 public:
  ScreenPresenter();  // throws GlError (scene_gl.h) when its program cannot be made
  ~ScreenPresenter();
  ScreenPresenter(const ScreenPresenter&) = delete;
  ScreenPresenter& operator=(const ScreenPresenter&) = delete;

  // Draws `bgr` (CV_8UC3) letterboxed into the default framebuffer of `drawable` pixels.
  void present(const cv::Mat& bgr, cv::Size drawable);

 private:
  unsigned program_ = 0, vao_ = 0, texture_ = 0;
  cv::Size texture_size_;
};

}  // namespace hudsim::scene
