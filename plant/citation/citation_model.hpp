// Cessna Citation nonlinear 6-DOF plant (seeds 000 and 003; data of the DASMAT Citation 500
// tables).
//
// Inputs:
//   command u_c = [delta_a, delta_e, delta_r] (rad): surface commands of the attitude controller;
//   disturbances (optional): wind (m/s, earth NED), turbulence (body gusts, m/s and rad/s),
//   injected body forces (N) and moments (N m), all functions of time t (s). The initial state is
//   trimmed relative to the air mass (trim.in_wind, default), or in still air so that the wind
//   of t = 0 meets it as a step.
// Outputs (truth_signals(), docs/reference/scenarios.md "Signal names"):
//   p q r (rad/s), phi theta psi (rad), V (m/s, air-relative), alpha beta (rad, air-relative),
//   Ax Ay Az (m/s^2, specific force, body axes), ny (g), X Y Z (m, earth NED),
//   Vx Vy Vz (m/s, earth NED, ground-relative), delta_a delta_e delta_r (rad, surface positions),
//   thrust (N), h (m).
// States (CitationState): position NED (m); body velocity relative to the ground u v w (m/s);
//   attitude quaternion body -> NED (w x y z); body rates p q r (rad/s); surface positions (rad;
//   constant and unused with ideal actuators);
//   thrust (N); the airspeed-hold integrator (N).
// Rates: continuous; `derivatives` and `outputs` do not allocate.
// Parameters: CitationParams (vehicles/citation/citation_params.hpp), read from the `plant` block.
//
// Equations:
// - flat non-rotating earth, gravity g0 along NED z;
// - m (v_dot + omega x v) = F_aero + F_thrust + m R^T g + F_injected;
// - Euler's equations I omega_dot = M - omega x I omega (seed 000 eq. 17), full tensor with Ixz;
// - q_dot = q (x) [0, omega] / 2 plus a term k (1 - |q|^2) q that removes the integrator's drift
//   off the unit sphere (it vanishes on the exact solution);
// - aerodynamics from the air-relative velocity v - R^T wind - gust and rates omega - gust rates,
//   in the stability-derivative form of vehicles/citation/citation_params.hpp. The alpha_dot terms
//   are solved exactly (lift depends on alpha_dot, alpha_dot on the lift). alpha_dot is the rate
//   of the air-relative alpha without the slope of the turbulence, which the stability-derivative
//   model does not describe (the gust field is piecewise linear in time);
// - actuators: delta_dot = clamp(bandwidth (clamp(delta_c, min, max) - delta), +-rate_max);
//   with actuators.model ideal instead delta = clamp(delta_c, min, max) (no lag, no rate limit);
// - thrust along body x through the c.g.: first-order lag to the demand of an airspeed-hold PI
//   loop on the trim airspeed, with back-calculation anti-windup: d integrator/dt = ki (V_ref - V)
//   + (clamp(demand, min, max) - demand) / time_constant (continuous, so CVODE never slides on a
//   switching surface).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "plant/disturbances.hpp"
#include "plant/plant_model.hpp"
#include "vehicles/citation/citation_params.hpp"

namespace indisim::plant::citation {

using vehicles::citation::CitationParams;
using vehicles::citation::SurfaceLimits;

// clang-format off
enum CitationState : int {
  kNorth = 0, kEast, kDown,        // m, earth NED
  kU, kV, kW,                      // m/s, body axes, ground-relative
  kQuatW, kQuatX, kQuatY, kQuatZ,  // body -> NED
  kP, kQ, kR,                      // rad/s, body axes
  kDeltaA, kDeltaE, kDeltaR,       // rad, surface positions
  kThrust,                         // N
  kSpeedIntegrator,                // N, airspeed-hold integrator (thrust demand at zero error)
  kStateSize
};
// clang-format on

enum CitationCommand : int { kCmdDeltaA = 0, kCmdDeltaE, kCmdDeltaR, kCommandSize };

/// Result of the level-flight trim (wings level, beta = 0, gamma = 0, so theta = alpha).
struct TrimResult {
  bool converged = false;
  int iterations = 0;
  double alpha = 0;    // rad
  double delta_e = 0;  // rad
  double thrust = 0;   // N
  /// Residual accelerations: u_dot v_dot w_dot (m/s^2), p_dot q_dot r_dot (rad/s^2).
  Eigen::Matrix<double, 6, 1> residual_accelerations = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, kStateSize, 1> state = Eigen::Matrix<double, kStateSize, 1>::Zero();
  Eigen::Vector3d command = Eigen::Vector3d::Zero();  // rad, [delta_a delta_e delta_r]
};

/// Rigid-body linearisation in Euler-angle coordinates z = [u v w p q r phi theta psi] (m/s, rad/s,
/// rad) with the surface positions [delta_a delta_e delta_r] (rad) as inputs; thrust, altitude and
/// the actuator states are held at the operating point. z_dot = A z + B delta.
struct RigidBodyLinearisation {
  Eigen::Matrix<double, 9, 9> A;
  Eigen::Matrix<double, 9, 3> B;
};

class CitationModel final : public PlantModel {
 public:
  /// Trims at params.trim; throws std::runtime_error when the trim does not converge or needs a
  /// surface or thrust outside its limits. `disturbances` may be null (no wind, turbulence or
  /// injected loads).
  CitationModel(const CitationParams& params, const Disturbances* disturbances);

  const SignalLayout& actuators() const override { return actuator_layout_; }
  const SignalLayout& truth_signals() const override { return truth_layout_; }
  /// The surfaces' position limits (DASMAT).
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

  const CitationParams& params() const { return params_; }
  /// The trim the initial state comes from (params.trim).
  const TrimResult& trim() const { return trim_; }

  /// Newton iterations on the nonlinear model (no disturbances) for alpha, delta_e and thrust in
  /// level, wings-level flight at true airspeed `airspeed_m_s` and altitude `altitude_m`; residuals
  /// reported.
  TrimResult trim_level_flight(double airspeed_m_s, double altitude_m) const;

  /// Central-difference Jacobians of the nonlinear model (no disturbances) at the trim
  /// `operating_point`.
  RigidBodyLinearisation linearise(const TrimResult& operating_point) const;

 private:
  struct Evaluation;
  /// The forces, air data and, when `state_derivative`, xdot (outputs need only the former).
  void evaluate(double t_s, const Eigen::Matrix<double, kStateSize, 1>& x,
                const Eigen::Vector3d& command, bool with_disturbances, bool state_derivative,
                Evaluation& out) const;
  Eigen::Matrix<double, kStateSize, 1> level_flight_state(double alpha, double delta_e,
                                                          double thrust, double airspeed,
                                                          double altitude) const;

  CitationParams params_;
  const Disturbances* disturbances_;
  // disturbances_ when it has any (wind, turbulence, forces or moments), else null: the right-hand
  // side then skips evaluating a dozen zero time functions at every call.
  const Disturbances* active_disturbances_;
  Eigen::Matrix3d inertia_;
  Eigen::Matrix3d inverse_inertia_;
  SignalLayout actuator_layout_;
  SignalLayout truth_layout_;
  TrimResult trim_;
};

}  // namespace indisim::plant::citation
