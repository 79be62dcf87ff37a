// The outer loop of seed 001 (Sun, Wang, Chu & de Visser, "Incremental nonlinear fault-tolerant
// control of a quadrotor with complete loss of two opposing rotors"), section IV.A, shared by the
// INDI and LQR controllers ("both used the same outer-loop control gains", section VIII):
//   eq. (23): a_ref = [-k_p e_x - k_d de_x - k_i int e_x, -k_p e_y - k_d de_y - k_i int e_y,
//             Zdd_ref], e = P - P_ref (earth NED);
//   eq. (24): n_d = (a_ref - g) / |a_ref - g|, g = [0, 0, g] (NED), the desired thrust direction.
// The error rates are taken as the measured velocities, de_x = V_x: a reference step has no rate
// to subtract, and differentiating it would kick n_d by k_d/T for one period (derivative on the
// measurement). Zdd_ref = 0 (the scenarios hold or step the altitude; altitude is the inner loop's
// output y1). The integrals are rectangle sums over the control periods.
// The reduced attitude n_d^B = R' n_d = [h1 h2 h3] (eq. (7)) is what the inner loops control.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "common/config.hpp"
#include "controller/bebop2/navigation.hpp"
#include "controller/controller.hpp"

namespace indisim::controller::bebop2 {

/// Table II outer-loop gains of seed 001.
struct PositionLoopGains {
  double k_p = 1.0;  // 1/s^2
  double k_i = 0.1;  // 1/s^3
  double k_d = 1.0;  // 1/s
};

/// Keys k_p (1/s^2), k_i (1/s^3), k_d (1/s) of the controller block.
PositionLoopGains load_position_loop_gains(const config::ParamReader& controller_block);

class PositionLoop {
 public:
  PositionLoop(const PositionLoopGains& gains, double gravity_m_s2, double period_s);

  /// n_d in earth axes (unit vector) from the position and velocity (earth NED) and the position
  /// reference; advances the integrals by one period.
  Eigen::Vector3d step(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                       const Eigen::Vector3d& reference);
  /// The reference acceleration of the latest step (eq. (23)), m/s^2.
  const Eigen::Vector3d& reference_acceleration() const { return a_ref_; }

 private:
  PositionLoopGains gains_;
  double gravity_;
  double period_s_;
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();  // m s
  Eigen::Vector3d a_ref_ = Eigen::Vector3d::Zero();
};

/// The position loop on the scenario's X, Y, Z references (resolved once), giving the reduced
/// attitude n_d^B = R' n_d of each step.
class ReducedAttitudeGuidance {
 public:
  /// Throws std::invalid_argument when a reference of X, Y or Z is missing.
  ReducedAttitudeGuidance(const PositionLoopGains& gains, double gravity_m_s2,
                          const ControllerContext& context);
  /// [h1 h2 h3] at this step (eqs. (7), (23)-(24)).
  Eigen::Vector3d step(const ControllerInput& input, const NavigationState& navigation);
  /// The position reference of the latest step (m, earth NED).
  const Eigen::Vector3d& reference() const { return reference_; }

 private:
  std::array<std::size_t, 3> index_{};
  PositionLoop loop_;
  Eigen::Vector3d reference_ = Eigen::Vector3d::Zero();
};

/// Body -> NED rotation of z-y-x Euler angles (rad).
Eigen::Matrix3d rotation_from_euler(double phi, double theta, double psi);

}  // namespace indisim::controller::bebop2
