#include "plant/linear/linear_model.hpp"

#include <cmath>

#include "plant/plant_registry.hpp"

namespace indisim::plant::linear {

LinearModel::LinearModel(LinearParams params)
    : params_(std::move(params)),
      n_x_(static_cast<int>(params_.F.rows())),
      n_u_(static_cast<int>(params_.G.cols())),
      actuators_(vehicles::linear::actuator_signals(n_u_)),
      truth_(vehicles::linear::state_signals(n_x_)) {
  for (const auto& signal : actuators_) truth_.add(signal);
}

Eigen::VectorXd LinearModel::initial_state() const {
  Eigen::VectorXd x(state_size());
  x.head(n_x_) = params_.x0;
  if (!params_.ideal_actuator) x.tail(n_u_) = params_.u0;
  return x;
}

void LinearModel::derivatives(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                              const Eigen::Ref<const Eigen::VectorXd>& command,
                              Eigen::Ref<Eigen::VectorXd> xdot) const {
  if (params_.ideal_actuator) {
    xdot.noalias() = params_.F * x;
    xdot.noalias() += params_.G * command;
    return;
  }
  const auto state = x.head(n_x_);
  const auto actuator = x.tail(n_u_);
  xdot.head(n_x_).noalias() = params_.F * state;
  xdot.head(n_x_).noalias() += params_.G * actuator;
  xdot.tail(n_u_) = params_.K_u.cwiseProduct(command - actuator);
}

void LinearModel::outputs(double, const Eigen::Ref<const Eigen::VectorXd>& x,
                          const Eigen::Ref<const Eigen::VectorXd>& command,
                          Eigen::Ref<Eigen::VectorXd> y) const {
  y.head(n_x_) = x.head(n_x_);
  y.tail(n_u_) = params_.ideal_actuator ? command : x.tail(n_u_);
}

std::optional<LinearSystem> LinearModel::linear_system() const {
  if (params_.ideal_actuator) return LinearSystem{params_.F, params_.G};
  const int n = state_size();
  LinearSystem system{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n_u_)};
  system.A.topLeftCorner(n_x_, n_x_) = params_.F;
  system.A.topRightCorner(n_x_, n_u_) = params_.G;
  system.A.bottomRightCorner(n_u_, n_u_) = -params_.K_u.asDiagonal().toDenseMatrix();
  system.B.bottomRows(n_u_) = params_.K_u.asDiagonal().toDenseMatrix();
  return system;
}

std::optional<std::string> LinearModel::envelope_violation(
    const Eigen::Ref<const Eigen::VectorXd>& y) const {
  for (int i = 0; i < n_x_; ++i) {
    if (std::fabs(y(i)) > params_.x_max) {
      return "|" + truth_[static_cast<std::size_t>(i)].name +
             "| = " + config::format_double(std::fabs(y(i))) +
             " exceeds plant.envelope.x_max = " + config::format_double(params_.x_max);
    }
  }
  return std::nullopt;
}

RegisteredModel model() {
  return ModelDescriptor<LinearParams>{
      .name = "linear",
      .load = vehicles::linear::load_linear_params,
      .make = [](const LinearParams& params, const Disturbances*) -> std::unique_ptr<PlantModel> {
        return std::make_unique<LinearModel>(params);
      },
      // Exact to rounding and a few matrix-vector products per grid interval; adams, bdf and
      // dormand_prince stay selectable (the exactness tests compare them).
      .integrator_defaults = IntegratorParams{.method = IntegrationMethod::exact}};
}

}  // namespace indisim::plant::linear
