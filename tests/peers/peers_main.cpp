// hudsim_peers: the side-by-side benchmark of issue 3, item 9. One run builds the four-bar and the
// 13-body chain in every engine column (hudsim, MuJoCo, ODE, Simbody), measures us/step, energy drift and
// closure error at h = 1.3 ms over 10 s, sweeps each column's step (h, h/2, h/4, h/10; our columns
// also 2h, 4h, 8h) and states the Pareto comparison of the Targets.
//
//   build/bin/hudsim_peers [--quick] [--repeats N]
//     --quick      only h = 1.3 ms, 3 timing repeats (a smoke run)
//     --repeats N  timing repeats per point (default 5)
//     --divisors L the step sweep h/k for k in L (default 1,2,4,10; 1 is always included)
//     --coarse L   our columns also run at h*k for k in L (default 2,4,8; 'none' for none): a peer
//                  that is less accurate than we are at h is compared with our cost at its error,
//                  which needs our larger steps (otherwise only a bound '<=' can be stated)
// Exit 0 when every model validates: every column's energy at t = 0 equals the model data's to 1e-9 J,
// closure at t = 0 <= 1e-12 m, the two tight four-bar references agree to 1e-3 deg, and our RK4 column's
// probe at t = 1 s is within 0.01 deg (four-bar) / 1e-4 m (chain) of the tight reference; 1 when a
// validation fails, 2 on a bad command line.
#include "peers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hudsim::peers {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr long kTimingWindow = 8000;     // steps timed per repeat at most (the whole run at h = 1.3 ms)
constexpr double kRepeatBudget = 0.15;   // s of CPU per timed repeat at most (then >= 1000 steps)

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Point {
  double h = 0;
  long steps = 0;
  double us_step = NAN;   // median over repeats, thread CPU time
  double us_frame = NAN;  // us per 1.3 ms of simulated time = us_step * kStep / h
  double e0 = NAN, drift = NAN, closure0 = NAN, closure = NAN, probe_1s = NAN;
  double us_estimate = NAN;  // from the accuracy run (each step timed alone)
  long timed_steps = 0;
  std::string error;
  bool ok() const { return error.empty(); }
};

struct Series {
  const Peer* peer = nullptr;
  ModelKind kind{};
  std::vector<Point> points;  // points[0] is h = 1.3 ms
};

Point accuracy_run(const Peer& peer, ModelKind kind, double h) {
  Point p;
  p.h = h;
  p.steps = static_cast<long>(std::ceil(kDuration / h - 1e-9));
  try {
    peer.build(kind, h);
    p.e0 = peer.energy();
    p.closure0 = peer.closure();
    double drift = 0.0, closure = p.closure0;
    double probe = peer.probe(), probe_raw = probe;
    double stepping = 0.0;
    for (long i = 1; i <= p.steps; ++i) {
      const double t0 = thread_seconds();
      peer.step(1);
      stepping += thread_seconds() - t0;
      const double e = peer.energy(), c = peer.closure();
      if (!std::isfinite(e) || !std::isfinite(c)) {
        p.error = "diverged at step " + std::to_string(i) + " (t = " + std::to_string(i * h) + " s)";
        return p;
      }
      drift = std::max(drift, std::abs(e - p.e0));
      closure = std::max(closure, c);
      const double raw = peer.probe(), probe_prev = probe;
      // The crank angle is unwrapped (the crank turns < pi per step); the chain's probe is a length.
      probe = kind == ModelKind::four_bar ? probe + std::remainder(raw - probe_raw, 2.0 * kPi) : raw;
      probe_raw = raw;
      const double t_prev = static_cast<double>(i - 1) * h, t = static_cast<double>(i) * h;
      if (std::isnan(p.probe_1s) && t >= 1.0) {  // linear interpolation to t = 1 s
        p.probe_1s = probe_prev + (probe - probe_prev) * (1.0 - t_prev) / h;
        if (kind == ModelKind::four_bar) p.probe_1s *= 180.0 / kPi;
      }
    }
    p.drift = drift;
    p.closure = closure;
    p.us_estimate = stepping * 1e6 / static_cast<double>(p.steps);
  } catch (const std::exception& e) {
    p.error = e.what();
  }
  return p;
}

