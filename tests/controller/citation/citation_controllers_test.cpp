// Tests of the seed 000 Citation controllers indi, indi_plus and pid: the INDI increment of eq.
// (19) with G from eq. (18), closed-loop behaviour on a rigid-body rotation model, delay
// identification, their registration and configuration errors, and that step() does not allocate.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "controller/citation/control_effectiveness.hpp"
#include "controller/citation/indi_attitude_controller.hpp"
#include "controller/citation/pid_attitude_controller.hpp"
#include "controller/controller_factory.hpp"
#include "tests/allocation_counter.hpp"
#include "vehicles/citation/citation_params.hpp"

namespace indisim::controller::citation {
namespace {

namespace model = vehicles::citation;
using vehicles::isa_density;

// The seed 000 attitude controllers (pitch_rate_indi, the fourth Citation type, has its own test).
const std::vector<std::string> kAttitudeTypes{"indi", "indi_plus", "pid"};

constexpr double kPeriod = 0.01;  // s, 100 Hz
constexpr double kAltitude = 6000;
constexpr double kAirspeed = 100;

SignalLayout layout(const std::vector<std::string>& names) {
  SignalLayout signals;
  for (const auto& name : names) signals.add({name, ""});
  return signals;
}

enum Measured { kP, kQ, kR, kPhi, kTheta, kV, kNy, kDa, kDe, kDr, kMeasuredCount };

struct Fixture {
  YAML::Node plant_yaml{YAML::NodeType::Map};
  ControllerContext context;
  Fixture() {
    context.measured =
        layout({"p", "q", "r", "phi", "theta", "V", "ny", "delta_a", "delta_e", "delta_r"});
    context.references = layout({"phi", "theta"});
    context.actuators = layout({"delta_a", "delta_e", "delta_r"});
    context.period = seconds_to_ns(kPeriod);
    context.plant_block = &plant_yaml;
  }
};

std::unique_ptr<Controller> make(const std::string& type, const std::string& block_yaml,
                                 const ControllerContext& context) {
  config::LoadContext load;
  YAML::Node node = YAML::Load(block_yaml);
  node["type"] = type;
  return build_controller(config::ParamReader(node, "controller", load), "citation", context);
}

Eigen::Matrix3d true_effectiveness() {
  return ControlEffectiveness(model::CitationParams{}, Eigen::Vector3d::Ones())
      .at(isa_density(kAltitude), kAirspeed);
}

// A rigid-body rotation model linearised about the seed 000 trim point: omega_dot = f + G u with an
// unknown constant f, Euler-angle kinematics eq. (21), first-order actuators (or instantaneous),
// constant V and n_y = 0, and integer-sample measurement delays on the rates (and attitude) and on
// the surfaces.
struct RotationModel {
  Eigen::Matrix3d G = true_effectiveness();
  Eigen::Vector3d disturbance{0.05, -0.03, 0.02};  // rad/s^2, unknown to the controller
  double actuator_bandwidth = 0;                   // rad/s; 0: instantaneous actuators
  int rate_delay = 0;                              // samples
  int actuator_delay = 0;                          // samples
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();
  Eigen::Vector3d surfaces{0.0, -0.04099, 0.0};  // trim (derived from DASMAT)
  double phi = 0, theta = 0.07504;
  std::vector<std::array<double, kMeasuredCount>> history;

