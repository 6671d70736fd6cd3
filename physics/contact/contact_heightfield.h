// Terrain as a height field z = h(x, y) in the world frame (Z up), the interface the contact
// model tests box corners and force points against. The vehicle/terrain helpers (sand field,
// tire discs) can implement it too.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace hudsim::physics::contact {

class HeightField {
 public:
  virtual ~HeightField() = default;
  // Terrain height at (x, y), m. Must not allocate.
  virtual double height(double x, double y) const = 0;
  // Unit upward surface normal at (x, y). Must not allocate.
  virtual Eigen::Vector3d normal(double x, double y) const = 0;
  // An upper bound of height() over the whole field (infinity when there is none): a point above
  // it cannot touch, so its height query is skipped.
  virtual double max_height() const { return std::numeric_limits<double>::infinity(); }
};

// The plane z = z0 + sx x + sy y (flat ground when sx = sy = 0, a slope otherwise).
class PlaneHeightField final : public HeightField {
 public:
  explicit PlaneHeightField(double z0 = 0.0, double slope_x = 0.0, double slope_y = 0.0);
  double height(double x, double y) const override;
  Eigen::Vector3d normal(double x, double y) const override;
  double max_height() const override;

 private:
  double z0_, sx_, sy_;
  Eigen::Vector3d n_;
};

// A regular grid of heights, bilinear between nodes; outside the grid the border height holds.
// Node (i, j) is at (x0 + i dx, y0 + j dy), heights stored row-major: heights[j * nx + i].
class GridHeightField final : public HeightField {
 public:
  GridHeightField(double x0, double y0, double dx, double dy, int nx, int ny, std::vector<double> heights);
  double height(double x, double y) const override;
  Eigen::Vector3d normal(double x, double y) const override;  // of the bilinear patch
  double max_height() const override;  // the highest node
  double& at(int i, int j) { return h_[static_cast<std::size_t>(j) * nx_ + i]; }

 private:
  // Cell indices and local coordinates in [0, 1].
  void locate(double x, double y, int& i, int& j, double& u, double& v) const;
  double x0_, y0_, dx_, dy_;
  int nx_, ny_;
  std::vector<double> h_;
};

}  // namespace hudsim::physics::contact