void timing_run(const Peer& peer, ModelKind kind, Point& p, int repeats) {
  const long budget = static_cast<long>(kRepeatBudget * 1e6 / std::max(p.us_estimate, 1e-3));
  const long n = std::min({p.steps, kTimingWindow, std::max(budget, 1000L)});
  p.timed_steps = n;
  try {
    peer.build(kind, p.h);
    peer.step(static_cast<int>(n));  // warm-up, not timed
    std::vector<double> us;
    for (int r = 0; r < repeats; ++r) {
      peer.build(kind, p.h);  // from the initial state again, not timed
      const double t0 = thread_seconds();
      peer.step(static_cast<int>(n));
      us.push_back((thread_seconds() - t0) * 1e6 / static_cast<double>(n));
    }
    std::sort(us.begin(), us.end());
    p.us_step = us[us.size() / 2];
    p.us_frame = p.us_step * kStep / p.h;
  } catch (const std::exception& e) {
    p.error = e.what();
  }
}

// ---- Pareto: piecewise-linear interpolation in log-log on a column's sweep -------------------------
// The cost axis is us per 1.3 ms of simulated time (a real-time frame): at a step h/k a column needs k
// steps per frame. A curve is sorted by cost; its error is made non-increasing (a larger budget can
// always reproduce a cheaper run's accuracy).
struct Curve {
  std::vector<double> cost, err;
};
Curve curve_of(const Series& s) {
  std::vector<std::pair<double, double>> pts;
  for (const Point& p : s.points) {
    if (p.ok() && p.drift > 0) pts.emplace_back(p.us_frame, p.drift);
  }
  std::sort(pts.begin(), pts.end());
  Curve c;
  for (auto [cost, err] : pts) {
    if (!c.err.empty()) err = std::min(err, c.err.back());
    c.cost.push_back(cost);
    c.err.push_back(err);
  }
  return c;
}
double lerp_log(double x, double x0, double x1, double y0, double y1) {
  if (x0 == x1) return std::min(y0, y1);
  const double f = (std::log(x) - std::log(x0)) / (std::log(x1) - std::log(x0));
  return std::exp(std::log(y0) + f * (std::log(y1) - std::log(y0)));
}

// How a value read from a curve relates to the truth.
enum class Read { exact, at_most, extrapolated, unreachable };
struct Reading {
  double value = NAN;
  Read kind = Read::unreachable;
};

// Energy error reachable with a budget of `cost`.
Reading err_at_cost(const Curve& c, double cost) {
  if (c.cost.empty() || cost < c.cost.front()) return {};
  if (cost >= c.cost.back()) return {c.err.back(), cost == c.cost.back() ? Read::exact : Read::at_most};
  for (size_t i = 0; i + 1 < c.cost.size(); ++i) {
    if (cost <= c.cost[i + 1]) return {lerp_log(cost, c.cost[i], c.cost[i + 1], c.err[i], c.err[i + 1]), Read::exact};
  }
  return {};
}

// Cost needed to reach energy error `err`.
constexpr double kMaxExtrapolation = 100.0;
Reading cost_at_err(const Curve& c, double err) {
  if (c.cost.empty()) return {};
  if (err >= c.err.front()) return {c.cost.front(), err == c.err.front() ? Read::exact : Read::at_most};
  for (size_t i = 0; i + 1 < c.cost.size(); ++i) {
    if (err >= c.err[i + 1] && c.err[i + 1] < c.err[i]) {
      return {lerp_log(err, c.err[i], c.err[i + 1], c.cost[i], c.cost[i + 1]), Read::exact};
    }
  }
  // Beyond the finest step: extend the last segment that still gains accuracy, by 100x in error at most.
  if (err < c.err.back() / kMaxExtrapolation) return {};
  for (size_t i = c.cost.size() - 1; i > 0; --i) {
    if (c.err[i] < c.err[i - 1]) {
      const double cost = lerp_log(err, c.err[i - 1], c.err[i], c.cost[i - 1], c.cost[i]);
      if (!std::isfinite(cost)) return {};
      return {cost, Read::extrapolated};
    }
  }
  return {};
}

