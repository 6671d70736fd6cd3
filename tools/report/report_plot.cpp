#include "tools/report/report_plot.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <opencv2/freetype.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#ifndef HUDSIM_FONT
#define HUDSIM_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
#endif

namespace hudsim::report::plot {

namespace {

constexpr int kShift = 4;  // sub-pixel bits of line coordinates
constexpr double kSub = 1 << kShift;
const cv::Scalar kInk(40, 40, 40), kFrame(90, 90, 90), kGrid(225, 225, 225), kMinorGrid(240, 240, 240),
    kGreyText(110, 110, 110);

// Text through FreeType (antialiased coverage masks blended onto the image).
class Text {
 public:
  Text() {
    try {
      ft_ = cv::freetype::createFreeType2();
      ft_->loadFontData(HUDSIM_FONT, 0);
      ok_ = true;
    } catch (const cv::Exception&) {
      ok_ = false;
    }
  }
  // Coverage mask of `s` at em size px, its ink box and baseline row.
  struct Mask {
    cv::Mat m;  // CV_8UC1
    cv::Rect ink;
    int baseline = 0;
  };
  Mask mask(const std::string& s, int px) const {
    Mask out;
    int b = 0;
    cv::Size sz = ok_ ? ft_->getTextSize(s, px, -1, &b) : cv::getTextSize(s, cv::FONT_HERSHEY_SIMPLEX, px / 24.0, 1, &b);
    const int pad = 2;
    const int w = std::max(1, sz.width + px + 2 * pad), h = static_cast<int>(std::ceil(px * 1.45)) + 2 * pad;
    out.baseline = pad + static_cast<int>(std::ceil(px * 1.05));
    cv::Mat scratch(h, w, CV_8UC3, cv::Scalar::all(0));
    if (ok_) ft_->putText(scratch, s, {pad, out.baseline}, px, cv::Scalar::all(255), -1, cv::LINE_AA, true);
    else cv::putText(scratch, s, {pad, out.baseline}, cv::FONT_HERSHEY_SIMPLEX, px / 24.0, cv::Scalar::all(255), 1, cv::LINE_AA);
    cv::extractChannel(scratch, out.m, 0);
    out.ink = cv::boundingRect(out.m);
    if (out.ink.width == 0) out.ink = cv::Rect(pad, 0, 0, h);
    return out;
  }
  int width(const std::string& s, int px) const { return mask(s, px).ink.width; }
  // align: -1 left, 0 centre, 1 right of x; y is the baseline.
  void draw(cv::Mat& img, const std::string& s, int x, int y, int px, const cv::Scalar& c, int align = -1) const {
    Mask k = mask(s, px);
    int x0 = align < 0 ? x : align == 0 ? x - k.ink.width / 2 : x - k.ink.width;
    blend(img, k.m, x0 - k.ink.x, y - k.baseline, c);
  }
  // Reads bottom to top, centred on (cx, cy).
  void draw_vertical(cv::Mat& img, const std::string& s, int cx, int cy, int px, const cv::Scalar& c) const {
    Mask k = mask(s, px);
    cv::Mat r;
    cv::rotate(k.m, r, cv::ROTATE_90_COUNTERCLOCKWISE);
    blend(img, r, cx - r.cols / 2, cy - r.rows / 2, c);
  }
  static void blend(cv::Mat& img, const cv::Mat& mask, int x, int y, const cv::Scalar& c) {
    for (int r = 0; r < mask.rows; ++r) {
      const int iy = y + r;
      if (iy < 0 || iy >= img.rows) continue;
      const unsigned char* m = mask.ptr<unsigned char>(r);
      cv::Vec3b* p = img.ptr<cv::Vec3b>(iy);
      for (int col = 0; col < mask.cols; ++col) {
        const int ix = x + col;
        if (ix < 0 || ix >= img.cols || m[col] == 0) continue;
        const int a = m[col];
        for (int ch = 0; ch < 3; ++ch)
          p[ix][ch] = static_cast<unsigned char>((p[ix][ch] * (255 - a) + static_cast<int>(c[ch]) * a + 127) / 255);
      }
    }
  }

