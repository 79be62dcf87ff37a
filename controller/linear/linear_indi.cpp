#include "controller/linear/linear_indi.hpp"

#include <Eigen/QR>
#include <cmath>
#include <stdexcept>

#include "controller/indi/incremental_command.hpp"
#include "vehicles/linear/linear_params.hpp"

namespace indisim::controller::linear {
namespace {

// The measured signals that are states of the linear system, in frame order.
std::vector<std::size_t> state_indices(const SignalLayout& measured) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    if (vehicles::linear::is_state_signal(measured[i].name)) out.push_back(i);
  }
  return out;
}

}  // namespace

LinearIndiParams load_linear_indi_params(const config::ParamReader& block) {
  LinearIndiParams p;
  p.K_x = block.matrix(
      "K_x",
      "outer-loop gain K_x of ν = K_x (x_ref − x), scalar or n_x x n_x (seed 000 eq. (15)), 1/s",
      p.K_x, -1, -1, config::Spec{.unit = "1/s", .min = -1e6, .max = 1e6});
  p.G_hat = block.matrix(
      "G_hat",
      "the controller's own control-effectiveness estimate Ĝ, n_x x n_u (seed 000 eq. (11)), 1/s",
      p.G_hat, -1, -1, config::Spec{.min = -1e9, .max = 1e9});
  if (p.G_hat.size() == 1 && std::fabs(p.G_hat(0, 0)) < 1e-4) {
    block.fail("G_hat", "magnitude must be at least 1e-4 (the controller inverts it)");
  }
  p.G_hat_scale = block.vector("G_hat_scale",
                               "multiplies the rows of Ĝ, scalar or one per state (seed 003's λ; "
                               "seed 000's γ is its inverse), dimensionless",
                               p.G_hat_scale, -1, config::Spec{.min = -1e6, .max = 1e6});
  p.actuator_unit_delay = block.flag(
      "actuator_unit_delay",
      "u_0 = u(t_k−1) instead of u(t_k): the dashed unit delay of seed 000 Fig. 1", false);
  p.derivative_unit_delay = block.flag(
      "derivative_unit_delay",
      "ẋ_0 = (x(t_k−1) − x(t_k−2))/T instead of (x(t_k) − x(t_k−1))/T (seed 000 Fig. 3)", false);
  return p;
}

void validate_linear_indi(const LinearIndiParams& params, const ControllerContext& context) {
  const auto n_x = static_cast<Eigen::Index>(state_indices(context.measured).size());
  const auto n_u = static_cast<Eigen::Index>(context.actuators.size());
  const std::string states = std::to_string(n_x);
  if (params.K_x.size() != 1 && (params.K_x.rows() != n_x || params.K_x.cols() != n_x)) {
    throw KeyError("K_x", "expected a scalar or a " + states + "x" + states + " matrix");
  }
  if (params.G_hat.rows() != n_x || params.G_hat.cols() != n_u) {
    throw KeyError("G_hat", "expected a " + states + "x" + std::to_string(n_u) +
                                " matrix (states x actuators)");
  }
  if (params.G_hat_scale.size() != 1 && params.G_hat_scale.size() != n_x) {
    throw KeyError("G_hat_scale", "expected a scalar or " + states + " values");
  }
}

LinearIndi::LinearIndi(const LinearIndiParams& params, const ControllerContext& context)
    : params_(params),
      state_index_(state_indices(context.measured)),
      state_rate_(ns_to_seconds(context.period), 1,
                  Eigen::VectorXd::Zero(static_cast<Eigen::Index>(state_index_.size()))),
      actuator_(2, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(context.actuators.size()))) {
  for (const auto& actuator : context.actuators) {
    const auto found = context.measured.find(actuator.name);
    if (!found) {
      throw std::invalid_argument("indi: actuator position '" + actuator.name +
                                  "' is not measured");
    }
    actuator_index_.push_back(*found);
  }
  const auto n_x = static_cast<Eigen::Index>(state_index_.size());
  const auto n_u = static_cast<Eigen::Index>(actuator_index_.size());
  for (std::size_t i = 0; i < state_index_.size(); ++i) {
    const auto found = context.references.find(context.measured[state_index_[i]].name);
    reference_index_.push_back(found ? static_cast<int>(*found) : -1);
  }
  gain_ = params_.K_x.size() == 1
              ? Eigen::MatrixXd(params_.K_x(0, 0) * Eigen::MatrixXd::Identity(n_x, n_x))
              : params_.K_x;
  const Eigen::VectorXd scale = params_.G_hat_scale.size() == 1
                                    ? Eigen::VectorXd::Constant(n_x, params_.G_hat_scale(0))
                                    : params_.G_hat_scale;
  const Eigen::MatrixXd effectiveness = scale.asDiagonal() * params_.G_hat;
  inverse_effectiveness_ = effectiveness.completeOrthogonalDecomposition().pseudoInverse();
  x_.resize(n_x);
  nu_.resize(n_x);
  error_.resize(n_x);
  rate_.resize(n_x);
  u_.resize(n_u);
  increment_.resize(n_u);
}

void LinearIndi::step(const ControllerInput& input, std::span<double> command) {
  for (std::size_t i = 0; i < state_index_.size(); ++i) {
    x_(static_cast<Eigen::Index>(i)) = input.measured[state_index_[i]];
  }
  for (std::size_t j = 0; j < actuator_index_.size(); ++j) {
    u_(static_cast<Eigen::Index>(j)) = input.measured[actuator_index_[j]];
  }
  state_rate_.push(x_);
  actuator_.push(u_);
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    const int r = reference_index_[static_cast<std::size_t>(i)];
    error_(i) = r >= 0 ? input.reference[static_cast<std::size_t>(r)] - x_(i) : 0.0;
  }
  nu_.noalias() = gain_ * error_;  // ν_k = K_x (x_ref − x_k), seed 000 eq. (15)
  rate_ = state_rate_.derivative(params_.derivative_unit_delay ? 1 : 0);
  const Eigen::VectorXd& u_0 = actuator_.at(params_.actuator_unit_delay ? 1 : 0);
  Eigen::Map<Eigen::VectorXd> out(command.data(), increment_.size());
  indi::incremental_command(u_0, inverse_effectiveness_, nu_, rate_, increment_, out);
}

ControllerDescriptor<LinearIndiParams> linear_indi_descriptor() {
  return {.type = "indi",
          .plant_model = "linear",
          .load = load_linear_indi_params,
          .validate = validate_linear_indi,
          .make = [](const LinearIndiParams& params,
                     const ControllerContext& context) -> std::unique_ptr<Controller> {
            return std::make_unique<LinearIndi>(params, context);
          }};
}

}  // namespace indisim::controller::linear
