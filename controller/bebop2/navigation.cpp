#include "controller/bebop2/navigation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "controller/bebop2/position_loop.hpp"

namespace indisim::controller::bebop2 {

EstimatorParams load_estimator_params(const config::ParamReader& block) {
  EstimatorParams e;
  const std::string type =
      block.text("type",
                 "state estimate: the measurements as they are, or the complementary filter and "
                 "position observer of seed 001 section VIII.C",
                 "measured", {"measured", "complementary"});
  e.kind = type == "complementary" ? EstimatorKind::complementary : EstimatorKind::measured;
  e.attitude.accelerometer =
      block.real("accelerometer_gain_1_s",
                 "complementary filter gain of the accelerometer tilt correction, 1/s",
                 e.attitude.accelerometer, {.unit = "1/s", .min = 0});
  e.attitude.heading =
      block.real("heading_gain_1_s", "complementary filter gain of the heading correction, 1/s",
                 e.attitude.heading, {.unit = "1/s", .min = 0});
  e.position_bandwidth =
      block.real("position_bandwidth_rad_s",
                 "bandwidth w_o of the position observer (both poles at −w_o), rad/s",
                 e.position_bandwidth, {.unit = "rad/s", .min = 0, .min_open = true});
  return e;
}

vehicles::bebop2::Bebop2Params onboard_model(const ControllerContext& context) {
  if (context.plant_block == nullptr || !context.plant_block->IsMap()) {
    throw KeyError("type", "needs the scenario's plant block (the on-board model of the Bebop 2)");
  }
  // The plant node validates and accounts for these keys itself: a private load context here.
  config::LoadContext private_context;
  return vehicles::bebop2::load_bebop2_params(
      config::ParamReader(*context.plant_block, "plant", private_context));
}

Navigation::Navigation(const EstimatorParams& params, const ControllerContext& context,
                       double gravity_m_s2)
    : params_(params),
      gravity_(gravity_m_s2),
      period_s_(ns_to_seconds(context.period)),
      filter_(params.attitude, ns_to_seconds(context.period)) {
  static constexpr const char* kNames[kSignalCount] = {
      "X", "Y", "Z",      "Vx",     "Vy",     "Vz",     "phi", "theta", "psi", "p",
      "q", "r", "omega1", "omega2", "omega3", "omega4", "Ax",  "Ay",    "Az"};
  for (std::size_t i = 0; i < kSignalCount; ++i) {
    const auto found = context.measured.find(kNames[i]);
    if (!found) {
      throw std::invalid_argument(std::string("needs the measured signal '") + kNames[i] + "'");
    }
    index_[i] = *found;
  }
}

const NavigationState& Navigation::update(const ControllerInput& input) {
  const auto value = [&](Signal s) { return input.measured[index_[s]]; };
  const Eigen::Vector3d position(value(kX), value(kY), value(kZ));
  state_.rates = {value(kP), value(kQ), value(kR)};
  state_.specific_force = {value(kAx), value(kAy), value(kAz)};
  state_.rotor_speeds = {value(kOmega1), value(kOmega2), value(kOmega3), value(kOmega4)};
  const bool measured = params_.kind == EstimatorKind::measured;
  if (measured || first_) {
    state_.position = position;
    state_.velocity = {value(kVx), value(kVy), value(kVz)};
    state_.attitude = rotation_from_euler(value(kPhi), value(kTheta), value(kPsi));
    state_.heading = value(kPsi);
    if (!measured) filter_.initialise(Eigen::Quaterniond(state_.attitude));
    last_position_sample_ = position;
    last_heading_sample_ = value(kPsi);
    last_position_time_ = last_heading_time_ = input.t;
    first_ = false;
    return state_;
  }
  filter_.step(state_.rates, state_.specific_force);
  if (value(kPsi) != last_heading_sample_) {
    filter_.correct_heading(value(kPsi), ns_to_seconds(input.t - last_heading_time_));
    last_heading_sample_ = value(kPsi);
    last_heading_time_ = input.t;
  }
  state_.attitude = filter_.attitude().toRotationMatrix();
  state_.heading = std::atan2(state_.attitude(1, 0), state_.attitude(0, 0));
  const Eigen::Vector3d acceleration =
      state_.attitude * state_.specific_force + Eigen::Vector3d(0, 0, gravity_);
  state_.position += period_s_ * state_.velocity + 0.5 * period_s_ * period_s_ * acceleration;
  state_.velocity += period_s_ * acceleration;
  if (position != last_position_sample_) {
    const double interval = ns_to_seconds(input.t - last_position_time_);
    const Eigen::Vector3d innovation = position - state_.position;
    const double w = params_.position_bandwidth;
    state_.position += 2.0 * w * interval * innovation;
    state_.velocity += w * w * interval * innovation;
    last_position_sample_ = position;
    last_position_time_ = input.t;
  }
  return state_;
}

}  // namespace indisim::controller::bebop2