 private:
  cv::Ptr<cv::freetype::FreeType2> ft_;
  bool ok_ = false;
};

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v, bool log) {
    if (!std::isfinite(v) || (log && v <= 0.0)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// Linear range with a margin; a flat range is widened around its value.
void pad_linear(double& lo, double& hi, double fraction) {
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double d = lo == 0.0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= d;
    hi += d;
    return;
  }
  const double d = (hi - lo) * fraction;
  lo -= d;
  hi += d;
}

std::string tick_label(double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0.0;
  const double a = std::abs(v);
  if (a >= 1e6 || (a > 0 && a < 1e-4)) return fmt::format("{:.3g}", v);
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return fmt::format("{:.{}f}", v, std::clamp(decimals, 0, 8));
}

void dashed_line(cv::Mat& img, cv::Point a, cv::Point b, const cv::Scalar& c, int thickness) {
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  const double on = 9, off = 6;
  for (double s = 0; s < len; s += on + off) {
    const double e = std::min(len, s + on);
    cv::Point p(a.x + static_cast<int>(std::lround((b.x - a.x) * s / len)), a.y + static_cast<int>(std::lround((b.y - a.y) * s / len)));
    cv::Point q(a.x + static_cast<int>(std::lround((b.x - a.x) * e / len)), a.y + static_cast<int>(std::lround((b.y - a.y) * e / len)));
    cv::line(img, p, q, c, thickness, cv::LINE_AA);
  }
}

struct Mapper {
  cv::Rect area;  // plot area in image pixels
  double xlo, xhi, ylo, yhi;  // ylo/yhi in log10 when log
  bool log = false;
  double fx(double x) const { return area.x + (x - xlo) / (xhi - xlo) * area.width; }
  double fy(double y) const {
    const double v = log ? std::log10(std::max(y, std::pow(10.0, ylo))) : y;
    return area.y + area.height - (v - ylo) / (yhi - ylo) * area.height;
  }
  static int clamp_px(double p) { return static_cast<int>(std::lround(std::clamp(p, -1e5, 1e5) * kSub)); }
  cv::Point sub(double x, double y) const { return {clamp_px(fx(x)), clamp_px(fy(y))}; }
  cv::Point px(double x, double y) const {
    return {static_cast<int>(std::lround(std::clamp(fx(x), -1e5, 1e5))), static_cast<int>(std::lround(std::clamp(fy(y), -1e5, 1e5)))};
  }
};

void draw_series(cv::Mat& img, const Mapper& m, const Series& s) {
  const std::size_t n = std::min(s.x.size(), s.y.size());
  cv::Mat roi = img(m.area);
  const cv::Point offset(m.area.x * static_cast<int>(kSub), m.area.y * static_cast<int>(kSub));
  if (s.envelope) {
    const int cols = m.area.width;
    std::vector<double> lo(static_cast<std::size_t>(cols), std::numeric_limits<double>::infinity()),
        hi(static_cast<std::size_t>(cols), -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const int c = std::clamp(static_cast<int>(std::floor(m.fx(s.x[i]))) - m.area.x, 0, cols - 1);
      lo[static_cast<std::size_t>(c)] = std::min(lo[static_cast<std::size_t>(c)], s.y[i]);
      hi[static_cast<std::size_t>(c)] = std::max(hi[static_cast<std::size_t>(c)], s.y[i]);
    }
    for (int c = 0; c < cols; ++c) {
      if (!(lo[static_cast<std::size_t>(c)] <= hi[static_cast<std::size_t>(c)])) continue;
      const int y0 = static_cast<int>(std::lround(std::clamp(m.fy(hi[static_cast<std::size_t>(c)]), -1e5, 1e5))) - m.area.y;
      const int y1 = static_cast<int>(std::lround(std::clamp(m.fy(lo[static_cast<std::size_t>(c)]), -1e5, 1e5))) - m.area.y;
      cv::line(roi, {c, y0}, {c, std::max(y1, y0)}, s.colour, 1, cv::LINE_8);
    }
    return;
  }
  std::vector<cv::Point> run;
  const auto flush = [&] {
    if (run.size() == 1) cv::circle(roi, run[0], s.thickness * static_cast<int>(kSub), s.colour, -1, cv::LINE_AA, kShift);
    if (run.size() > 1)
      cv::polylines(roi, std::vector<std::vector<cv::Point>>{run}, false, s.colour, s.thickness, cv::LINE_AA, kShift);
    run.clear();
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      flush();
      continue;
    }
    run.push_back(m.sub(s.x[i], s.y[i]) - offset);
  }
  flush();
}

struct LegendEntry {
  std::string label;
  cv::Scalar colour;
  int style;  // 0 line, 1 dashed, 2 box
};

void draw_legend(cv::Mat& img, const Text& text, const cv::Rect& area, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const int px = 13, row = 19;
  int w = 0;
  for (const auto& e : entries) w = std::max(w, text.width(e.label, px));
  const int bw = w + 46, bh = static_cast<int>(entries.size()) * row + 8;
  cv::Rect box(area.x + area.width - bw - 8, area.y + 8, bw, bh);
  box &= cv::Rect(0, 0, img.cols, img.rows);
  cv::Mat roi = img(box);
  cv::Mat white(roi.size(), roi.type(), cv::Scalar::all(255));
  cv::addWeighted(roi, 0.15, white, 0.85, 0.0, roi);
  cv::rectangle(img, box, cv::Scalar::all(180), 1, cv::LINE_8);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int y = box.y + 4 + static_cast<int>(i) * row + row / 2;
    const cv::Point a(box.x + 8, y), b(box.x + 32, y);
    if (entries[i].style == 0) cv::line(img, a, b, entries[i].colour, 2, cv::LINE_AA);
    else if (entries[i].style == 1) dashed_line(img, a, b, entries[i].colour, 2);
    else cv::rectangle(img, {a.x, y - 6}, {b.x, y + 6}, entries[i].colour, -1, cv::LINE_8);
    text.draw(img, entries[i].label, box.x + 38, y + 5, px, kInk);
  }
}

