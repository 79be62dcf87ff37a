// Parrot Bebop 2 quadrotor with rotor failures: the plant of seed 001 (Sun, Wang, Chu & de Visser,
// "Incremental nonlinear fault-tolerant control of a quadrotor with complete loss of two opposing
// rotors"), eqs. (1)-(6), with the aerodynamic F_a, M_a of Sun & de Visser (RA-L 2019) in one of
// two forms (plant.aero.model, below; coefficients in vehicles/bebop2/bebop2_params.hpp). Rotor
// numbering and spin: that header (seed 001 Fig. 3: rotor 1 front left, 2 front right, 3 rear
// right, 4 rear left; 1 and 3 spin counter-clockwise seen from above, 2 and 4 clockwise).
//
// Inputs:  command omega1..omega4 (rad/s): rotor speed commands, held between switching instants.
//          Disturbances (optional): wind (m/s, earth NED, constant or a time profile), Dryden
//          turbulence (body gusts), injected body forces (N) and moments (N m).
// Outputs (truth_signals()): X Y Z (m, earth NED), Vx Vy Vz (m/s, earth NED), phi theta psi (rad,
//          z-y-x Euler angles; psi continuous, not wrapped, so the spinning vehicle's heading is a
//          smooth signal the sensor emulator may interpolate), p q r (rad/s, body), omega1..omega4
//          (rad/s, rotor speeds), Ax Ay Az (m/s^2, specific force in body axes: what an
//          accelerometer at the centre of mass measures, -g along z in hover), V_wind (m/s, speed
//          of the mean wind at t).
// States (Bebop2State): position, earth velocity, attitude quaternion body -> NED (w x y z), body
//          rates, the four rotor speeds and the heading psi integrated from the Euler kinematics
//          (only to unwrap the heading of the quaternion, see outputs()).
// Rates:   continuous; `derivatives` and `outputs` do not allocate.
// Envelope (crash): Z > 0 with Vz > 0 (through the ground, NED), tilt of the thrust axis from the
//          vertical beyond envelope.max_tilt_deg, or a distance from the initial position beyond
//          envelope.max_distance_m.
// Initial state: at plant.initial.position_m in the equilibrium of relaxed_hover_equilibrium() for
//          the rotors working at t = 0 (the faults apply from t = 0 when plant.faults.t_s = 0, so
//          the paper's tests start already spinning on two rotors, as they flew); with the
//          identified model refined from there by Gauss-Newton, in still air.
//
// Equations (R body -> NED, Omega = [p q r], omega_i rotor speeds, e_i(t) the rotor's
// effectiveness: 1 before plant.faults.t_s, then 0 for a lost rotor and faults.effectiveness_i
// otherwise):
//   P' = V;  m V' = m g e_z + R F;  q' = q (x) [0, Omega]/2 + (1 - |q|^2) q  (eqs. (1)-(3); the
//     last term removes the integrator's drift off the unit sphere, zero on the exact solution);
//   I Omega' = -Omega x I Omega + M  (eq. (4), I = diag(Ix, Iy, Iz));
//   rotor i at d_i = [x_i, y_i, 0] (x_i = +-b cos beta, y_i = +-b sin beta), spin sign s_i, local
//   air-relative velocity [u_i v_i w_i] (body):
//     thrust T_i along -z_B and torque N_i about z_B;
//     in-plane force [X_i, Y_i] = e_i omega_i [k4 u_i + s_i k5 v_i, -s_i k5 u_i + k4 v_i] and hub
//     moment [L_i, M_i] = e_i omega_i [s_i k7 u_i - k6 v_i, k6 u_i + s_i k7 v_i] (Sun & de Visser);
//   F = sum_i [X_i, Y_i, -T_i] + airframe force + injected force;
//   M = sum_i (d_i x [X_i, Y_i, -T_i] + [L_i, M_i, N_i])  (the b sin beta, b cos beta rows of eq.
//   (6))
//     - Omega x H e_z - H' e_z, H = I_p sum_{i not lost} s_i omega_i  (gyroscopic and rotor
//       acceleration terms of eq. (6)) + airframe moment + damping + injected moment;
//   motors: omega_i' = clamp((clamp(omega_c,i, omega_min, omega_max) - omega_i)/tau, +-a_max).
// aero.model simple (seed 001's model):
//   T_i = e_i kappa omega_i |omega_i| (eq. (5)), N_i = -s_i sigma T_i (eq. (6)); [u_i v_i w_i] the
//   centre of mass's air-relative velocity; airframe drag X0 = (rho S/2)(k2_1 u V + k2_2 u|u|),
//   Y0 = (rho S/2)(k3_1 v V + k3_2 v|v|), S = 4 b^2 sin beta cos beta (the public model's
//   [|u/V|, (u/V)^2] U sign(u/V) k2, U = rho V^2 S/2, without the division by V); damping
//   -[0, 0, gamma r_a] (eq. (6)) - k (.) Omega_a (.) |Omega_a|, Omega_a the rates relative to the
//   air. Why the centre of mass's velocity and not each hub's: the forces and moments are linear in
//   the local velocity, so a hub's extra velocity Omega x d_i adds, for opposite rotors at one
//   speed, exactly the yaw moment -|k4| b^2 sum_i e_i omega_i r: 1.7e-3 N m s at the two-rotor
//   hover, the physics of Table I's gamma = 1.5e-3 N m s, which the paper identified and uses.
//   Counting both would damp the yaw twice.
// aero.model sun_de_visser (the identified model the authors' simulation runs):
//   [u_i v_i w_i] = the hub's own velocity (air-relative velocity + Omega_a x d_i); advance ratio
//   mu_i = |[u_i v_i w_i]| / (omega_i R) (at most 0.6), incidence a_i = atan(w_i / |[u_i v_i]|);
//   T_i = e_i C_T(mu_i, a_i) rho (omega_i R)^2 pi R^2, N_i = e_i s_i C_Q(mu_i, a_i) rho (omega_i
//   R)^2 pi R^3 (polynomials of vehicles/bebop2/bebop2_params.hpp); airframe force X0, Y0 as above
//   and T0 = -U sign(w/V)(k1_1 |w/V| + k1_2 (w/V)^2) along -z_B; airframe moments U sign(.) (k [x1,
//   x1^2, x1 x2, x1^3, x1 x2^2, x1^2 x2]) with (x1, x2) = (|v/V|, w/V) for roll (k8, sign of v),
//   (|u/V|, w/V) for pitch (k9, sign of u), (|v/V|, |u/V|) for yaw (k10, sign of u v); no gamma and
//   no rotational damping (the identified forces carry them).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "common/config.hpp"
#include "plant/disturbances.hpp"
#include "plant/plant_model.hpp"
#include "vehicles/bebop2/bebop2_params.hpp"

