// Draw primitives -> pixels. The only file of the HUD that draws with OpenCV.
//
// The canvas is premultiplied BGRA. OpenCV's anti-aliased drawing on 4 channels blends every channel
// by coverage, dst + (src - dst) * coverage, which is premultiplied "over" for an opaque source.
// Translucent sources (halo, backdrops, dimmed text) are drawn by coverage masks blended here.
#include <opencv2/freetype.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <list>
#include <map>
#include <tuple>
#include <stdexcept>
#include <unordered_map>

#include "hud/hud_raster.h"
#include "hud/image/image_file.h"

namespace hudsim::hud {
namespace {

constexpr int kShift = 4;  // sub-pixel bits of OpenCV drawing coordinates
constexpr double kOne = 1 << kShift;

cv::Point fixp(Vec2 p, double scale) {
  return {static_cast<int>(std::lround(p.x * scale * kOne)), static_cast<int>(std::lround(p.y * scale * kOne))};
}
cv::Scalar premul(dsl::HudColor c, double alpha) {
  return {c.b * alpha, c.g * alpha, c.r * alpha, 255.0 * alpha};
}
int px_width(double w, double scale) { return std::max(1, static_cast<int>(std::lround(w * scale))); }

std::vector<Vec2> arc_points(const Primitive& p, double scale) {
  double len_px = (p.a1 - p.a0) * p.radius * scale;
  int n = std::clamp(static_cast<int>(std::ceil(len_px / 3.0)), 4, 720);
  std::vector<Vec2> pts(n + 1);
  for (int i = 0; i <= n; ++i) {
    double a = p.a0 + (p.a1 - p.a0) * i / n;
    pts[i] = {p.center.x + p.radius * std::sin(a), p.center.y - p.radius * std::cos(a)};
  }
  return pts;
}

// The primitive's outline in fixed-point pixels: an arc sampled by arc_points, otherwise its points.
std::vector<cv::Point> fixed_points(const Primitive& p, double scale) {
  std::vector<cv::Point> pts;
  for (Vec2 v : p.kind == PrimKind::arc ? arc_points(p, scale) : p.points) pts.push_back(fixp(v, scale));
  return pts;
}

// Blends a coverage mask (CV_8UC1) of colour c with opacity alpha into the canvas at (x, y).
void blend_mask(cv::Mat& canvas, const cv::Mat& mask, int x, int y, dsl::HudColor c, double alpha) {
  cv::Rect dst(x, y, mask.cols, mask.rows);
  cv::Rect clip = dst & cv::Rect(0, 0, canvas.cols, canvas.rows);
  if (clip.empty()) return;
  const int a255 = static_cast<int>(std::lround(alpha * 255.0));
  const int src[4] = {c.b, c.g, c.r, 255};
  for (int row = clip.y; row < clip.y + clip.height; ++row) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(row - y) + (clip.x - x);
    std::uint8_t* d = canvas.ptr<std::uint8_t>(row) + 4 * clip.x;
    for (int col = 0; col < clip.width; ++col, d += 4) {
      int cov = (m[col] * a255 + 127) / 255;  // 0..255
      if (cov == 0) continue;
      for (int k = 0; k < 4; ++k) d[k] = static_cast<std::uint8_t>((src[k] * cov + d[k] * (255 - cov) + 127) / 255);
    }
  }
}

// Blends a premultiplied BGRA sprite into the canvas at (x, y).
void blend_sprite(cv::Mat& canvas, const cv::Mat& sprite, int x, int y) {
  cv::Rect clip = cv::Rect(x, y, sprite.cols, sprite.rows) & cv::Rect(0, 0, canvas.cols, canvas.rows);
  for (int row = clip.y; row < clip.y + clip.height; ++row) {
    const std::uint8_t* s = sprite.ptr<std::uint8_t>(row - y) + 4 * (clip.x - x);
    std::uint8_t* d = canvas.ptr<std::uint8_t>(row) + 4 * clip.x;
    for (int col = 0; col < clip.width; ++col, d += 4, s += 4) {
      int inv = 255 - s[3];
      for (int k = 0; k < 4; ++k) d[k] = static_cast<std::uint8_t>(std::min(255, s[k] + (d[k] * inv + 127) / 255));
    }
  }
}

}  // namespace

// A rendered text run: glyph coverage (and its halo) with the baseline row and ink box.
struct TextMask {
  cv::Mat fill, halo;  // CV_8UC1, same size
  int ink_x0 = 0, ink_w = 0;  // ink columns inside the mask
  int baseline = 0;            // row of the baseline inside the mask
};