void draw_panel(cv::Mat& img, const Text& text, const Panel& p, const cv::Rect& cell) {
  const int left = 84, right = 18, top = 30, bottom = 50;
  text.draw(img, p.title, cell.x + cell.width / 2, cell.y + 20, 16, kInk, 0);
  const cv::Rect area(cell.x + left, cell.y + top, std::max(10, cell.width - left - right),
                      std::max(10, cell.height - top - bottom));
  Range xr, yr;
  for (const auto& s : p.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (p.log_y && s.y[i] <= 0.0)) continue;
      xr.add(s.x[i], false);
      yr.add(s.y[i], p.log_y);
    }
  }
  const bool has_data = xr.valid() && yr.valid();
  for (const auto& h : p.hlines) yr.add(h.y, p.log_y);
  for (const auto& r : p.rects) {
    xr.add(r.x0, false), xr.add(r.x1, false);
    yr.add(r.y0, p.log_y), yr.add(r.y1, p.log_y);
  }
  for (const auto& mk : p.markers) xr.add(mk.x, false), yr.add(mk.y, p.log_y);
  std::string missing = p.missing;
  if (missing.empty() && !has_data) missing = "no finite values to plot";
  if (!missing.empty()) {
    cv::rectangle(img, area, cv::Scalar::all(200), 1, cv::LINE_8);
    text.draw(img, missing, area.x + area.width / 2, area.y + area.height / 2 + 6, 16, kGreyText, 0);
    return;
  }
  if (p.y_from_zero && !p.log_y) yr.add(0.0, false);

  Mapper m;
  m.area = area;
  m.log = p.log_y;
  m.xlo = xr.lo, m.xhi = xr.hi;
  if (p.equal_aspect || !p.rects.empty() || m.xhi - m.xlo <= 0.0) pad_linear(m.xlo, m.xhi, 0.04);
  else if (m.xlo > 0.0 && m.xlo < 0.05 * (m.xhi - m.xlo)) m.xlo = 0.0;  // a time axis starts at 0
  if (p.log_y) {
    m.ylo = std::floor(std::log10(yr.lo));
    m.yhi = std::ceil(std::log10(yr.hi));
    if (m.yhi <= m.ylo) m.yhi = m.ylo + 1;
  } else {
    m.ylo = yr.lo, m.yhi = yr.hi;
    pad_linear(m.ylo, m.yhi, 0.06);
    if (p.y_from_zero && yr.lo >= 0.0) m.ylo = 0.0;
  }
  if (p.equal_aspect) {
    const double u = std::max((m.xhi - m.xlo) / area.width, (m.yhi - m.ylo) / area.height);
    const double cx = (m.xlo + m.xhi) / 2, cy = (m.ylo + m.yhi) / 2;
    m.xlo = cx - u * area.width / 2, m.xhi = cx + u * area.width / 2;
    m.ylo = cy - u * area.height / 2, m.yhi = cy + u * area.height / 2;
  }

  // Grid and tick labels.
  double xstep = 1.0;
  for (double t : nice_ticks(m.xlo, m.xhi, std::max(3, area.width / 110), &xstep)) {
    const int x = static_cast<int>(std::lround(m.fx(t)));
    cv::line(img, {x, area.y}, {x, area.y + area.height}, kGrid, 1, cv::LINE_8);
    cv::line(img, {x, area.y + area.height}, {x, area.y + area.height + 5}, kFrame, 1, cv::LINE_8);
    text.draw(img, tick_label(t, xstep), x, area.y + area.height + 20, 13, kInk, 0);
  }
  if (p.log_y) {
    for (int d = static_cast<int>(m.ylo); d < static_cast<int>(m.yhi); ++d)
      for (int k = 2; k <= 9; ++k) {
        const int y = static_cast<int>(std::lround(m.fy(k * std::pow(10.0, d))));
        cv::line(img, {area.x, y}, {area.x + area.width, y}, kMinorGrid, 1, cv::LINE_8);
      }
    for (int d = static_cast<int>(m.ylo); d <= static_cast<int>(m.yhi); ++d) {
      const double v = std::pow(10.0, d);
      const int y = static_cast<int>(std::lround(m.fy(v)));
      cv::line(img, {area.x, y}, {area.x + area.width, y}, kGrid, 1, cv::LINE_8);
      cv::line(img, {area.x - 5, y}, {area.x, y}, kFrame, 1, cv::LINE_8);
      text.draw(img, tick_label(v, std::min(1.0, v)), area.x - 8, y + 5, 13, kInk, 1);
    }
  } else {
    double ystep = 1.0;
    for (double t : nice_ticks(m.ylo, m.yhi, std::max(3, area.height / 60), &ystep)) {
      const int y = static_cast<int>(std::lround(m.fy(t)));
      cv::line(img, {area.x, y}, {area.x + area.width, y}, kGrid, 1, cv::LINE_8);
      cv::line(img, {area.x - 5, y}, {area.x, y}, kFrame, 1, cv::LINE_8);
      text.draw(img, tick_label(t, ystep), area.x - 8, y + 5, 13, kInk, 1);
    }
  }

  std::vector<LegendEntry> legend;
  cv::Mat roi = img(area);
  for (const auto& r : p.rects) {
    cv::Point a = m.px(r.x0, r.y1) - area.tl(), b = m.px(r.x1, r.y0) - area.tl();
    cv::Rect rr = cv::Rect(a, b) & cv::Rect(0, 0, area.width, area.height);
    if (rr.area() > 0) {
      cv::Mat sub = roi(rr);
      cv::Mat fill(sub.size(), sub.type(), r.colour);
      cv::addWeighted(sub, 0.7, fill, 0.3, 0.0, sub);
    }
    cv::rectangle(roi, a, b, r.colour, 2, cv::LINE_8);
    if (!r.label.empty()) {
      text.draw(roi, r.label, (a.x + b.x) / 2, a.y + 18, 13, kInk, 0);
      legend.push_back({r.label, r.colour, 2});
    }
  }
  for (const auto& s : p.series) {
    draw_series(img, m, s);
    if (!s.label.empty()) legend.push_back({s.label, s.colour, 0});
  }
  for (const auto& h : p.hlines) {  // over the data: a reference line stays visible
    const int y = static_cast<int>(std::lround(m.fy(h.y)));
    dashed_line(img, {area.x, y}, {area.x + area.width, y}, h.colour, 2);
    if (!h.label.empty()) legend.push_back({h.label, h.colour, 1});
  }
  for (std::size_t i = 0; i < p.markers.size(); ++i) {
    const auto& mk = p.markers[i];
    const cv::Point c = m.px(mk.x, mk.y);
    cv::circle(img, c, 6, mk.colour, -1, cv::LINE_AA);
    cv::circle(img, c, 6, kInk, 1, cv::LINE_AA);
    // Alternate labels above and below, so a start and an end at one place stay readable.
    if (!mk.label.empty()) text.draw(img, mk.label, c.x + 9, i % 2 ? c.y + 20 : c.y - 8, 13, kInk);
  }
  cv::rectangle(img, area, kFrame, 1, cv::LINE_8);
  draw_legend(img, text, area, legend);

  text.draw(img, p.x_label, area.x + area.width / 2, area.y + area.height + 42, 14, kInk, 0);
  text.draw_vertical(img, p.y_label, cell.x + 16, area.y + area.height / 2, 14, kInk);
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target, double* step_out) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double r = raw / mag;
  const double step = (r < 1.5 ? 1.0 : r < 3.0 ? 2.0 : r < 7.0 ? 5.0 : 10.0) * mag;
  if (step_out) *step_out = step;
  const double first = std::ceil(lo / step - 1e-9);
  for (int i = 0; i < 1000; ++i) {
    const double v = (first + i) * step;
    if (v > hi + step * 1e-9) break;
    ticks.push_back(v);
  }
  return ticks;
}

cv::Scalar colour(int index) {
  static const cv::Scalar palette[] = {{180, 119, 31}, {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                                       {189, 103, 148}, {75, 86, 140}, {194, 119, 227}, {127, 127, 127}};
  return palette[static_cast<std::size_t>(index) % 8];
}

cv::Mat render(const std::string& title, const std::vector<Panel>& panels, int width, int height) {
  cv::Mat img(std::max(64, height), std::max(64, width), CV_8UC3, cv::Scalar::all(255));
  const Text text;
  const int head = title.empty() ? 6 : 40;
  if (!title.empty()) text.draw(img, title, img.cols / 2, 28, 20, kInk, 0);
  if (panels.empty()) return img;
  const int each = (img.rows - head) / static_cast<int>(panels.size());
  for (std::size_t i = 0; i < panels.size(); ++i)
    draw_panel(img, text, panels[i], cv::Rect(0, head + static_cast<int>(i) * each, img.cols, each));
  return img;
}

std::vector<unsigned char> encode_png(const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, 6}))
    throw std::runtime_error("cannot encode a PNG image");
  return bytes;
}

}  // namespace hudsim::report::plot