namespace indisim::plant::bebop2 {

using vehicles::bebop2::Bebop2Params;
using vehicles::bebop2::kRotorCount;

// clang-format off
enum Bebop2State : int {
  kX = 0, kY, kZ,                        // m, earth NED
  kVx, kVy, kVz,                         // m/s, earth NED
  kQuatW, kQuatX, kQuatY, kQuatZ,        // body -> NED
  kP, kQ, kR,                            // rad/s, body
  kOmega1, kOmega2, kOmega3, kOmega4,    // rad/s, rotor speeds
  kHeading,                              // rad, psi integrated (unwrapping only)
  kStateSize
};
// clang-format on

/// The relaxed-hover equilibrium (seed 001 section V.A, eq. (47)): the thrust axis vertical,
/// p = q = 0, total thrust m g, no roll or pitch moment, and the yaw rate at which the damping
/// balances the rotors' drag torques (zero with four rotors).
struct Bebop2Equilibrium {
  std::array<double, kRotorCount> omega{};  // rad/s
  double yaw_rate = 0;                      // rad/s, r-bar
};

/// Solves for the equilibrium with the rotors' effectiveness `effectiveness` (0: lost), in still
/// air. Throws std::invalid_argument when none exists (two adjacent rotors lost, a rotor beyond
/// omega_max).
Bebop2Equilibrium relaxed_hover_equilibrium(const vehicles::bebop2::Bebop2Vehicle& vehicle,
                                            const std::array<double, kRotorCount>& effectiveness);

class Bebop2Model final : public PlantModel {
 public:
  /// `disturbances` may be null; when given it must outlive the model. Throws
  /// std::invalid_argument when the initial configuration has no equilibrium.
  Bebop2Model(const Bebop2Params& params, const Disturbances* disturbances);

  const SignalLayout& actuators() const override { return vehicles::bebop2::actuator_signals(); }
  const SignalLayout& truth_signals() const override { return vehicles::bebop2::truth_signals(); }
  /// Every rotor's speed range, motor.omega_{min,max}.
  std::vector<ActuatorRange> actuator_ranges() const override;
  int state_size() const override { return kStateSize; }
  Eigen::VectorXd initial_state() const override;
  Eigen::VectorXd initial_command() const override;
  void derivatives(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& command,
                   Eigen::Ref<Eigen::VectorXd> xdot) const override;
  void outputs(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
               const Eigen::Ref<const Eigen::VectorXd>& command,
               Eigen::Ref<Eigen::VectorXd> y) const override;
  std::optional<std::string> envelope_violation(
      const Eigen::Ref<const Eigen::VectorXd>& y) const override;

  const Bebop2Params& params() const { return params_; }
  const Bebop2Equilibrium& initial_equilibrium() const { return initial_; }
  /// e_i(t): 1 before the fault time, then 0 for lost rotors and the configured effectiveness.
  std::array<double, kRotorCount> effectiveness(double t_s) const;

  /// Body force (N, without gravity) and moment (N m) at (t, x) with rotor accelerations
  /// `omega_dot` (for the I_p omega-dot term of eq. (6)).
  struct Loads {
    Eigen::Vector3d force;
    Eigen::Vector3d moment;
  };
  Loads loads(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
              const Eigen::Vector4d& omega_dot) const;

 private:
  Loads loads_with(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Vector4d& omega_dot, const Disturbances* disturbances) const;
  /// The equilibrium of the identified aerodynamic model in still air, by Gauss-Newton from
  /// `start`.
  Bebop2Equilibrium refine_equilibrium(const Bebop2Equilibrium& start) const;
  /// C_T and C_Q of the identified model for a rotor with local air-relative velocity `local`
  /// (m/s, body) at speed omega (rad/s).
  std::pair<double, double> rotor_coefficients(const Eigen::Vector3d& local, double omega) const;
  /// The identified model's airframe force along z_B (N) and moments (N m) beyond X0 and Y0.
  Eigen::Vector3d airframe_extra_force(const Eigen::Vector3d& air_velocity,
                                       double half_rho_s) const;
  Eigen::Vector3d airframe_moment(const Eigen::Vector3d& air_velocity, double half_rho_s) const;
  Eigen::Vector4d rotor_accelerations(const Eigen::Ref<const Eigen::VectorXd>& x,
                                      const Eigen::Ref<const Eigen::VectorXd>& command) const;

  Bebop2Params params_;
  const Disturbances* disturbances_;
  Bebop2Equilibrium initial_;
  std::array<double, kRotorCount> rotor_x_{};  // m, body x of each hub
  std::array<double, kRotorCount> rotor_y_{};  // m, body y of each hub
};

}  // namespace indisim::plant::bebop2
