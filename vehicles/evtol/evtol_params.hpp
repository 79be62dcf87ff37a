// Parameters of the seed 004 eVTOL air taxi (Suiçmez & Kutay, "Full envelope nonlinear flight
// controller design for a novel electric VTOL (eVTOL) air taxi"): one typed struct with the
// defaults of the paper's Tables 1 to 4 and Fig. 3, loaded from the scenario's `plant` block by
// load_evtol_params, and its signal names. The plant (plant/evtol/) and the controller's on-board
// knowledge (mass, inertia, lever arms and actuator limits, seed 004 section 3.2) read the same
// struct.
//
// Sources of the defaults (config/vehicles/evtol.yaml repeats each value with its source):
// - mass, inertia, reference lengths and areas, C_Q: Table 1;
// - forward-flight coefficients: the curve fits of Fig. 3 (DATCOM output fitted by the authors),
//   polynomials in alpha (deg) and Mach exactly as the figure prints them. The paper's ref. [27]
//   (the first author's 2021 METU PhD thesis) holds the DATCOM input and tables; it is not public
//   and was not used. Eq. (1) has C_L,alpha_dot and C_m,alpha_dot terms that Fig. 3 gives no value
//   for: they are left out (zero);
// - hover drag: eqs. (3)-(4), C_d,x = 0.74 (circular cylinder), C_d,y = C_d,z = 1.2 (plate); the
//   frontal areas are computed from the geometry by eq. (3) (pi h^2/4 = 3.14, l h = 8,
//   l h + S = 10.7 m^2; the paper rounds them to 3, 8 and 10);
// - blend of eq. (5): hover model below u = 10 m/s, forward-flight model above 20 m/s;
// - EDF sections: Table 3 (turn direction, mean lever arms; no vertical offset is given, so 0)
//   and Table 4 (section thrust limits, tilt limits and rate limit, actuator bandwidths). The
//   section thrust is the state and the control input: the EDF counts of Table 3 and C_T only
//   convert it to per-fan rpm (eq. (6)), which nothing here needs. (Table 3 as printed lists 9
//   EDFs per front section and 4 per wing section, against the text's 8 in front and 18 on the
//   wings and Table 4's 1,200 N = 4 x 300 N and 2,700 N = 9 x 300 N: the text is right.)
//
// Keys below `plant` (units in the names; angles in degrees in the file, radians in the struct):
//   mass.{mass_kg, Ixx_kgm2, Iyy_kgm2, Izz_kgm2}; gravity_m_s2;
//   geometry.{span_m, chord_m, wing_area_m2, fuselage_length_m, fuselage_height_m};
//   aero.forward.{CD0, CD_M, CD_M2, CD_alpha2_per_deg2} and aero.forward.<name>: [c0, c1, c2]
//     (the polynomial c0 + c1 alpha + c2 alpha^2, alpha in deg) for CL, CL_q, Cm, Cm_q, CY_beta,
//     CY_p, Cl_beta, Cl_p, Cl_r, Cn_beta, Cn_p, Cn_r (per deg where eq. (1) multiplies by a
//     quantity in deg);
//   aero.hover.{Cd_x, Cd_y, Cd_z}; aero.blend.{u_start_m_s, u_end_m_s};
//   propulsion.CQ_m; sections.<fl|fr|wl|wr>.{turn_direction (+1 CCW, -1 CW), x_m, y_m, z_m,
//     thrust_max_N, tilt_min_deg, tilt_max_deg};
//   actuators.thrust.{natural_frequency_rad_s, damping_ratio};
//   actuators.tilt.{natural_frequency_rad_s, damping_ratio, rate_limit_deg_s};
//   trim.altitude_m; envelope.{phi_max_deg, theta_max_deg, h_min_m, V_max_m_s}.
// Signals: truth p q r (rad/s), phi theta psi (rad), V (m/s), alpha beta (rad), Ax Ay Az (m/s^2),
//   X Y Z (m), Vx Vy Vz (m/s), h (m), u_body v_body w_body (m/s), gamma (rad), T_fl T_fr T_wl T_wr
//   (N), tilt_fl tilt_fr tilt_wl tilt_wr (rad), n_saturated (-) (plant/evtol/evtol_model.hpp says
//   what each is); actuators T_fl T_fr T_wl T_wr (N), tilt_fl tilt_fr tilt_wl tilt_wr (rad).
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <numbers>
#include <string>

#include "common/config.hpp"
#include "common/signals.hpp"

