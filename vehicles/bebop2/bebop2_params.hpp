// Parameters of the Parrot Bebop 2 quadrotor of seed 001 (Sun, Wang, Chu & de Visser, "Incremental
// nonlinear fault-tolerant control of a quadrotor with complete loss of two opposing rotors"): one
// typed struct with defaults, loaded by one function from the `plant` block. Both the plant model
// (plant/bebop2/) and the controllers' on-board model (controller/bebop2/) read it.
//
// Sources of the defaults:
//   Table I of seed 001: mass, inertia, rotor inertia, thrust coefficient, arm b and angle beta,
//     yaw damping gamma, drag-to-thrust ratio sigma;
//   the authors' public simulation (SihaoSun/INDI_Quadrotor_FTC, simParams.m): motor time constant
//     1/30 s, rotor speed 0..1200 rad/s, rotor acceleration limit 5e4 rad/s^2, rotational damping
//     5e-5 N m s^2 on p and q, gravity 9.8124 m/s^2 (Delft);
//   Sun & de Visser (RA-L 2019), Bebop2Model/FM_BB2_6DOF.m of the same repository: rotor in-plane
//     force coefficients k4, k5, rotor hub moment coefficients k6, k7 (its k_model{6}, {7}) and
//     airframe drag coefficients k2, k3 (reference area S = 4 l_x l_y with the arm components
//     l_x = b cos beta, l_y = b sin beta).
//
// Rotor numbering and spin (seed 001 Fig. 3 and eq. (6)), body axes x forward, y right, z down:
//   rotor 1 front left  (+b cos beta, -b sin beta), spins counter-clockwise seen from above
//   rotor 2 front right (+b cos beta, +b sin beta), clockwise
//   rotor 3 rear right  (-b cos beta, +b sin beta), counter-clockwise
//   rotor 4 rear left   (-b cos beta, -b sin beta), clockwise
// The spin sign s_i is +1 for clockwise seen from above (angular velocity along +z_B), the s_n of
// seed 001 eq. (27): s = [-1, +1, -1, +1]. So rotors 1 and 3 push the nose right (+sigma in the
// third row of eq. (6)) and rotors 2 and 4 push it left.
//
// Keys below `plant` (units in the names):
//   mass_kg, inertia_kg_m2 [Ix, Iy, Iz], rotor_inertia_kg_m2 (I_p), thrust_coefficient_N_s2
//   (kappa, N per (rad/s)^2), arm_m (b), arm_angle_deg (beta), yaw_damping_N_m_s (gamma),
//   drag_thrust_ratio_m (sigma), gravity_m_s2, air_density_kg_m3;
//   motor.{time_constant_s, omega_min_rad_s, omega_max_rad_s, acceleration_max_rad_s2};
//   aero.{enabled, model (simple|sun_de_visser), k4, k5, k6, k7, k2 [2], k3 [2],
//   rotational_damping_N_m_s2 [3], rotor_radius_m, thrust_polynomial [16], torque_polynomial [16],
//   k1 [2], k8 [6], k9 [6], k10 [6]};
//   faults.{rotors_lost [indices 1..4], t_s, effectiveness [4]};
//   initial.{position_m [3], yaw_deg};
//   envelope.{max_tilt_deg, max_distance_m}.
#pragma once

#include <Eigen/Core>
#include <array>
#include <numbers>
#include <vector>

#include "common/config.hpp"
#include "common/signals.hpp"

