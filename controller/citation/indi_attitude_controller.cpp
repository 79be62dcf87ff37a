#include "controller/citation/indi_attitude_controller.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>

#include "controller/citation/attitude_outer_loop.hpp"
#include "controller/citation/fixed_vector_param.hpp"
#include "controller/citation/signal_lookup.hpp"
#include "controller/indi/incremental_command.hpp"

namespace indisim::controller::citation {
namespace {

const char* sync_mode_name(SyncMode mode) {
  switch (mode) {
    case SyncMode::none:
      return "none";
    case SyncMode::fixed:
      return "fixed";
    case SyncMode::asdf:
      return "asdf";
  }
  return "none";
}

SyncMode parse_sync_mode(const std::string& text) {
  if (text == "fixed") return SyncMode::fixed;
  if (text == "asdf") return SyncMode::asdf;
  return SyncMode::none;
}

double period_in_seconds(const ControllerContext& context) {
  if (context.period <= 0) throw std::invalid_argument("Citation INDI: control period must be > 0");
  return ns_to_seconds(context.period);
}

}  // namespace

IndiAttitudeParams indi_plus_defaults() {
  IndiAttitudeParams params;
  params.inner.proportional = {20, 20, 20};  // Table 1, K_P_in
  params.inner.integral = Eigen::Vector3d::Zero();
  params.pch_enabled = true;
  params.filter.enabled = true;
  params.sync_mode = SyncMode::asdf;
  return params;
}

IndiAttitudeParams load_indi_attitude_params(const config::ParamReader& block,
                                             const IndiAttitudeParams& defaults) {
  IndiAttitudeParams params;
  params.G_hat_scale = read_fixed_vector<3>(
      block, "G_hat_scale",
      "scale of the on-board control effectiveness G per axis p q r (scalar: all), dimensionless",
      defaults.G_hat_scale, {.min = 0, .min_open = true});
  params.altitude =
      block.real("altitude_m", "density altitude of the effectiveness G of seed 000 eq. (18), m",
                 defaults.altitude, {.unit = "m", .min = 0, .max = 11000});
  params.use_measured_altitude =
      block.flag("use_measured_altitude",
                 "the density of eq. (18) from the measured altitude −Z instead of altitude_m",
                 defaults.use_measured_altitude);
  params.min_airspeed =
      block.real("min_airspeed_m_s", "floor on the measured V in eq. (18) (G grows with V²), m/s",
                 defaults.min_airspeed, {.unit = "m/s", .min = 0, .min_open = true});

  const config::ParamReader outer = block.child("outer");
  params.outer_K_P = read_fixed_vector<2>(
      outer, "K_P", "outer-loop gain K_P_out on phi theta (seed 000 Table 1), 1/s",
      defaults.outer_K_P, {.unit = "1/s"});
  params.ny_sign = outer.real(
      "n_y_sign",
      "sign (+1 or −1) with which the measured n_y enters the yaw-rate command of eq. (23)",
      defaults.ny_sign, {.min = -1, .max = 1});
  if (params.ny_sign != 1 && params.ny_sign != -1) outer.fail("n_y_sign", "must be 1 or -1");

  const config::ParamReader inner = block.child("inner");
  params.inner.proportional = read_fixed_vector<3>(
      inner, "K_P",
      "proportional gain of the inner linear controller LC on p q r (Table 1, K_P_in), 1/s",
      defaults.inner.proportional, {.unit = "1/s"});
  params.inner.integral = read_fixed_vector<3>(
      inner, "K_I", "integral gain of the inner linear controller LC on p q r, 1/s^2",
      defaults.inner.integral, {.unit = "1/s^2"});

  const config::ParamReader pch = block.child("pch");
  params.pch_enabled =
      pch.flag("enabled", "pseudo-control hedging with the reference model of eqs. (25)-(28)",
               defaults.pch_enabled);
  params.pch_K_P = read_fixed_vector<3>(
      pch, "K_P", "proportional gain of the PCH reference model on p q r (Table 1, K_P_rm), 1/s",
      defaults.pch_K_P, {.unit = "1/s"});
  params.pch_K_I = read_fixed_vector<3>(
      pch, "K_I", "integral gain of the PCH reference model on p q r (Table 1, K_I_rm), 1/s^2",
      defaults.pch_K_I, {.unit = "1/s^2"});

  params.filter = load_low_pass_params(block.child("filter"), defaults.filter);

  const config::ParamReader sync = block.child("sync");
  params.sync_mode =
      parse_sync_mode(sync.text("mode",
                                "delay synchronisation of rates and actuator feedback (section "
                                "V.C): none, fixed lag or ASDF estimate (eqs. (30)-(31))",
                                sync_mode_name(defaults.sync_mode), {"none", "fixed", "asdf"}));
  params.max_lag_samples = static_cast<int>(sync.integer(
      "max_lag_samples", "largest lag synchronised or searched by ASDF, control periods",
      defaults.max_lag_samples, {.unit = "periods", .min = 0, .max = 1000}));
  params.rate_lag_samples = static_cast<int>(sync.integer(
      "rate_lag_samples", "control periods the rates lag the actuator feedback (sync.mode fixed)",
      defaults.rate_lag_samples,
      {.unit = "periods",
       .min = -static_cast<double>(params.max_lag_samples),
       .max = static_cast<double>(params.max_lag_samples)}));
  return params;
}

IndiAttitudeController::IndiAttitudeController(
    const IndiAttitudeParams& params, const vehicles::citation::CitationParams& onboard_model,
    const ControllerContext& context)
    : params_(params),
      period_s_(period_in_seconds(context)),
      gravity_(onboard_model.atmosphere.g0),
      atmosphere_(onboard_model.atmosphere),
      configured_density_(vehicles::isa_density(params.altitude, onboard_model.atmosphere)),
      effectiveness_(onboard_model, params.G_hat_scale),
      rate_filter_(params.filter.natural_frequency, params.filter.damping_ratio, period_s_),
      surface_filter_(params.filter.natural_frequency, params.filter.damping_ratio, period_s_),
      synchroniser_(params.max_lag_samples, period_s_),
      identifier_(params.max_lag_samples, period_s_),
      reference_model_(params.pch_K_P, params.pch_K_I, period_s_),
      linear_controller_(params.inner, period_s_) {
  constexpr const char* kType = "Citation INDI";
  const auto measured = [&](const char* name) {
    return require_signal(context.measured, name, "measurement", kType);
  };
  measured_ =
      MeasuredIndices{measured("p"),       measured("q"),       measured("r"),  measured("phi"),
                      measured("theta"),   measured("V"),       measured("ny"), measured("delta_a"),
                      measured("delta_e"), measured("delta_r"), std::nullopt};
  if (params.use_measured_altitude) measured_.Z = measured("Z");
  phi_reference_ = require_signal(context.references, "phi", "reference", kType);
  theta_reference_ = require_signal(context.references, "theta", "reference", kType);
  delta_a_command_ = require_signal(context.actuators, "delta_a", "actuator", kType);
  delta_e_command_ = require_signal(context.actuators, "delta_e", "actuator", kType);
  delta_r_command_ = require_signal(context.actuators, "delta_r", "actuator", kType);
  synchroniser_.set_rate_lag_samples(params.sync_mode == SyncMode::fixed ? params.rate_lag_samples
                                                                         : 0);
}

void IndiAttitudeController::step(const ControllerInput& input, std::span<double> command) {
  const auto& y = input.measured;
  const Eigen::Vector3d measured_rates{y[measured_.p], y[measured_.q], y[measured_.r]};
  const Eigen::Vector3d measured_surfaces{y[measured_.delta_a], y[measured_.delta_e],
                                          y[measured_.delta_r]};
  const double phi = y[measured_.phi];
  const double theta = y[measured_.theta];

  // 1.-2. Identical filtering of both INDI feedback signals, then their synchronisation.
  const Eigen::Vector3d filtered_rates =
      params_.filter.enabled ? rate_filter_.update(measured_rates) : measured_rates;
  const Eigen::Vector3d filtered_surfaces =
      params_.filter.enabled ? surface_filter_.update(measured_surfaces) : measured_surfaces;
  synchroniser_.push(filtered_rates, filtered_surfaces);
  if (params_.sync_mode == SyncMode::asdf) {
    synchroniser_.set_rate_lag_samples(identifier_.rate_lag_samples());
  }
  const Eigen::Vector3d angular_acceleration = synchroniser_.angular_acceleration();
  const Eigen::Vector3d surfaces_0 = synchroniser_.actuator();

  // 3. Eq. (18) from the measured airspeed and the density at the configured or measured altitude.
  const double airspeed = std::max(y[measured_.V], params_.min_airspeed);
  const double density =
      measured_.Z ? vehicles::isa_density(-y[*measured_.Z], atmosphere_) : configured_density_;
  const Eigen::Matrix3d control_effectiveness = effectiveness_.at(density, airspeed);

  // 4. Outer loops: eq. (23) for r_c, P on the attitude errors, eq. (22) for p_c and q_c.
  const double yaw_rate_command =
      coordinated_yaw_rate(params_.ny_sign * y[measured_.ny], phi, theta, airspeed, gravity_);
  const Eigen::Vector2d attitude_error{input.reference[phi_reference_] - phi,
                                       input.reference[theta_reference_] - theta};
  const Eigen::Vector2d pitch_roll_command = ndi_rate_command(
      phi, theta, params_.outer_K_P.cwiseProduct(attitude_error), yaw_rate_command);
  const Eigen::Vector3d rate_command{pitch_roll_command(0), pitch_roll_command(1),
                                     yaw_rate_command};

  // 5. Virtual control: reference model with hedge plus LC (PCH, eqs. (25)-(28)), or LC alone.
  Eigen::Vector3d virtual_control;
  if (params_.pch_enabled) {
    if (input.step == 0) reference_model_.start(measured_rates);
    const Eigen::Vector3d previous_command{input.applied_command[delta_a_command_],
                                           input.applied_command[delta_e_command_],
                                           input.applied_command[delta_r_command_]};
    const Eigen::Vector3d hedge =
        pseudo_control_hedge(control_effectiveness, previous_command, surfaces_0);
    const Eigen::Vector3d reference_derivative = reference_model_.update(rate_command, hedge);
    virtual_control =
        reference_derivative + linear_controller_.update(reference_model_.rates() - measured_rates);
  } else {
    virtual_control = linear_controller_.update(rate_command - measured_rates);
  }

  // 6. Eq. (19): the increment on the synchronised actuator feedback.
  Eigen::Vector3d increment;
  Eigen::Vector3d surface_command;
  indi::incremental_command(surfaces_0, control_effectiveness.inverse(), virtual_control,
                            angular_acceleration, increment, surface_command);

  // 7. ASDF on the unsynchronised feedback (section VI.B).
  if (params_.sync_mode == SyncMode::asdf) {
    identifier_.update(surface_command, filtered_surfaces, virtual_control,
                       synchroniser_.latest_angular_acceleration());
  }

  for (std::size_t i = 0; i < command.size(); ++i) command[i] = input.applied_command[i];
  command[delta_a_command_] = surface_command(0);
  command[delta_e_command_] = surface_command(1);
  command[delta_r_command_] = surface_command(2);
}

std::vector<DiagnosticOutput> IndiAttitudeController::diagnostic_outputs() const {
  return {{"rate_lag", "samples"}};
}

void IndiAttitudeController::diagnostics(std::span<double> values) const {
  values[0] = applied_rate_lag_samples();
}

namespace {

std::unique_ptr<Controller> make_indi_attitude(const IndiAttitudeParams& params,
                                               const ControllerContext& context,
                                               const std::string& type) {
  return std::make_unique<IndiAttitudeController>(params, load_onboard_model(context, type),
                                                  context);
}

}  // namespace

ControllerDescriptor<IndiAttitudeParams> indi_descriptor() {
  return {.type = "indi",
          .plant_model = "citation",
          .load =
              [](const config::ParamReader& block) {
                return load_indi_attitude_params(block, IndiAttitudeParams{});
              },
          .make =
              [](const IndiAttitudeParams& params, const ControllerContext& context) {
                return make_indi_attitude(params, context, "indi");
              }};
}

ControllerDescriptor<IndiAttitudeParams> indi_plus_descriptor() {
  return {.type = "indi_plus",
          .plant_model = "citation",
          .load =
              [](const config::ParamReader& block) {
                return load_indi_attitude_params(block, indi_plus_defaults());
              },
          .make =
              [](const IndiAttitudeParams& params, const ControllerContext& context) {
                return make_indi_attitude(params, context, "indi_plus");
              }};
}

}  // namespace indisim::controller::citation
