#include "hud/scene/scene_compose.h"

#include "hud/hud.h"

namespace hudsim::scene {

cv::Rect hud_area_in_view(const dsl::HudViewing& viewing, cv::Size size) { return hud::hud_area(viewing, size); }

void compose_view(cv::Mat& view, const cv::Mat& hud_layer, cv::Rect area) {
  if (hud_layer.empty()) return;
  hud::composite_over(hud_layer, view, area);
}

}  // namespace hudsim::scene
