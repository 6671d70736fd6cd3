// Draws a SceneDesc at a SceneFrame from a SceneCamera into an offscreen image (cv::Mat, BGR):
//   1. shadow pass   the body meshes' depth from the sun (1024^2, orthographic over the machine)
//   2. colour pass   into a 4x multisampled framebuffer, nearest first so that the depth test
//                    rejects what is hidden: body meshes, sand particles (instanced spheres), the
//                    sand surface (only its sandy quads), the ground (pushed back by a polygon
//                    offset, so the bare sand never z-fights with it), the path so far (top
//                    camera, with the machine over it), the sky last (only where nothing is)
//   3. resolve       the multisampled image blitted to a single-sampled one, read back as BGR
//                    (the projection flips y, so the rows come out top first with no copy)
// Needs a current GL context (scene_gl_context.h) for its whole life. Buffers are made once; a
// frame allocates nothing (the path's buffer grows by doubling). Same inputs, same pixels on one
// build of Mesa.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "hud/scene/scene_camera.h"
#include "hud/scene/scene_types.h"

namespace hudsim::scene {

// Wall time of each pass. The GL work is asynchronous: without SceneOptions::time_passes a pass's
// figure is only its submission, and the work lands in the read-back (resolve_ms + readback_ms);
// with it, a glFinish after each pass charges each its own work.
struct SceneTimings {
  double shadow_ms = 0, draw_ms = 0, resolve_ms = 0, readback_ms = 0;
  std::size_t triangles = 0;                          // drawn in the colour pass
  int sand_rows_uploaded = 0;                         // in the last frame
};

struct SceneOptions {
  int samples = 4;         // MSAA samples (1: none)
  int shadow_size = 1024;  // 0: no shadows
  bool draw_path = true;   // the path so far, in the top camera
  bool time_passes = false;  // glFinish after each pass so that timings() splits the work (benchmarks)
};

class SceneRenderer {
 public:
  // Throws GlError (scene_gl.h) when a program or framebuffer cannot be made.
  SceneRenderer(const SceneDesc& desc, cv::Size size, SceneOptions options = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // The scene image (CV_8UC3, BGR) of `frame` from `camera`; valid until the next call.
  const cv::Mat& render(const SceneFrame& frame, const SceneCamera& camera);
  // Appends the chassis position of `frame` to the path (the caller decides the rate).
  void trace_path(const SceneFrame& frame);
  void clear_path();

  cv::Size size() const { return size_; }
  const SceneTimings& timings() const { return timings_; }
  std::size_t triangle_count() const;  // of everything the scene holds (one frame, all cameras)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  cv::Size size_;
  SceneTimings timings_;
};

}  // namespace hudsim::scene
