// The scene view of a scenario run (hud/scene/scene.h over the machine plugin): what to draw, built
// once from the content and the assembled machine; each frame's poses, sand surface and particles
// read from the plugin into buffers allocated once; and the recorder behind `hudsim run --frames DIR
// --video FILE --camera C` and `hudsnap --camera C`, which composites the HUD layer over the
// windshield area and writes PNGs and / or a video (MJPG in AVI, through cv::VideoWriter).
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "hud/scene/scene.h"
#include "physics/plugin/physics_plugin.h"
#include "tools/hudsim_engine_job.h"

namespace hudsim::tools {

// No GL context can be made, or the camera name is unknown: the commands print what() and exit 2.
class SceneUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The camera of a command-line name; throws SceneUnavailable listing the names.
scene::CameraKind camera_from_name(const std::string& name);
// "WxH" -> size (16..8192 each); throws SceneUnavailable naming the option.
cv::Size parse_frame_size(const std::string& text, const char* option);

// What there is to draw: the machine's visual meshes (with their materials' colours), the ground,
// the sand field, the dump zone and the piles. Throws SceneUnavailable for a mesh that cannot be read.
scene::SceneDesc make_scene_desc(const JobContent& content, const physics::MachinePlugin& plugin);

// A frame's moving parts, read from the plugin into buffers that are reused.
class SceneFrameReader {
 public:
  void read(const physics::MachinePlugin& plugin, double t);
  const scene::SceneFrame& frame() const { return frame_; }

 private:
  std::vector<engine::Pose> poses_;
  std::vector<scene::BodyPose> body_poses_;
  std::vector<float> sand_, particles_;
  scene::SceneFrame frame_;
};

struct SceneOutputOptions {
  std::string frames;        // folder for PNG frames; empty: none
  std::string video;         // video file (.avi: MJPG); empty: none
  std::string camera = "cabin";
  double rate = 10.0;        // frames per simulated second
  cv::Size size{1280, 720};
  scene::SceneOptions render;
};

// Renders scene + HUD frames and writes them. Makes the headless GL context on construction
// (throws SceneUnavailable saying why and what to install).
class SceneRecorder {
 public:
  SceneRecorder(const JobContent& content, const physics::MachinePlugin& plugin, SceneOutputOptions options);
  ~SceneRecorder();
  // One frame at simulated time t with the HUD layer (premultiplied BGRA the size of hud_area();
  // empty: none). dt is the time since the last frame (camera smoothing).
  void capture(double t, double dt, const cv::Mat& hud_layer);
  // The last composited frame (BGR).
  const cv::Mat& last_frame() const { return composed_; }
  cv::Rect hud_area() const { return hud_area_; }
  std::int64_t frames() const { return frames_; }
  double ms_per_frame() const { return frames_ ? ms_ / double(frames_) : 0.0; }
  double last_compose_ms() const { return compose_ms_; }  // the last frame's copy + HUD composite
  const scene::SceneRenderer& renderer() const { return *renderer_; }
  const std::string& gl_renderer() const { return context_->renderer(); }

 private:
  const physics::MachinePlugin& plugin_;
  SceneOutputOptions options_;
  std::unique_ptr<scene::GlContext> context_;
  scene::SceneDesc desc_;
  std::unique_ptr<scene::SceneRenderer> renderer_;
  scene::SceneCamera camera_;
  SceneFrameReader reader_;
  cv::VideoWriter video_;
  cv::Mat composed_;
  cv::Rect hud_area_;
  std::int64_t frames_ = 0;
  double ms_ = 0.0, compose_ms_ = 0.0;
  std::vector<int> png_params_;
};

}  // namespace hudsim::tools
