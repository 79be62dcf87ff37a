#include "controller/missile/missile_rate_control.hpp"

#include "controller/indi/incremental_command.hpp"

namespace indisim::controller::missile {

IndiRateParams load_indi_rate_params(const config::ParamReader& controller_block) {
  IndiRateParams p;
  p.k_P = controller_block.real("k_P", "pitch-rate loop gain k_P2 of seed 002 eq. (35), rad/s",
                                p.k_P, {.unit = "rad/s", .min = 0, .min_open = true});
  p.effector = load_effector_estimate(controller_block);
  p.u_previous = load_previous_input_source(controller_block);
  return p;
}

PiIncrementalParams load_pi_incremental_params(const config::ParamReader& controller_block) {
  PiIncrementalParams p;
  p.K = load_optional_gain(controller_block, "K",
                           "gain K of the incremental PI, seed 002 eq. (43), rad/(rad/s)",
                           "rad/(rad/s)", "(G_hat_scale*G_hat*t_s)^-1 (seed 002 eq. (44))");
  if (p.K && (controller_block.has("G_hat") || controller_block.has("G_hat_scale"))) {
    controller_block.fail("K", "give either K or G_hat/G_hat_scale (eq. (44) derives K from them)");
  }
  p.T_I_s = controller_block.real("T_I_s",
                                  "integral time T_I of the incremental PI, eq. (44) (1/k_P2), s",
                                  p.T_I_s, {.unit = "s", .min = 0, .min_open = true});
  p.effector = load_effector_estimate(controller_block);
  p.u_previous = load_previous_input_source(controller_block);
  return p;
}

RateLoop::RateLoop(const IndiRateParams& params, const std::optional<MissileParams>& onboard_model,
                   const ControllerContext& context)
    : channels(params.u_previous, "q", context),
      k_P(params.k_P),
      g_bar(effector_blending_gain(params.effector, onboard_model)),
      rate_derivative(sample_time_seconds(context)),
      reference_derivative(sample_time_seconds(context)) {}

RateLoop::Sample RateLoop::sample(const ControllerInput& input) {
  Sample sample;
  sample.rate = channels.measured(input);
  sample.reference = channels.reference(input);
  // Eq. (25): backward differences for ẋ2 and ẋ2_ref.
  sample.rate_derivative = rate_derivative.update(sample.rate);
  sample.reference_derivative = reference_derivative.update(sample.reference);
  return sample;
}

void IndiRateController::step(const ControllerInput& input, std::span<double> command) {
  const RateLoop::Sample x = loop_.sample(input);
  const double tracking_error = x.rate - x.reference;  // z2, eq. (33)
  const double virtual_control =
      -loop_.k_P * tracking_error + x.reference_derivative;  // ν, eq. (39)
  // Eq. (38)/(42): u = u0 + ḡ⁻¹(ν − ẋ2_0).
  loop_.channels.write(command,
                       indi::incremental_command(loop_.channels.previous_input(input), loop_.g_bar,
                                                 virtual_control, x.rate_derivative));
}

void TdcRateController::step(const ControllerInput& input, std::span<double> command) {
  const RateLoop::Sample x = loop_.sample(input);
  // Eq. (21): the time-delay estimate of H = f + (G - ḡ) u from the previous sample.
  const double H_estimate = x.rate_derivative - loop_.g_bar * loop_.channels.previous_input(input);
  // Eqs. (8), (39): ν = ẋ2_ref + k_P (x2_ref - x2); eq. (19): u = ḡ⁻¹ (ν - H_bar).
  const double virtual_control = x.reference_derivative + loop_.k_P * (x.reference - x.rate);
  loop_.channels.write(command, (virtual_control - H_estimate) / loop_.g_bar);
}

PiIncrementalController::PiIncrementalController(const PiIncrementalParams& params,
                                                 const std::optional<MissileParams>& onboard_model,
                                                 const ControllerContext& context)
    : channels_(params.u_previous, "q", context),
      K_(params.K ? *params.K
                  : 1.0 / (effector_blending_gain(params.effector, onboard_model) *
                           sample_time_seconds(context))),  // eq. (44)
      T_I_s_(params.T_I_s),
      sample_time_s_(sample_time_seconds(context)),
      error_derivative_(sample_time_s_) {}

void PiIncrementalController::step(const ControllerInput& input, std::span<double> command) {
  // e = x2_ref − x2, eq. (28)'s error: with eq. (43)'s z2 = x2 − x2_ref as printed the loop would
  // be positive feedback (header).
  const double error = channels_.reference(input) - channels_.measured(input);
  const double error_derivative = error_derivative_.update(error);  // eq. (25)
  // Eq. (43): u(k) = u(k-1) + K·t_s·(ė + e/T_I).
  channels_.write(command, channels_.previous_input(input) +
                               K_ * sample_time_s_ * (error_derivative + error / T_I_s_));
}

ControllerDescriptor<IndiRateParams> indi_rate_descriptor() {
  return effector_descriptor<IndiRateController>("indi_rate", load_indi_rate_params);
}

ControllerDescriptor<IndiRateParams> tdc_rate_descriptor() {
  return effector_descriptor<TdcRateController>("tdc_rate", load_indi_rate_params);
}

ControllerDescriptor<PiIncrementalParams> pi_incremental_descriptor() {
  return {.type = "pi_incremental",
          .plant_model = "missile",
          .load = load_pi_incremental_params,
          // A given K needs no effectiveness estimate (eq. (44) is not used).
          .validate =
              [](const PiIncrementalParams& params, const ControllerContext& context) {
                if (!params.K) validate_effector_source(params.effector, context);
              },
          .make = [](const PiIncrementalParams& params,
                     const ControllerContext& context) -> std::unique_ptr<Controller> {
            return std::make_unique<PiIncrementalController>(
                params, params.K ? std::nullopt : onboard_model(params.effector, context), context);
          }};
}

}  // namespace indisim::controller::missile
