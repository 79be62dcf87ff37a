#include "controller/missile/missile_pitch_common.hpp"

#include <cmath>
#include <stdexcept>

namespace indisim::controller::missile {
namespace {

std::size_t resolve(const SignalLayout& layout, std::string_view name, const char* role) {
  if (auto index = layout.find(name)) return *index;
  throw KeyError("type", std::string("needs ") + role + " signal '" + std::string(name) + "'");
}

}  // namespace

PreviousInputSource load_previous_input_source(const config::ParamReader& controller_block) {
  const std::string source = controller_block.text(
      "u_previous", "the previous input u(k−1): the measured fin position or the previous command",
      "measured", {"measured", "command"});
  return source == "command" ? PreviousInputSource::command : PreviousInputSource::measured;
}

std::optional<double> load_optional_gain(const config::ParamReader& block, std::string_view key,
                                         std::string_view description, const char* unit,
                                         const std::string& derivation) {
  const double value = block.real(key, description, std::nan(""), {.unit = unit});
  if (!block.has(key)) {
    if (block.context().catalog != nullptr) {
      for (auto& info : *block.context().catalog) {
        if (info.path == block.key_path(key)) info.default_value = info.current_value = derivation;
      }
    }
    return std::nullopt;
  }
  if (value == 0.0 || !std::isfinite(value)) block.fail(key, "must be finite and non-zero");
  return value;
}

EffectorEstimate load_effector_estimate(const config::ParamReader& controller_block) {
  EffectorEstimate estimate;
  estimate.G_hat = load_optional_gain(
      controller_block, "G_hat",
      "the on-board fin effectiveness estimate ĝ2 = C2·b_m of seed 002 eq. (32b), 1/s^2", "1/s2",
      "C2*b_m of the plant block (seed 002 eq. (32b))");
  estimate.G_hat_scale = controller_block.real(
      "G_hat_scale",
      "multiplies ĝ2 into ḡ, the k_G of seed 002 eq. (38) (effectiveness mismatch), dimensionless",
      estimate.G_hat_scale, {.unit = "-", .min = 0, .min_open = true});
  return estimate;
}

void validate_effector_source(const EffectorEstimate& estimate, const ControllerContext& context) {
  if (estimate.G_hat) return;
  if (context.plant_block == nullptr || !context.plant_block->IsMap()) {
    throw KeyError("G_hat", "no estimate given and no plant block to compute g2 from");
  }
  const YAML::Node model = (*context.plant_block)["model"];
  if (model && model.IsScalar() && model.Scalar() != "missile") {
    throw KeyError("G_hat", "no estimate given and the plant is '" + model.Scalar() +
                                "', not the missile whose g2 the default uses");
  }
}

std::optional<MissileParams> onboard_model(const EffectorEstimate& estimate,
                                           const ControllerContext& context) {
  if (estimate.G_hat || context.plant_block == nullptr) return std::nullopt;
  config::LoadContext private_context;
  return vehicles::missile::load_missile_params(
      config::ParamReader(*context.plant_block, "plant", private_context));
}

double effector_blending_gain(const EffectorEstimate& estimate,
                              const std::optional<MissileParams>& onboard_model) {
  if (estimate.G_hat) return estimate.G_hat_scale * *estimate.G_hat;
  if (!onboard_model) throw std::invalid_argument("missile: neither G_hat nor an on-board model");
  // Seed 002 after eq. (36): ḡ = k_G·ĝ2 with ĝ2 = C2·b_m (eq. (32b)).
  return estimate.G_hat_scale *
         vehicles::missile::flight_condition(*onboard_model).pitch_effectiveness();
}

double sample_time_seconds(const ControllerContext& context) {
  if (context.period <= 0) throw KeyError("type", "the control period must be positive");
  return ns_to_seconds(context.period);
}

PitchChannels::PitchChannels(PreviousInputSource source, std::string_view signal,
                             const ControllerContext& context)
    : source_(source),
      signal_measured_(resolve(context.measured, signal, "measured")),
      fin_measured_(source == PreviousInputSource::measured
                        ? resolve(context.measured, "delta_e", "measured")
                        : 0),
      signal_reference_(resolve(context.references, signal, "reference")),
      fin_command_(resolve(context.actuators, "delta_e", "actuator")) {}

double PitchChannels::previous_input(const ControllerInput& input) const {
  return source_ == PreviousInputSource::measured ? input.measured[fin_measured_]
                                                  : input.applied_command[fin_command_];
}

}  // namespace indisim::controller::missile
