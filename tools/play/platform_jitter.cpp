// platform_jitter: how often this machine takes a real-time thread's CPU away for longer than the
// physics step, whatever the thread does. The thread runs as `hudsim play`'s physics thread does
// (SCHED_FIFO priority 10, memory locked, woken every h = 1.3 ms), but instead of a step it only
// reads the clock for SPIN microseconds, and reports every gap between two readings longer than
// GAP microseconds, with the thread's CPU time and context switches over the gap:
//   CPU time ~ the gap, no switches: the guest thinks the thread ran (the host of the virtual
//     machine ran something else and the guest does not account stolen time, or an interrupt);
//   CPU time ~ 0: the thread did not run, and the guest's scheduler did not switch it out.
// A step of `hudsim play` of duration d is hit by such a gap about rate x d / SPIN times.
//
//   platform_jitter [SECONDS=60] [SPIN_US=600] [GAP_US=1300]
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <time.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace {

std::int64_t now_ns(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return std::int64_t{t.tv_sec} * 1000000000 + t.tv_nsec;
}

bool parse(const char* text, double lo, double hi, double& out) {
  const std::string_view s(text);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && out >= lo && out <= hi;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 60, spin_us = 600, gap_us = 1300;
  const char* names[] = {"SECONDS", "SPIN_US", "GAP_US"};
  double* values[] = {&seconds, &spin_us, &gap_us};
  const double lo[] = {1, 10, 10}, hi[] = {86400, 1200, 1e6};
  if (argc > 4 || (argc > 1 && (std::strcmp(argv[1], "-h") == 0 || std::strcmp(argv[1], "--help") == 0))) {
    std::fprintf(stderr, "usage: platform_jitter [SECONDS=60 (1..86400)] [SPIN_US=600 (10..1200)] [GAP_US=1300]\n");
    return argc > 4 ? 2 : 0;
  }
  for (int i = 1; i < argc; ++i)
    if (!parse(argv[i], lo[i - 1], hi[i - 1], *values[i - 1])) {
      std::fprintf(stderr, "platform_jitter: error: %s must be a number in %g..%g, got '%s'\n", names[i - 1], lo[i - 1],
                   hi[i - 1], argv[i]);
      return 2;
    }
  sched_param sp{};
  sp.sched_priority = 10;
  const bool fifo = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) == 0;
  const bool locked = mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
  const std::int64_t h = 1300000, spin = static_cast<std::int64_t>(spin_us * 1e3), gap_limit = static_cast<std::int64_t>(gap_us * 1e3);
  const std::int64_t cycles = static_cast<std::int64_t>(seconds * 1e9 / static_cast<double>(h));
  const std::int64_t start = now_ns(CLOCK_MONOTONIC);
  std::int64_t gaps = 0, ran = 0, max_gap = 0, spun = 0;
  for (std::int64_t n = 1; n < cycles; ++n) {
    const std::int64_t wake = start + n * h - 50000;  // as play: sleep, then spin the last 50 us
    const timespec target{static_cast<time_t>(wake / 1000000000), static_cast<long>(wake % 1000000000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &target, nullptr);
    std::int64_t prev = now_ns(CLOCK_MONOTONIC), prev_cpu = now_ns(CLOCK_THREAD_CPUTIME_ID);
    rusage before{};
    getrusage(RUSAGE_THREAD, &before);
    const std::int64_t end = prev + spin, began = prev;
    while (prev < end) {
      const std::int64_t t = now_ns(CLOCK_MONOTONIC), cpu = now_ns(CLOCK_THREAD_CPUTIME_ID);
      if (t - prev > gap_limit) {
        rusage after{};
        getrusage(RUSAGE_THREAD, &after);
        ++gaps;
        if (2 * (cpu - prev_cpu) > t - prev) ++ran;
        if (t - prev > max_gap) max_gap = t - prev;
        std::printf("t = %8.3f s: gap %7.0f us, thread CPU over it %7.0f us, switches this cycle %ld voluntary, %ld involuntary\n",
                    static_cast<double>(t - start) * 1e-9, static_cast<double>(t - prev) * 1e-3,
                    static_cast<double>(cpu - prev_cpu) * 1e-3, after.ru_nvcsw - before.ru_nvcsw,
                    after.ru_nivcsw - before.ru_nivcsw);
      }
      prev = t;
      prev_cpu = cpu;
    }
    spun += prev - began;
  }
  const double spun_s = static_cast<double>(spun) * 1e-9;
  std::printf("platform_jitter: %.0f s, %s, memory %s: %ld gaps over %.0f us in %.1f s of spinning (%.1f a minute of "
              "spinning; %ld with the thread on the CPU by its clock), longest %.0f us\n",
              seconds, fifo ? "SCHED_FIFO priority 10" : "normal scheduling (no permission for SCHED_FIFO)",
              locked ? "locked" : "not locked", static_cast<long>(gaps), gap_us, spun_s,
              spun_s > 0 ? static_cast<double>(gaps) * 60.0 / spun_s : 0.0, static_cast<long>(ran),
              static_cast<double>(max_gap) * 1e-3);
  return 0;
}
