// The generic linear test system of seed 000 section III, eqs. (13)-(14), in MIMO form.
//
//   x' = F x + G u       (seed 000 eq. (13))
//   u' = K_u (u_c - u)   (seed 000 eq. (14), first-order actuator, one bandwidth per actuator)
//   u  = u_c             (ideal actuator: the command acts directly)
//
// Inputs:     u_c (n_u commands, "u" or "u1".."um"), held by the integrator between switching
//             instants.
// States:     [x (n_x); u (n_u, first-order actuator only)].
// Outputs:    truth signals x ("x" or "x1".."xn") then u (actuator positions, also measured).
// Parameters: LinearParams (vehicles/linear/linear_params.hpp), read from the `plant` block.
#pragma once

#include <Eigen/Core>

#include "plant/plant_model.hpp"
#include "vehicles/linear/linear_params.hpp"

namespace indisim::plant::linear {

using vehicles::linear::LinearParams;

class LinearModel final : public PlantModel {
 public:
  explicit LinearModel(LinearParams params);

  const SignalLayout& actuators() const override { return actuators_; }
  const SignalLayout& truth_signals() const override { return truth_; }
  int state_size() const override { return n_x_ + (params_.ideal_actuator ? 0 : n_u_); }
  Eigen::VectorXd initial_state() const override;
  Eigen::VectorXd initial_command() const override { return params_.u0; }
  void derivatives(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& command,
                   Eigen::Ref<Eigen::VectorXd> xdot) const override;
  void outputs(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
               const Eigen::Ref<const Eigen::VectorXd>& command,
               Eigen::Ref<Eigen::VectorXd> y) const override;
  std::optional<std::string> envelope_violation(
      const Eigen::Ref<const Eigen::VectorXd>& y) const override;
  /// Eqs. (13)-(14): A = [F G; 0 -diag(K_u)], B = [0; diag(K_u)]; ideal actuator A = F, B = G.
  std::optional<LinearSystem> linear_system() const override;

  const LinearParams& params() const { return params_; }

 private:
  LinearParams params_;
  int n_x_;
  int n_u_;
  SignalLayout actuators_;
  SignalLayout truth_;
};

}  // namespace indisim::plant::linear
