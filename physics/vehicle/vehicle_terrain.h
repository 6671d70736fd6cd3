// Rigid ground for the tires (and anything else that touches the ground): height, normal and
// surface queries behind a small interface that the deformable sand field implements as well.
// World frame W: z up. All queries are const, allocation-free and thread-compatible.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dsl/desc_world.h"

namespace hudsim::physics::vehicle {

// The surface under a point of the ground.
struct SurfaceMaterial {
  double friction = 1.0;            // scale on a tire's mu_s, mu_c (Canudas-de-Wit's 1/theta)
  double rolling_resistance = 1.0;  // scale on a tire's rolling-resistance coefficient
};

class Terrain {
 public:
  virtual ~Terrain() = default;
  // Ground height h(x, y) in m.
  virtual double height(double x, double y) const = 0;
  // Upward unit normal of the ground at (x, y): n ~ (-dh/dx, -dh/dy, 1).
  virtual Eigen::Vector3d normal(double x, double y) const = 0;
  virtual SurfaceMaterial material(double x, double y) const = 0;
  // An upper bound of height() everywhere (infinity when there is none, as on a slope).
  virtual double max_height() const { return std::numeric_limits<double>::infinity(); }
  // Height and normal in one query (what the tires ask per disc); override when cheaper.
  virtual void sample(double x, double y, double& h, Eigen::Vector3d& n) const {
    h = height(x, y);
    n = normal(x, y);
  }
};

// Friction regions shared by the rigid terrains: axis-aligned rectangles, later ones win.
class SurfaceMap {
 public:
  SurfaceMap() = default;
  explicit SurfaceMap(const dsl::TerrainDesc& desc);
  SurfaceMaterial at(double x, double y) const;

 private:
  struct Region {
    double x_min, x_max, y_min, y_max;
    SurfaceMaterial material;
  };
  SurfaceMaterial default_;
  std::vector<Region> regions_;
};

// Flat, slope, bumps, undulations: closed-form height and gradient.
class AnalyticTerrain final : public Terrain {
 public:
  explicit AnalyticTerrain(const dsl::TerrainDesc& desc);
  double height(double x, double y) const override;
  Eigen::Vector3d normal(double x, double y) const override;
  SurfaceMaterial material(double x, double y) const override { return surface_.at(x, y); }
  void sample(double x, double y, double& h, Eigen::Vector3d& n) const override;
  double max_height() const override;

 private:
  // gradient = false: h only (dh_dx, dh_dy left 0); the same h either way.
  void height_and_gradient(double x, double y, double& h, double& dh_dx, double& dh_dy, bool gradient = true) const;
  dsl::TerrainDesc desc_;
  SurfaceMap surface_;
  double slope_gx_ = 0.0, slope_gy_ = 0.0;  // gradient of the slope part
};

// A regular grid of heights, bilinear between samples, clamped at the edges.
class HeightFieldTerrain final : public Terrain {
 public:
  // heights[j * nx + i] is the height at x = x0 + i dx, y = y0 + j dy.
  HeightFieldTerrain(int nx, int ny, double x0, double y0, double dx, double dy, std::vector<double> heights,
                     SurfaceMap surface);
  double height(double x, double y) const override;
  Eigen::Vector3d normal(double x, double y) const override;
  SurfaceMaterial material(double x, double y) const override { return surface_.at(x, y); }
  void sample(double x, double y, double& h, Eigen::Vector3d& n) const override;
  double max_height() const override { return max_height_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }

 private:
  double sample(int i, int j) const;
  void height_and_gradient(double x, double y, double& h, double& dh_dx, double& dh_dy) const;
  int nx_, ny_;
  double x0_, y0_, dx_, dy_;
  std::vector<double> heights_;
  double max_height_;
  SurfaceMap surface_;
};

// Builds the terrain a description asks for. A height map is read with OpenCV (8- or 16-bit grey
// PNG). Throws std::runtime_error with the file name and the reason on bad input.
std::unique_ptr<Terrain> make_terrain(const dsl::TerrainDesc& desc);

}  // namespace hudsim::physics::vehicle