// A number printed with `format`, after `prefix` ("<=", "~", ...); "-" for NaN.
std::string fmt(const char* format, double value, const char* prefix = "") {
  if (std::isnan(value)) return "-";
  char number[64], text[80];
  std::snprintf(number, sizeof number, format, value);
  std::snprintf(text, sizeof text, "%s%s", prefix, number);
  return text;
}
std::string reading(const Reading& r, const char* format) {
  switch (r.kind) {
    case Read::exact: return fmt(format, r.value);
    case Read::at_most: return fmt(format, r.value, "<=");
    case Read::extrapolated: return fmt(format, r.value, "~");
    case Read::unreachable: return "n/a";
  }
  return "n/a";
}

const char* probe_label(ModelKind kind) { return kind == ModelKind::four_bar ? "crank(1s)" : "tipy(1s)"; }
const char* probe_format(ModelKind kind) { return kind == ModelKind::four_bar ? "%.3f" : "%.5f"; }

void print_main_table(ModelKind kind, const std::vector<Series>& all, double ref_simbody, double ref_lagrange) {
  std::printf("\n== %s: %.0f s at h = %.1f ms ==\n", model_name(kind), kDuration, kStep * 1e3);
  std::printf("%-14s %-16s %9s %12s %12s %12s %11s  %s\n", "key", "engine", "us/step", "E drift [J]",
              "closure [m]", "E(0) [J]", probe_label(kind), "settings");
  for (const Series& s : all) {
    if (s.kind != kind) continue;
    const Point& p = s.points.front();
    if (!p.ok()) {
      std::printf("%-14s %-16s FAILED: %s\n", s.peer->key.c_str(), s.peer->engine.c_str(), p.error.c_str());
      continue;
    }
    std::printf("%-14s %-16s %9.3f %12.3e %12.3e %12.9f %11s  %s\n", s.peer->key.c_str(), s.peer->engine.c_str(),
                p.us_step, p.drift, p.closure, p.e0, fmt(probe_format(kind), p.probe_1s).c_str(), s.peer->settings.c_str());
  }
  if (kind == ModelKind::four_bar) {
    std::printf("crank(1s): crank angle at t = 1 s [deg], linear interpolation between the two steps around it.\n");
    std::printf("references: %.3f deg (semirecursive.md); computed here: Simbody variable-step RK-Merson at\n"
                "accuracy 1e-12: %s deg; independent Lagrangian (3 angles + 2 closure equations), RK4 at 1e-5 s: %s deg\n",
                kReferenceCrankDeg1s, fmt("%.4f", ref_simbody).c_str(), fmt("%.4f", ref_lagrange).c_str());
  } else {
    std::printf("tipy(1s): y of the last rod's centre of mass at t = 1 s [m], linear interpolation between steps.\n");
    std::printf("reference computed here: Simbody variable-step RK-Merson at accuracy 1e-12: %s m\n",
                fmt("%.6f", ref_simbody).c_str());
  }
}

void print_sweep(ModelKind kind, const std::vector<Series>& all) {
  std::printf("\n-- %s: step sweep (cost = us per %.1f ms of simulated time = us/step * %.1f ms / h) --\n",
              model_name(kind), kStep * 1e3, kStep * 1e3);
  std::printf("%-14s %9s %9s %11s %12s %12s %11s %7s\n", "key", "h [ms]", "us/step", "us/1.3ms", "E drift [J]",
              "closure [m]", probe_label(kind), "timed");
  for (const Series& s : all) {
    if (s.kind != kind) continue;
    for (const Point& p : s.points) {
      if (!p.ok()) {
        std::printf("%-14s %9.4f FAILED: %s\n", s.peer->key.c_str(), p.h * 1e3, p.error.c_str());
        continue;
      }
      std::printf("%-14s %9.4f %9.3f %11.3f %12.3e %12.3e %11s %7ld\n", s.peer->key.c_str(), p.h * 1e3, p.us_step,
                  p.us_frame, p.drift, p.closure, fmt(probe_format(kind), p.probe_1s).c_str(), p.timed_steps);
    }
  }
}

// A column's point for the comparison: h = 1.3 ms, or its largest step that ran when 1.3 ms failed.
const Point* compared_point(const Series& s) {
  for (const Point& p : s.points) {
    if (p.ok()) return &p;
  }
  return nullptr;
}

