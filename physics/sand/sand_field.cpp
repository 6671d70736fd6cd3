#include "physics/sand/sand_field.h"
#include "physics/physics_build_error.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "hud/image/image_file.h"
#include <stdexcept>

namespace hudsim::physics::sand {

namespace {

std::string at(const std::string& file, const dsl::SourceRef& w) {
  if (w.line > 0) return fmt::format("{}:{}:{}: ", w.file.empty() ? file : w.file, w.line, w.column);
  return file + ": ";
}

// Height of a pile above the ground at (x, y) (dsl/desc_world.h gives the shapes).
struct PileShape {
  const dsl::SandPileDesc& d;
  cv::Mat image;  // CV_64F in 0..1 for heightmaps
  double operator()(double x, double y) const {
    const double hx = d.size_x / 2, hy = d.size_y / 2, dx = x - d.x, dy = y - d.y;
    if (std::abs(dx) > hx || std::abs(dy) > hy) return 0.0;
    switch (d.shape) {
      case dsl::SandPileDesc::Shape::cone:
        return d.height * std::max(0.0, 1.0 - std::sqrt((dx / hx) * (dx / hx) + (dy / hy) * (dy / hy)));
      case dsl::SandPileDesc::Shape::ridge:
        return d.height * std::max(0.0, std::min(1.0 - std::abs(dy) / hy, (hx - std::abs(dx)) / hy));
      case dsl::SandPileDesc::Shape::heightmap: {
        const int cols = image.cols, rows = image.rows;
        const int c = std::clamp(static_cast<int>((dx + hx) / d.size_x * cols), 0, cols - 1);
        const int r = std::clamp(static_cast<int>((hy - dy) / d.size_y * rows), 0, rows - 1);
        return d.height * image.at<double>(r, c);
      }
    }
    return 0.0;
  }
};

}  // namespace

FieldState make_field_state(const SandModel& m, const dsl::SandFieldDesc& desc, const std::string& world_file) {
  FieldState f;
  const std::size_t n = m.cells();
  f.q.assign(n, 0);
  f.moved.assign(n, 0);
  f.spilled.assign(n, 0);
  f.is_active.assign(n, 0);
  f.active.reserve(n);
  f.next.reserve(n);
  for (const auto& p : desc.piles) {
    PileShape shape{p, {}};
    if (p.shape == dsl::SandPileDesc::Shape::heightmap) {
      cv::Mat img = hudsim::image::read(p.heightmap_file, cv::IMREAD_GRAYSCALE | cv::IMREAD_ANYDEPTH);
      if (img.empty())
        throw physics::build_error(p.where, "heightmap",
                                   fmt::format("pile '{}': cannot read the height map '{}': missing, unreadable or not "
                                               "an image", p.name, p.heightmap_file),
                                   "E044");
      const double white = img.depth() == CV_16U ? 65535.0 : 255.0;
      img.convertTo(shape.image, CV_64F, 1.0 / white);
    }
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const double h = shape(m.x0 + (i + 0.5) * m.cell, m.y0 + (j + 0.5) * m.cell);
        if (h <= 0.0) continue;
        const std::size_t c = static_cast<std::size_t>(m.cell_index(i, j));
        const double q = std::floor(h * m.quanta_per_m);
        if (q + f.q[c] > 2.0e9)
          throw std::invalid_argument(at(world_file, p.where) + fmt::format("pile '{}': a cell would hold more than "
                                                                            "2e9 quanta (lower the pile)", p.name));
        f.q[c] += static_cast<std::int32_t>(q);
      }
  }
  for (std::size_t c = 0; c < n; ++c) {
    f.total += f.q[c];
    if (f.q[c] > 0) mark_active(f, static_cast<int>(c));  // an authored slope steeper than repose slumps
    f.max_surface = std::max(f.max_surface, cell_height(m, f, static_cast<int>(c)));
  }
  return f;
}

double surface_height(const SandModel& m, const FieldState& f, double x, double y) {
  const double fx = (x - m.x0) * m.inv_cell - 0.5, fy = (y - m.y0) * m.inv_cell - 0.5;
  if (!(fx >= -0.5 && fy >= -0.5 && fx <= m.nx - 0.5 && fy <= m.ny - 0.5)) return m.terrain->height(x, y);
  const int i0 = std::clamp(static_cast<int>(std::floor(fx)), 0, m.nx - 1), j0 = std::clamp(static_cast<int>(std::floor(fy)), 0, m.ny - 1);
  const int i1 = std::min(i0 + 1, m.nx - 1), j1 = std::min(j0 + 1, m.ny - 1);
  const double tx = std::clamp(fx - i0, 0.0, 1.0), ty = std::clamp(fy - j0, 0.0, 1.0);
  const double h00 = cell_height(m, f, m.cell_index(i0, j0)), h10 = cell_height(m, f, m.cell_index(i1, j0));
  const double h01 = cell_height(m, f, m.cell_index(i0, j1)), h11 = cell_height(m, f, m.cell_index(i1, j1));
  return (1 - ty) * ((1 - tx) * h00 + tx * h10) + ty * ((1 - tx) * h01 + tx * h11);
}

