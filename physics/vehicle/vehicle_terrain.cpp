#include "physics/vehicle/vehicle_terrain.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include "hud/image/image_file.h"

#include "physics/physics_build_error.h"
#include "physics/vehicle/vehicle_trig.h"

namespace hudsim::physics::vehicle {

namespace {
constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d normal_from_gradient(double dh_dx, double dh_dy) {
  return Eigen::Vector3d(-dh_dx, -dh_dy, 1.0).normalized();
}
}  // namespace

SurfaceMap::SurfaceMap(const dsl::TerrainDesc& desc)
    : default_{desc.friction, desc.rolling_resistance} {
  for (const auto& r : desc.regions) {
    regions_.push_back({r.x_min, r.x_max, r.y_min, r.y_max, {r.friction, r.rolling_resistance}});
  }
}

SurfaceMaterial SurfaceMap::at(double x, double y) const {
  for (auto it = regions_.rbegin(); it != regions_.rend(); ++it) {
    if (x >= it->x_min && x <= it->x_max && y >= it->y_min && y <= it->y_max) return it->material;
  }
  return default_;
}

AnalyticTerrain::AnalyticTerrain(const dsl::TerrainDesc& desc) : desc_(desc), surface_(desc) {
  if (desc.kind == dsl::TerrainDesc::Kind::slope) {
    if (!(std::abs(desc.slope_angle) < 0.5 * kPi)) {
      throw std::runtime_error(fmt::format("terrain: slope angle {} rad is not in (-pi/2, pi/2)", desc.slope_angle));
    }
    const double t = std::tan(desc.slope_angle);
    slope_gx_ = t * std::cos(desc.slope_heading);
    slope_gy_ = t * std::sin(desc.slope_heading);
  }
  if (desc.kind == dsl::TerrainDesc::Kind::bumps && !(desc.bump_length > 0.0 && desc.bump_spacing > 0.0)) {
    throw std::runtime_error("terrain: bump_length and bump_spacing must be positive");
  }
  if (desc.kind == dsl::TerrainDesc::Kind::undulations && !(desc.wavelength_x > 0.0 && desc.wavelength_y > 0.0)) {
    throw std::runtime_error("terrain: undulation wavelengths must be positive");
  }
}

void AnalyticTerrain::height_and_gradient(double x, double y, double& h, double& dh_dx, double& dh_dy,
                                          bool gradient) const {
  h = desc_.height;
  dh_dx = 0.0;
  dh_dy = 0.0;
  switch (desc_.kind) {
    case dsl::TerrainDesc::Kind::flat:
    case dsl::TerrainDesc::Kind::heightmap:
      break;
    case dsl::TerrainDesc::Kind::slope:
      h += slope_gx_ * x + slope_gy_ * y;
      dh_dx = slope_gx_;
      dh_dy = slope_gy_;
      break;
    case dsl::TerrainDesc::Kind::bumps: {
      const double u = x - desc_.bump_start;
      if (u >= 0.0) {
        const double local = u - std::floor(u / desc_.bump_spacing) * desc_.bump_spacing;
        if (local < desc_.bump_length) {
          const double k = 2.0 * kPi / desc_.bump_length;
          h += 0.5 * desc_.bump_height * (1.0 - std::cos(k * local));
          if (gradient) dh_dx = 0.5 * desc_.bump_height * k * std::sin(k * local);
        }
      }
      break;
    }
    case dsl::TerrainDesc::Kind::undulations: {
      const double kx = 2.0 * kPi / desc_.wavelength_x, ky = 2.0 * kPi / desc_.wavelength_y;
      double sx, cx, sy, cy;
      sincos_terrain(kx * x, sx, cx);
      sincos_terrain(ky * y, sy, cy);
      h += desc_.amplitude * sx * sy;
      if (gradient) {
        dh_dx = desc_.amplitude * kx * cx * sy;
        dh_dy = desc_.amplitude * ky * sx * cy;
      }
      break;
    }
  }
}

double AnalyticTerrain::max_height() const {
  switch (desc_.kind) {
    case dsl::TerrainDesc::Kind::flat:
    case dsl::TerrainDesc::Kind::heightmap: return desc_.height;
    case dsl::TerrainDesc::Kind::bumps: return desc_.height + std::max(0.0, desc_.bump_height);
    case dsl::TerrainDesc::Kind::undulations: return desc_.height + std::abs(desc_.amplitude);
    case dsl::TerrainDesc::Kind::slope:
      if (slope_gx_ == 0.0 && slope_gy_ == 0.0) return desc_.height;
      break;
  }
  return std::numeric_limits<double>::infinity();
}

double AnalyticTerrain::height(double x, double y) const {
  double h, gx, gy;
  height_and_gradient(x, y, h, gx, gy, /*gradient=*/false);  // the same h, without the gradient
  return h;
}

Eigen::Vector3d AnalyticTerrain::normal(double x, double y) const {
  double h, gx, gy;
  height_and_gradient(x, y, h, gx, gy);
  return normal_from_gradient(gx, gy);
}

void AnalyticTerrain::sample(double x, double y, double& h, Eigen::Vector3d& n) const {
  double gx, gy;
  height_and_gradient(x, y, h, gx, gy);
  n = normal_from_gradient(gx, gy);
}

HeightFieldTerrain::HeightFieldTerrain(int nx, int ny, double x0, double y0, double dx, double dy,
                                       std::vector<double> heights, SurfaceMap surface)
    : nx_(nx), ny_(ny), x0_(x0), y0_(y0), dx_(dx), dy_(dy), heights_(std::move(heights)), max_height_(0.0), surface_(std::move(surface)) {
  if (nx < 2 || ny < 2 || !(dx > 0.0) || !(dy > 0.0) ||
      heights_.size() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny)) {
    throw std::runtime_error(fmt::format("terrain: height field needs at least 2x2 samples and positive spacing "
                                         "(got {}x{}, dx {}, dy {}, {} values)",
                                         nx, ny, dx, dy, heights_.size()));
  }
  max_height_ = *std::max_element(heights_.begin(), heights_.end());
}