struct Rasterizer::Impl {
  cv::Ptr<cv::freetype::FreeType2> ft;
  std::unordered_map<std::string, cv::Mat> images;       // path -> straight BGRA as loaded
  std::map<std::pair<std::string, int>, cv::Mat> sized;  // (path, height px) -> premultiplied sprite
  std::map<std::tuple<std::string, int, int>, cv::Mat> sprite_halos;  // (path, height, halo px) -> mask
  // Text runs by (text, em px, halo px); least recently used dropped beyond kMaxTexts.
  static constexpr std::size_t kMaxTexts = 512;
  std::list<std::pair<std::string, TextMask>> lru;
  std::unordered_map<std::string, std::list<std::pair<std::string, TextMask>>::iterator> texts;

  const TextMask& text(const std::string& s, int em_px, int halo_px) {
    std::string key = std::to_string(em_px) + '/' + std::to_string(halo_px) + '/' + s;
    if (auto it = texts.find(key); it != texts.end()) {
      lru.splice(lru.begin(), lru, it->second);
      return it->second->second;
    }
    int baseline_unused = 0;
    cv::Size sz = ft->getTextSize(s, em_px, -1, &baseline_unused);
    const int pad = halo_px + 2;
    const int w = sz.width + em_px + 2 * pad, h = static_cast<int>(std::ceil(em_px * 1.35)) + 2 * pad;
    const int base = pad + static_cast<int>(std::ceil(em_px * 1.02));
    cv::Mat scratch(h, w, CV_8UC3, cv::Scalar::all(0));
    ft->putText(scratch, s, {pad, base}, em_px, cv::Scalar::all(255), -1, cv::LINE_AA, true);
    cv::Mat cov;
    cv::extractChannel(scratch, cov, 0);
    cv::Rect ink = cv::boundingRect(cov);
    TextMask m;
    int x0 = std::max(0, ink.x - pad), x1 = std::min(w, ink.x + ink.width + pad);
    if (ink.width == 0) x0 = 0, x1 = 1;
    m.fill = cov(cv::Rect(x0, 0, x1 - x0, h)).clone();
    m.ink_x0 = ink.x - x0;
    m.ink_w = ink.width;
    m.baseline = base;
    if (halo_px > 0) {
      cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * halo_px + 1, 2 * halo_px + 1});
      cv::dilate(m.fill, m.halo, k);
    } else {
      m.halo = cv::Mat::zeros(m.fill.size(), CV_8UC1);
    }
    lru.emplace_front(key, std::move(m));
    texts[key] = lru.begin();
    if (lru.size() > kMaxTexts) {
      texts.erase(lru.back().first);
      lru.pop_back();
    }
    return lru.front().second;
  }

  const cv::Mat& sprite(const std::string& path, int height_px) {
    auto key = std::make_pair(path, height_px);
    if (auto it = sized.find(key); it != sized.end()) return it->second;
    auto img = images.find(path);
    cv::Mat out;
    if (img != images.end() && height_px > 0) {
      const cv::Mat& src = img->second;
      int w = std::max(1, static_cast<int>(std::lround(src.cols * double(height_px) / src.rows)));
      cv::Mat r;
      cv::resize(src, r, {w, height_px}, 0, 0, cv::INTER_AREA);
      out.create(r.size(), CV_8UC4);
      for (int y = 0; y < r.rows; ++y)
        for (int x = 0; x < r.cols; ++x) {
          cv::Vec4b p = r.at<cv::Vec4b>(y, x);
          out.at<cv::Vec4b>(y, x) = {static_cast<uchar>((p[0] * p[3] + 127) / 255),
                                     static_cast<uchar>((p[1] * p[3] + 127) / 255),
                                     static_cast<uchar>((p[2] * p[3] + 127) / 255), p[3]};
        }
    }
    return sized.emplace(key, out).first->second;
  }

  // The halo of a sprite: its alpha dilated by the halo width, padded by it on every side.
  const cv::Mat& sprite_halo(const std::string& path, int height_px, int halo_px) {
    auto key = std::make_tuple(path, height_px, halo_px);
    if (auto it = sprite_halos.find(key); it != sprite_halos.end()) return it->second;
    const cv::Mat& s = sprite(path, height_px);
    cv::Mat mask;
    if (!s.empty()) {
      cv::Mat alpha;
      cv::extractChannel(s, alpha, 3);
      cv::copyMakeBorder(alpha, alpha, halo_px, halo_px, halo_px, halo_px, cv::BORDER_CONSTANT, 0);
      cv::Mat k = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * halo_px + 1, 2 * halo_px + 1});
      cv::dilate(alpha, mask, k);
    }
    return sprite_halos.emplace(key, mask).first->second;
  }

  // Places a text run: returns the mask's top-left corner in canvas pixels.
  static cv::Point text_origin(const Primitive& p, const TextMask& m, double scale, int em_px) {
    double x = p.center.x * scale, y = p.center.y * scale;
    double cap = 0.729 * em_px;
    double base_y = p.v == VAnchor::baseline ? y : p.v == VAnchor::middle ? y + cap / 2 : y + cap;
    double ink_left = p.h == HAnchor::left ? x : p.h == HAnchor::center ? x - m.ink_w / 2.0 : x - m.ink_w;
    return {static_cast<int>(std::lround(ink_left)) - m.ink_x0, static_cast<int>(std::lround(base_y)) - m.baseline};
  }

  // A conservative pixel box of everything a primitive (and its halo) may touch.
  cv::Rect bounds(const Primitive& p, const dsl::HudPalette& pal, double scale) {
    const int hw = px_width(pal.halo_width, scale);
    const double pad = px_width(p.style.width, scale) / 2.0 + hw + 3.0;
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    auto grow = [&](double x, double y) {
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
    };
    switch (p.kind) {
      case PrimKind::line:
      case PrimKind::polyline:
      case PrimKind::polygon:
        for (Vec2 v : p.points) grow(v.x * scale, v.y * scale);
        break;
      case PrimKind::arc:
        for (Vec2 v : arc_points(p, scale)) grow(v.x * scale, v.y * scale);
        break;
      case PrimKind::circle:
        grow((p.center.x - p.radius) * scale, (p.center.y - p.radius) * scale);
        grow((p.center.x + p.radius) * scale, (p.center.y + p.radius) * scale);
        break;
      case PrimKind::text: {
        int em_px = std::max(4, static_cast<int>(std::lround(p.em * scale)));
        const TextMask& m = text(p.text, em_px, p.style.halo ? hw : 0);
        cv::Point o = text_origin(p, m, scale, em_px);
        return {o.x - 1, o.y - 1, m.fill.cols + 2, m.fill.rows + 2};
      }
      case PrimKind::image: {
        int h = std::max(1, static_cast<int>(std::lround(p.em * scale)));
        const cv::Mat& sp = sprite(p.text, h);
        grow(p.center.x * scale - sp.cols / 2.0, p.center.y * scale - sp.rows / 2.0);
        grow(p.center.x * scale + sp.cols / 2.0, p.center.y * scale + sp.rows / 2.0);
        break;
      }
    }
    if (x1 < x0) return {};
    int ix0 = static_cast<int>(std::floor(x0 - pad)), iy0 = static_cast<int>(std::floor(y0 - pad));
    int ix1 = static_cast<int>(std::ceil(x1 + pad)), iy1 = static_cast<int>(std::ceil(y1 + pad));
    return {ix0, iy0, ix1 - ix0 + 1, iy1 - iy0 + 1};
  }

  void draw_halo(const Primitive& p, const dsl::HudPalette& pal, cv::Mat& c, double scale) {
    const int hw = px_width(pal.halo_width, scale);
    const cv::Scalar col = premul(pal.halo, pal.halo_alpha * p.style.alpha);
    const int w = px_width(p.style.width, scale) + 2 * hw;
    switch (p.kind) {
      case PrimKind::line:
        cv::line(c, fixp(p.points[0], scale), fixp(p.points[1], scale), col, w, cv::LINE_AA, kShift);
        break;
      case PrimKind::polyline:
      case PrimKind::arc: {
        const std::vector<cv::Point> pts = fixed_points(p, scale);
        cv::polylines(c, pts, p.closed, col, w, cv::LINE_AA, kShift);
        break;
      }
      case PrimKind::polygon: {
        const std::vector<cv::Point> pts = fixed_points(p, scale);
        cv::fillPoly(c, std::vector<std::vector<cv::Point>>{pts}, col, cv::LINE_AA, kShift);
        cv::polylines(c, pts, true, col, 2 * hw, cv::LINE_AA, kShift);
        break;
      }
      case PrimKind::circle: {
        int r = static_cast<int>(std::lround(p.radius * scale * kOne));
        if (p.filled)
          cv::circle(c, fixp(p.center, scale), r + hw * static_cast<int>(kOne), col, -1, cv::LINE_AA, kShift);
        else
          cv::circle(c, fixp(p.center, scale), r, col, w, cv::LINE_AA, kShift);
        break;
      }
      case PrimKind::text: {
        int em_px = std::max(4, static_cast<int>(std::lround(p.em * scale)));
        const TextMask& m = text(p.text, em_px, hw);
        cv::Point o = text_origin(p, m, scale, em_px);
        blend_mask(c, m.halo, o.x, o.y, pal.halo, pal.halo_alpha * p.style.alpha);
        break;
      }
      case PrimKind::image: {
        int h = std::max(1, static_cast<int>(std::lround(p.em * scale)));
        const cv::Mat& m = sprite_halo(p.text, h, hw);
        if (m.empty()) break;
        blend_mask(c, m, static_cast<int>(std::lround(p.center.x * scale - m.cols / 2.0)),
                   static_cast<int>(std::lround(p.center.y * scale - m.rows / 2.0)), pal.halo, pal.halo_alpha);
        break;
      }
    }
  }

  void draw_fill(const Primitive& p, const dsl::HudPalette& pal, cv::Mat& c, double scale) {
    const cv::Scalar col = premul(p.style.color, p.style.alpha);
    const int w = px_width(p.style.width, scale);
    switch (p.kind) {
      case PrimKind::line:
        cv::line(c, fixp(p.points[0], scale), fixp(p.points[1], scale), col, w, cv::LINE_AA, kShift);
        break;
      case PrimKind::polyline:
      case PrimKind::arc: {
        const std::vector<cv::Point> pts = fixed_points(p, scale);
        cv::polylines(c, pts, p.closed, col, w, cv::LINE_AA, kShift);
        break;
      }
      case PrimKind::polygon: {
        const std::vector<cv::Point> pts = fixed_points(p, scale);
        cv::fillPoly(c, std::vector<std::vector<cv::Point>>{pts}, col, cv::LINE_AA, kShift);
        break;
      }
      case PrimKind::circle: {
        int r = static_cast<int>(std::lround(p.radius * scale * kOne));
        cv::circle(c, fixp(p.center, scale), r, col, p.filled ? -1 : w, cv::LINE_AA, kShift);
        break;
      }
      case PrimKind::text: {
        int hw = p.style.halo ? px_width(pal.halo_width, scale) : 0;
        int em_px = std::max(4, static_cast<int>(std::lround(p.em * scale)));
        const TextMask& m = text(p.text, em_px, hw);
        cv::Point o = text_origin(p, m, scale, em_px);
        blend_mask(c, m.fill, o.x, o.y, p.style.color, p.style.alpha);
        break;
      }
      case PrimKind::image: {
        int h = std::max(1, static_cast<int>(std::lround(p.em * scale)));
        const cv::Mat& s = sprite(p.text, h);
        if (s.empty()) break;
        blend_sprite(c, s, static_cast<int>(std::lround(p.center.x * scale - s.cols / 2.0)),
                     static_cast<int>(std::lround(p.center.y * scale - s.rows / 2.0)));
        break;
      }
    }
  }

  // A translucent backdrop: drawn as a mask, then blended, so it darkens what lies below correctly.
  void draw_backdrop(const Primitive& p, cv::Mat& c, double scale) {
    if (p.style.alpha >= 1.0) return draw_fill(p, {}, c, scale);
    // Bounding box of the shape in pixels.
    double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
    auto grow = [&](Vec2 v) {
      x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
    };
    if (p.kind == PrimKind::circle) {
      grow({p.center.x - p.radius, p.center.y - p.radius});
      grow({p.center.x + p.radius, p.center.y + p.radius});
    } else {
      for (Vec2 v : p.points) grow(v);
    }
    int ix0 = static_cast<int>(std::floor(x0 * scale)) - 2, iy0 = static_cast<int>(std::floor(y0 * scale)) - 2;
    int ix1 = static_cast<int>(std::ceil(x1 * scale)) + 2, iy1 = static_cast<int>(std::ceil(y1 * scale)) + 2;
    if (ix1 <= ix0 || iy1 <= iy0) return;
    cv::Mat mask(iy1 - iy0, ix1 - ix0, CV_8UC1, cv::Scalar(0));
    Vec2 off{-ix0 / scale, -iy0 / scale};
    auto shifted = [&](Vec2 v) { return fixp({v.x + off.x, v.y + off.y}, scale); };
    if (p.kind == PrimKind::circle) {
      cv::circle(mask, shifted(p.center), static_cast<int>(std::lround(p.radius * scale * kOne)), 255, -1, cv::LINE_AA,
                 kShift);
    } else {
      std::vector<cv::Point> pts;
      for (Vec2 v : p.points) pts.push_back(shifted(v));
      cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{pts}, 255, cv::LINE_AA, kShift);
    }
    blend_mask(c, mask, ix0, iy0, p.style.color, p.style.alpha);
  }
};

