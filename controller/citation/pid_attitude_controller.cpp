#include "controller/citation/pid_attitude_controller.hpp"

#include <stdexcept>

#include "controller/citation/fixed_vector_param.hpp"
#include "controller/citation/signal_lookup.hpp"

namespace indisim::controller::citation {
namespace {

double period_in_seconds(const ControllerContext& context) {
  if (context.period <= 0) throw std::invalid_argument("Citation PID: control period must be > 0");
  return ns_to_seconds(context.period);
}

}  // namespace

PidAttitudeParams load_pid_params(const config::ParamReader& controller_block) {
  const PidAttitudeParams defaults;
  PidAttitudeParams params;
  const config::ParamReader inner = controller_block.child("inner");
  params.inner.proportional = read_fixed_vector<3>(
      inner, "K_P",
      "inner PI proportional gain on the rate errors p q r (seed 000 Table 1), s (rad per rad/s)",
      defaults.inner.proportional, {.unit = "s (rad per rad/s)"});
  params.inner.integral = read_fixed_vector<3>(
      inner, "K_I", "inner PI integral gain on the rate errors p q r (Table 1), rad per rad",
      defaults.inner.integral, {.unit = "1 (rad per rad)"});
  const config::ParamReader outer = controller_block.child("outer");
  params.outer.proportional = read_fixed_vector<3>(
      outer, "K_P",
      "outer PD proportional gain on phi theta n_y (Table 1), 1/s; rad/s per g for n_y",
      defaults.outer.proportional, {.unit = "1/s (phi, theta); rad/s/g (n_y)"});
  params.outer.derivative = read_fixed_vector<3>(
      outer, "K_D",
      "outer PD derivative gain on phi theta n_y (Table 1), dimensionless; rad per g for n_y",
      defaults.outer.derivative, {.unit = "1 (phi, theta); rad/g (n_y)"});
  return params;
}

PidAttitudeController::PidAttitudeController(const PidAttitudeParams& params,
                                             const ControllerContext& context)
    : outer_loop_(params.outer, period_in_seconds(context)),
      inner_loop_(params.inner, period_in_seconds(context)) {
  constexpr const char* kType = "Citation PID";
  const auto measured = [&](const char* name) {
    return require_signal(context.measured, name, "measurement", kType);
  };
  p_ = measured("p");
  q_ = measured("q");
  r_ = measured("r");
  phi_ = measured("phi");
  theta_ = measured("theta");
  ny_ = measured("ny");
  phi_reference_ = require_signal(context.references, "phi", "reference", kType);
  theta_reference_ = require_signal(context.references, "theta", "reference", kType);
  delta_a_command_ = require_signal(context.actuators, "delta_a", "actuator", kType);
  delta_e_command_ = require_signal(context.actuators, "delta_e", "actuator", kType);
  delta_r_command_ = require_signal(context.actuators, "delta_r", "actuator", kType);
}

void PidAttitudeController::step(const ControllerInput& input, std::span<double> command) {
  const auto& y = input.measured;
  if (input.step == 0) {
    trim_surfaces_ = {input.applied_command[delta_a_command_],
                      input.applied_command[delta_e_command_],
                      input.applied_command[delta_r_command_]};
  }
  const Eigen::Vector3d outer_error{input.reference[phi_reference_] - y[phi_],
                                    input.reference[theta_reference_] - y[theta_], y[ny_]};
  const Eigen::Vector3d rate_command = outer_loop_.update(outer_error);
  const Eigen::Vector3d rates{y[p_], y[q_], y[r_]};
  const Eigen::Vector3d surfaces = trim_surfaces_ + inner_loop_.update(rate_command - rates);

  for (std::size_t i = 0; i < command.size(); ++i) command[i] = input.applied_command[i];
  command[delta_a_command_] = surfaces(0);
  command[delta_e_command_] = surfaces(1);
  command[delta_r_command_] = surfaces(2);
}

ControllerDescriptor<PidAttitudeParams> pid_descriptor() {
  return {.type = "pid",
          .plant_model = "citation",
          .load = load_pid_params,
          .make = [](const PidAttitudeParams& params,
                     const ControllerContext& context) -> std::unique_ptr<Controller> {
            return std::make_unique<PidAttitudeController>(params, context);
          }};
}

}  // namespace indisim::controller::citation
