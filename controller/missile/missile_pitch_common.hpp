// What the pitch controllers of seed 002 (Acquatella, van Ekeren & Chu, "PI(D) tuning for flight
// control systems via INDI") share on the longitudinal missile: where u(k-1) comes from, the
// effector blending estimate ḡ and its on-board model, and the signals a pitch loop reads and
// writes.
//
// Previous input u(k-1), key `u_previous` (measured|command, default measured): `measured` takes
//   the fin position from the actuator output, as seed 002 eq. (14) does for δ0; `command` takes
//   the command last applied, as eqs. (42) and (43) write it. Both continue from what actually
//   reached the actuators, so a controller taking over from another continues without a jump
//   (bumpless).
// Effector blending estimate, keys `G_hat` (1/s², ĝ2 = C2·b_m of eq. (32b); by default computed
//   from the on-board model, the scenario's plant block read with the missile loader,
//   vehicles/missile/missile_params.hpp: Mach, altitude, airframe) and `G_hat_scale` (-, default
//   1): ḡ = G_hat_scale·ĝ2, the k_G of seed 002 eq. (38) (the effectiveness mismatch factor).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "common/config.hpp"
#include "controller/controller.hpp"
#include "controller/controller_registry.hpp"
#include "vehicles/missile/missile_params.hpp"

namespace indisim::controller::missile {

using vehicles::missile::MissileParams;

enum class PreviousInputSource { measured, command };

/// The effector blending estimate ḡ = scale·ĝ2 (seed 002, after eq. (36)).
struct EffectorEstimate {
  std::optional<double> G_hat;  // 1/s²; absent: ĝ2 from the on-board model (the plant block)
  double G_hat_scale = 1.0;     // -, k_G
};

/// Reads `u_previous`.
PreviousInputSource load_previous_input_source(const config::ParamReader& controller_block);
/// Reads `G_hat` and `G_hat_scale`.
EffectorEstimate load_effector_estimate(const config::ParamReader& controller_block);

/// An optional non-zero gain whose default is derived at construction (from the on-board model and
/// the control period); `derivation` is what `indisim keys` shows as its default.
std::optional<double> load_optional_gain(const config::ParamReader& block, std::string_view key,
                                         std::string_view description, const char* unit,
                                         const std::string& derivation);

/// The check against the run of every type with an effector estimate: without G_hat the on-board
/// model must be there, a missile plant block (throws KeyError naming G_hat).
void validate_effector_source(const EffectorEstimate& estimate, const ControllerContext& context);

/// The on-board model the estimate needs: none when G_hat is given, else the plant block read with
/// the missile loader (in a private load context: the plant node validates that block itself).
std::optional<MissileParams> onboard_model(const EffectorEstimate& estimate,
                                           const ControllerContext& context);

/// ḡ in 1/s²: G_hat_scale times G_hat, or times g2 of the on-board model (std::invalid_argument
/// when there is neither).
double effector_blending_gain(const EffectorEstimate& estimate,
                              const std::optional<MissileParams>& onboard_model);

/// The control period t_s in s (KeyError on `type` unless positive).
double sample_time_seconds(const ControllerContext& context);

/// The signals a pitch controller uses, resolved to indices once (KeyError on `type` when the run
/// lacks one): the measured and referenced pitch signal (q for the rate controllers, theta for the
/// attitude pair), the fin position for u(k-1) and the fin command.
class PitchChannels {
 public:
  PitchChannels(PreviousInputSource source, std::string_view signal,
                const ControllerContext& context);
  double measured(const ControllerInput& input) const { return input.measured[signal_measured_]; }
  double reference(const ControllerInput& input) const {
    return input.reference[signal_reference_];
  }
  /// u(k-1) from the configured source.
  double previous_input(const ControllerInput& input) const;
  void write(std::span<double> command, double fin_command_rad) const {
    command[fin_command_] = fin_command_rad;
  }

 private:
  PreviousInputSource source_;
  std::size_t signal_measured_ = 0;
  std::size_t fin_measured_ = 0;
  std::size_t signal_reference_ = 0;
  std::size_t fin_command_ = 0;
};

/// The descriptor of a type whose parameters hold an EffectorEstimate `effector`, built as
/// PitchController(params, onboard_model(), context): validated by validate_effector_source().
template <class PitchController, class Params>
ControllerDescriptor<Params> effector_descriptor(std::string type,
                                                 Params (*load)(const config::ParamReader&)) {
  return {.type = std::move(type),
          .plant_model = "missile",
          .load = load,
          .validate =
              [](const Params& params, const ControllerContext& context) {
                validate_effector_source(params.effector, context);
              },
          .make = [](const Params& params,
                     const ControllerContext& context) -> std::unique_ptr<Controller> {
            return std::make_unique<PitchController>(
                params, onboard_model(params.effector, context), context);
          }};
}

}  // namespace indisim::controller::missile