Rasterizer::Rasterizer(std::string font_path) : impl_(std::make_unique<Impl>()) {
  impl_->ft = cv::freetype::createFreeType2();
  try {
    impl_->ft->loadFontData(font_path, 0);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot load the HUD font '" + font_path + "' (install fonts-dejavu-core)");
  }
}
Rasterizer::~Rasterizer() = default;

namespace {
// Reads a HUD image; empty with `why` set when it cannot be read.
cv::Mat read_hud_image(const std::string& path, std::string& why) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    why = "no such file";
    return {};
  }
  if (!std::filesystem::is_regular_file(path, ec)) {
    why = "not a regular file";
    return {};
  }
  if (std::filesystem::file_size(path, ec) == 0) {
    why = "the file is empty";
    return {};
  }
  cv::Mat img;
  try {
    img = hudsim::image::read(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    img.release();
  }
  if (img.empty()) why = "not an image OpenCV can decode (PNG, JPEG, BMP, ...)";
  return img;
}
}  // namespace

std::string image_problem(const std::string& path) {
  std::string why;
  read_hud_image(path, why);
  return why;
}

void Rasterizer::preload_image(const std::string& path) {
  if (impl_->images.count(path)) return;
  std::string why;
  cv::Mat img = read_hud_image(path, why);
  if (img.empty()) throw std::runtime_error("cannot read HUD image '" + path + "': " + why);
  if (img.channels() == 1) cv::cvtColor(img, img, cv::COLOR_GRAY2BGRA);
  if (img.channels() == 3) cv::cvtColor(img, img, cv::COLOR_BGR2BGRA);
  if (img.depth() != CV_8U) img.convertTo(img, CV_8U, 1.0 / 257.0);
  impl_->images.emplace(path, img);
}

