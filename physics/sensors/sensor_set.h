// The machine's virtual sensors (DESIGN.md section 5, "Sensors"): what each catalogue entry measures
// (dsl/desc_sensors.h: an element signal, an inclinometer, a distance, an encoder, a GPS-like
// position or heading, a joint coordinate, a constant or a placeholder) and how the reading is
// processed, sampled once after every physics step.
//
// Life cycle (the assembly drives it):
//   SensorSet sensors(catalogue, resolver, h, run_seed);  // resolves names; throws std::invalid_argument
//   sensors.reset(inputs);                                // first reading; fills the delay lines with it
//   every step: sensors.sample(inputs);                   // after the step; never allocates
//   sensors.values()                                      // SI, in catalogue order
//
// Processing of one reading, in this order (all SI; each stage optional), as in a sensor whose
// electronics sample a noisy transducer and filter the samples digitally:
//   1. measure: the true value u(t) at the end of the step;
//   2. sample-and-hold at the rate: a sample is taken at the first step with t >= t_k - h/2,
//      t_k = t_reset + k / rate (so a rate that divides 1/h samples exactly every 1/(rate h) steps);
//      rate 0 or above 1/h: every step;
//   3. at each sample: + bias + noise * N(0, 1) (a per-sensor stream; see seeds below);
//   4. low-pass, every step: y += (1 - exp(-h/tau)) (x - y), the exact first-order response to the
//      held sample x (a step input gives 1 - exp(-t/tau) at the step instants; white noise of
//      standard deviation s sampled every step leaves s sqrt(alpha / (2 - alpha)), alpha = 1 - exp(-h/tau));
//   5. quantisation: q round(y / q);
//   6. latency: a fixed delay of round(latency / h) steps (a ring buffer allocated at construction).
// Angles that wrap (heading, encoder and inclinometer roll) are unwrapped before stage 2 and
// wrapped to (-pi, pi] after stage 6, so a filter never averages across +-180 deg.
//
// Accelerometers (inclinometer, accelerometer kinds) need the acceleration of the sensor point P,
// which BodyKinematics does not carry: a_WP is the backward difference (v_WP(t) - v_WP(t - h)) / h of
// the point's velocity over the step, i.e. the mean acceleration over the step, a(t - h/2) + O(h^2):
// the error against a(t) is about (h/2) |da/dt| (O(h); 0.65 ms of lag at h = 1.3 ms, far below any
// filter constant a real inclinometer uses). reset() takes a = 0 (the first reading sees gravity only:
// no spurious acceleration from a missing previous velocity).
//
// Seeds: sensor i draws from its own stream seeded by mix(run_seed, s_i), s_i = the sensor's own
// `seed` if given, else mix(catalogue seed, hash(name)): the same content and run seed repeat a run
// bit for bit, and adding a sensor does not change the noise of the others.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dsl/desc_sensors.h"
#include "physics/multibody/mb_model.h"
#include "physics/physics_element.h"
#include "physics/sensors/sensor_rng.h"

namespace hudsim::physics {

// Name resolution at construction (the assembly provides these).
struct SensorResolver {
  std::function<BodyIndex(std::string_view)> body;        // invalid index if unknown ("ground" is always body 0)
  std::function<Vec3(BodyIndex)> com_offset;              // p_BoBcm_B: authored body origin -> centre of mass
  std::function<int(std::string_view)> element_signal;    // index into SensorInputs::element_signals, -1 if unknown
  std::function<int(std::string_view)> joint_coordinate;  // index into SensorInputs::q, -1 if unknown
  // Optional: the SI unit of an element signal ("rad/s", "1", "m"); when given, the dimension of a
  // signal measurement (a product's dimensions multiplied) is checked against the sensor's range.
  std::function<std::string(int)> element_signal_unit;
};

// The resolver over a multibody model (bodies by name, "ground" included; centre-of-mass offsets;
// coordinates named as Model::coordinate_names()) and the elements' published signals, in the order
// their values are laid out in SensorInputs::element_signals. It refers to both: they must outlive
// the SensorSet's construction (not the set itself).
SensorResolver model_resolver(const Model& model, const std::vector<ElementSignal>& signals);

// What sensors read after each step.
struct SensorInputs {
  double t = 0.0, h = 0.0;
  std::span<const BodyKinematics> bodies;   // world-frame kinematics of every body, index 0 = ground
  std::span<const double> q, v;             // tree joint coordinates, velocities
  std::span<const double> element_signals;  // all elements' signals, SI
  Vec3 gravity = Vec3(0, 0, -9.81);         // m/s^2, world
};

class SensorSet {
 public:
  // h: the physics step (latency is rounded to whole steps of it). Throws std::invalid_argument
  // naming the sensor and its file:line:col for unknown bodies, joints and signals.
  SensorSet(const dsl::SensorCatalogue& catalogue, const SensorResolver& resolver, double h,
            std::uint64_t run_seed = 0);

  void reset(const SensorInputs& in);   // first readings; the delay lines start filled with them
  void sample(const SensorInputs& in);  // after every step; no allocation

  std::size_t size() const { return sensors_.size(); }
  std::span<const double> values() const { return values_; }  // SI, in catalogue order
  double value(std::size_t i) const { return values_[i]; }
  int index(std::string_view name) const;      // -1 if not in the catalogue
  const std::string& name(std::size_t i) const { return sensors_[i].desc.name; }
  bool measured(std::size_t i) const;          // false: declared only, published by another system (value 0)
  bool placeholder(std::size_t i) const;       // a stand-in reading (bucket.mass until the sand field)
  std::string describe(std::size_t i) const;   // one line for model-info: kind, source, processing
  int delay_steps(std::size_t i) const { return sensors_[i].delay; }

 private:
  struct Sensor {
    dsl::SensorDesc desc;  // a copy: the catalogue need not outlive the set
    dsl::MeasureKind kind = dsl::MeasureKind::kNone;
    // resolved measurement
    int body = -1, other = -1;             // body indices (other: distance target, encoder reference)
    Vec3 p_BcmP_B = Vec3::Zero();          // sensor point, from the centre of mass
    Vec3 p_OcmQ_O = Vec3::Zero();          // distance: target point on `other`
    Vec3 about_B = Vec3::UnitY(), dir_B = Vec3::UnitX();
    std::vector<int> sources, factors;     // signal indices (factors empty: plain mean)
    int coordinate = -1;
    bool wraps = false;
    // processing constants
    double alpha = 1.0;    // low-pass gain per step, 1 - exp(-h/tau) (1: no filter)
    double period = 0.0;   // s between samples (0: every step)
    int delay = 0;         // steps
    SensorRng rng;
    // state
    Vec3 v_prev_WP = Vec3::Zero();
    double raw_prev = 0.0, unwrapped = 0.0;
    double filtered = 0.0, held = 0.0;
    double next_sample = 0.0;
    std::vector<double> line;  // (delay + 1) ring buffer of processed samples
    int head = 0;
  };

  double measure(Sensor& s, const SensorInputs& in, bool first) const;
  static double draw(Sensor& s, double u);
  static double quantise(const Sensor& s, double y);
  void check_inputs(const SensorInputs& in) const;

  std::vector<Sensor> sensors_;
  std::vector<double> values_;
  double h_ = 0.0;
};

}  // namespace hudsim::physics