namespace indisim::vehicles::bebop2 {

inline constexpr int kRotorCount = 4;
inline constexpr double kDegree = std::numbers::pi / 180.0;  // rad

/// Spin sign s_i of rotor i (0-based): +1 clockwise seen from above (see the header).
inline constexpr std::array<double, kRotorCount> kSpinSign = {-1.0, 1.0, -1.0, 1.0};
/// Sign of the roll (x) and pitch (y) moment of each rotor's thrust, seed 001 eq. (6) rows 1-2.
inline constexpr std::array<double, kRotorCount> kRollSign = {1.0, -1.0, -1.0, 1.0};
inline constexpr std::array<double, kRotorCount> kPitchSign = {1.0, 1.0, -1.0, -1.0};

struct Bebop2Motor {
  double time_constant_s = 1.0 / 30.0;  // s, first-order motor dynamics
  double omega_min = 0.0;               // rad/s
  double omega_max = 1200.0;            // rad/s
  double acceleration_max = 5e4;        // rad/s^2, symmetric
};

/// F_a and M_a of seed 001 eqs. (5)-(6) (see plant/bebop2/bebop2_model.hpp for the equations).
/// `simple`: seed 001's model, eqs. (5)-(6) with Table I's kappa, sigma and gamma, plus the
/// in-plane forces, hub moments and airframe drag of Sun & de Visser at the centre of mass's
/// airspeed and the public simulation's rotational damping. `sun_de_visser`: their complete
/// identified model (FM_BB2_6DOF.m and its data file model_individual_damage_BB2_v4.mat): each
/// rotor's thrust and torque coefficients as polynomials of its local advance ratio and incidence,
/// in-plane forces and hub moments at each hub's own velocity, and the airframe's forces and
/// moments; Table I's kappa, sigma and gamma then describe only the controllers' on-board model.
struct Bebop2Aerodynamics {
  enum class Model { simple, sun_de_visser };
  bool enabled = true;
  Model model = Model::simple;
  double k4 = -3.96215e-5;    // N/((m/s)(rad/s)), rotor in-plane force along the airflow
  double k5 = 2.29259e-5;     // N/((m/s)(rad/s)), rotor in-plane force across the airflow
  double k6 = 4.6444947e-6;   // N m/((m/s)(rad/s)), rotor hub moment about the axis across the flow
  double k7 = -9.6610559e-7;  // N m/((m/s)(rad/s)), rotor hub moment about the axis of the flow
  std::array<double, 2> k2 = {0.0300102, -0.0891891};  // -, airframe drag along x_B
  std::array<double, 2> k3 = {-0.509321, 0.399665};    // -, airframe drag along y_B
  // N m s^2, -sign(Omega) k Omega^2 per axis (simple model). The public simulation's yaw value 1e-4
  // is left out: Table I's gamma is the yaw damping of this model (see bebop2_model.hpp).
  std::array<double, 3> rotational_damping = {5e-5, 5e-5, 0.0};
  // sun_de_visser only (its data file; rotor radius from Bebop2_guido_parameters.mat):
  double rotor_radius = 0.075;  // m
  // C_T and C_Q over [1, mu, mu^2, mu^3, mu^4, mu^5, mu a, mu^2 a, mu^3 a, mu^4 a, mu a^2,
  // mu^2 a^2, mu^3 a^2, mu a^3, mu^2 a^3, mu a^4], mu the advance ratio, a the incidence (rad).
  std::array<double, 16> thrust_polynomial = {
      1.5608699336e-02,  -5.5203712207e-02, 6.8373739472e-01,  -2.2386746544e+00,
      3.0487551954e+00,  -1.5151394629e+00, -1.4452997585e-02, 4.5664172756e-01,
      -5.2451229105e-01, 2.3311292320e-01,  -2.5847908176e-02, 4.0081035350e-02,
      -1.1555207087e-02, -2.2312195772e-03, -2.2536635249e-02, 3.3603579144e-03};
  std::array<double, 16> torque_polynomial = {
      -2.2666284e-03,   -1.1272325e-03,   3.6755813e-03,  -1.008448301e-01,
      2.25989504e-01,   -1.462570465e-01, -3.0488011e-03, -7.4756002e-03,
      -1.111295173e-01, 1.215421861e-01,  3.3562636e-03,  3.634029e-03,
      -7.2880066e-03,   1.1629569e-03,    2.5734357e-03,  -6.805636e-04};
  std::array<double, 2> k1 = {0.8383, -2.8537};  // -, airframe force along -z_B
  std::array<double, 6> k8 = {0.0117443488,  -0.0004978306, 0.0168768947,
                              -0.0264817272, 0.0624349136,  -0.0456888184};  // -, roll moment
  std::array<double, 6> k9 = {-0.0846258515, 0.2764628618, 0.1018825242,
                              -0.1941857221, 0.0362841838, 0.0197867764};  // -, pitch moment
  std::array<double, 6> k10 = {-0.0307292466, 0.0759085412, -0.0133990209,
                               -0.0450667695, 0.0155219503, -0.0057219661};  // -, yaw moment
};

struct Bebop2Vehicle {
  double mass = 0.410;                                 // kg, m_v
  Eigen::Vector3d inertia{1.45e-3, 1.26e-3, 2.52e-3};  // kg m^2, diag(Ix, Iy, Iz)
  double rotor_inertia = 8.00e-6;                      // kg m^2, I_p
  double thrust_coefficient = 1.90e-6;                 // N/(rad/s)^2, kappa-bar
  double arm = 0.145;                                  // m, b
  double arm_angle = 52.6 * kDegree;                   // rad, beta
  double yaw_damping = 1.50e-3;                        // N m s, gamma
  double drag_thrust_ratio = 0.01;                     // m, sigma
  double gravity = 9.8124;                             // m/s^2
  double air_density = 1.225;                          // kg/m^3
  Bebop2Motor motor;
  Bebop2Aerodynamics aero;

  double arm_x() const;  // m, b cos beta
  double arm_y() const;  // m, b sin beta
};

/// Rotor failures as scenario events (issue: rotor faults): from t_s on, the rotors listed are
/// lost (no thrust, no drag torque, no gyroscopic moment: the propeller is gone) and every other
/// rotor produces `effectiveness` times its thrust, torque and in-plane force.
struct Bebop2Faults {
  std::vector<int> rotors_lost;  // 0-based indices, ascending, no duplicates
  double t_s = 0.0;              // s
  std::array<double, kRotorCount> effectiveness = {1.0, 1.0, 1.0, 1.0};  // -, in [0, 1]

  bool lost(int rotor) const;
  /// True when exactly two diagonally opposite rotors (1 and 3, or 2 and 4) are lost.
  bool two_opposing() const;
};

struct Bebop2Initial {
  Eigen::Vector3d position{0.0, 0.0, -1.5};  // m, earth NED
  double yaw = 0.0;                          // rad
};

struct Bebop2Envelope {
  double max_tilt = 80.0 * kDegree;  // rad, angle of the thrust axis from the vertical
  double max_distance = 10.0;        // m, from the initial position
};

struct Bebop2Params {
  Bebop2Vehicle vehicle;
  Bebop2Faults faults;
  Bebop2Initial initial;
  Bebop2Envelope envelope;
};

/// Loads the keys of the header comment from the `plant` block (model, integrator.*,
/// output_rate_hz and disturbances.* belong to the plant node). Errors name the key path; two
/// adjacent rotors lost from t = 0 are one (no hover equilibrium holds the thrust axis up).
Bebop2Params load_bebop2_params(const config::ParamReader& plant_block);

/// The truth signals of the Bebop 2 model, in order: X Y Z (m), Vx Vy Vz (m/s), phi theta psi
/// (rad), p q r (rad/s), omega1..omega4 (rad/s), Ax Ay Az (m/s^2), V_wind (m/s)
/// (plant/bebop2/bebop2_model.hpp says what each is).
const SignalLayout& truth_signals();
/// Its actuators: the rotor speed commands omega1..omega4 (rad/s).
const SignalLayout& actuator_signals();

}  // namespace indisim::vehicles::bebop2