void print_pareto(ModelKind kind, const std::vector<Series>& all) {
  std::vector<const Series*> ours, theirs;
  for (const Series& s : all) {
    if (s.kind != kind || !compared_point(s)) continue;
    (s.peer->engine == "hudsim" ? ours : theirs).push_back(&s);
  }
  std::printf("\n-- %s: Pareto (targets: at the same cost our energy error >= 100x smaller; at the same error "
              ">= 2x faster) --\n", model_name(kind));
  if (ours.empty()) {
    std::printf("hudsim's solver is not part of this build: no comparison is stated.\n");
    return;
  }
  std::printf("Interpolation: piecewise linear in log(cost)-log(error) between adjacent sweep points of a\n"
              "column; '<=' a bound (outside our sweep, on the safe side), '~' extrapolated along the last\n"
              "segment (100x in error at most), n/a unreachable. Each peer setting at h = 1.3 ms (or, when\n"
              "that failed, at its largest step that ran, h shown), against the best of our settings.\n");
  double our_best_err = INFINITY;  // our most accurate setting at h = 1.3 ms
  for (const Series* us : ours) {
    if (us->points.front().ok()) our_best_err = std::min(our_best_err, us->points.front().drift);
  }
  std::printf("%-14s %6s %9s %11s | %11s %-12s %9s | %11s %-12s %8s | %s\n", "peer", "h[ms]", "cost", "E drift",
              "our E", "(ours)", "E ratio", "our cost", "(ours)", "speedup", "peer cost at our best E(1.3 ms)");
  for (const Series& s : all) {
    if (s.kind == kind && s.peer->engine != "hudsim" && !compared_point(s)) {
      std::printf("%-14s failed at every step: no comparison\n", s.peer->key.c_str());
    }
  }
  int err_met = 0, speed_met = 0;
  for (const Series* peer : theirs) {
    const Point& pp = *compared_point(*peer);
    const Reading their_cost = cost_at_err(curve_of(*peer), our_best_err);
    Reading best_err, best_cost;
    std::string best_err_key, best_cost_key;
    for (const Series* us : ours) {
      const Curve c = curve_of(*us);
      const Reading e = err_at_cost(c, pp.us_frame);
      if (e.kind != Read::unreachable && (best_err.kind == Read::unreachable || e.value < best_err.value)) {
        best_err = e;
        best_err_key = us->peer->key;
      }
      const Reading k = cost_at_err(c, pp.drift);
      if (k.kind != Read::unreachable && (best_cost.kind == Read::unreachable || k.value < best_cost.value)) {
        best_cost = k;
        best_cost_key = us->peer->key;
      }
    }
    const double err_ratio = best_err.kind == Read::unreachable ? NAN : pp.drift / best_err.value;
    const double speedup = best_cost.kind == Read::unreachable ? NAN : pp.us_frame / best_cost.value;
    const std::string ratio = fmt("%.3g", err_ratio, best_err.kind == Read::at_most ? ">=" : "");
    const std::string speed = fmt("%.3g", speedup, best_cost.kind == Read::at_most ? ">=" : best_cost.kind == Read::extrapolated ? "~" : "");
    std::printf("%-14s %6.3f %9.3f %11.3e | %11s %-12s %9s | %11s %-12s %8s | %s\n", peer->peer->key.c_str(), pp.h * 1e3, pp.us_frame,
                pp.drift, reading(best_err, "%.3e").c_str(), best_err_key.c_str(), ratio.c_str(),
                reading(best_cost, "%.3f").c_str(), best_cost_key.c_str(), speed.c_str(),
                their_cost.kind == Read::at_most ? "(peer already as accurate)" : reading(their_cost, "%.1f").c_str());
    err_met += !std::isnan(err_ratio) && err_ratio >= 100.0;
    speed_met += !std::isnan(speedup) && speedup >= 2.0;
  }
  std::printf("cost = us per 1.3 ms of simulated time. Same cost -> E ratio (peer / ours) >= 100 for %d of %zu peer settings;\n"
              "same energy error -> speedup (peer cost / our cost) >= 2 for %d of %zu (a '>=' bound counts as its value).\n",
              err_met, theirs.size(), speed_met, theirs.size());
}

