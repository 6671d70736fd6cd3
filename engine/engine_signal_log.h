// A recording system for signals: samples chosen signals at its own rate into a buffer allocated
// once (before the run), and writes them as CSV afterwards (`t,<signal>,...`, one row per sample).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/engine_scheduler.h"
#include "engine/engine_signals.h"

namespace hudsim::engine {

class SignalLog final : public System {
 public:
  // Binds the names (all signals when `names` is empty). Throws SignalBindError.
  SignalLog(const SignalBus& bus, const std::vector<std::string>& names);
  // Room for `samples` rows; further samples are dropped (counted in dropped()).
  void reserve(std::size_t samples);
  void update(const StepContext& ctx) override;  // no allocation within the reserved rows

  std::size_t rows() const { return times_.size(); }
  std::size_t dropped() const { return dropped_; }
  double time(std::size_t row) const { return times_[row]; }
  double value(std::size_t row, std::size_t col) const { return values_[row * ids_.size() + col]; }
  std::string csv() const;
  void write_csv(const std::string& path) const;  // throws std::runtime_error

 private:
  std::vector<SignalId> ids_;
  std::vector<std::string> header_;
  std::vector<double> times_;
  std::vector<double> values_;  // (rows x signals)
  std::size_t capacity_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace hudsim::engine
