// The run clock and step timing.
//
// Two modes: kHeadless steps as fast as possible; kRealTime paces every step to its boundary in wall
// time (start + (n + 1) h, computed from the integer step counter, so pacing never drifts): it sleeps
// until shortly before the boundary, then spins on the clock for the last stretch.
// All times come from std::chrono::steady_clock (monotonic, nanosecond ticks on Linux; libstdc++'s
// high_resolution_clock is the non-monotonic system_clock, so it is not used).
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace hudsim::engine {

enum class ClockMode { kHeadless, kRealTime };

using MonoClock = std::chrono::steady_clock;

class PacingClock {
 public:
  // h in seconds; spin_margin: how long before a boundary the sleep ends and the spin begins.
  explicit PacingClock(double h, std::chrono::nanoseconds spin_margin = std::chrono::microseconds(200));
  void start();                                 // boundary 0 is now
  MonoClock::time_point boundary(std::int64_t n) const { return start_ + n * h_ns_; }
  // Waits until boundary n (returns at once when it has passed). Returns how late the wait returned
  // after the boundary (>= 0; large when the boundary had already passed).
  std::chrono::nanoseconds wait_for_boundary(std::int64_t n) const;
  std::chrono::nanoseconds h_ns() const { return h_ns_; }

 private:
  std::chrono::nanoseconds h_ns_;
  std::chrono::nanoseconds spin_margin_;
  MonoClock::time_point start_{};
};

// Summary statistics of a set of durations (ns).
struct DurationStats {
  std::int64_t count = 0;
  std::int64_t min_ns = 0, median_ns = 0, p99_ns = 0, max_ns = 0;
  double mean_ns = 0.0;
};
// Sorts a copy; p99 is the nearest-rank 99th percentile.
DurationStats duration_stats(const std::vector<std::int64_t>& samples_ns);

// What one thread has used so far: CPU time (its CPU clock), page faults and context switches
// (getrusage(RUSAGE_THREAD)). About 4 us on this VM, so only runs that account slow steps read it.
struct ThreadUsage {
  std::int64_t cpu_ns = 0;
  std::int64_t minor_faults = 0, major_faults = 0;
  std::int64_t involuntary_switches = 0;
  std::int64_t voluntary_switches = 0;  // the thread blocked (sleep, lock, I/O)
};
ThreadUsage thread_usage();

// A step whose compute time exceeded h, with what the thread did meanwhile: a step that used about
// as much CPU as wall time was slow in itself (work, page faults); one that used little CPU and
// was not switched out by the scheduler lost its time outside the process (the host of a virtual
// machine, interrupts).
struct SlowStep {
  std::int64_t step = 0;
  std::int64_t wall_ns = 0, cpu_ns = 0;
  std::int64_t minor_faults = 0, major_faults = 0, involuntary_switches = 0, voluntary_switches = 0;
  bool in_process() const { return cpu_ns * 2 > wall_ns; }  // at least half of its wall time on the CPU
  // One word for the report: "computing" (slow in itself), "blocked" (it waited: a sleep, a lock,
  // I/O), "preempted" (the guest's scheduler ran something else), "lost" (none of these: the time
  // went outside the guest, e.g. the host of the virtual machine ran another guest).
  const char* cause() const;
};
inline constexpr std::size_t kMaxSlowSteps = 256;  // slow steps a run keeps the details of

struct TimingSummary {
  ClockMode mode = ClockMode::kHeadless;
  double h = 0.0;                 // s
  DurationStats step;             // compute time of each step (waiting excluded)
  std::int64_t overruns = 0;      // steps whose compute time exceeded h
  DurationStats lateness;         // real-time mode: how late each step started after its boundary
  std::int64_t late_starts = 0;   // real-time mode: steps started more than h/10 after their boundary
  double frame_work_s = 0.0;      // time in the HUD and recording systems (not part of the step time)
  double wall_s = 0.0;            // wall time of the whole run
  double sim_s = 0.0;             // simulated time
  std::vector<SlowStep> slow;     // accounted runs (SimulationConfig::account_slow_steps): the first overruns
  // Multi-line human-readable summary.
  std::string format() const;
};

// Records each step's compute time into a buffer allocated once (reserve), so recording never allocates.
// Steps a StepTimer keeps (2 x 8 bytes each): about 3 h of steps of 1.3 ms; later steps are not timed.
inline constexpr std::int64_t kMaxTimedSteps = std::int64_t{1} << 23;

class StepTimer {
 public:
  void reserve(std::int64_t steps);
  void clear();
  MonoClock::time_point begin() const { return MonoClock::now(); }
  void end(MonoClock::time_point began) { record(MonoClock::now() - began); }
  void record(std::chrono::nanoseconds d) {
    if (samples_.size() < samples_.capacity()) samples_.push_back(d.count());
  }
  void reserve_slow() { slow_.reserve(kMaxSlowSteps); }
  void record_slow(const SlowStep& s) {
    if (slow_.size() < slow_.capacity()) slow_.push_back(s);
  }
  void record_lateness(std::chrono::nanoseconds d) {
    if (lateness_.size() < lateness_.capacity()) lateness_.push_back(d.count());
  }
  const std::vector<std::int64_t>& samples() const { return samples_; }
  const std::vector<std::int64_t>& lateness() const { return lateness_; }
  TimingSummary summarize(ClockMode mode, double h, double wall_s, double sim_s) const;

 private:
  std::vector<std::int64_t> samples_;
  std::vector<std::int64_t> lateness_;
  std::vector<SlowStep> slow_;
};

}  // namespace hudsim::engine
