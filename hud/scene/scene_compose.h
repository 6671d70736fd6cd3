// The frame the trainee sees: the scene image with the HUD layer (premultiplied BGRA, hud/hud.h)
// composited over the HUD's area of the view (the windshield, as in the paper's Fig. 6).
#pragma once

#include <opencv2/core.hpp>

#include "dsl/desc_hud.h"

namespace hudsim::scene {

// The HUD area in a view of `size` pixels (the layout's viewing.area_in_view).
cv::Rect hud_area_in_view(const dsl::HudViewing& viewing, cv::Size size);
// Composites `hud_layer` (premultiplied BGRA, the area's size) over `view` (BGR) in place; only the
// layer's non-transparent pixels cost anything.
void compose_view(cv::Mat& view, const cv::Mat& hud_layer, cv::Rect area);

}  // namespace hudsim::scene
