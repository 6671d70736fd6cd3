#include "physics/contact/contact_heightfield.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hudsim::physics::contact {

PlaneHeightField::PlaneHeightField(double z0, double slope_x, double slope_y)
    : z0_(z0), sx_(slope_x), sy_(slope_y), n_(Eigen::Vector3d(-slope_x, -slope_y, 1.0).normalized()) {}

double PlaneHeightField::height(double x, double y) const { return z0_ + sx_ * x + sy_ * y; }
double PlaneHeightField::max_height() const {
  return sx_ == 0.0 && sy_ == 0.0 ? z0_ : std::numeric_limits<double>::infinity();
}
Eigen::Vector3d PlaneHeightField::normal(double, double) const { return n_; }

GridHeightField::GridHeightField(double x0, double y0, double dx, double dy, int nx, int ny, std::vector<double> heights)
    : x0_(x0), y0_(y0), dx_(dx), dy_(dy), nx_(nx), ny_(ny), h_(std::move(heights)) {
  if (nx < 2 || ny < 2 || !(dx > 0.0) || !(dy > 0.0))
    throw std::invalid_argument("GridHeightField: needs nx, ny >= 2 and dx, dy > 0");
  if (h_.size() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny))
    throw std::invalid_argument("GridHeightField: " + std::to_string(h_.size()) + " heights for a " +
                                std::to_string(nx) + " x " + std::to_string(ny) + " grid");
  for (double h : h_)
    if (!std::isfinite(h)) throw std::invalid_argument("GridHeightField: a height is not finite");
}

void GridHeightField::locate(double x, double y, int& i, int& j, double& u, double& v) const {
  const double fx = std::clamp((x - x0_) / dx_, 0.0, static_cast<double>(nx_ - 1));
  const double fy = std::clamp((y - y0_) / dy_, 0.0, static_cast<double>(ny_ - 1));
  i = std::min(static_cast<int>(fx), nx_ - 2);
  j = std::min(static_cast<int>(fy), ny_ - 2);
  u = fx - i;
  v = fy - j;
}

double GridHeightField::max_height() const {
  double m = -std::numeric_limits<double>::infinity();
  for (const double h : h_) m = std::max(m, h);
  return h_.empty() ? std::numeric_limits<double>::infinity() : m;
}

double GridHeightField::height(double x, double y) const {
  int i, j;
  double u, v;
  locate(x, y, i, j, u, v);
  const std::size_t k = static_cast<std::size_t>(j) * nx_ + i;
  return (1 - u) * (1 - v) * h_[k] + u * (1 - v) * h_[k + 1] + (1 - u) * v * h_[k + nx_] + u * v * h_[k + nx_ + 1];
}

Eigen::Vector3d GridHeightField::normal(double x, double y) const {
  int i, j;
  double u, v;
  locate(x, y, i, j, u, v);
  const std::size_t k = static_cast<std::size_t>(j) * nx_ + i;
  const double h00 = h_[k], h10 = h_[k + 1], h01 = h_[k + nx_], h11 = h_[k + nx_ + 1];
  const bool outside_x = (x - x0_) < 0.0 || (x - x0_) > dx_ * (nx_ - 1);
  const bool outside_y = (y - y0_) < 0.0 || (y - y0_) > dy_ * (ny_ - 1);
  const double dhdx = outside_x ? 0.0 : ((1 - v) * (h10 - h00) + v * (h11 - h01)) / dx_;
  const double dhdy = outside_y ? 0.0 : ((1 - u) * (h01 - h00) + u * (h11 - h10)) / dy_;
  return Eigen::Vector3d(-dhdx, -dhdy, 1.0).normalized();
}

}  // namespace hudsim::physics::contact
