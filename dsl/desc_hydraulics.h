// Typed description of volumes, pumps, valves, cylinders and their ports.
// Plain data in SI units, filled by the hydraulics schema loader in dsl/.
//
// A circuit is a set of named nodes and components. A node is either a control volume (a pressure
// state, Eq 10; hoses are volumes) or a fixed-pressure node (tank, constant-pressure source). Every
// component port names the node it opens into. Cylinder chambers add their swept volume to the
// volume their port opens into. Pressures are gauge pressures (tank = 0 Pa).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace hudsim::dsl {

// Where an entry was written (filled by the schema loader; empty when built in code).
struct HydraulicsSource {
  std::string file;
  int line = 0;
  int column = 0;
};

// Oil and entrained air. Effective bulk modulus (pressure dependent when air_fraction > 0):
//   1/B_e(p) = 1/B_oil + 1/B_wall + X(p) / (n p_abs),  X(p) = X0 (p_atm / p_abs)^(1/n).
struct HydraulicFluidDesc {
  double bulk_modulus = 1.5e9;          // Pa, oil
  double wall_bulk_modulus = 0.0;       // Pa, hose/wall compliance; 0 = rigid walls
  double air_fraction = 0.0;            // 1, entrained air volume fraction at atmospheric pressure
  double polytropic_index = 1.4;        // 1, air compression exponent
  double atmospheric_pressure = 101325.0;  // Pa absolute
  double cavitation_pressure = -0.95e5;    // Pa gauge: pressure floor of every volume
  double transition_pressure = 2.0e4;   // Pa: laminar regularisation of the square-root law near dp = 0
};

struct HydraulicVolumeDesc {
  std::string name;
  double volume = 0.0;             // m^3 (hose / line volume; cylinder chambers add theirs)
  double initial_pressure = 0.0;   // Pa gauge
  double bulk_modulus = 0.0;       // Pa; 0 = the fluid's
  HydraulicsSource where;
};

// Fixed-pressure node: a tank (pressure 0) or a constant-pressure source for tests.
struct HydraulicFixedNodeDesc {
  enum class Kind { kTank, kPressureSource };
  std::string name;
  Kind kind = Kind::kTank;
  double pressure = 0.0;  // Pa gauge
  HydraulicsSource where;
};

// Fixed-displacement pump: Q = D / (2 pi) * omega * eta_v; torque on the engine D dp / (2 pi eta_hm).
struct HydraulicPumpDesc {
  std::string name;
  std::string inlet, outlet;                 // node names
  double displacement = 0.0;                 // m^3/rev
  double volumetric_efficiency = 0.95;       // 1
  double hydromechanical_efficiency = 0.9;   // 1
  bool driven_by_engine = true;              // speed = Coupling::engine_speed * gear_ratio
  double gear_ratio = 1.0;                   // pump speed / engine speed
  double constant_speed = 0.0;               // rad/s, used when !driven_by_engine
  HydraulicsSource where;
};

// Pressure-relief valve: Q = rated_flow (dp - p_crack) / (p_full - p_crack) for dp > p_crack.
struct HydraulicReliefValveDesc {
  std::string name;
  std::string inlet, outlet;
  double cracking_pressure = 0.0;   // Pa
  double full_flow_pressure = 0.0;  // Pa, pressure at rated_flow
  double rated_flow = 0.0;          // m^3/s
  HydraulicsSource where;
};

// Check valve inlet -> outlet: opens linearly from cracking_pressure over opening_pressure,
// then Q = Cv x sgn(dp) sqrt(|dp|) with x the opening.
struct HydraulicCheckValveDesc {
  std::string name;
  std::string inlet, outlet;
  double flow_constant = 0.0;        // Cv, m^3/(s sqrt(Pa))
  double cracking_pressure = 0.5e5;  // Pa
  double opening_pressure = 0.5e5;   // Pa from cracked to fully open
  HydraulicsSource where;
};

// Orifice / throttle between two nodes: Q = Cv sgn(dp) sqrt(|dp|) (+ laminar conductance G dp).
struct HydraulicOrificeDesc {
  std::string name;
  std::string a, b;
  double flow_constant = 0.0;        // Cv, m^3/(s sqrt(Pa))
  double laminar_conductance = 0.0;  // m^3/(s Pa), e.g. a leakage
  HydraulicsSource where;
};

