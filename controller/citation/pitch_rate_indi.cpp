#include "controller/citation/pitch_rate_indi.hpp"

#include <algorithm>
#include <stdexcept>

#include "controller/citation/fixed_vector_param.hpp"
#include "controller/citation/signal_lookup.hpp"
#include "controller/indi/incremental_command.hpp"

namespace indisim::controller::citation {
namespace {

constexpr const char* kType = "pitch_rate_indi";

double period_in_seconds(const ControllerContext& context) {
  if (context.period <= 0)
    throw std::invalid_argument("pitch_rate_indi: control period must be > 0");
  return ns_to_seconds(context.period);
}

}  // namespace

PitchRateIndiParams load_pitch_rate_indi_params(const config::ParamReader& block) {
  const PitchRateIndiParams defaults;
  PitchRateIndiParams params;
  params.K_p =
      block.real("K_p", "pitch-rate gain K_p of ν = K_p (q_ref − q) (seed 003 section V), 1/s",
                 defaults.K_p, {.unit = "1/s", .min = 0, .min_open = true});
  params.G_hat_scale =
      read_fixed_vector<3>(block, "G_hat_scale",
                           "scale of the on-board effectiveness per axis p q r (only q is used; "
                           "seed 003's λ_2 with the ramp), dimensionless",
                           defaults.G_hat_scale, {.min = 0, .min_open = true});
  params.G_hat_scale_ramp = load_scale_ramp(block);
  params.altitude =
      block.real("altitude_m", "density altitude of the effectiveness of seed 000 eq. (18), m",
                 defaults.altitude, {.unit = "m", .min = 0, .max = 11000});
  params.min_airspeed =
      block.real("min_airspeed_m_s", "floor on the measured V in eq. (18), m/s",
                 defaults.min_airspeed, {.unit = "m/s", .min = 0, .min_open = true});
  params.feedback_delay_samples = static_cast<int>(block.integer(
      "feedback_delay_samples", "control periods by which u_0 and q̇_0 lag the latest samples",
      defaults.feedback_delay_samples, {.unit = "periods", .min = 0, .max = 100000}));
  return params;
}

PitchRateIndi::PitchRateIndi(const PitchRateIndiParams& params,
                             const vehicles::citation::CitationParams& onboard_model,
                             const ControllerContext& context)
    : params_(params),
      period_s_(period_in_seconds(context)),
      density_(vehicles::isa_density(params.altitude, onboard_model.atmosphere)),
      effectiveness_(onboard_model, params.G_hat_scale),
      q_measured_(require_signal(context.measured, "q", "measurement", kType)),
      V_measured_(require_signal(context.measured, "V", "measurement", kType)),
      delta_e_measured_(require_signal(context.measured, "delta_e", "measurement", kType)),
      q_reference_(require_signal(context.references, "q", "reference", kType)),
      delta_e_command_(require_signal(context.actuators, "delta_e", "actuator", kType)),
      pitch_acceleration_(period_s_, static_cast<std::size_t>(params.feedback_delay_samples)),
      elevators_(static_cast<std::size_t>(params.feedback_delay_samples) + 1) {}

double PitchRateIndi::mismatch(Nanoseconds t) const {
  return params_.G_hat_scale(1) * params_.G_hat_scale_ramp.factor(t);
}

void PitchRateIndi::step(const ControllerInput& input, std::span<double> command) {
  const auto& y = input.measured;
  const double q = y[q_measured_];
  const auto lag = static_cast<std::size_t>(params_.feedback_delay_samples);
  pitch_acceleration_.push(q);
  elevators_.push(y[delta_e_measured_]);
  const double pitch_acceleration = pitch_acceleration_.derivative(lag);

  const double airspeed = std::max(y[V_measured_], params_.min_airspeed);
  // Entry (q, delta_e) of eq. (18), G_hat_scale included; the ramp factor multiplies it.
  const double effectiveness =
      params_.G_hat_scale_ramp.factor(input.t) * effectiveness_.at(density_, airspeed)(1, 1);
  const double virtual_control = params_.K_p * (input.reference[q_reference_] - q);
  const double elevator_command = indi::incremental_command(elevators_.at(lag), effectiveness,
                                                            virtual_control, pitch_acceleration);

  for (std::size_t i = 0; i < command.size(); ++i) command[i] = input.applied_command[i];
  command[delta_e_command_] = elevator_command;
}

ControllerDescriptor<PitchRateIndiParams> pitch_rate_indi_descriptor() {
  return {.type = kType,
          .plant_model = "citation",
          .load = load_pitch_rate_indi_params,
          .make = [](const PitchRateIndiParams& params,
                     const ControllerContext& context) -> std::unique_ptr<Controller> {
            return std::make_unique<PitchRateIndi>(params, load_onboard_model(context, kType),
                                                   context);
          }};
}

}  // namespace indisim::controller::citation