double HeightFieldTerrain::sample(int i, int j) const {
  i = std::clamp(i, 0, nx_ - 1);
  j = std::clamp(j, 0, ny_ - 1);
  return heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)];
}

void HeightFieldTerrain::height_and_gradient(double x, double y, double& h, double& dh_dx, double& dh_dy) const {
  // Clamp to the grid: outside it the edge heights continue flat.
  const double u = std::clamp((x - x0_) / dx_, 0.0, static_cast<double>(nx_ - 1));
  const double v = std::clamp((y - y0_) / dy_, 0.0, static_cast<double>(ny_ - 1));
  const int i = std::min(static_cast<int>(u), nx_ - 2);
  const int j = std::min(static_cast<int>(v), ny_ - 2);
  const double a = u - i, b = v - j;
  const double h00 = sample(i, j), h10 = sample(i + 1, j), h01 = sample(i, j + 1), h11 = sample(i + 1, j + 1);
  h = (1 - a) * (1 - b) * h00 + a * (1 - b) * h10 + (1 - a) * b * h01 + a * b * h11;
  const bool inside_x = (x - x0_) / dx_ > 0.0 && (x - x0_) / dx_ < nx_ - 1;
  const bool inside_y = (y - y0_) / dy_ > 0.0 && (y - y0_) / dy_ < ny_ - 1;
  dh_dx = inside_x ? ((1 - b) * (h10 - h00) + b * (h11 - h01)) / dx_ : 0.0;
  dh_dy = inside_y ? ((1 - a) * (h01 - h00) + a * (h11 - h10)) / dy_ : 0.0;
}

double HeightFieldTerrain::height(double x, double y) const {
  double h, gx, gy;
  height_and_gradient(x, y, h, gx, gy);
  return h;
}

Eigen::Vector3d HeightFieldTerrain::normal(double x, double y) const {
  double h, gx, gy;
  height_and_gradient(x, y, h, gx, gy);
  return normal_from_gradient(gx, gy);
}

void HeightFieldTerrain::sample(double x, double y, double& h, Eigen::Vector3d& n) const {
  double gx, gy;
  height_and_gradient(x, y, h, gx, gy);
  n = normal_from_gradient(gx, gy);
}

std::unique_ptr<Terrain> make_terrain(const dsl::TerrainDesc& desc) {
  if (desc.kind != dsl::TerrainDesc::Kind::heightmap) return std::make_unique<AnalyticTerrain>(desc);
  const cv::Mat image = hudsim::image::read(desc.heightmap_file, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  if (image.empty())
    throw build_error(desc.where, "heightmap",
                      fmt::format("terrain: cannot read the height map '{}': missing, unreadable or not an image",
                                  desc.heightmap_file),
                      "E044");
  if (image.cols < 2 || image.rows < 2) {
    throw std::runtime_error(fmt::format("{}: a height map needs at least 2x2 pixels, got {}x{}", desc.heightmap_file,
                                         image.cols, image.rows));
  }
  if (!(desc.size_x > 0.0 && desc.size_y > 0.0)) {
    throw std::runtime_error(fmt::format("{}: the height map size must be positive", desc.heightmap_file));
  }
  const double full = image.depth() == CV_16U ? 65535.0 : 255.0;
  const int nx = image.cols, ny = image.rows;
  std::vector<double> heights(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  for (int j = 0; j < ny; ++j) {
    const int row = ny - 1 - j;  // image row 0 is the +y edge
    for (int i = 0; i < nx; ++i) {
      const double g = image.depth() == CV_16U ? image.at<std::uint16_t>(row, i) : image.at<std::uint8_t>(row, i);
      heights[static_cast<std::size_t>(j) * nx + i] = desc.height + desc.heightmap_range * g / full;
    }
  }
  const double dx = desc.size_x / (nx - 1), dy = desc.size_y / (ny - 1);
  return std::make_unique<HeightFieldTerrain>(nx, ny, desc.origin_x - 0.5 * desc.size_x,
                                              desc.origin_y - 0.5 * desc.size_y, dx, dy, std::move(heights),
                                              SurfaceMap(desc));
}

}  // namespace hudsim::physics::vehicle
