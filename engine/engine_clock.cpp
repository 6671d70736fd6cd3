#include "engine/engine_clock.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <thread>

#include <sys/resource.h>
#include <time.h>

namespace hudsim::engine {

PacingClock::PacingClock(double h, std::chrono::nanoseconds spin_margin) : spin_margin_(spin_margin) {
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument(fmt::format("clock: step h = {} s must be positive", h));
  if (h > 3600.0) throw std::invalid_argument(fmt::format("clock: step h = {} s is longer than an hour", h));
  h_ns_ = std::chrono::nanoseconds(std::llround(h * 1e9));
  if (h_ns_.count() <= 0) throw std::invalid_argument(fmt::format("clock: step h = {} s is below 1 ns", h));
}

void PacingClock::start() { start_ = MonoClock::now(); }

std::chrono::nanoseconds PacingClock::wait_for_boundary(std::int64_t n) const {
  const auto target = boundary(n);
  auto now = MonoClock::now();
  if (now < target - spin_margin_) {
    std::this_thread::sleep_until(target - spin_margin_);
    now = MonoClock::now();
  }
  while (now < target) now = MonoClock::now();
  return std::chrono::duration_cast<std::chrono::nanoseconds>(now - target);
}

DurationStats duration_stats(const std::vector<std::int64_t>& samples_ns) {
  DurationStats s;
  s.count = static_cast<std::int64_t>(samples_ns.size());
  if (samples_ns.empty()) return s;
  std::vector<std::int64_t> sorted = samples_ns;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  s.min_ns = sorted.front();
  s.max_ns = sorted.back();
  s.median_ns = n % 2 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
  // Nearest rank: the smallest value with at least 99 % of the samples at or below it.
  std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(n)));
  s.p99_ns = sorted[std::max<std::size_t>(rank, 1) - 1];
  double sum = 0.0;
  for (auto v : sorted) sum += static_cast<double>(v);
  s.mean_ns = sum / static_cast<double>(n);
  return s;
}

ThreadUsage thread_usage() {
  rusage ru{};
  ThreadUsage u;
  if (getrusage(RUSAGE_THREAD, &ru) != 0) return u;
  // getrusage's utime and stime are sampled at the scheduler's tick (4 ms here): the CPU time comes
  // from the thread's CPU clock, which the kernel keeps to the nanosecond.
  timespec ts{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0) u.cpu_ns = std::int64_t{ts.tv_sec} * 1000000000 + ts.tv_nsec;
  u.minor_faults = ru.ru_minflt;
  u.major_faults = ru.ru_majflt;
  u.involuntary_switches = ru.ru_nivcsw;
  u.voluntary_switches = ru.ru_nvcsw;
  return u;
}

const char* SlowStep::cause() const {
  if (in_process()) return "computing";
  if (voluntary_switches > 0) return "blocked";
  if (involuntary_switches > 0) return "preempted";
  return "lost";
}

void StepTimer::reserve(std::int64_t steps) {
  samples_.clear();
  lateness_.clear();
  slow_.clear();
  // The first kMaxTimedSteps steps are timed (memory stays bounded whatever a run or a recording claims).
  const auto n = static_cast<std::size_t>(std::clamp<std::int64_t>(steps, 0, kMaxTimedSteps));
  samples_.reserve(n);
  lateness_.reserve(n);
}

void StepTimer::clear() {
  samples_.clear();
  lateness_.clear();
  slow_.clear();
}

TimingSummary StepTimer::summarize(ClockMode mode, double h, double wall_s, double sim_s) const {
  TimingSummary t;
  t.mode = mode;
  t.h = h;
  t.step = duration_stats(samples_);
  const auto h_ns = static_cast<std::int64_t>(std::llround(h * 1e9));
  for (auto v : samples_)
    if (v > h_ns) ++t.overruns;
  t.lateness = duration_stats(lateness_);
  for (auto v : lateness_)
    if (v > h_ns / 10) ++t.late_starts;
  t.wall_s = wall_s;
  t.sim_s = sim_s;
  t.slow = slow_;
  return t;
}

namespace {
std::string us(std::int64_t ns) { return fmt::format("{:.2f} us", static_cast<double>(ns) * 1e-3); }
}  // namespace

std::string TimingSummary::format() const {
  std::string out;
  out += fmt::format("step compute time over {} steps of h = {:.4g} ms: min {}, median {}, p99 {}, max {}, mean {}\n",
                     step.count, h * 1e3, us(step.min_ns), us(step.median_ns), us(step.p99_ns), us(step.max_ns),
                     us(static_cast<std::int64_t>(step.mean_ns)));
  out += fmt::format("overruns of h: {} of {} steps\n", overruns, step.count);
  for (const SlowStep& s : slow)
    out += fmt::format("  step {} (t = {:.3f} s): {} wall, {} on the CPU, {} page faults ({} major), switches {} "
                       "voluntary and {} involuntary: {}\n", s.step, static_cast<double>(s.step) * h, us(s.wall_ns),
                       us(s.cpu_ns), s.minor_faults + s.major_faults, s.major_faults, s.voluntary_switches,
                       s.involuntary_switches, s.cause());
  if (frame_work_s > 0)
    out += fmt::format("HUD and recording systems (timed apart from the steps): {:.3f} s in all\n", frame_work_s);
  if (mode == ClockMode::kRealTime) {
    out += fmt::format("real-time pacing: lateness after the step boundary min {}, median {}, p99 {}, max {}; "
                       "{} steps started more than h/10 late\n",
                       us(lateness.min_ns), us(lateness.median_ns), us(lateness.p99_ns), us(lateness.max_ns),
                       late_starts);
  }
  out += fmt::format("simulated {:.6g} s in {:.6g} s of wall time ({:.1f}x real time, {})\n", sim_s, wall_s,
                     wall_s > 0 ? sim_s / wall_s : 0.0, mode == ClockMode::kRealTime ? "paced" : "headless");
  return out;
}

}  // namespace hudsim::engine
