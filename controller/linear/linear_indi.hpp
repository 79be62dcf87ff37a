// Discrete INDI for the generic linear system, seed 000 eq. (11) with the P outer loop eq. (15),
// MIMO (van 't Veld, van Kampen & Chu, "Stability and Robustness Analysis and Improvements for
// Incremental Nonlinear Dynamic Inversion Control").
//
//   ν_k  = K_x (x_ref(t_k) − x(t_k))        seed 000 eq. (15)
//   u_k  = u_0 + Ĝ⁺ (ν_k − ẋ_0)              seed 000 eq. (11), controller/indi/
// with the semantics of seed 000 Fig. 1 (baseline): the latest measurements at t_k are x(t_k) and
// the actuator position u(t_k); ẋ_0 is the backward difference (x(t_k) − x(t_k−1))/T; u_k is held
// until t_k+1. Options (the four variants of seed 000 Fig. 3):
//   actuator_unit_delay   u_0 = u(t_k−1) instead of u(t_k) (the dashed unit delay of Fig. 1);
//   derivative_unit_delay ẋ_0 = (x(t_k−1) − x(t_k−2))/T instead of (x(t_k) − x(t_k−1))/T.
// At k = 0 the controller takes x(t_−1) = x(t_0) and u(t_−1) = u(t_0) (docs/reference/scenarios.md
// "controller").
//
// Inputs:     measured x ("x" or "x1".."xn": the states, vehicles/linear/linear_params.hpp),
//             measured actuator positions u ("u" or "u1".."um"), references for the states (a
//             state without a reference has x_ref = x: no feedback).
// Outputs:    u_c, one per actuator.
// States:     x(t_k−1), x(t_k−2), u(t_k−1).
// Parameters (controller block, type indi on the linear plant):
//   K_x           outer-loop gain, 1/s: scalar (K_x·I) or n_x x n_x matrix (default 7, seed 000
//                 Fig. 2)
//   G_hat         the controller's own effectiveness estimate Ĝ, n_x x n_u (default 1); never
//                 the plant's value
//   G_hat_scale   scalar or one per state axis, multiplies the rows of Ĝ (default 1): seed 003's
//                 λ is the scale, seed 000's γ = G/(G+ΔG) its inverse
//   actuator_unit_delay, derivative_unit_delay   booleans (default false)
#pragma once

#include <Eigen/Core>

#include "common/config.hpp"
#include "controller/controller.hpp"
#include "controller/controller_registry.hpp"
#include "controller/indi/backward_difference.hpp"
#include "controller/indi/sample_history.hpp"

namespace indisim::controller::linear {

struct LinearIndiParams {
  Eigen::MatrixXd K_x = Eigen::MatrixXd::Constant(1, 1, 7.0);
  Eigen::MatrixXd G_hat = Eigen::MatrixXd::Constant(1, 1, 1.0);
  Eigen::VectorXd G_hat_scale = Eigen::VectorXd::Ones(1);
  bool actuator_unit_delay = false;
  bool derivative_unit_delay = false;
};

LinearIndiParams load_linear_indi_params(const config::ParamReader& block);

/// The shapes of K_x, G_hat and G_hat_scale against the measured states and the actuators
/// (throws KeyError naming the key).
void validate_linear_indi(const LinearIndiParams& params, const ControllerContext& context);

class LinearIndi final : public Controller {
 public:
  /// `params` as validate_linear_indi() accepts them for `context`; throws std::invalid_argument
  /// when an actuator position is not measured.
  LinearIndi(const LinearIndiParams& params, const ControllerContext& context);
  void step(const ControllerInput& input, std::span<double> command) override;

 private:
  LinearIndiParams params_;
  std::vector<std::size_t> state_index_;     // measured index of x_i
  std::vector<std::size_t> actuator_index_;  // measured index of u_j
  std::vector<int> reference_index_;         // reference index of x_i, -1 when none
  Eigen::MatrixXd gain_;                     // K_x as n_x x n_x
  Eigen::MatrixXd inverse_effectiveness_;    // (diag(G_hat_scale) Ĝ)⁺, n_u x n_x
  // ẋ_0 (delays 0 and 1) and u(t_k), u(t_k−1).
  indi::BackwardDifference<Eigen::VectorXd> state_rate_;
  indi::SampleHistory<Eigen::VectorXd> actuator_;
  Eigen::VectorXd x_, u_, error_, nu_, rate_, increment_;
};

/// Type `indi` on plant.model linear.
ControllerDescriptor<LinearIndiParams> linear_indi_descriptor();

}  // namespace indisim::controller::linear