// Proportional 4/3 directional control valve. Metering edges P->A, B->T (U > 0) and P->B, A->T
// (U < 0), each Q = Cv x sgn(dp) sqrt(|dp|) (Eq 11) with x = clamp(+-U + underlap, 0, 1) + leakage.
// Spool: Udot = (U_ref - U) / tau (Eq 12), U_ref = gain * input. Open centre: a P->bypass passage
// (bypass defaults to T) of opening clamp(1 - |U| / open_centre_closing, 0, 1).
struct HydraulicDirectionalValveDesc {
  // kChannel: the machine's control map routes a driver control to it (ActuatorInputs::channel).
  enum class Input { kNone, kLoaderLift, kLoaderTilt, kChannel };
  std::string name;
  std::string p, t, a, b;
  std::string bypass;                     // open-centre passage target; empty = t
  double flow_constant = 0.0;             // Cv per metering edge, m^3/(s sqrt(Pa))
  double time_constant = 0.03;            // s
  double underlap = 0.0;                  // 1 (relative spool travel)
  double leakage = 0.0;                   // 1, relative opening always present on every edge
  bool open_centre = false;
  double open_centre_flow_constant = 0.0; // Cv of the P->bypass passage; 0 = flow_constant
  double open_centre_closing = 0.3;       // |U| at which the centre passage is closed
  Input input = Input::kNone;
  double input_gain = 1.0;                // U_ref = gain * input, clamped to [-1, 1]
  int channel = -1;                       // kChannel: index into ActuatorInputs::channel
  double initial_spool = 0.0;
  HydraulicsSource where;
};

// Double-acting cylinder between point_a on body_a (barrel, cap end) and point_b on body_b (rod eye).
// Stroke s = |p_WB - p_WA| - closed_length; chamber A (piston side, area pi bore^2/4) opens into
// port_a, chamber B (rod side, area pi (bore^2 - rod^2)/4) into port_b. Force Eq 13:
// F = p_A A_A - p_B A_B - F_mu - F_stop pushes the two points apart.
struct HydraulicCylinderDesc {
  std::string name;
  std::string body_a, body_b;                // body names of the mechanism
  std::array<double, 3> point_a{};           // m, in body_a's frame (authored origin and axes)
  std::array<double, 3> point_b{};           // m, in body_b's frame (authored origin and axes)
  std::string port_a, port_b;                // volume names
  double bore = 0.0;                         // m
  double rod = 0.0;                          // m
  double stroke = 0.0;                       // m
  double closed_length = 0.0;                // m, pin-to-pin length at s = 0
  double dead_volume_a = 0.0;                // m^3
  double dead_volume_b = 0.0;                // m^3
  // Seal friction, Stribeck-Tustin: F_mu = (F_c + (F_s - F_c) exp(-(v/v_s)^2)) tanh(v/v_t) + b v.
  double coulomb_friction = 0.0;             // N
  double static_friction = 0.0;              // N
  double stribeck_velocity = 0.01;           // m/s
  double tanh_velocity = 1e-3;               // m/s, smoothing of sgn(v)
  double viscous_friction = 0.0;             // N s/m
  // Cushioned end stops: extra damping within cushion_length of either end, then a stiff stop.
  double cushion_length = 0.02;              // m
  double cushion_damping = 2.0e5;            // N s/m at the very end (ramps up linearly)
  double end_stop_stiffness = 5.0e7;         // N/m beyond the stroke
  double end_stop_damping = 2.0e5;           // N s/m beyond the stroke
  double leakage_conductance = 0.0;          // m^3/(s Pa), internal A <-> B
  HydraulicsSource where;
};

struct HydraulicsDesc {
  HydraulicFluidDesc fluid;
  std::vector<HydraulicVolumeDesc> volumes;
  std::vector<HydraulicFixedNodeDesc> fixed_nodes;
  std::vector<HydraulicPumpDesc> pumps;
  std::vector<HydraulicReliefValveDesc> relief_valves;
  std::vector<HydraulicCheckValveDesc> check_valves;
  std::vector<HydraulicOrificeDesc> orifices;
  std::vector<HydraulicDirectionalValveDesc> directional_valves;
  std::vector<HydraulicCylinderDesc> cylinders;

  bool empty() const {
    return volumes.empty() && fixed_nodes.empty() && pumps.empty() && relief_valves.empty() &&
           check_valves.empty() && orifices.empty() && directional_valves.empty() && cylinders.empty();
  }
};

}  // namespace hudsim::dsl
