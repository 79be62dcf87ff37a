#include "controller/bebop2/position_loop.hpp"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

namespace indisim::controller::bebop2 {

PositionLoopGains load_position_loop_gains(const config::ParamReader& block) {
  PositionLoopGains g;
  g.k_p = block.real("k_p", "position-loop proportional gain k_p of seed 001 eq. (23), 1/s^2",
                     g.k_p, {.unit = "1/s^2", .min = 0});
  g.k_i = block.real("k_i", "position-loop integral gain k_i of eq. (23), 1/s^3", g.k_i,
                     {.unit = "1/s^3", .min = 0});
  g.k_d = block.real("k_d", "position-loop derivative gain k_d of eq. (23), 1/s", g.k_d,
                     {.unit = "1/s", .min = 0});
  return g;
}

PositionLoop::PositionLoop(const PositionLoopGains& gains, double gravity_m_s2, double period_s)
    : gains_(gains), gravity_(gravity_m_s2), period_s_(period_s) {}

Eigen::Vector3d PositionLoop::step(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                   const Eigen::Vector3d& reference) {
  const Eigen::Vector2d error = (position - reference).head<2>();
  integral_ += period_s_ * error;
  a_ref_.head<2>() =
      -gains_.k_p * error - gains_.k_d * velocity.head<2>() - gains_.k_i * integral_;  // eq. (23)
  a_ref_.z() = 0.0;
  return (a_ref_ - Eigen::Vector3d(0, 0, gravity_)).normalized();  // eq. (24)
}

ReducedAttitudeGuidance::ReducedAttitudeGuidance(const PositionLoopGains& gains,
                                                 double gravity_m_s2,
                                                 const ControllerContext& context)
    : loop_(gains, gravity_m_s2, ns_to_seconds(context.period)) {
  const char* names[3] = {"X", "Y", "Z"};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto found = context.references.find(names[i]);
    if (!found)
      throw std::invalid_argument(std::string("needs a reference for '") + names[i] + "'");
    index_[i] = *found;
  }
}

Eigen::Vector3d ReducedAttitudeGuidance::step(const ControllerInput& input,
                                              const NavigationState& navigation) {
  reference_ = {input.reference[index_[0]], input.reference[index_[1]], input.reference[index_[2]]};
  const Eigen::Vector3d n_d = loop_.step(navigation.position, navigation.velocity, reference_);
  return navigation.attitude.transpose() * n_d;  // eq. (7): n_d^B = [h1 h2 h3]
}

Eigen::Matrix3d rotation_from_euler(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace indisim::controller::bebop2
