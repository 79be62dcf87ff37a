#include "controller/complementary_filter.hpp"

#include <cmath>
#include <numbers>

namespace indisim::controller {

ComplementaryFilter::ComplementaryFilter(const ComplementaryFilterGains& gains, double period_s)
    : gains_(gains), period_s_(period_s) {}

const Eigen::Quaterniond& ComplementaryFilter::step(const Eigen::Vector3d& gyro,
                                                    const Eigen::Vector3d& specific_force) {
  const Eigen::Matrix3d R = attitude_.toRotationMatrix();
  Eigen::Vector3d correction = Eigen::Vector3d::Zero();
  const double force = specific_force.norm();
  if (force > 1.0) {
    const Eigen::Vector3d up_hat = R.transpose() * Eigen::Vector3d(0, 0, -1);
    correction += gains_.accelerometer * (specific_force / force).cross(up_hat);
  }
  const Eigen::Vector3d rate = gyro + correction;
  const double angle = rate.norm() * period_s_;
  if (angle > 0) {
    attitude_ = attitude_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rate.normalized()));
    attitude_.normalize();
  }
  return attitude_;
}

void ComplementaryFilter::correct_heading(double heading_rad, double interval_s) {
  const Eigen::Matrix3d R = attitude_.toRotationMatrix();
  const double heading_hat = std::atan2(R(1, 0), R(0, 0));
  const double error = std::remainder(heading_rad - heading_hat, 2.0 * std::numbers::pi);
  // A rotation about the earth vertical, applied on the earth side of the attitude.
  attitude_ = Eigen::Quaterniond(Eigen::AngleAxisd(gains_.heading * error * interval_s,
                                                   Eigen::Vector3d::UnitZ())) *
              attitude_;
  attitude_.normalize();
}

}  // namespace indisim::controller
