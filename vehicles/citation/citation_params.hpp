// Parameters of the Cessna Citation 6-DOF plant (DASMAT Citation 500 and PH-LAB Cit_par data), the
// model its controllers carry on board too, and its signal names.
//
// One typed struct with defaults, loaded by one function from the `plant` block. The defaults are
// the TU Delft DASMAT Citation 500 set (`plant.aero_set: citation500`); `plant.aero_set:
// citation_phlab` takes the PH-LAB Citation II (model 550) defaults instead. Every value can be
// overridden key by key; the files config/vehicles/citation500.yaml and citation_phlab.yaml list
// each value with its source.
//
// Aerodynamic model (stability-derivative form about a reference point alpha0, delta_e0):
// lift and drag act in stability axes, rotated by the actual air-relative alpha into body axes,
//   CL = CL0 + CL_alpha da + CL_alpha_dot alpha_dot c/V + CL_q q c/V + CL_delta_e dde
//   CD = CD0 + CD_alpha da + CD_delta_e dde
//   Cm = Cm0 + Cm_alpha da + Cm_alpha_dot alpha_dot c/V + Cm_q q c/V + Cm_delta_e dde
// with da = alpha - alpha0 and dde = delta_e - delta_e0; side force, rolling and yawing moment in
// body axes with p^ = p b/2V, r^ = r b/2V:
//   CY = CY_beta beta + CY_p p^ + CY_r r^ + CY_delta_a delta_a + CY_delta_r delta_r (Cl, Cn alike).
// All derivatives are per radian; moments about the centre of gravity.
//
// Config keys below `plant` (units in the key names): aero_set; geometry.{wing_area_m2, span_m,
// chord_m}; mass.{mass_kg, Ixx_kgm2, Iyy_kgm2, Izz_kgm2, Ixz_kgm2}; aero.<coefficient> (names as
// the fields below, plus aero.alpha0_rad, aero.delta_e0_rad); actuators.{model (first_order|ideal),
// bandwidth_rad_s, delta_a|delta_e|delta_r.{min_deg, max_deg, rate_deg_s}};
// thrust.{time_constant_s, min_N, max_N, speed_kp_N_per_m_s, speed_ki_N_per_m};
// atmosphere.{rho0_kg_m3, T0_K, lapse_K_m, R_J_kgK, g0_m_s2}; trim.{V_m_s, altitude_m, in_wind};
// envelope.{alpha_min_deg, alpha_max_deg, V_min_m_s, V_max_m_s, h_min_m, phi_max_deg,
// theta_max_deg}.
#pragma once

#include <Eigen/Core>
#include <numbers>
#include <string>

#include "common/config.hpp"
#include "common/signals.hpp"
#include "vehicles/atmosphere.hpp"