void mark_active(FieldState& f, int c) {
  std::uint8_t& a = f.is_active[static_cast<std::size_t>(c)];
  if (a) return;
  a = 1;
  f.active.push_back(c);
}

std::int32_t take_from_cell(const SandModel& m, FieldState& f, int c, std::int32_t want) {
  const std::size_t k = static_cast<std::size_t>(c);
  const std::int32_t t = std::min(want, f.q[k]);
  if (t <= 0) return 0;
  const std::int32_t ts = std::min(t, f.spilled[k]);
  const std::int32_t tm = std::min(t - ts, f.moved[k]);
  f.spilled[k] -= ts, f.moved[k] -= tm, f.q[k] -= t;
  f.total_spilled -= ts, f.total_moved -= tm, f.total -= t;
  // c lost sand: it and its neighbours may now be too steep.
  mark_active(f, c);
  const int i = c % m.nx, j = c / m.nx;
  if (i > 0) mark_active(f, c - 1);
  if (i + 1 < m.nx) mark_active(f, c + 1);
  if (j > 0) mark_active(f, c - m.nx);
  if (j + 1 < m.ny) mark_active(f, c + m.nx);
  return t;
}

void deposit_in_cell(const SandModel& m, FieldState& f, int c, std::int32_t q) {
  const std::size_t k = static_cast<std::size_t>(c);
  f.q[k] += q;
  f.total += q;
  if (m.in_zone[k]) f.moved[k] += q, f.total_moved += q;
  else f.spilled[k] += q, f.total_spilled += q;
  f.max_surface = std::max(f.max_surface, cell_height(m, f, c));
  mark_active(f, c);
}

namespace {
// Moves t quanta from cell a to cell b, the tags on top first.
void transfer(FieldState& f, std::size_t a, std::size_t b, std::int32_t t) {
  const std::int32_t ts = std::min(t, f.spilled[a]);
  const std::int32_t tm = std::min(t - ts, f.moved[a]);
  f.q[a] -= t, f.spilled[a] -= ts, f.moved[a] -= tm;
  f.q[b] += t, f.spilled[b] += ts, f.moved[b] += tm;
}
}  // namespace

Quanta relax_field(const SandModel& m, FieldState& f) {
  if (f.active.empty()) return 0;
  f.next.clear();
  // During the pass the flags say "on the next list".
  for (const int c : f.active) f.is_active[static_cast<std::size_t>(c)] = 0;
  auto keep = [&f](int c) {
    std::uint8_t& a = f.is_active[static_cast<std::size_t>(c)];
    if (!a) a = 1, f.next.push_back(c);
  };
  Quanta moved = 0;
  const double limit_q = m.tan_repose * m.cell * m.quanta_per_m;  // allowed difference, quanta
  for (const int c : f.active) {
    const int i = c % m.nx, j = c / m.nx;
    bool any = false;
    const int nb[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& ij : nb) {
      if (ij[0] < 0 || ij[1] < 0 || ij[0] >= m.nx || ij[1] >= m.ny) continue;
      const int n = m.cell_index(ij[0], ij[1]);
      const std::size_t ck = static_cast<std::size_t>(c), nk = static_cast<std::size_t>(n);
      const double excess = (m.base[ck] - m.base[nk]) * m.quanta_per_m + f.q[ck] - f.q[nk] - limit_q;
      if (excess < 4.0) continue;
      const std::int32_t t = std::min(static_cast<std::int32_t>(excess * 0.25), f.q[ck]);
      if (t <= 0) continue;
      transfer(f, ck, nk, t);
      moved += t;
      any = true;
    }
    // c lost sand: its uphill neighbours may now be too steep, its downhill ones got sand.
    if (any) {
      keep(c);
      for (const auto& ij : nb)
        if (ij[0] >= 0 && ij[1] >= 0 && ij[0] < m.nx && ij[1] < m.ny) keep(m.cell_index(ij[0], ij[1]));
    }
  }
  std::swap(f.active, f.next);
  return moved;
}

}  // namespace hudsim::physics::sand