void print_targets(const std::vector<Series>& all) {
  std::printf("\n-- issue 3 targets for our column (h = 1.3 ms, 10 s) --\n");
  bool any = false;
  for (const Series& s : all) {
    if (s.peer->engine != "hudsim") continue;
    any = true;
    const Point& p = s.points.front();
    if (!p.ok()) {
      std::printf("%-14s %-14s FAILED: %s\n", model_name(s.kind), s.peer->key.c_str(), p.error.c_str());
      continue;
    }
    auto verdict = [](bool met) { return met ? "met" : "MISSED"; };
    if (s.kind == ModelKind::four_bar) {
      std::printf("%-14s %-14s %.3f us/step (<= 1.0: %s), E drift %.2e J (<= 1e-5: %s), closure %.2e m (<= 1e-7: %s)\n",
                  model_name(s.kind), s.peer->key.c_str(), p.us_step, verdict(p.us_step <= 1.0), p.drift,
                  verdict(p.drift <= 1e-5), p.closure, verdict(p.closure <= 1e-7));
    } else {
      std::printf("%-14s %-14s %.3f us/step (<= 4.5 at RK4 accuracy: %s), E drift %.2e J\n", model_name(s.kind),
                  s.peer->key.c_str(), p.us_step, verdict(p.us_step <= 4.5), p.drift);
    }
  }
  if (!any) std::printf("hudsim's solver is not part of this build.\n");
}

}  // namespace
}  // namespace hudsim::peers