namespace indisim::vehicles::citation {

inline constexpr double kDegree = std::numbers::pi / 180.0;  // rad

struct CitationGeometry {
  double wing_area = 24.99;  // m^2, S
  double span = 13.325;      // m, b
  double chord = 1.991;      // m, mean aerodynamic chord c
};

/// Body axes x forward, y right, z down. The inertia tensor is [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz]
/// with Ixz = integral of x z dm (the convention of Stevens & Lewis and of DASMAT).
struct CitationMassProperties {
  double mass = 4500;    // kg
  double Ixx = 11187.8;  // kg m^2
  double Iyy = 22854.8;  // kg m^2
  double Izz = 31974.8;  // kg m^2
  double Ixz = 1930.1;   // kg m^2
};

/// Stability and control derivatives (per radian) about the reference point; see the header
/// comment.
struct CitationAeroDerivatives {
  double alpha0 = 0.07504;     // rad, reference angle of attack
  double delta_e0 = -0.04099;  // rad, reference elevator deflection
  double CL0 = 0.5325, CL_alpha = 5.50, CL_alpha_dot = 0, CL_q = 5.42, CL_delta_e = 0.58;
  double CD0 = 0.0385, CD_alpha = 0.341, CD_delta_e = 0.030;
  double Cm0 = 0, Cm_alpha = -0.884, Cm_alpha_dot = 0, Cm_q = -10.21, Cm_delta_e = -1.435;
  double CY_beta = -0.75, CY_p = 0, CY_r = 0.85, CY_delta_a = -0.04, CY_delta_r = 0.23;
  double Cl_beta = -0.1002, Cl_p = -0.440, Cl_r = 0.203, Cl_delta_a = -0.185, Cl_delta_r = 0.0325;
  double Cn_beta = 0.1478, Cn_p = -0.0873, Cn_r = -0.206, Cn_delta_a = -0.0115, Cn_delta_r = -0.102;
};

/// One control surface: first-order actuator with position and rate limits.
struct SurfaceLimits {
  double min = 0;       // rad
  double max = 0;       // rad
  double rate_max = 0;  // rad/s, symmetric
};

struct CitationActuators {
  // rad/s, first-order actuator 1/(s/bandwidth + 1) (seed 000 section III).
  double bandwidth = 13.0;
  // `actuators.model: ideal`: each surface equals its command clipped to the travel, with no lag
  // and no rate limit (seed 003 Fig. 7, tau_a = 0); bandwidth and rate_deg_s are then unused.
  bool ideal = false;
  // Position limits: DASMAT. Rate limits: 40 deg/s on all three surfaces, our
  // choice (neither seed 000 nor DASMAT states one), see config/vehicles/citation500.yaml.
  // Signs: positive aileron rolls left (Cl_delta_a < 0), positive elevator (trailing edge down)
  // pitches down, positive rudder yaws left (Cn_delta_r < 0).
  SurfaceLimits delta_a{-37 * kDegree, 37 * kDegree, 40 * kDegree};
  SurfaceLimits delta_e{-20 * kDegree, 15 * kDegree, 40 * kDegree};
  SurfaceLimits delta_r{-22 * kDegree, 22 * kDegree, 40 * kDegree};
};

/// Thrust along the body x axis through the centre of gravity, with a first-order lag and an
/// airspeed-hold PI loop: demand = integrator + kp (V_ref - V), d integrator/dt = ki (V_ref - V).
struct CitationThrust {
  double time_constant = 0.5;  // s (DASMAT: JT15D fan spool dN1/dt = 2 (N1_demand - N1))
  double min = 0;              // N
  double max = 19570;          // N, 2 x 2200 lbf sea-level static (JT15D-1)
  double speed_kp = 2250;      // N/(m/s)
  double speed_ki = 450;       // N/(m s)
};

struct CitationTrimCondition {
  double airspeed = 100;   // m/s, true airspeed (seed 000)
  double altitude = 6000;  // m (seed 000)
  // true: the initial state is trimmed relative to the air mass (a constant wind only moves the
  // ground track); false: trimmed in still air, so the wind of t = 0 meets the trimmed aircraft
  // as a step in airspeed, alpha and beta (seed 000 section V.C: the INDI controller "has to adapt
  // to the constant wind", which it "eventually" rejects).
  bool in_wind = true;
};

struct CitationEnvelope {
  double alpha_min = -10 * kDegree;  // rad
  double alpha_max = 20 * kDegree;   // rad
  double V_min = 40;                 // m/s
  double V_max = 200;                // m/s
  double h_min = 0;                  // m
  double phi_max = 80 * kDegree;     // rad
  double theta_max = 60 * kDegree;   // rad
};

struct CitationParams {
  std::string aero_set = "citation500";
  CitationGeometry geometry;
  CitationMassProperties mass;
  CitationAeroDerivatives aero;
  CitationActuators actuators;
  CitationThrust thrust;
  IsaConstants atmosphere;  // the ISA of vehicles/atmosphere.hpp; heat_capacity_ratio unused
  CitationTrimCondition trim;
  CitationEnvelope envelope;
};

/// The PH-LAB Citation II (model 550) defaults: Cit_par geometry, inertia and derivatives converted
/// to the lift/drag form above (conversion and assumptions in config/vehicles/citation_phlab.yaml).
CitationParams citation_phlab_defaults();

/// The body-axis inertia tensor [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz] (kg m^2), as seed 000 eq. (17)
/// uses it.
Eigen::Matrix3d inertia_matrix(const CitationMassProperties& mass);

/// Reads every key of the `plant` block except model, integrator.*, output_rate_hz and
/// disturbances.* (read by the plant runner). Invalid values throw config::ConfigError naming the
/// key path.
CitationParams load_citation_params(const config::ParamReader& plant_block);

/// The truth signals of the Citation model, in order: p q r (rad/s), phi theta psi (rad), V (m/s),
/// alpha beta (rad), Ax Ay Az (m/s^2), ny (g), X Y Z (m, NED), Vx Vy Vz (m/s, NED), delta_a
/// delta_e delta_r (rad), thrust (N), h (m).
const SignalLayout& truth_signals();
/// Its actuators, in order: delta_a delta_e delta_r (rad).
const SignalLayout& actuator_signals();

}  // namespace indisim::vehicles::citation
