#include "controller/evtol/command_generator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace indisim::controller::evtol {

double SpeedBand::weight(double speed) const {
  if (speed <= low) return 0.0;
  if (speed >= high) return 1.0;
  return (speed - low) / (high - low);
}

CommandAndRate CommandGenerator::Filter::update(double input, double period_s) {
  if (!started_) {
    state_ = {input, 0.0};
    started_ = true;
    return state_;
  }
  // Semi-implicit Euler of c'' = w^2 (r - c) - 2 zeta w c' with |c'| limited; w T is kept small
  // by the loader (w T <= 0.2), where this is within a fraction of a percent of the exact response.
  const double w = params_.natural_frequency;
  const double acceleration =
      w * w * (input - state_.value) - 2.0 * params_.damping_ratio * w * state_.rate;
  state_.rate =
      std::clamp(state_.rate + period_s * acceleration, -params_.rate_limit, params_.rate_limit);
  state_.value += period_s * state_.rate;
  return state_;
}

CommandGenerator::CommandGenerator(const CommandGeneratorParams& params, double period_s)
    : params_(params),
      period_s_(period_s),
      h_(params.h),
      u_(params.u),
      v_(params.v),
      w_(params.w),
      theta_(params.theta),
      phi_(params.phi),
      psi_(params.psi),
      alpha_(params.alpha),
      gamma_(params.gamma) {
  if (!(period_s > 0)) throw std::invalid_argument("command generator: period must be positive");
}

AttitudeVelocityCommands CommandGenerator::update(const PilotCommands& pilot,
                                                  const FlightState& state) {
  const CommandAndRate h = h_.update(pilot.h, period_s_);
  const CommandAndRate u = u_.update(pilot.u, period_s_);
  const CommandAndRate v = v_.update(pilot.v, period_s_);
  const CommandAndRate w = w_.update(pilot.w, period_s_);
  const CommandAndRate theta = theta_.update(pilot.theta, period_s_);
  const CommandAndRate phi = phi_.update(pilot.phi, period_s_);
  const CommandAndRate psi = psi_.update(pilot.psi, period_s_);
  const CommandAndRate alpha = alpha_.update(pilot.alpha, period_s_);
  const CommandAndRate gamma = gamma_.update(pilot.gamma, period_s_);

  // Step 2: hover navigation. The held altitude climbs with the manual vertical speed.
  const double roll_nav_weight = 1.0 - params_.roll_nav_fade.weight(state.ground_speed);
  const double phi_nav = roll_nav_weight * std::clamp(params_.K_v * (v.value - state.v) +
                                                          params_.K_v_dot * (v.rate - state.v_dot),
                                                      -params_.phi_nav_max, params_.phi_nav_max);
  held_altitude_offset_ -= period_s_ * w.value;
  const double h_command = h.value + held_altitude_offset_;
  const double h_dot_command = h.rate - w.value;
  const double w_nav = std::clamp(
      -(params_.K_h * (h_command - state.h) + params_.K_h_dot * (h_dot_command - state.h_dot)),
      -params_.w_nav_max, params_.w_nav_max);

  // Step 3: flight-path-angle commands.
  const double k = params_.fpa_blend.weight(state.airspeed);
  const double theta_fpa = gamma.value + alpha.value;
  const double theta_fpa_rate = gamma.rate + alpha.rate;
  const double tan_alpha = std::tan(alpha.value);
  const double w_fpa = state.u * tan_alpha;
  const double w_fpa_rate = state.u * alpha.rate * (1.0 + tan_alpha * tan_alpha);

  // Step 4: coordinated turn.
  const double phi_command = phi.value + phi_nav;
  const double turn_rate = state.airspeed > 0
                               ? params_.turn_blend.weight(state.airspeed) * params_.gravity *
                                     std::tan(phi_command) / state.airspeed
                               : 0.0;
  turn_heading_ += period_s_ * turn_rate;

  // Step 5: eq. (19).
  AttitudeVelocityCommands out;
  out.phi = {phi_command, phi.rate};
  out.theta = {theta.value + k * theta_fpa, theta.rate + k * theta_fpa_rate};
  out.psi = {psi.value + turn_heading_, psi.rate + turn_rate};
  out.w = {w.value + (1.0 - k) * w_nav + k * w_fpa, w.rate + k * w_fpa_rate};
  out.u = u;
  return out;
}

}  // namespace indisim::controller::evtol
