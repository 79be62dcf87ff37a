#include "controller/missile/missile_attitude_control.hpp"

#include "controller/indi/incremental_command.hpp"

namespace indisim::controller::missile {

PitchAttitudeParams load_pitch_attitude_params(const config::ParamReader& controller_block) {
  PitchAttitudeParams p;
  p.k_P = controller_block.real(
      "k_P",
      "proportional gain k_P of the error dynamics e'' + k_D e' + k_P e = 0 (seed 002), 1/s^2",
      p.k_P, {.unit = "1/s2", .min = 0, .min_open = true});
  p.k_D = controller_block.real(
      "k_D", "derivative gain k_D of the error dynamics e'' + k_D e' + k_P e = 0 (seed 002), 1/s",
      p.k_D, {.unit = "1/s", .min = 0, .min_open = true});
  p.effector = load_effector_estimate(controller_block);
  p.u_previous = load_previous_input_source(controller_block);
  return p;
}

AttitudeHistory::AttitudeHistory(double sample_time_s)
    : sample_time_s_(sample_time_s), theta_(3), reference_(3) {}

AttitudeHistory::Differences AttitudeHistory::update(double theta, double reference) {
  theta_.push(theta);
  reference_.push(reference);
  const double ts2 = sample_time_s_ * sample_time_s_;
  Differences d;
  // Eq. (25) twice: second backward differences.
  d.attitude_acceleration = (theta_.at(0) - 2 * theta_.at(1) + theta_.at(2)) / ts2;
  d.reference_acceleration = (reference_.at(0) - 2 * reference_.at(1) + reference_.at(2)) / ts2;
  const double e0 = reference_.at(0) - theta_.at(0);
  const double e1 = reference_.at(1) - theta_.at(1);
  const double e2 = reference_.at(2) - theta_.at(2);
  d.error = e0;
  d.error_rate = (e0 - e1) / sample_time_s_;
  d.error_acceleration = (e0 - 2 * e1 + e2) / ts2;
  return d;
}

IndiPitchAttitudeController::IndiPitchAttitudeController(
    const PitchAttitudeParams& params, const std::optional<MissileParams>& onboard_model,
    const ControllerContext& context)
    : channels_(params.u_previous, "theta", context),
      history_(sample_time_seconds(context)),
      k_P_(params.k_P),
      k_D_(params.k_D),
      g_bar_(effector_blending_gain(params.effector, onboard_model)) {}

void IndiPitchAttitudeController::step(const ControllerInput& input, std::span<double> command) {
  const AttitudeHistory::Differences d =
      history_.update(channels_.measured(input), channels_.reference(input));
  // ν = theta''_ref + k_D e' + k_P e (e'' + k_D e' + k_P e = 0); u = u0 + ḡ⁻¹ (ν - theta''_0).
  const double virtual_control = d.reference_acceleration + k_D_ * d.error_rate + k_P_ * d.error;
  channels_.write(command, indi::incremental_command(channels_.previous_input(input), g_bar_,
                                                     virtual_control, d.attitude_acceleration));
}

PidIncrementalController::PidIncrementalController(
    const PitchAttitudeParams& params, const std::optional<MissileParams>& onboard_model,
    const ControllerContext& context)
    : channels_(params.u_previous, "theta", context),
      history_(sample_time_seconds(context)),
      // Eq. (30): K = k_D (ḡ t_s)⁻¹, T_I = k_D / k_P, T_D = 1 / k_D.
      K_(params.k_D /
         (effector_blending_gain(params.effector, onboard_model) * sample_time_seconds(context))),
      T_I_s_(params.k_D / params.k_P),
      T_D_s_(1.0 / params.k_D) {}

void PidIncrementalController::step(const ControllerInput& input, std::span<double> command) {
  const AttitudeHistory::Differences d =
      history_.update(channels_.measured(input), channels_.reference(input));
  // Eq. (30): u(k) = u(k-1) + K t_s (T_D e'' + e' + e / T_I).
  channels_.write(command, channels_.previous_input(input) + K_ * history_.sample_time_s() *
                                                                 (T_D_s_ * d.error_acceleration +
                                                                  d.error_rate + d.error / T_I_s_));
}

ControllerDescriptor<PitchAttitudeParams> indi_attitude_descriptor() {
  return effector_descriptor<IndiPitchAttitudeController>("indi_attitude",
                                                          load_pitch_attitude_params);
}

ControllerDescriptor<PitchAttitudeParams> pid_incremental_descriptor() {
  return effector_descriptor<PidIncrementalController>("pid_incremental",
                                                       load_pitch_attitude_params);
}

}  // namespace indisim::controller::missile
