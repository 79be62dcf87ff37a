#include "controller/evtol/actuator_model.hpp"

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace indisim::controller::evtol {

using vehicles::evtol::kSectionCount;

ActuatorModel::ActuatorModel(const vehicles::evtol::EvtolParams& vehicle, double period_s) {
  for (int i = 0; i < 2 * kSectionCount; ++i) {
    const auto& actuator = i < kSectionCount ? vehicle.thrust_actuator : vehicle.tilt_actuator;
    const double w = actuator.natural_frequency;
    Eigen::Matrix2d A;
    A << 0, 1, -w * w, -2 * actuator.damping_ratio * w;
    const Eigen::Matrix2d phi = (A * period_s).exp();
    const Eigen::Vector2d gamma =
        A.inverse() * (phi - Eigen::Matrix2d::Identity()) * Eigen::Vector2d(0, w * w);
    pp_[i] = phi(0, 0);
    pr_[i] = phi(0, 1);
    pu_[i] = gamma[0];
    rp_[i] = phi(1, 0);
    rr_[i] = phi(1, 1);
    ru_[i] = gamma[1];
  }
}

void ActuatorModel::reset(const Vector& position) {
  position_ = position;
  rate_.setZero();
}

const ActuatorModel::Vector& ActuatorModel::step(const Vector& command) {
  const Vector position = position_;
  position_ = pp_.cwiseProduct(position) + pr_.cwiseProduct(rate_) + pu_.cwiseProduct(command);
  rate_ = rp_.cwiseProduct(position) + rr_.cwiseProduct(rate_) + ru_.cwiseProduct(command);
  return position_;
}

}  // namespace indisim::controller::evtol
