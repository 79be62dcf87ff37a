#include "controller/evtol/evtol_indi_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "controller/citation/signal_lookup.hpp"

namespace indisim::controller::evtol {
namespace {

using config::ParamReader;
using config::Spec;
using vehicles::evtol::kDegree;
using vehicles::evtol::kSectionCount;
using vehicles::evtol::kSectionNames;

constexpr const char* kType = "indi_ca";

/// Reads one command filter; `scale` converts the file's rate unit (deg/s for angles) to SI.
CommandFilterParams load_filter(const ParamReader& block, const CommandFilterParams& defaults,
                                const char* rate_key, const char* rate_unit, double scale) {
  // The block's name is the command's ("theta").
  const std::string command = block.path().substr(block.path().rfind('.') + 1);
  CommandFilterParams filter;
  filter.natural_frequency = block.real("natural_frequency_rad_s",
                                        "natural frequency of the second-order filter of the " +
                                            command + " command (Table 5), rad/s",
                                        defaults.natural_frequency, config::positive("rad/s"));
  filter.damping_ratio = block.real(
      "damping_ratio",
      "damping ratio of the second-order filter of the " + command + " command, dimensionless",
      defaults.damping_ratio, config::positive(""));
  filter.rate_limit =
      block.real(rate_key,
                 "rate limit of the " + command + " command (Table 5), " + std::string(rate_unit),
                 defaults.rate_limit / scale, config::positive(rate_unit)) *
      scale;
  return filter;
}

SpeedBand load_band(const ParamReader& block, std::string_view key, std::string_view description,
                    const SpeedBand& defaults) {
  const Eigen::VectorXd band = block.vector(
      key, description, Eigen::Vector2d(defaults.low, defaults.high), 2, Spec{"m/s", 0});
  if (band[1] <= band[0]) block.fail(key, "the second speed must be above the first");
  return {band[0], band[1]};
}

}  // namespace

CommandGeneratorParams EvtolIndiParams::default_command_generator_params() {
  // Section 3.2.3 gives the structure, Table 5 the outer-loop gains, and the limits phi_nav 30 deg,
  // the hover navigation until 20 m/s ground speed and the altitude hold until 50 m/s. The paper
  // does not give its command filters or blend widths; these are our choices:
  // - h: rate 5 m/s, the vertical speed up to which the hover aerodynamic model holds (section
  //   2.2); also w_nav_max. The take-off of section 4.1 (40 m from 3 s) then ends near 15 s;
  // - u: rate 3.9 m/s^2, so that 0 to 78 m/s takes the 20 s of sections 4.1 (15-35 s) and 4.3
  //   (50-70 s); alpha: rate 0.8 deg/s, 4 deg in the 5 s of section 4.1 (35-40 s); gamma:
  //   1 deg/s; theta 5 deg/s; phi 10 deg/s; psi 3 deg/s (the "heading rate" of section 4.1);
  //   v: 2 m/s^2; w: no rate limit (the strong climb command of section 4.4);
  // - natural frequencies 1 rad/s (2 rad/s for the attitude angles and w), damping 1;
  // - the fades start 10 m/s below the speeds the paper names: roll navigation over 10-20 m/s
  //   ground speed (10 m/s is where the aerodynamic blend of eq. (5) starts), altitude hold to
  //   flight-path commands over 40-50 m/s airspeed, coordinated turn over 10-20 m/s airspeed.
  CommandGeneratorParams p;
  const double inf = std::numeric_limits<double>::infinity();
  p.h = {1, 1, 5};
  p.u = {1, 1, 3.9};
  p.v = {1, 1, 2};
  p.w = {2, 1, inf};
  p.theta = {2, 1, 5 * kDegree};
  p.phi = {2, 1, 10 * kDegree};
  p.psi = {1, 1, 3 * kDegree};
  p.alpha = {1, 1, 0.8 * kDegree};
  p.gamma = {1, 1, 1 * kDegree};
  p.K_h = 0.5;
  p.K_h_dot = 1;
  // Table 5 gives K_v = 5 and K_v_dot = 3 without units; read as deg per m/s and deg per m/s^2.
  // In rad the accelerometer noise alone (0.1 m/s^2, section 3.2.2) would give a roll command
  // noise of 0.3 rad through K_v_dot.
  p.K_v = 5 * kDegree;
  p.K_v_dot = 3 * kDegree;
  p.phi_nav_max = 30 * kDegree;
  p.w_nav_max = 5;
  p.roll_nav_fade = {10, 20};
  p.fpa_blend = {40, 50};
  p.turn_blend = {10, 20};
  return p;
}

// Keys of an `indi_ca` block:
//   allocation: wls | pseudo_inverse (default wls)
//   actuator_feedback: model | measured (default model; U_act of step 5 in the header)
//   wls.{W_v (5 values > 0, or one for all), W_u (8 values > 0, or one), gamma (> 0),
//     max_iterations (>= 1)}
//   filter.{natural_frequency_rad_s, damping_ratio, enabled}: H_f of section 3.2.2
//   gains.{K_phi, K_phi_dot, K_theta, K_theta_dot, K_psi, K_psi_dot, K_w, K_w_dot, K_u, K_u_dot,
//     K_h, K_h_dot, K_v_deg_per_m_s, K_v_dot_deg_per_m_s2}: Table 5
//   commands.<h|u|v|w|theta|phi|psi|alpha|gamma>.{natural_frequency_rad_s, damping_ratio,
//     rate_limit_<unit>} (unit m_s for h, m_s2 for u v w, deg_s for the angles);
//   commands.{phi_nav_max_deg, w_nav_max_m_s, roll_nav_fade_m_s: [low, high],
//     fpa_blend_m_s: [low, high], turn_blend_m_s: [low, high]}
EvtolIndiParams load_evtol_indi_params(const config::ParamReader& block) {
  EvtolIndiParams params;
  params.allocation = block.text("allocation",
                                 "control allocation (seed 004 section 3.3): weighted least "
                                 "squares by active set (eq. (20)) or the pseudo-inverse",
                                 "wls", {"wls", "pseudo_inverse"}) == "wls"
                          ? AllocationMethod::wls
                          : AllocationMethod::pseudo_inverse;
  params.actuator_feedback = block.text("actuator_feedback",
                                        "the actuator state U_act of the INDI increment: the "
                                        "controller's actuator model or the measured actuators",
                                        "model", {"model", "measured"}) == "measured"
                                 ? ActuatorFeedback::measured
                                 : ActuatorFeedback::model;
  const ParamReader wls = block.child("wls");
  params.wls.W_v = wls.vector("W_v",
                              "weights W_v of the virtual controls [L M N Fz Fx] in eq. (20) (5 "
                              "values, or one for all), dimensionless",
                              params.wls.W_v, 5, config::positive(""));
  params.wls.W_u = wls.vector(
      "W_u", "weights W_u of the 8 actuators in eq. (20) (or one for all), dimensionless",
      params.wls.W_u, 8, config::positive(""));
  params.wls.gamma = wls.real("gamma", "weight γ of the actuator term of eq. (20), dimensionless",
                              params.wls.gamma, config::positive(""));
  params.wls.max_iterations = static_cast<int>(
      wls.integer("max_iterations", "most active-set iterations of the allocation per step",
                  params.wls.max_iterations, Spec{"", 1, 10000}));
  params.filter = load_low_pass_params(block.child("filter"), params.filter);

  const ParamReader gains = block.child("gains");
  EvtolIndiGains& g = params.gains;
  const Spec per_s2 = Spec{"1/s^2", 0};
  const Spec per_s = Spec{"1/s", 0};
  g.K_phi = gains.real("K_phi", "roll-angle gain K_φ (seed 004 Table 5), 1/s^2", g.K_phi, per_s2);
  g.K_phi_dot = gains.real("K_phi_dot", "roll-rate gain K_φ̇ (Table 5), 1/s", g.K_phi_dot, per_s);
  g.K_theta = gains.real("K_theta", "pitch-angle gain K_θ (Table 5), 1/s^2", g.K_theta, per_s2);
  g.K_theta_dot =
      gains.real("K_theta_dot", "pitch-rate gain K_θ̇ (Table 5), 1/s", g.K_theta_dot, per_s);
  g.K_psi = gains.real("K_psi", "heading gain K_ψ (Table 5), 1/s^2", g.K_psi, per_s2);
  g.K_psi_dot = gains.real("K_psi_dot", "yaw-rate gain K_ψ̇ (Table 5), 1/s", g.K_psi_dot, per_s);
  g.K_w = gains.real("K_w", "body vertical-speed gain K_w (Table 5), 1/s", g.K_w, per_s);
  g.K_w_dot = gains.real("K_w_dot", "body vertical-acceleration gain K_ẇ (Table 5), dimensionless",
                         g.K_w_dot, Spec{"", 0});
  g.K_u = gains.real("K_u", "body forward-speed gain K_u (Table 5), 1/s", g.K_u, per_s);
  g.K_u_dot = gains.real("K_u_dot", "body forward-acceleration gain K_u̇ (Table 5), dimensionless",
                         g.K_u_dot, Spec{"", 0});
  CommandGeneratorParams& c = params.commands;
  c.K_h = gains.real("K_h", "altitude gain K_h of the hover navigation, eq. (19) (Table 5), 1/s",
                     c.K_h, per_s);
  c.K_h_dot =
      gains.real("K_h_dot", "climb-rate gain K_ḣ of the hover navigation (Table 5), dimensionless",
                 c.K_h_dot, Spec{"", 0});
  c.K_v = gains.real(
              "K_v_deg_per_m_s",
              "lateral-speed gain K_v of the hover roll navigation, eq. (19) (Table 5), deg/(m/s)",
              c.K_v / kDegree, Spec{"deg/(m/s)", 0}) *
          kDegree;
  c.K_v_dot =
      gains.real(
          "K_v_dot_deg_per_m_s2",
          "lateral-acceleration gain K_v̇ of the hover roll navigation (Table 5), deg/(m/s^2)",
          c.K_v_dot / kDegree, Spec{"deg/(m/s^2)", 0}) *
      kDegree;

  const ParamReader commands = block.child("commands");
  c.h = load_filter(commands.child("h"), c.h, "rate_limit_m_s", "m/s", 1.0);
  c.u = load_filter(commands.child("u"), c.u, "rate_limit_m_s2", "m/s^2", 1.0);
  c.v = load_filter(commands.child("v"), c.v, "rate_limit_m_s2", "m/s^2", 1.0);
  c.w = load_filter(commands.child("w"), c.w, "rate_limit_m_s2", "m/s^2", 1.0);
  c.theta = load_filter(commands.child("theta"), c.theta, "rate_limit_deg_s", "deg/s", kDegree);
  c.phi = load_filter(commands.child("phi"), c.phi, "rate_limit_deg_s", "deg/s", kDegree);
  c.psi = load_filter(commands.child("psi"), c.psi, "rate_limit_deg_s", "deg/s", kDegree);
  c.alpha = load_filter(commands.child("alpha"), c.alpha, "rate_limit_deg_s", "deg/s", kDegree);
  c.gamma = load_filter(commands.child("gamma"), c.gamma, "rate_limit_deg_s", "deg/s", kDegree);
  c.phi_nav_max =
      commands.real("phi_nav_max_deg", "largest roll command of the hover navigation, deg",
                    c.phi_nav_max / kDegree, Spec{"deg", 0, 90}) *
      kDegree;
  c.w_nav_max =
      commands.real("w_nav_max_m_s", "largest vertical-speed command of the hover navigation, m/s",
                    c.w_nav_max, config::positive("m/s"));
  c.roll_nav_fade =
      load_band(commands, "roll_nav_fade_m_s",
                "ground-speed band [low, high] over which the hover roll navigation fades out, m/s",
                c.roll_nav_fade);
  c.fpa_blend = load_band(commands, "fpa_blend_m_s",
                          "airspeed band [low, high] over which the flight-path commands replace "
                          "the altitude hold, m/s",
                          c.fpa_blend);
  c.turn_blend = load_band(
      commands, "turn_blend_m_s",
      "airspeed band [low, high] over which the coordinated-turn heading rate fades in, m/s",
      c.turn_blend);
  return params;
}

EvtolIndiController::EvtolIndiController(const EvtolIndiParams& params,
                                         const vehicles::evtol::EvtolParams& vehicle,
                                         const ControllerContext& context)
    : params_(params),
      vehicle_(vehicle),
      period_s_(ns_to_seconds(context.period)),
      pseudo_inverse_(indi_effectiveness(vehicle)),
      wls_(params.wls, indi_effectiveness(vehicle)),
      derivative_filter_(params.filter, period_s_),
      input_filter_(params.filter, period_s_),
      command_generator_(
          [&] {
            CommandGeneratorParams commands = params.commands;
            commands.gravity = vehicle.gravity;
            return commands;
          }(),
          period_s_),
      actuator_model_(vehicle, period_s_) {
  auto measured = [&](const char* name) {
    return citation::require_signal(context.measured, name, "measurement", kType);
  };
  measured_ = {measured("p"),      measured("q"),      measured("r"),
               measured("phi"),    measured("theta"),  measured("psi"),
               measured("Ax"),     measured("Ay"),     measured("Az"),
               measured("u_body"), measured("v_body"), measured("w_body"),
               measured("h"),      measured("Vx"),     measured("Vy"),
               measured("Vz"),     measured("V"),      {}};
  auto reference = [&](const char* name) { return context.references.find(name); };
  references_ = {reference("h"),      reference("u_body"), reference("v_body"),
                 reference("w_body"), reference("theta"),  reference("phi"),
                 reference("psi"),    reference("alpha"),  reference("gamma")};
  for (int i = 0; i < kSectionCount; ++i) {
    measured_.actuators[i] = measured((std::string("T_") + kSectionNames[i]).c_str());
    measured_.actuators[kSectionCount + i] =
        measured((std::string("tilt_") + kSectionNames[i]).c_str());
    command_index_[i] = citation::require_signal(
        context.actuators, std::string("T_") + kSectionNames[i], "actuator", kType);
    command_index_[kSectionCount + i] = citation::require_signal(
        context.actuators, std::string("tilt_") + kSectionNames[i], "actuator", kType);
  }
  // The semi-implicit Euler of the command filters stays within a fraction of a percent of the
  // continuous response for w T <= 0.2.
  const std::pair<const char*, const CommandFilterParams*> filters[] = {
      {"h", &params.commands.h},         {"u", &params.commands.u},
      {"v", &params.commands.v},         {"w", &params.commands.w},
      {"theta", &params.commands.theta}, {"phi", &params.commands.phi},
      {"psi", &params.commands.psi},     {"alpha", &params.commands.alpha},
      {"gamma", &params.commands.gamma}};
  for (const auto& [name, filter] : filters) {
    if (filter->natural_frequency * period_s_ > 0.2) {
      throw KeyError(std::string("commands.") + name + ".natural_frequency_rad_s",
                     "must be at most 0.2 / period_s");
    }
  }
  inverse_g_ << vehicle.mass.Ixx, vehicle.mass.Iyy, vehicle.mass.Izz, vehicle.mass.mass,
      vehicle.mass.mass;
}

void EvtolIndiController::step(const ControllerInput& input, std::span<double> command) {
  const auto& m = input.measured;
  const Eigen::Vector3d rates(m[measured_.p], m[measured_.q], m[measured_.r]);
  const double p = rates.x(), q = rates.y(), r = rates.z();
  const double phi = m[measured_.phi], theta = m[measured_.theta], psi = m[measured_.psi];
  const double u = m[measured_.u], v = m[measured_.v], w = m[measured_.w];
  const double g = vehicle_.gravity;
  if (!started_) {
    previous_rates_ = rates;
    initial_h_ = m[measured_.h];
    initial_u_ = u;
    initial_psi_ = psi;
    started_ = true;
  }

  // Step 1: x_dot_0 (and v_dot for the navigation), through H_f.
  Eigen::Matrix<double, 6, 1> derivatives;
  derivatives.head<3>() = (rates - previous_rates_) / period_s_;
  previous_rates_ = rates;
  derivatives[3] = m[measured_.Az] + g * std::cos(phi) * std::cos(theta) + q * u - p * v;
  derivatives[4] = m[measured_.Ax] - g * std::sin(theta) + r * v - q * w;
  derivatives[5] = m[measured_.Ay] + g * std::sin(phi) * std::cos(theta) + p * w - r * u;
  const Eigen::Matrix<double, 6, 1> filtered = derivative_filter_.update(derivatives);
  x_dot_0_ = filtered.head<5>();

  // Step 2: commands.
  auto reference = [&](const std::optional<std::size_t>& index, double fallback) {
    return index ? input.reference[*index] : fallback;
  };
  PilotCommands pilot;
  pilot.h = reference(references_.h, initial_h_);
  pilot.u = reference(references_.u, initial_u_);
  pilot.v = reference(references_.v, 0.0);
  pilot.w = reference(references_.w, 0.0);
  pilot.theta = reference(references_.theta, 0.0);
  pilot.phi = reference(references_.phi, 0.0);
  pilot.psi = reference(references_.psi, initial_psi_);
  pilot.alpha = reference(references_.alpha, 0.0);
  pilot.gamma = reference(references_.gamma, 0.0);
  FlightState state;
  state.h = m[measured_.h];
  state.h_dot = -m[measured_.Vz];
  state.u = u;
  state.v = v;
  state.v_dot = filtered[5];
  state.airspeed = m[measured_.V];
  state.ground_speed = std::hypot(m[measured_.Vx], m[measured_.Vy]);
  const AttitudeVelocityCommands c = command_generator_.update(pilot, state);

  // Step 3: eq. (18), with the Euler-angle rates of the measured body rates.
  const double lateral_rate = q * std::sin(phi) + r * std::cos(phi);
  const double phi_dot = p + lateral_rate * std::tan(theta);
  const double theta_dot = q * std::cos(phi) - r * std::sin(phi);
  const double psi_dot = lateral_rate / std::cos(theta);
  const EvtolIndiGains& k = params_.gains;
  x_dot_required_ << k.K_phi * (c.phi.value - phi) + k.K_phi_dot * (c.phi.rate - phi_dot),
      k.K_theta * (c.theta.value - theta) + k.K_theta_dot * (c.theta.rate - theta_dot),
      k.K_psi * (c.psi.value - psi) + k.K_psi_dot * (c.psi.rate - psi_dot),
      k.K_w * (c.w.value - w) + k.K_w_dot * (c.w.rate - x_dot_0_[3]),
      k.K_u * (c.u.value - u) + k.K_u_dot * (c.u.rate - x_dot_0_[4]);

  // Step 4: eq. (16).
  virtual_increment_ = inverse_g_.cwiseProduct(x_dot_required_ - x_dot_0_);
  IndiInput increment;
  const IndiInput no_bound = IndiInput::Zero();
  pseudo_inverse_.allocate(virtual_increment_, no_bound, no_bound, no_bound, increment);

  // Step 5: U_INDI,0 from the actuator states, through the same H_f.
  PhysicalInput actuator_states;
  if (params_.actuator_feedback == ActuatorFeedback::measured) {
    for (int i = 0; i < 8; ++i) actuator_states[i] = m[measured_.actuators[i]];
  } else {
    PhysicalInput applied;
    for (int i = 0; i < 8; ++i) applied[i] = input.applied_command[command_index_[i]];
    if (input.step == 0) actuator_model_.reset(applied);
    actuator_states = input.step == 0 ? applied : actuator_model_.step(applied);
  }
  previous_input_filtered_ = input_filter_.update(to_indi_input(actuator_states));

  // Step 6: control allocation.
  diagnostics_.active = false;
  diagnostics_.iterations = 0;
  diagnostics_.optimal = true;
  if (params_.allocation == AllocationMethod::wls &&
      !within_limits(to_physical_input(previous_input_filtered_ + increment), vehicle_)) {
    IndiInput lower, upper, allocated;
    incremental_limits(previous_input_filtered_, vehicle_, lower, upper);
    const allocation::AllocationResult result =
        wls_.allocate(virtual_increment_, lower, upper, increment, allocated);
    increment = allocated;
    diagnostics_.active = true;
    diagnostics_.iterations = result.iterations;
    diagnostics_.optimal = result.optimal;
    ++diagnostics_.active_steps;
    diagnostics_.max_iterations = std::max(diagnostics_.max_iterations, result.iterations);
    if (!result.optimal) ++diagnostics_.suboptimal_steps;
  }
  input_increment_ = increment;

  // Step 7: eq. (17) and back to thrust and tilt.
  const PhysicalInput physical = to_physical_input(previous_input_filtered_ + increment);
  diagnostics_.limits_exceeded = !within_limits(physical, vehicle_);
  for (int i = 0; i < 8; ++i) command[command_index_[i]] = physical[i];
}

std::vector<DiagnosticOutput> EvtolIndiController::diagnostic_outputs() const {
  return {{"ca_active", ""},          {"ca_iterations", ""},   {"ca_optimal", ""},
          {"limits_exceeded", ""},    {"ca_active_steps", ""}, {"ca_max_iterations", ""},
          {"ca_suboptimal_steps", ""}};
}

void EvtolIndiController::diagnostics(std::span<double> values) const {
  values[0] = diagnostics_.active ? 1.0 : 0.0;
  values[1] = diagnostics_.iterations;
  values[2] = diagnostics_.optimal ? 1.0 : 0.0;
  values[3] = diagnostics_.limits_exceeded ? 1.0 : 0.0;
  values[4] = static_cast<double>(diagnostics_.active_steps);
  values[5] = diagnostics_.max_iterations;
  values[6] = static_cast<double>(diagnostics_.suboptimal_steps);
}

vehicles::evtol::EvtolParams load_onboard_model(const ControllerContext& context) {
  if (context.plant_block == nullptr) {
    throw KeyError("type", std::string(kType) + " needs the plant block for its on-board model");
  }
  config::LoadContext model_reading;
  return vehicles::evtol::load_evtol_params(
      config::ParamReader(*context.plant_block, "plant", model_reading));
}

ControllerDescriptor<EvtolIndiParams> indi_ca_descriptor() {
  return {.type = kType,
          .plant_model = "evtol",
          .load = load_evtol_indi_params,
          .validate = [](const EvtolIndiParams&,
                         const ControllerContext& context) { load_onboard_model(context); },
          .make = [](const EvtolIndiParams& params,
                     const ControllerContext& context) -> std::unique_ptr<Controller> {
            return std::make_unique<EvtolIndiController>(params, load_onboard_model(context),
                                                         context);
          }};
}

}  // namespace indisim::controller::evtol
