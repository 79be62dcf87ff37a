// The eVTOL air taxi of seed 004 (Suiçmez & Kutay, "Full envelope nonlinear flight controller
// design for a novel electric VTOL (eVTOL) air taxi", section 2): a 6-DOF rigid body with 26
// tilting electric ducted fans combined into four sections (front left/right, wing left/right), no
// control surfaces. Model `evtol`.
//
// Inputs:
//   command u_c = [T_fl T_fr T_wl T_wr] (N, section thrust) and [tilt_fl tilt_fr tilt_wl tilt_wr]
//   (rad, section tilt: 0 thrust forward, 90 deg thrust up), the U of eq. (12);
//   disturbances (optional): wind (m/s, earth NED), turbulence (body gusts), injected body forces
//   (N) and moments (N m): the F_dist, M_dist of eqs. (10)-(11).
// Outputs (truth_signals()):
//   p q r (rad/s), phi theta psi (rad), V (m/s, air-relative), alpha beta (rad, air-relative),
//   Ax Ay Az (m/s^2, specific force, body), X Y Z (m, NED), Vx Vy Vz (m/s, NED, ground-relative),
//   h (m, -Z), u_body v_body w_body (m/s, body axes, ground-relative), gamma (rad, flight-path
//   angle atan2(-Vz, ground speed)), T_fl T_fr T_wl T_wr (N, section thrust), tilt_fl tilt_fr
//   tilt_wl tilt_wr (rad), n_saturated (the number of the eight actuators saturated at this
//   instant: command outside its range, rate demand beyond the rate limit, or position clipped).
// States (EvtolState): NED position; body velocity u v w; Euler angles phi theta psi (z-y-x);
//   body rates p q r; per section thrust T and its rate demand, tilt and its rate demand.
// Rates: continuous; derivatives() and outputs() do not allocate.
// Parameters: EvtolParams (vehicles/evtol/evtol_params.hpp), read from the `plant` block;
// registered
//   as plant.model evtol (plant::evtol::model(), plant_registry.hpp).
//
// Equations (seed 004 numbering):
// - eq. (10): [u v w]' = (F_aero + F_prop + m g_body + F_dist)/m - omega x [u v w], g_body =
//   g [-sin theta, sin phi cos theta, cos phi cos theta] (the paper writes F_grav without the m);
// - eq. (11): omega' = J^-1 (M_aero + M_prop + M_dist - omega x J omega), J = diag(Ix, Iy, Iz);
// - Euler-angle kinematics and NED position from the body velocity (flat, non-rotating earth);
// - eqs. (1)-(2): forward-flight aerodynamics from Fig. 3 at the air-relative alpha, beta (in deg
//   in the fits), Mach (ISA speed of sound at the altitude) and rates, q_bar = rho V^2 / 2 (ISA
//   density, vehicles/atmosphere.hpp); forces and moments taken as body-axis values, as the paper
//   does ("the transformation from wind axes to body axes is considered insignificant");
// - eqs. (3)-(4): hover drag -sign(u) rho u^2 S_x C_d,x / 2 etc. on the air-relative body
//   velocities;
// - eq. (5): F_aero = (1 - k) F_forward + k F_hover, M_aero = (1 - k) M_forward, k from the
//   air-relative body x velocity (1 below u_start, 0 above u_end, linear between);
// - eqs. (6)-(9): per section F_i = T_i [cos d_i, 0, -sin d_i], M_i = C_Q T_i td_i [cos d_i, 0,
//   -sin d_i] + r_i x F_i (T_i the section total: n EDFs of T_i/n each), summed over sections;
// - actuators (section 2.5, Table 4): v' = w^2 (clamp(T_c, 0, T_max) - T) - 2 zeta w v, T' = v,
//   and the same for the tilt with clamp(d_c, d_min, d_max) and d' = clamp(v, +-rate_limit); the
//   loads use the positions clipped to their ranges. This keeps the right-hand side continuous:
//   limited integrators (position and rate that stop on their limits) switch it, and the
//   Dormand-Prince step then shrinks to its minimum where a trajectory slides along a limit. With
//   a command clipped to the range and zeta = 1, the two agree: no overshoot from rest, and a
//   rate-limited step leaves the rate limit below 2 rate_limit / w from the target, from where the
//   linear response approaches without overshoot.
// The forward-flight fits are evaluated as printed also outside their stated validity (|alpha|,
// |beta| < 15 deg, 0.05 < M < 0.5): the paper does not say what its simulation did there.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "common/config.hpp"
#include "plant/disturbances.hpp"
#include "plant/plant_model.hpp"
#include "vehicles/evtol/evtol_params.hpp"