int main(int argc, char** argv) {
  using namespace hudsim::peers;
  bool quick = false;
  int repeats = 5;
  std::vector<double> divisors{1, 2, 4, 10};
  std::vector<double> coarse{2, 4, 8};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
      repeats = 3;
    } else if (std::strcmp(argv[i], "--repeats") == 0 && i + 1 < argc) {
      repeats = std::atoi(argv[++i]);
      if (repeats < 1 || repeats > 99) {
        std::fprintf(stderr, "hudsim_peers: --repeats wants 1..99, got '%s'\n", argv[i]);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--divisors") == 0 && i + 1 < argc) {
      divisors.clear();
      const std::string list = argv[++i];
      size_t at = 0;
      while (at <= list.size()) {
        const size_t end = std::min(list.find(',', at), list.size());
        char* stop = nullptr;
        const std::string item = list.substr(at, end - at);
        const double k = std::strtod(item.c_str(), &stop);
        if (item.empty() || *stop != '\0' || !(k >= 1.0 && k <= 100.0)) {
          std::fprintf(stderr, "hudsim_peers: --divisors wants numbers in 1..100 separated by commas, got '%s'\n",
                       list.c_str());
          return 2;
        }
        divisors.push_back(k);
        at = end + 1;
      }
      if (divisors.front() != 1.0) divisors.insert(divisors.begin(), 1.0);
    } else if (std::strcmp(argv[i], "--coarse") == 0 && i + 1 < argc) {
      coarse.clear();
      const std::string list = argv[++i];
      for (size_t at = 0; list != "none" && at <= list.size();) {
        const size_t end = std::min(list.find(',', at), list.size());
        char* stop = nullptr;
        const std::string item = list.substr(at, end - at);
        const double k = std::strtod(item.c_str(), &stop);
        if (item.empty() || *stop != '\0' || !(k > 1.0 && k <= 20.0)) {
          std::fprintf(stderr, "hudsim_peers: --coarse wants numbers in (1, 20] separated by commas, or none; got '%s'\n",
                       list.c_str());
          return 2;
        }
        coarse.push_back(k);
        at = end + 1;
      }
    } else {
      std::fprintf(stderr, "usage: hudsim_peers [--quick] [--repeats N] [--divisors 1,2,4,10] [--coarse 2,4,8|none]\n");
      return 2;
    }
  }

  PeerList peers = make_hudsim_peers();
  const bool have_ours = !peers.empty();
  for (PeerList more : {make_mujoco_peers(), make_ode_peers(), make_simbody_peers()}) {
    peers.insert(peers.end(), more.begin(), more.end());
  }
  if (quick) {
    divisors = {1};
    coarse.clear();
  }

  std::printf("hudsim_peers: us/step = median of %d timed repeats (thread CPU time) of the first min(N, %ld)\n"
              "steps from the initial state (fewer for slow columns: ~%.2f s of CPU, >= 1000 steps), after one\n"
              "untimed warm-up repeat; energy drift = max |E(t)-E(0)| and closure = max constraint position\n"
              "error, both over every step of the full %.0f s run.\n",
              repeats, kTimingWindow, kRepeatBudget, kDuration);
  if (!have_ours) std::printf("NOTE: hudsim's semi-recursive solver is not in this build; its column is left out.\n");

  std::vector<Series> all;
  bool valid = true;
  for (ModelKind kind : {ModelKind::four_bar, ModelKind::chain13}) {
    const double e0_ref = energy_of(initial_bodies(kind));
    for (const Peer& peer : peers) {
      if (!peer.supports(kind)) continue;
      Series s{&peer, kind, {}};
      std::vector<double> steps;
      for (double k : divisors) steps.push_back(kStep / k);  // h = 1.3 ms first: the compared point
      if (peer.engine == "hudsim")
        for (double k : coarse) steps.push_back(kStep * k);
      for (double h : steps) {
        Point p = accuracy_run(peer, kind, h);
        if (p.ok()) timing_run(peer, kind, p, repeats);
        s.points.push_back(p);
      }
      const Point& p = s.points.front();
      if (!std::isnan(p.e0) && std::abs(p.e0 - e0_ref) > 1e-9) {
        std::printf("VALIDATION FAILED: %s %s: E(0) = %.12f J, expected %.12f J\n", model_name(kind), peer.key.c_str(),
                    p.e0, e0_ref);
        valid = false;
      }
      if (!std::isnan(p.closure0) && p.closure0 > 1e-12) {
        std::printf("VALIDATION FAILED: %s %s: closure error at t = 0 is %.3e m\n", model_name(kind), peer.key.c_str(),
                    p.closure0);
        valid = false;
      }
      std::fflush(stdout);
      all.push_back(std::move(s));
    }
    std::printf("\n%s: E(0) = %.12f J from the model data; every column's E(0) agrees to 1e-9 J: %s\n",
                model_name(kind), e0_ref, valid ? "yes" : "NO");
  }

  const double ref_lagrange = lagrangian_reference_crank_deg_1s();
  std::map<ModelKind, double> ref_simbody;
  for (ModelKind kind : {ModelKind::four_bar, ModelKind::chain13}) ref_simbody[kind] = simbody_reference_probe_1s(kind);
  // The two independent tight references of the four-bar must agree; our RK4 column must reproduce them.
  if (!(std::abs(ref_simbody[ModelKind::four_bar] - ref_lagrange) <= 1e-3)) {
    std::printf("VALIDATION FAILED: four-bar crank(1s) references disagree: Simbody %.5f deg, Lagrangian %.5f deg\n",
                ref_simbody[ModelKind::four_bar], ref_lagrange);
    valid = false;
  }
  for (const Series& s : all) {
    if (s.peer->key != "hs-rk4-pen" || !s.points.front().ok()) continue;
    const double tolerance = s.kind == ModelKind::four_bar ? 0.01 : 1e-4;  // deg, m
    const double deviation = s.points.front().probe_1s - ref_simbody[s.kind];
    if (!(std::abs(deviation) <= tolerance)) {
      std::printf("VALIDATION FAILED: %s %s: %s deviates by %.3e from the tight reference (tolerance %.0e)\n",
                  model_name(s.kind), s.peer->key.c_str(), probe_label(s.kind), deviation, tolerance);
      valid = false;
    }
  }
  for (ModelKind kind : {ModelKind::four_bar, ModelKind::chain13}) {
    print_main_table(kind, all, ref_simbody[kind], ref_lagrange);
    if (!quick) print_sweep(kind, all);
    if (!quick) print_pareto(kind, all);
  }
  if (!quick) print_targets(all);
  std::printf("\nvalidation (E(0), closure(0), crank/tip references): %s\n", valid ? "passed" : "FAILED");
  return valid ? 0 : 1;
}
