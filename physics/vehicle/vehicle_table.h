// Piecewise-linear tables from content (torque curves, throttle maps, fuel maps). Built once,
// validated at build (std::invalid_argument naming the table), evaluated without allocation.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dsl/desc_vehicle.h"

namespace hudsim::physics::vehicle {

namespace detail {
inline void check_axis(const std::vector<double>& x, const std::string& what) {
  if (x.size() < 2) throw std::invalid_argument(what + ": a table needs at least 2 rows");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) throw std::invalid_argument(what + ": axis value is not finite");
    if (i > 0 && !(x[i] > x[i - 1])) {
      throw std::invalid_argument(what + ": axis is not strictly increasing at row " + std::to_string(i + 1));
    }
  }
}
// Index i with x[i] <= v < x[i+1] (clamped) and the weight of x[i+1].
inline void locate(const std::vector<double>& x, double v, std::size_t& i, double& w) {
  if (v <= x.front()) { i = 0; w = 0.0; return; }
  if (v >= x.back()) { i = x.size() - 2; w = 1.0; return; }
  i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin()) - 1;
  w = (v - x[i]) / (x[i + 1] - x[i]);
}
}  // namespace detail

class Table1 {
 public:
  Table1() = default;
  Table1(const dsl::Table1Desc& d, const std::string& what) : x_(d.x), y_(d.y) {
    detail::check_axis(x_, what);
    if (y_.size() != x_.size()) throw std::invalid_argument(what + ": column lengths differ");
    for (double v : y_) if (!std::isfinite(v)) throw std::invalid_argument(what + ": value is not finite");
  }
  bool empty() const { return x_.empty(); }
  double operator()(double v) const {
    std::size_t i;
    double w;
    detail::locate(x_, v, i, w);
    return (1.0 - w) * y_[i] + w * y_[i + 1];
  }
  double x_max() const { return x_.back(); }

 private:
  std::vector<double> x_, y_;
};

class Table2 {
 public:
  Table2() = default;
  Table2(const dsl::Table2Desc& d, const std::string& what) : x_(d.x), y_(d.y), v_(d.v) {
    detail::check_axis(x_, what + " (first axis)");
    detail::check_axis(y_, what + " (second axis)");
    if (v_.size() != x_.size() * y_.size()) {
      throw std::invalid_argument(what + ": expected " + std::to_string(x_.size() * y_.size()) + " values, got " +
                                  std::to_string(v_.size()));
    }
    for (double v : v_) if (!std::isfinite(v) || v < 0.0) throw std::invalid_argument(what + ": value is negative or not finite");
  }
  bool empty() const { return x_.empty(); }
  double operator()(double a, double b) const {
    std::size_t i, j;
    double wa, wb;
    detail::locate(x_, a, i, wa);
    detail::locate(y_, b, j, wb);
    const std::size_t n = y_.size();
    return (1 - wa) * ((1 - wb) * v_[i * n + j] + wb * v_[i * n + j + 1]) +
           wa * ((1 - wb) * v_[(i + 1) * n + j] + wb * v_[(i + 1) * n + j + 1]);
  }

 private:
  std::vector<double> x_, y_, v_;
};

}  // namespace hudsim::physics::vehicle