namespace indisim::vehicles::evtol {

inline constexpr double kDegree = std::numbers::pi / 180.0;  // rad

/// The four EDF sections, in the order of the control vector U of seed 004 eq. (12).
enum Section : int { kFrontLeft = 0, kFrontRight, kWingLeft, kWingRight, kSectionCount };

/// Short names of the sections ("fl", "fr", "wl", "wr"), as in the signal names T_fl, tilt_fl.
inline constexpr std::array<const char*, kSectionCount> kSectionNames = {"fl", "fr", "wl", "wr"};

struct EvtolMass {
  double mass = 500;  // kg, maximum take-off mass (Table 1)
  double Ixx = 353;   // kg m^2 (Table 1, J = diag(Ix, Iy, Iz))
  double Iyy = 732;   // kg m^2
  double Izz = 1017;  // kg m^2
};

struct EvtolGeometry {
  double span = 6.6;           // m, b_ref
  double chord = 0.45;         // m, mean aerodynamic chord
  double wing_area = 2.7;      // m^2, S
  double fuselage_length = 4;  // m, l_fus
  double fuselage_height = 2;  // m, h_fus
};

/// c0 + c1 alpha + c2 alpha^2 with alpha in degrees (the form of Fig. 3).
using AlphaPolynomial = std::array<double, 3>;

inline double polynomial_value(const AlphaPolynomial& polynomial, double alpha_deg) {
  return polynomial[0] + alpha_deg * (polynomial[1] + alpha_deg * polynomial[2]);
}

/// Fig. 3: the forward-flight coefficients. CL, Cm and CD are coefficients; the others are
/// derivatives per degree of beta or of the rate term of eq. (1).
struct ForwardAero {
  // C_D = CD0 + CD_M M + CD_alpha2 alpha_deg^2 + CD_M2 M^2
  double CD0 = 0.1425;
  double CD_M = -0.3395;
  double CD_M2 = 0.5479;
  double CD_alpha2 = 0.00038;  // 1/deg^2
  AlphaPolynomial CL{0, 0.1128, 0};
  AlphaPolynomial CL_q{0.3726, 0, 0};
  AlphaPolynomial Cm{0, -0.0425, 0};
  AlphaPolynomial Cm_q{-2.554, 0, 0};
  AlphaPolynomial CY_beta{-0.0075, 0, 0};
  AlphaPolynomial CY_p{0, -6.5e-5, 0};
  AlphaPolynomial Cl_beta{0, -6.68e-5, 0};
  AlphaPolynomial Cl_p{-0.0093, 0, -7.37e-6};
  AlphaPolynomial Cl_r{0, 4.21e-4, 0};
  AlphaPolynomial Cn_beta{-0.0066, 0, 0};
  AlphaPolynomial Cn_p{0, -1.88e-4, 0};
  AlphaPolynomial Cn_r{-1.11e-4, 0, -9.19e-6};
};

/// Eq. (4): flat-plate and cylinder drag around hover.
struct HoverAero {
  double Cd_x = 0.74;  // circular cylinder (seed 004 ref. [29])
  double Cd_y = 1.2;   // rectangular plate
  double Cd_z = 1.2;   // rectangular plate
};

/// Eq. (5): k_aero = 1 below u_start, (u_end - u)/(u_end - u_start) between, 0 above u_end.
struct AeroBlend {
  double u_start = 10;  // m/s, body x velocity where the forward-flight model starts
  double u_end = 20;    // m/s, where it is fully active
};

struct EdfSection {
  int turn_direction = 1;                              // td: +1 CCW, -1 CW (Table 3)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // m, mean lever arm from the c.g., body FRD
  double thrust_max = 0;                               // N, section total (Table 4); minimum 0
  double tilt_min = 0;                                 // rad (Table 4)
  double tilt_max = 0;                                 // rad
};

/// Second-order actuator w^2 / (s^2 + 2 zeta w s + w^2) with an optional rate limit.
struct SecondOrderActuator {
  double natural_frequency = 0;                                 // rad/s
  double damping_ratio = 1;                                     // -
  double rate_limit = std::numeric_limits<double>::infinity();  // unit/s
};

struct EvtolEnvelope {
  double phi_max = 80 * kDegree;    // rad
  double theta_max = 60 * kDegree;  // rad
  double h_min = -2;                // m: no ground model; below this the run counts as crashed
  double V_max = 150;               // m/s, airspeed
};

struct EvtolParams {
  EvtolMass mass;
  double gravity = 9.80665;  // m/s^2 (ISA g0)
  EvtolGeometry geometry;
  ForwardAero forward;
  HoverAero hover;
  AeroBlend blend;
  double CQ = 0.04;  // m, EDF torque per thrust Q = C_Q T (Table 1, eq. (6))
  std::array<EdfSection, kSectionCount> sections{{
      {+1, {2.1, -0.8, 0}, 1200, -30 * kDegree, 120 * kDegree},
      {-1, {2.1, 0.8, 0}, 1200, -30 * kDegree, 120 * kDegree},
      {-1, {-0.85, -2.05, 0}, 2700, 0, 120 * kDegree},
      {+1, {-0.85, 2.05, 0}, 2700, 0, 120 * kDegree},
  }};
  SecondOrderActuator thrust_actuator{25, 1};              // Table 4, no rate limit
  SecondOrderActuator tilt_actuator{10, 1, 90 * kDegree};  // Table 4
  double trim_altitude = 0;  // m, hover trim altitude of the initial state
  EvtolEnvelope envelope;
};

/// The truth signals of the eVTOL model, in order (header comment).
const SignalLayout& truth_signals();
/// Its actuators, in the order of U (seed 004 eq. (12)).
const SignalLayout& actuator_signals();

/// Frontal areas S_x, S_y, S_z (m^2) of eq. (3): pi h^2 / 4, l h, l h + S.
Eigen::Vector3d hover_drag_areas(const EvtolGeometry& geometry);

/// Reads the eVTOL keys of the `plant` block (all but model, integrator.*, output_rate_hz and
/// disturbances.*); invalid values throw config::ConfigError naming the key path.
EvtolParams load_evtol_params(const config::ParamReader& plant_block);

}  // namespace indisim::vehicles::evtol