void Rasterizer::draw(const DrawList& list, const dsl::HudPalette& pal, cv::Mat& canvas, std::vector<cv::Rect>* touched) {
  CV_Assert(canvas.type() == CV_8UC4);
  const double scale = canvas.rows;
  if (touched) {
    // One box per gauge: the union of its primitives' boxes.
    std::map<int, cv::Rect> by_gauge;
    const cv::Rect all(0, 0, canvas.cols, canvas.rows);
    for (const auto& p : list.prims) {
      cv::Rect r = impl_->bounds(p, pal, scale) & all;
      if (r.empty()) continue;
      auto [it, fresh] = by_gauge.emplace(p.gauge, r);
      if (!fresh) it->second |= r;
    }
    for (const auto& [g, r] : by_gauge) touched->push_back(r);
  }
  for (const auto& p : list.prims)
    if (p.style.backdrop) impl_->draw_backdrop(p, canvas, scale);
  for (const auto& p : list.prims)
    if (!p.style.backdrop && p.style.halo && pal.halo_alpha > 0) impl_->draw_halo(p, pal, canvas, scale);
  for (const auto& p : list.prims)
    if (!p.style.backdrop) impl_->draw_fill(p, pal, canvas, scale);
}

// ---- HudRenderer ----------------------------------------------------------------------------------