namespace indisim::plant::evtol {

using vehicles::evtol::EvtolParams;

// clang-format off
enum EvtolState : int {
  kNorth = 0, kEast, kDown,   // m, earth NED
  kU, kV, kW,                 // m/s, body axes, ground-relative
  kPhi, kTheta, kPsi,         // rad, z-y-x Euler angles
  kP, kQ, kR,                 // rad/s, body axes
  kThrust = 12,               // N, section thrust, 4 entries in Section order
  kThrustRate = 16,           // N/s, rate demand v
  kTilt = 20,                 // rad
  kTiltRate = 24,             // rad/s, rate demand v (the tilt moves at v clipped to the limit)
  kStateSize = 28
};
// clang-format on

/// Command order: thrusts then tilts, each in Section order (seed 004 eq. (12)).
enum EvtolCommand : int { kCmdThrust = 0, kCmdTilt = 4, kCommandSize = 8 };

/// Forces and moments of one evaluation, body axes (for tests and studies).
struct EvtolLoads {
  Eigen::Vector3d aero_force = Eigen::Vector3d::Zero();         // N, eq. (5)
  Eigen::Vector3d aero_moment = Eigen::Vector3d::Zero();        // N m
  Eigen::Vector3d propulsion_force = Eigen::Vector3d::Zero();   // N, eq. (9)
  Eigen::Vector3d propulsion_moment = Eigen::Vector3d::Zero();  // N m
  double blend = 1;                                             // k_aero of eq. (5)
};

class EvtolModel final : public PlantModel {
 public:
  /// Trims in hover at params.trim_altitude (all tilts 90 deg, section thrusts balancing weight,
  /// pitch, roll and EDF torque); throws std::runtime_error when a thrust is outside its range.
  /// `disturbances` may be null.
  EvtolModel(const EvtolParams& params, const Disturbances* disturbances);

  const SignalLayout& actuators() const override { return actuator_layout_; }
  const SignalLayout& truth_signals() const override { return truth_layout_; }
  int state_size() const override { return kStateSize; }
  Eigen::VectorXd initial_state() const override { return trim_state_; }
  Eigen::VectorXd initial_command() const override { return trim_command_; }
  void derivatives(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& command,
                   Eigen::Ref<Eigen::VectorXd> xdot) const override;
  void outputs(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
               const Eigen::Ref<const Eigen::VectorXd>& command,
               Eigen::Ref<Eigen::VectorXd> y) const override;
  std::optional<std::string> envelope_violation(
      const Eigen::Ref<const Eigen::VectorXd>& y) const override;

  const EvtolParams& params() const { return params_; }

  /// Aerodynamic and propulsion loads (no disturbances) at the state x: eqs. (1)-(9).
  EvtolLoads loads(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  /// eqs. (7)-(8) for one section: force and moment (body) of section thrust T (N) at tilt d (rad).
  void section_loads(int section, double thrust, double tilt, Eigen::Vector3d& force,
                     Eigen::Vector3d& moment) const;

 private:
  struct Evaluation;
  void evaluate(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                const Eigen::Ref<const Eigen::VectorXd>& command, bool with_disturbances,
                Evaluation& out) const;

  EvtolParams params_;
  const Disturbances* disturbances_;
  Eigen::Vector3d hover_areas_;
  SignalLayout actuator_layout_;
  SignalLayout truth_layout_;
  Eigen::VectorXd trim_state_;
  Eigen::VectorXd trim_command_;
};

}  // namespace indisim::plant::evtol
