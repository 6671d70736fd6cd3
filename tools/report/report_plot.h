// Line plots for the run report, drawn with OpenCV: a figure of one or more panels stacked
// vertically, each with a frame, grid, nice tick labels, axis labels with units, a legend, and
// optional horizontal reference lines, rectangles (places seen from above) and markers. Text is
// drawn with FreeType and the HUD's TrueType font (OpenCV's Hershey font when it cannot be loaded).
// Deterministic: the same input gives the same pixels.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace hudsim::report::plot {

struct Series {
  std::string label;  // legend text; empty: not in the legend
  std::vector<double> x, y;  // non-finite points break the line
  cv::Scalar colour;
  int thickness = 2;
  // Many points (more than the panel's columns): draw the min..max of each pixel column as a bar
  // (x must be non-decreasing), so 460,000 step times read as the paper's dense band.
  bool envelope = false;
};

struct HLine {
  double y = 0.0;
  std::string label;
  cv::Scalar colour;
};

struct Rect {  // x0 < x1, y0 < y1 in data units
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string label;
  cv::Scalar colour;
};

struct Marker {
  double x = 0, y = 0;
  std::string label;
  cv::Scalar colour;
};

struct Panel {
  std::string title, x_label, y_label;  // labels include the unit: "t [s]"
  bool log_y = false;        // decades; values <= 0 are clipped to the axis bottom
  bool equal_aspect = false; // one metre in x is one metre in y (the path from above)
  bool y_from_zero = false;  // the y range includes 0
  std::vector<Series> series;
  std::vector<HLine> hlines;
  std::vector<Rect> rects;
  std::vector<Marker> markers;
  std::string missing;  // non-empty: the panel shows only this sentence (e.g. a signal is missing)
};

// Renders the panels stacked in a BGR image of width x height.
cv::Mat render(const std::string& title, const std::vector<Panel>& panels, int width, int height);

// PNG bytes of an image (throws std::runtime_error when OpenCV cannot encode).
std::vector<unsigned char> encode_png(const cv::Mat& image);

// A fixed palette (BGR): blue, orange, green, red, purple, brown, pink, grey.
cv::Scalar colour(int index);

// Nice tick positions covering [lo, hi]: steps of 1, 2 or 5 times a power of ten, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target, double* step_out = nullptr);

}  // namespace hudsim::report::plot