HudRenderer::HudRenderer(const HudModel& model, std::string font_path) : model_(&model), raster_(std::move(font_path)) {
  for (const auto& g : model.layout().gauges) {
    if (auto* im = std::get_if<dsl::ImageDesc>(&g.body)) raster_.preload_image(im->path);
    if (auto* b = std::get_if<dsl::BannerDesc>(&g.body); b && !b->image.empty()) raster_.preload_image(b->image);
  }
}

const cv::Mat& HudRenderer::render(const FrameInput& in, cv::Size size) {
  if (size.width < 1 || size.height < 1 || size.width > 16384 || size.height > 16384)
    throw std::invalid_argument("HUD size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                                " is outside 1x1..16384x16384");
  const dsl::HudLayout& L = model_->layout();
  const double aspect = double(size.width) / size.height;
  std::vector<std::uint8_t> vis(model_->gauge_count());
  for (std::size_t i = 0; i < vis.size(); ++i)
    vis[i] = in.visible.size() != vis.size() ? L.gauges[i].visible : in.visible[i] != 0;
  if (cache_enabled_) {
    if (!cache_valid_ || static_layer_.size() != size || vis != cached_visible_) {
      static_layer_.create(size, CV_8UC4);
      static_layer_.setTo(cv::Scalar::all(0));
      list_.clear();
      build_static(*model_, aspect, vis, list_);
      raster_.draw(list_, L.palette, static_layer_);
      cached_visible_ = vis;
      cache_valid_ = true;
      ++static_builds_;
    }
    // Restore only what the moving parts of the last frame touched (all of it after a rebuild).
    if (frame_.size() != size || static_builds_ != restored_build_) {
      static_layer_.copyTo(frame_);
      restored_build_ = static_builds_;
    } else {
      for (const cv::Rect& r : touched_) static_layer_(r).copyTo(frame_(r));
    }
  } else {
    frame_.create(size, CV_8UC4);
    frame_.setTo(cv::Scalar::all(0));
    list_.clear();
    build_static(*model_, aspect, vis, list_);
    raster_.draw(list_, L.palette, frame_);
    ++static_builds_;
    restored_build_ = -1;
  }
  list_.clear();
  build_dynamic(*model_, aspect, in, list_);
  touched_.clear();
  raster_.draw(list_, L.palette, frame_, cache_enabled_ ? &touched_ : nullptr);
  return frame_;
}

// ---- composition ----------------------------------------------------------------------------------

cv::Rect hud_area(const dsl::HudViewing& v, cv::Size view) {
  cv::Rect r(static_cast<int>(std::lround(v.area_in_view.x * view.width)),
             static_cast<int>(std::lround(v.area_in_view.y * view.height)),
             static_cast<int>(std::lround(v.area_in_view.w * view.width)),
             static_cast<int>(std::lround(v.area_in_view.h * view.height)));
  return r & cv::Rect(0, 0, view.width, view.height);
}

void composite_over(const cv::Mat& hud, cv::Mat& view, cv::Rect area) {
  CV_Assert(hud.type() == CV_8UC4 && (view.type() == CV_8UC3 || view.type() == CV_8UC4));
  area &= cv::Rect(0, 0, view.cols, view.rows);
  if (area.empty()) return;
  cv::Mat layer = hud;
  if (hud.size() != area.size()) cv::resize(hud, layer, area.size(), 0, 0, cv::INTER_AREA);
  const int n = view.channels();
  constexpr std::uint64_t kAlphas = 0xFF000000FF000000ull;  // alpha bytes of two BGRA pixels
  for (int y = 0; y < area.height; ++y) {
    const std::uint8_t* s = layer.ptr<std::uint8_t>(y);
    std::uint8_t* d = view.ptr<std::uint8_t>(area.y + y) + n * area.x;
    int x = 0;
    while (x < area.width) {
      // Most of a HUD is transparent: skip 8 transparent pixels at a time.
      if (x + 8 <= area.width) {
        std::uint64_t w[4];
        std::memcpy(w, s, sizeof w);
        if (((w[0] | w[1] | w[2] | w[3]) & kAlphas) == 0) {
          x += 8, s += 32, d += 8 * n;
          continue;
        }
      }
      const int a = s[3];
      if (a != 0) {
        const int inv = 255 - a;
        for (int k = 0; k < 3; ++k) d[k] = static_cast<std::uint8_t>(std::min(255, s[k] + (d[k] * inv + 127) / 255));
        if (n == 4) d[3] = static_cast<std::uint8_t>(std::min(255, a + (d[3] * inv + 127) / 255));
      }
      ++x, s += 4, d += n;
    }
  }
}

cv::Mat unpremultiply(const cv::Mat& premul) {
  CV_Assert(premul.type() == CV_8UC4);
  cv::Mat out(premul.size(), CV_8UC4);
  for (int y = 0; y < premul.rows; ++y)
    for (int x = 0; x < premul.cols; ++x) {
      cv::Vec4b p = premul.at<cv::Vec4b>(y, x);
      cv::Vec4b q{0, 0, 0, 0};
      if (p[3] > 0)
        for (int k = 0; k < 3; ++k) q[k] = static_cast<uchar>(std::min(255, (p[k] * 255 + p[3] / 2) / p[3]));
      q[3] = p[3];
      out.at<cv::Vec4b>(y, x) = q;
    }
  return out;
}

}  // namespace hudsim::hud
