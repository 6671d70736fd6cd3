// How to draw it: draw primitives -> pixels (OpenCV, anti-aliased; text with FreeType and DejaVu Sans).
// Every OpenCV drawing call of the HUD lives in hud_raster_opencv.cpp.
//
// The HUD layer is a premultiplied BGRA image (CV_8UC4) the size of the HUD area: transparent where
// nothing is drawn, ready to be composited over a view with composite_over().
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "hud/hud_primitives.h"

namespace hudsim::hud {

// Why a HUD image cannot be drawn ("no such file", "not an image OpenCV can decode", ...), or
// empty when it can: the one reading of HUD images, used by Rasterizer::preload_image and by the
// programs' content check (tools/content_check.cpp), so that hudlint finds what hudsnap would.
std::string image_problem(const std::string& path);

class Rasterizer {
 public:
  // Throws std::runtime_error when the font cannot be loaded.
  explicit Rasterizer(std::string font_path = HUDSIM_FONT);
  ~Rasterizer();
  Rasterizer(const Rasterizer&) = delete;
  Rasterizer& operator=(const Rasterizer&) = delete;

  // Loads (once) a PNG used by image primitives. Throws std::runtime_error naming the path.
  void preload_image(const std::string& path);
  // Draws `list` over `canvas` (premultiplied CV_8UC4): backdrops, then halos, then fills.
  // The pixel scale is canvas.rows per area height. With `touched`, appends one pixel box per
  // gauge that covers everything drawn for it.
  void draw(const DrawList& list, const dsl::HudPalette& palette, cv::Mat& canvas,
            std::vector<cv::Rect>* touched = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Renders a layout frame by frame. render() is a pure function of (layout, FrameInput, size): the
// static layer (faces, ticks, labels) is a memo, rebuilt when the size or the visibility changes.
class HudRenderer {
 public:
  explicit HudRenderer(const HudModel& model, std::string font_path = HUDSIM_FONT);
  const HudModel& model() const { return *model_; }
  // Loads an image that FrameInput may name (the scenario's breakdown and alarm images).
  void preload_image(const std::string& path) { raster_.preload_image(path); }

  // The HUD layer (premultiplied BGRA) of a frame; valid until the next call.
  const cv::Mat& render(const FrameInput& in, cv::Size size);
  // Without the static cache (cold path, for tests and benchmarks).
  void set_cache_enabled(bool on) { cache_enabled_ = on; }
  int static_builds() const { return static_builds_; }

 private:
  const HudModel* model_;
  Rasterizer raster_;
  bool cache_enabled_ = true;
  cv::Mat static_layer_, frame_;
  std::vector<std::uint8_t> cached_visible_;
  bool cache_valid_ = false;
  int static_builds_ = 0;
  int restored_build_ = -1;         // the static build frame_ was last fully restored from
  std::vector<cv::Rect> touched_;  // boxes the moving parts of the last frame drew into
  DrawList list_;
};

// Composites a premultiplied BGRA HUD layer over `view` (CV_8UC3 or CV_8UC4) inside `area`
// (the windshield area in view pixels); the layer is resized to the area if sizes differ.
void composite_over(const cv::Mat& hud_premul, cv::Mat& view, cv::Rect area);
// The HUD area of a view image, from viewing.area_in_view.
cv::Rect hud_area(const dsl::HudViewing& viewing, cv::Size view);
// Premultiplied -> straight alpha (for writing the bare layer as a PNG).
cv::Mat unpremultiply(const cv::Mat& premul);

}  // namespace hudsim::hud