  void advance(const Eigen::Vector3d& command) {
    const int substeps = 20;
    const double h = kPeriod / substeps;
    for (int i = 0; i < substeps; ++i) {
      if (actuator_bandwidth > 0) {
        surfaces += h * actuator_bandwidth * (command - surfaces);
      } else {
        surfaces = command;
      }
      const double phi_dot = rates(0) + std::sin(phi) * std::tan(theta) * rates(1) +
                             std::cos(phi) * std::tan(theta) * rates(2);
      const double theta_dot = std::cos(phi) * rates(1) - std::sin(phi) * rates(2);
      rates += h * (disturbance + G * (surfaces - Eigen::Vector3d{0.0, -0.04099, 0.0}));
      phi += h * phi_dot;
      theta += h * theta_dot;
    }
  }
  std::array<double, kMeasuredCount> truth() const {
    return {rates(0),  rates(1), rates(2),    phi,         theta,
            kAirspeed, 0.0,      surfaces(0), surfaces(1), surfaces(2)};
  }
  // The measurement frame at step k: truth delayed per signal group (the first sample before that).
  std::array<double, kMeasuredCount> measure() {
    history.push_back(truth());
    const auto delayed = [&](int delay) {
      const long index = static_cast<long>(history.size()) - 1 - delay;
      return history[static_cast<std::size_t>(std::max(index, 0L))];
    };
    std::array<double, kMeasuredCount> frame = truth();
    const auto rate_frame = delayed(rate_delay);
    const auto surface_frame = delayed(actuator_delay);
    for (int i : {kP, kQ, kR, kPhi, kTheta}) frame[i] = rate_frame[i];
    for (int i : {kDa, kDe, kDr}) frame[i] = surface_frame[i];
    return frame;
  }
};

// The seed's maneuver shape: a 3211 (3, 2, 1, 1 time units of alternating sign), amplitude in rad.
double maneuver_3211(double t, double start, double unit, double amplitude) {
  const double s = (t - start) / unit;
  if (s < 0 || s >= 7) return 0;
  if (s < 3) return amplitude;
  if (s < 5) return -amplitude;
  if (s < 6) return amplitude;
  return -amplitude;
}

struct RunResult {
  double final_phi_error = 0, final_theta_error = 0;
  double max_rate = 0;
};

RunResult fly(Controller& controller, RotationModel& plant, double duration,
              const std::function<std::array<double, 2>(double)>& reference) {
  RunResult result;
  Eigen::Vector3d applied = plant.surfaces;
  std::array<double, 3> command{};
  std::array<std::uint8_t, kMeasuredCount> stale{};
  const long steps = std::lround(duration / kPeriod);
  for (long k = 0; k < steps; ++k) {
    const double t = k * kPeriod;
    const auto frame = plant.measure();
    const auto ref = reference(t);
    const std::array<double, 3> applied_array{applied(0), applied(1), applied(2)};
    const ControllerInput input{k, seconds_to_ns(t), frame, stale, ref, applied_array};
    controller.step(input, command);
    applied = {command[0], command[1], command[2]};
    plant.advance(applied);
    result.max_rate = std::max(result.max_rate, plant.rates.cwiseAbs().maxCoeff());
    result.final_phi_error = ref[0] - plant.phi;
    result.final_theta_error = ref[1] - plant.theta;
  }
  return result;
}

// Eq. (19) with eq. (18) and eq. (22) at the first step: from trim with zero rates and a 0.1 rad
// pitch error, nu_q = K_P_rm q_c + K_I_rm T q_c with q_c = 1.5 * 0.1 (Table 1), and the increment
// is G^-1 nu with G computed from the measured V: only the elevator moves, by nu_q / G_qe.
TEST(CitationIndi, FirstStepIncrementInvertsEq18ForPitchVirtualControl) {
  Fixture fixture;
  auto controller = make("indi", "{}", fixture.context);
  const double measured_airspeed = 90;  // not the trim value: G must use the measurement
  std::array<double, kMeasuredCount> frame{0, 0,     0,     0,  0.0, measured_airspeed,
                                           0, 0.001, -0.04, 0.0};
  const std::array<double, 2> reference{0.0, 0.1};
  const std::array<double, 3> applied{0.001, -0.04, 0.0};
  std::array<std::uint8_t, kMeasuredCount> stale{};
  std::array<double, 3> command{};
  controller->step({0, 0, frame, stale, reference, applied}, command);

  const model::CitationParams params;
  const double dynamic_pressure =
      0.5 * isa_density(kAltitude) * measured_airspeed * measured_airspeed;
  const double G_qe = dynamic_pressure * params.geometry.wing_area * params.geometry.chord *
                      params.aero.Cm_delta_e / params.mass.Iyy;
  const double q_command = 1.5 * 0.1;
  const double nu_q = 6.0 * q_command + 1.2 * kPeriod * q_command;
  EXPECT_NEAR(command[1] - frame[kDe], nu_q / G_qe, 1e-12);
  EXPECT_NEAR(command[0] - frame[kDa], 0.0, 1e-15);
  EXPECT_NEAR(command[2] - frame[kDr], 0.0, 1e-15);
  EXPECT_LT(command[1], frame[kDe]);  // pitch up is trailing edge up, Cm_delta_e < 0
}

// Eq. (18) with the Citation inertia [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz]: an aileron deflection gives
// p_dot = (Izz L + Ixz N)/(Ixx Izz - Ixz^2) and r_dot = (Ixz L + Ixx N)/(...), L and N from Cl_da,
// Cn_da; G_hat_scale multiplies each axis row.
TEST(CitationIndi, ControlEffectivenessCouplesRollAndYawThroughIxz) {
  const model::CitationParams params;
  const double rho = isa_density(kAltitude);
  const double qS = 0.5 * rho * kAirspeed * kAirspeed * params.geometry.wing_area;
  const double L = qS * params.geometry.span * params.aero.Cl_delta_a;
  const double N = qS * params.geometry.span * params.aero.Cn_delta_a;
  const auto& m = params.mass;
  const double determinant = m.Ixx * m.Izz - m.Ixz * m.Ixz;
  const Eigen::Matrix3d G = ControlEffectiveness(params, {2.0, 1.0, 1.0}).at(rho, kAirspeed);
  EXPECT_NEAR(G(0, 0), 2.0 * (m.Izz * L + m.Ixz * N) / determinant, 1e-12);
  EXPECT_NEAR(G(2, 0), (m.Ixz * L + m.Ixx * N) / determinant, 1e-12);
  EXPECT_EQ(G(1, 0), 0.0);
}

// INDI rejects an unknown constant angular acceleration: with a P-only inner loop (no integrator
// that could do it instead) and instantaneous actuators the attitude converges to the reference,
// also with a 50 % effectiveness over-estimate (G_hat_scale 1.5, seed 000 section III.D: gamma =
// 2/3).
TEST(CitationIndi, RejectsUnknownConstantMomentWithoutIntegrator) {
  for (const std::string scale : {"1.0", "1.5"}) {
    Fixture fixture;
    auto controller =
        make("indi", "{inner: {K_I: 0}, G_hat_scale: " + scale + "}", fixture.context);
    RotationModel plant;
    const auto result = fly(*controller, plant, 20.0, [](double) {
      return std::array<double, 2>{0.1, 0.12};
    });
    EXPECT_NEAR(result.final_phi_error, 0.0, 1e-6) << "scale " << scale;
    EXPECT_NEAR(result.final_theta_error, 0.0, 1e-6) << "scale " << scale;
  }
}

std::array<double, 2> doublet_references(double t) {
  return {maneuver_3211(t, 1.0, 1.0, 0.1745), 0.07504 + maneuver_3211(t, 10.0, 1.0, 0.1745)};
}

// INDI+ (PCH, filter, ASDF) on the model with 13 rad/s actuators and no measurement delay: it
// tracks the 3211 maneuvers and settles on the reference, and the ASDF finds no mismatch (within
// one period).
TEST(CitationIndiPlus, TracksAndIdentifiesNoMismatchWithoutDelays) {
  Fixture fixture;
  auto controller = make("indi_plus", "{}", fixture.context);
  RotationModel plant;
  plant.actuator_bandwidth = 13;
  const auto result = fly(*controller, plant, 30.0, doublet_references);
  EXPECT_NEAR(result.final_phi_error, 0.0, 1e-4);
  EXPECT_NEAR(result.final_theta_error, 0.0, 1e-4);
  const auto& indi = dynamic_cast<const IndiAttitudeController&>(*controller);
  EXPECT_LE(std::abs(indi.applied_rate_lag_samples()), 1);
}

// Section V.C and VI with the PH-LAB delays of Table 2 (rates and attitude 128 ms, about 13
// periods; surfaces 40 ms, 4 periods): INDI without synchronisation diverges (beyond 10 rad/s),
// INDI+ with the ASDF sets the synchronisation within one period of the true mismatch of 9 (Fig. 9:
// -10..30 ms) and is back on the reference after the 3211 maneuvers.
TEST(CitationIndiPlus, AsdfSynchronisesUnequalFeedbackDelays) {
  const auto delayed_plant = [] {
    RotationModel plant;
    plant.actuator_bandwidth = 13;
    plant.rate_delay = 13;
    plant.actuator_delay = 4;
    return plant;
  };
  Fixture fixture;
  auto unsynchronised = make("indi", "{}", fixture.context);
  RotationModel unsynchronised_plant = delayed_plant();
  EXPECT_GT(fly(*unsynchronised, unsynchronised_plant, 40.0, doublet_references).max_rate, 10.0);

  auto controller = make("indi_plus", "{}", fixture.context);
  RotationModel plant = delayed_plant();
  const auto result = fly(*controller, plant, 40.0, doublet_references);
  const auto& indi = dynamic_cast<const IndiAttitudeController&>(*controller);
  EXPECT_NEAR(indi.applied_rate_lag_samples(), 9, 1);
  EXPECT_LT(result.max_rate, 1.5);
  EXPECT_NEAR(result.final_phi_error, 0.0, 1e-3);
  EXPECT_NEAR(result.final_theta_error, 0.0, 1e-3);
}

// Section VI, Fig. 9 from the outside: the controller reports the lag it synchronises with as its
// diagnostic output rate_lag (samples), so that a run can be scored on the identified mismatch.
// With the Table 2 delays on the synthetic plant (rates 13 periods, surfaces 4) INDI+ reports the
// true mismatch of 9 within one period; INDI without synchronisation reports 0; PID declares none.
TEST(CitationIndiPlus, ReportsIdentifiedLagAsDiagnosticOutput) {
  Fixture fixture;
  auto controller = make("indi_plus", "{}", fixture.context);
  const auto outputs = controller->diagnostic_outputs();
  ASSERT_EQ(outputs.size(), 1u);
  EXPECT_EQ(outputs[0].key(), "rate_lag_samples");
  RotationModel plant;
  plant.actuator_bandwidth = 13;
  plant.rate_delay = 13;
  plant.actuator_delay = 4;
  fly(*controller, plant, 40.0, doublet_references);
  std::array<double, 1> reported{};
  controller->diagnostics(reported);
  EXPECT_NEAR(reported[0], 9, 1);

  auto unsynchronised = make("indi", "{}", fixture.context);
  RotationModel undelayed;
  fly(*unsynchronised, undelayed, 1.0, doublet_references);
  unsynchronised->diagnostics(reported);
  EXPECT_EQ(reported[0], 0);
  EXPECT_TRUE(make("pid", "{}", fixture.context)->diagnostic_outputs().empty());
}

// The PID baseline starts from the trim deflections (bumpless) and answers a pitch-up error with
// trailing-edge-up elevator: delta_e = trim + K_P q_c + K_I T q_c, q_c = 1.5 * 0.1 (Table 1).
TEST(CitationPid, FirstStepIsTrimPlusTable1Response) {
  Fixture fixture;
  auto controller = make("pid", "{}", fixture.context);
  std::array<double, kMeasuredCount> frame{0, 0, 0, 0, 0.0, kAirspeed, 0, 0, 0, 0};
  std::array<std::uint8_t, kMeasuredCount> stale{};
  std::array<double, 3> command{};
  const std::array<double, 3> trim{0.002, -0.04099, 0.001};
  controller->step({0, 0, frame, stale, std::array<double, 2>{0.0, 0.0}, trim}, command);
  EXPECT_NEAR(command[1], trim[1], 1e-15);
  controller->step({1, seconds_to_ns(kPeriod), frame, stale, std::array<double, 2>{0.0, 0.1}, trim},
                   command);
  const double q_command = 1.5 * 0.1;
  EXPECT_NEAR(command[1], trim[1] - 0.4 * q_command - 1.0 * kPeriod * q_command, 1e-12);
  EXPECT_NEAR(command[0], trim[0], 1e-15);
}

// The PID baseline flies the 3211 maneuvers on the rotation model with actuators and settles near
// the reference (its integrators remove the constant disturbance).
TEST(CitationPid, TracksManeuversOnRotationModel) {
  Fixture fixture;
  auto controller = make("pid", "{}", fixture.context);
  RotationModel plant;
  plant.actuator_bandwidth = 13;
  const auto result = fly(*controller, plant, 40.0, doublet_references);
  EXPECT_NEAR(result.final_phi_error, 0.0, 2e-3);
  EXPECT_NEAR(result.final_theta_error, 0.0, 2e-3);
}

// Sideslip after 30 s of a controller of `type` (block `block`) holding wings level and the trim
// pitch attitude on the linearised lateral-directional Citation (DASMAT derivatives at 100 m/s,
// 6000 m, 13 rad/s actuators), from beta = 0.05 rad.
double final_sideslip(const std::string& type, const std::string& block) {
  Fixture fixture;
  auto controller = make(type, block, fixture.context);
  const model::CitationParams params;
  const auto& aero = params.aero;
  const double rho = isa_density(kAltitude), V = kAirspeed, g = 9.80665;
  const double qS = 0.5 * rho * V * V * params.geometry.wing_area, b = params.geometry.span;
  const double theta0 = 0.07504, alpha0 = 0.07504;  // level trim: theta = alpha (DASMAT)
  const Eigen::Matrix2d inertia{{params.mass.Ixx, -params.mass.Ixz},
                                {-params.mass.Ixz, params.mass.Izz}};
  double beta = 0.05, p = 0, r = 0, phi = 0, aileron = 0, rudder = 0;
  std::array<double, 3> command{0, -0.04099, 0}, applied = command;
  std::array<std::uint8_t, kMeasuredCount> stale{};
  const auto side_force_coefficient = [&] {
    return aero.CY_beta * beta + aero.CY_p * p * b / (2 * V) + aero.CY_r * r * b / (2 * V) +
           aero.CY_delta_a * aileron + aero.CY_delta_r * rudder;
  };
  for (int k = 0; k < 3000; ++k) {
    const double ny = qS * side_force_coefficient() / (params.mass.mass * g);
    const std::array<double, kMeasuredCount> frame{p, 0,  r,       phi,      theta0,
                                                   V, ny, aileron, -0.04099, rudder};
    const std::array<double, 2> reference{0.0, theta0};
    controller->step({k, seconds_to_ns(k * kPeriod), frame, stale, reference, applied}, command);
    applied = command;
    const double h = kPeriod / 10;
    for (int i = 0; i < 10; ++i) {
      const double p_hat = p * b / (2 * V), r_hat = r * b / (2 * V);
      const double Cl = aero.Cl_beta * beta + aero.Cl_p * p_hat + aero.Cl_r * r_hat +
                        aero.Cl_delta_a * aileron + aero.Cl_delta_r * rudder;
      const double Cn = aero.Cn_beta * beta + aero.Cn_p * p_hat + aero.Cn_r * r_hat +
                        aero.Cn_delta_a * aileron + aero.Cn_delta_r * rudder;
      const Eigen::Vector2d acceleration =
          inertia.inverse() * Eigen::Vector2d(qS * b * Cl, qS * b * Cn);
      const double beta_dot = qS * side_force_coefficient() / (params.mass.mass * V) +
                              g / V * std::cos(theta0) * phi - r * std::cos(alpha0) +
                              p * std::sin(alpha0);
      beta += h * beta_dot;
      phi += h * (p + std::tan(theta0) * r);
      p += h * acceleration(0);
      r += h * acceleration(1);
      aileron += h * 13 * (command[0] - aileron);
      rudder += h * 13 * (command[2] - rudder);
    }
  }
  return beta;
}

// The yaw loop of the PID baseline damps sideslip: from beta = 0.05 rad it is below 1e-3 rad after
// 30 s; without the n_y loop (outer K_P = K_D = 0 on n_y) only the weak weathercock stability acts
// and beta is still above 1e-3 rad. This fixes the sign of Table 1's n_y gains.
TEST(CitationPid, YawLoopDampsSideslip) {
  EXPECT_LT(std::abs(final_sideslip("pid", "{}")), 1e-3);
  EXPECT_GT(std::abs(final_sideslip("pid", "{outer: {K_P: [1.5, 1.5, 0], K_D: [0, 0, 0]}}")), 1e-3);
}

// Eq. (23) as printed is the yaw rate of beta_dot = 0 (eq. (24) with beta = v = 0): INDI tracks it,
// so the sideslip stays where it is (more than half of the 0.05 rad after 30 s). With the n_y sign
// that Table 1's PID gains imply (outer.n_y_sign -1), r_c - r_hold = -2 g n_y / V feeds the side
// force back and beta decays with about V / (2 g |dn_y/dbeta|) = 3.6 s: below 1e-3 rad.
TEST(CitationIndi, SideslipLoopHoldsBetaAsPrintedAndRemovesItWithTable1NySign) {
  EXPECT_GT(std::abs(final_sideslip("indi", "{}")), 0.025);
  EXPECT_LT(std::abs(final_sideslip("indi", "{outer: {n_y_sign: -1}}")), 1e-3);
}

// Loads a shipped controller file with `load`, checks that every key in it is read, and returns
// the parameters of the file and the type's defaults (the loader on an empty block).
template <class Params>
std::pair<Params, Params> file_and_defaults(const std::string& type,
                                            Params (*load)(const config::ParamReader&)) {
  const YAML::Node root =
      YAML::LoadFile(std::string(INDISIM_CONFIG_DIR) + "/controllers/citation_" + type + ".yaml");
  config::LoadContext file_load;
  const config::ParamReader block(root["controller"], "controller", file_load);
  EXPECT_EQ(block.text("type", "controller type", ""), type);
  block.duration("period_s", "control period, s",
                 0);  // the scenario's control period, read by the scenario loader
  const Params from_file = load(block);
  EXPECT_NO_THROW(file_load.check_unused(root)) << type;
  config::LoadContext defaults_load;
  return {from_file, load(config::ParamReader(YAML::Node(), "controller", defaults_load))};
}

// The shipped controller files hold exactly the Table 1 defaults of their type, and every key in
// them is one the loader reads (no unknown key).
TEST(CitationControllerFactory, ShippedConfigFilesAreTheTypeDefaults) {
  {
    const auto [file, fallback] = file_and_defaults("pid", pid_descriptor().load);
    EXPECT_EQ(file.inner.proportional, fallback.inner.proportional);
    EXPECT_EQ(file.inner.integral, fallback.inner.integral);
    EXPECT_EQ(file.outer.proportional, fallback.outer.proportional);
    EXPECT_EQ(file.outer.derivative, fallback.outer.derivative);
  }
  for (const auto& descriptor : {indi_descriptor(), indi_plus_descriptor()}) {
    const std::string& type = descriptor.type;
    const auto [file, fallback] = file_and_defaults(type, descriptor.load);
    EXPECT_EQ(file.inner.proportional, fallback.inner.proportional) << type;
    EXPECT_EQ(file.inner.integral, fallback.inner.integral) << type;
    EXPECT_EQ(file.outer_K_P, fallback.outer_K_P) << type;
    EXPECT_EQ(file.ny_sign, fallback.ny_sign) << type;
    EXPECT_EQ(file.pch_enabled, fallback.pch_enabled) << type;
    EXPECT_EQ(file.pch_K_P, fallback.pch_K_P) << type;
    EXPECT_EQ(file.pch_K_I, fallback.pch_K_I) << type;
    EXPECT_EQ(file.filter.enabled, fallback.filter.enabled) << type;
    EXPECT_EQ(file.sync_mode, fallback.sync_mode) << type;
    EXPECT_EQ(file.altitude, fallback.altitude) << type;
  }
}

// The Citation registers its four types (indi the default), each attitude type describes its keys
// and builds, and an unknown type is rejected naming the key path.
TEST(CitationControllerFactory, ListsTypesAndRejectsUnknownType) {
  EXPECT_EQ(controller_type_names("citation"),
            (std::vector<std::string>{"indi", "indi_plus", "pid", "pitch_rate_indi"}));
  Fixture fixture;
  for (const auto& descriptor : {indi_descriptor(), indi_plus_descriptor()}) {
    std::vector<config::KeyInfo> catalog;
    config::LoadContext load;
    load.catalog = &catalog;
    descriptor.load(config::ParamReader(YAML::Node(), "controller", load));
    EXPECT_GE(catalog.size(), 4u) << descriptor.type;
  }
  for (const auto& type : kAttitudeTypes) {
    EXPECT_NO_THROW(make(type, "{}", fixture.context)) << type;
  }
  try {
    make("lqr", "{}", fixture.context);
    FAIL() << "no error for an unknown type";
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(error.key_path(), "controller.type");
  }
}

// Invalid values throw ConfigError naming the full key path.
TEST(CitationControllerFactory, InvalidValueNamesKeyPath) {
  Fixture fixture;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{filter: {damping_ratio: -0.6}}", "controller.filter.damping_ratio"},
      {"{G_hat_scale: [1, 2]}", "controller.G_hat_scale"},
      {"{sync: {mode: guess}}", "controller.sync.mode"},
      {"{sync: {max_lag_samples: 5, rate_lag_samples: 6}}", "controller.sync.rate_lag_samples"},
      {"{pch: {K_P: fast}}", "controller.pch.K_P"}};
  for (const auto& [yaml, path] : cases) {
    try {
      make("indi_plus", yaml, fixture.context);
      ADD_FAILURE() << "no error for " << yaml;
    } catch (const config::ConfigError& error) {
      EXPECT_EQ(error.key_path(), path) << yaml;
    }
  }
}

// A measurement the controller needs but the frame lacks is reported by name at construction, as
// an error of the controller's block.
TEST(CitationControllerFactory, MissingSignalIsNamed) {
  Fixture fixture;
  fixture.context.measured =
      layout({"p", "q", "r", "phi", "theta", "V", "delta_a", "delta_e", "delta_r"});  // no ny
  for (const auto& type : kAttitudeTypes) {
    try {
      make(type, "{}", fixture.context);
      ADD_FAILURE() << type;
    } catch (const config::ConfigError& error) {
      EXPECT_EQ(error.key_path(), "controller");
      EXPECT_NE(std::string(error.what()).find("'ny'"), std::string::npos) << error.what();
    }
  }
}

// step() and diagnostics() of every type perform no heap allocation (the stepping loop does not
// allocate).
TEST(CitationControllerFactory, StepDoesNotAllocate) {
  Fixture fixture;
  for (const auto& type : kAttitudeTypes) {
    auto controller = make(type, "{}", fixture.context);
    std::array<double, kMeasuredCount> frame{0.01, -0.02, 0.003, 0.05,  0.08,
                                             99,   0.01,  0.001, -0.04, 0.0};
    std::array<std::uint8_t, kMeasuredCount> stale{};
    const std::array<double, 2> reference{0.1, 0.1};
    std::array<double, 3> applied{0.001, -0.04, 0.0};
    std::array<double, 3> command{};
    std::vector<double> diagnostics(controller->diagnostic_outputs().size());
    g_allocations = 0;
    g_count_allocations = true;
    const auto counted = std::make_unique<int>(1);  // the counter sees an allocation...
    EXPECT_EQ(g_allocations.exchange(0), 1);
    for (int k = 0; k < 100; ++k) {  // ...and none in step()
      frame[kP] += 0.001;
      controller->step({k, seconds_to_ns(k * kPeriod), frame, stale, reference, applied}, command);
      controller->diagnostics(diagnostics);
      applied = command;
    }
    g_count_allocations = false;
    EXPECT_EQ(g_allocations.load(), 0) << type;
  }
}

}  // namespace
}  // namespace indisim::controller::citation
