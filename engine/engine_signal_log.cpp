#include "engine/engine_signal_log.h"

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

#include "engine/engine_text.h"

namespace hudsim::engine {

SignalLog::SignalLog(const SignalBus& bus, const std::vector<std::string>& names) {
  SignalBinder binder(bus, "signal log");
  if (names.empty()) {
    for (std::size_t i = 0; i < bus.size(); ++i) {
      ids_.push_back(SignalId{static_cast<std::uint32_t>(i)});
      header_.push_back(fmt::format("{} [{}]", bus.infos()[i].name, bus.infos()[i].unit));
    }
    return;
  }
  for (const auto& n : names) {
    SignalId id;
    binder.bind(n, id);
    ids_.push_back(id);
    if (id.valid()) header_.push_back(fmt::format("{} [{}]", n, bus.info(id).unit));
  }
  binder.check();
}

void SignalLog::reserve(std::size_t samples) {
  capacity_ = samples;
  times_.reserve(samples);
  values_.reserve(samples * ids_.size());
}

void SignalLog::update(const StepContext& ctx) {
  if (times_.size() >= capacity_) {
    ++dropped_;
    return;
  }
  // The state after this step's physics: t = (n + 1) h.
  times_.push_back(static_cast<double>(ctx.step + 1) * ctx.h);
  for (auto id : ids_) values_.push_back(ctx.bus->get(id));
}

std::string SignalLog::csv() const {
  std::string out = "t [s]";
  for (const auto& h : header_) {
    out += ',';
    out += h;
  }
  out += '\n';
  for (std::size_t r = 0; r < rows(); ++r) {
    out += format_exact(times_[r]);
    for (std::size_t c = 0; c < ids_.size(); ++c) {
      out += ',';
      out += format_exact(value(r, c));
    }
    out += '\n';
  }
  return out;
}

void SignalLog::write_csv(const std::string& path) const {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  f << csv();
  f.close();
  if (!f) throw std::runtime_error(fmt::format("{}: write error", path));
}

}  // namespace hudsim::engine
