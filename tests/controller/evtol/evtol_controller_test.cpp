// The seed 004 eVTOL controller indi_ca (controller/evtol/): the thrust-vector relations of eqs.
// (12) and (21), the INDI step of eqs. (13)-(19) on hand-worked inputs, the filter on U_INDI
// against the filter on the measurements, the allocator's activation at the limits, the command
// generation of section 3.2.3, the actuator model and the loader's errors.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <vector>

#include "controller/evtol/actuator_model.hpp"
#include "controller/evtol/command_generator.hpp"
#include "controller/evtol/evtol_indi_controller.hpp"
#include "controller/evtol/filter_bank.hpp"
#include "controller/evtol/thrust_vector.hpp"
#include "plant/evtol/evtol_model.hpp"
#include "tests/allocation_counter.hpp"

namespace indisim::controller::evtol {
namespace {

using vehicles::evtol::EvtolParams;
using vehicles::evtol::kDegree;
constexpr double kG = 9.80665;  // m/s^2

// Eq. (12) with Table 3's lever arms: rows L M N Fz Fx, columns Tx_fl..Tx_wr Tz_fl..Tz_wr.
TEST(ThrustVector, EffectivenessIsEquation12) {
  IndiEffectiveness expected;
  expected << 0, 0, 0, 0, 0.8, -0.8, 2.05, -2.05,  //
      0, 0, 0, 0, 2.1, 2.1, -0.85, -0.85,          //
      0.8, -0.8, 2.05, -2.05, 0, 0, 0, 0,          //
      0, 0, 0, 0, -1, -1, -1, -1,                  //
      1, 1, 1, 1, 0, 0, 0, 0;
  EXPECT_EQ(indi_effectiveness(EvtolParams{}), expected);
}

// U <-> U_INDI (eq. (12)): Tx = cos(d) T, Tz = sin(d) T, and back by hypot and atan2; at 90 deg
// all of T is Tz (1e-12).
TEST(ThrustVector, MapsThrustAndTiltToComponentsAndBack) {
  PhysicalInput u;
  u << 700, 800, 1700, 2600, 90 * kDegree, -20 * kDegree, 0, 115 * kDegree;
  const IndiInput indi = to_indi_input(u);
  EXPECT_NEAR(indi[0], 0.0, 1e-12);
  EXPECT_NEAR(indi[4], 700, 1e-12);
  EXPECT_NEAR(indi[1], 800 * std::cos(20 * kDegree), 1e-12);
  EXPECT_NEAR(indi[5], -800 * std::sin(20 * kDegree), 1e-12);
  EXPECT_LT((to_physical_input(indi) - u).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(within_limits(u, EvtolParams{}));
  u[3] = 2701;
  EXPECT_FALSE(within_limits(u, EvtolParams{}));
}

// Eq. (21) on a hand-worked wing section (T_max 2700 N, tilt 0..120 deg) at Tx = 300, Tz = 400 N
// (|T| = 500 N): Tx in [cos(120) 500, sqrt(2700^2 - 400^2)] = [-250, 2670.206], Tz in [sin(0) 500,
// sqrt(2700^2 - 300^2)] = [0, 2683.282], each minus the current component (1e-9 N). A front section
// (-30 deg) at hover, Tz = 700: Tz may fall to sin(-30) 700 = -350 N.
TEST(ThrustVector, IncrementalLimitsFollowEquation21) {
  IndiInput current = IndiInput::Zero();
  current[2] = 300;  // Tx_wl
  current[6] = 400;  // Tz_wl
  current[4] = 700;  // Tz_fl
  IndiInput lower, upper;
  incremental_limits(current, EvtolParams{}, lower, upper);
  EXPECT_NEAR(lower[2], -250 - 300, 1e-9);
  EXPECT_NEAR(upper[2], std::sqrt(2700.0 * 2700 - 400 * 400) - 300, 1e-9);
  EXPECT_NEAR(lower[6], 0 - 400, 1e-9);
  EXPECT_NEAR(upper[6], std::sqrt(2700.0 * 2700 - 300 * 300) - 400, 1e-9);
  EXPECT_NEAR(lower[4], -350 - 700, 1e-9);
  EXPECT_NEAR(upper[4], 1200 - 700, 1e-9);
}

/// A controller on the eVTOL plant's signal layouts at 100 Hz, and the hover-trim measurement.
struct Harness {
  plant::evtol::EvtolModel model{EvtolParams{}, nullptr};
  ControllerContext context;
  std::vector<double> measured, reference, applied;
  std::vector<std::uint8_t> stale;
  std::vector<double> command;

  explicit Harness(const std::vector<std::string>& reference_names = {}) {
    context.measured = model.truth_signals();
    for (const auto& name : reference_names) context.references.add({name, ""});
    context.actuators = model.actuators();
    context.period = 10'000'000;
    Eigen::VectorXd y(model.truth_signals().size());
    model.outputs(0.0, model.initial_state(), model.initial_command(), y);
    measured.assign(y.data(), y.data() + y.size());
    stale.assign(measured.size(), 0);
    reference.assign(reference_names.size(), 0.0);
    const Eigen::VectorXd u0 = model.initial_command();
    applied.assign(u0.data(), u0.data() + u0.size());
    command.assign(applied.size(), 0.0);
  }
  double& signal(const char* name) { return measured[model.truth_signals().index(name)]; }
  void step(Controller& controller, std::int64_t k) {
    ControllerInput input{k, k * context.period, measured, stale, reference, applied};
    controller.step(input, command);
  }
  PhysicalInput command_vector() const {
    PhysicalInput u;
    for (int i = 0; i < 8; ++i) u[i] = command[i];
    return u;
  }
};

// Eqs. (13)-(19) on a hand-worked first step: hover trim but pitched 0.1 rad, the thrust still
// along body z (Ax = 0, Az = -g), no references (hold). Filters at rest on the first samples, so
// x_dot_0 = [0, 0, 0, -g (1 - cos 0.1), -g sin 0.1] (eq. (10): w_dot = Az + g cos(phi) cos(theta),
// u_dot = Ax - g sin(theta)); eq. (18): x_dot_req = [0, K_theta (0 - 0.1), 0, K_w_dot (0 -
// w_dot_0), K_u_dot (0 - u_dot_0)] = [0, -0.3, 0, 0.5 g (1 - cos 0.1), 0.5 g sin 0.1]; eq. (16):
// Delta v = diag(Ix, Iy, Iz, m, m) (x_dot_req - x_dot_0) = [0, -219.6, 0, 750 g (1 - cos 0.1), 750
// g sin 0.1] (1e-9 relative); the command meets it through T_v (eq. (12)), within limits, so the
// allocator stays off.
TEST(EvtolIndiController, FirstStepFollowsEquations13To19) {
  Harness h;
  h.signal("theta") = 0.1;
  h.signal("Ax") = 0.0;
  h.signal("Az") = -kG;
  EvtolIndiController controller(EvtolIndiParams{}, EvtolParams{}, h.context);
  h.step(controller, 0);
  VirtualInput expected;
  expected << 0, 732 * -0.3, 0, 750 * kG * (1 - std::cos(0.1)), 750 * kG * std::sin(0.1);
  EXPECT_LT((controller.virtual_increment() - expected).norm(), 1e-9 * expected.norm());
  EXPECT_NEAR(controller.state_derivative_estimate()[4], -kG * std::sin(0.1), 1e-12);
  const IndiInput trim = to_indi_input(h.model.initial_command().head<8>());
  const IndiInput achieved = to_indi_input(h.command_vector()) - trim;
  EXPECT_LT((indi_effectiveness(EvtolParams{}) * achieved - expected).norm(),
            1e-9 * expected.norm());
  EXPECT_FALSE(controller.allocation_diagnostics().active);
  EXPECT_FALSE(controller.allocation_diagnostics().limits_exceeded);
}

// H_f on U_INDI is the filter on the measured state derivatives (section 3.2): the same
// coefficients (Tustin of w_n = 80 rad/s, zeta = 1 at T = 0.01 s: b0 = 6400/78400, a1 =
// -67200/78400, a2 = 14400/78400), and on the same input sequence the six-channel and the
// eight-channel banks give bit-identical outputs.
TEST(EvtolIndiController, InputFilterEqualsMeasurementFilter) {
  const LowPassParams params = EvtolIndiParams{}.filter;
  const SecondOrderLowPass filter(params.natural_frequency, params.damping_ratio, 0.01);
  EXPECT_DOUBLE_EQ(filter.b0(), 6400.0 / 78400);
  EXPECT_DOUBLE_EQ(filter.a1(), -67200.0 / 78400);
  EXPECT_DOUBLE_EQ(filter.a2(), 14400.0 / 78400);
  FilterBank<6> derivatives(params, 0.01);
  FilterBank<8> inputs(params, 0.01);
  for (int k = 0; k < 200; ++k) {
    const double x = std::sin(0.37 * k) + (k > 50 ? 1.0 : 0.0);
    const Eigen::Matrix<double, 6, 1> a =
        derivatives.update(Eigen::Matrix<double, 6, 1>::Constant(x));
    const Eigen::Matrix<double, 8, 1> b = inputs.update(Eigen::Matrix<double, 8, 1>::Constant(x));
    for (int i = 0; i < 6; ++i) ASSERT_EQ(a[i], b[0]);
    for (int i = 0; i < 8; ++i) ASSERT_EQ(b[i], b[0]);
  }
}

// The same in the controller (actuator_feedback: measured): after a first step at rest, a step of
// Delta q in the gyro and of Delta T in the measured front-left thrust (tilt 90 deg, so Delta Tz)
// reach x_dot_0 and U_INDI,0 through the same first filter coefficient: q_dot_0 = b0 Delta q / T
// and Tz_fl,0 - Tz_trim = b0 Delta T (1e-12 relative).
TEST(EvtolIndiController, ControllerFiltersDerivativesAndInputsAlike) {
  Harness h;
  EvtolIndiParams params;
  params.actuator_feedback = ActuatorFeedback::measured;
  EvtolIndiController controller(params, EvtolParams{}, h.context);
  h.step(controller, 0);
  const double trim_tz = controller.filtered_previous_input()[4];
  h.signal("q") = 0.02;
  h.signal("T_fl") += 50;
  h.step(controller, 1);
  const double b0 = 6400.0 / 78400;
  EXPECT_NEAR(controller.state_derivative_estimate()[1], b0 * 0.02 / 0.01, 1e-12);
  EXPECT_NEAR(controller.filtered_previous_input()[4] - trim_tz, b0 * 50, 1e-12 * 50);
}

// Section 3.3: near the wing-right thrust limit (measured T_wr = 2690 N of 2700) a roll demand
// that needs more T_wr (phi = +0.2 rad: p_dot_req = -0.6 rad/s^2, Delta L = -212 N m, L = -2.05
// Tz_wr) takes the pseudo-inverse increment beyond the limit: the WLS allocator solves eq. (20)
// (active, optimal, within the 50-iteration cap) and the command stays within the eq. (21) box
// (T_wr <= 2700 N). With allocation pseudo_inverse the command leaves the range.
TEST(EvtolIndiController, AllocatorActsWhenTheIncrementLeavesTheLimits) {
  for (const AllocationMethod method : {AllocationMethod::wls, AllocationMethod::pseudo_inverse}) {
    Harness h;
    h.signal("T_wr") = 2690;
    h.signal("phi") = 0.2;
    EvtolIndiParams params;
    params.actuator_feedback = ActuatorFeedback::measured;
    params.allocation = method;
    EvtolIndiController controller(params, EvtolParams{}, h.context);
    h.step(controller, 0);
    const AllocationDiagnostics& d = controller.allocation_diagnostics();
    if (method == AllocationMethod::wls) {
      EXPECT_TRUE(d.active);
      EXPECT_TRUE(d.optimal);
      EXPECT_GE(d.iterations, 1);
      EXPECT_LE(d.iterations, 50);
      EXPECT_LE(h.command[3], 2700 * (1 + 1e-12));
      EXPECT_EQ(d.active_steps, 1);
    } else {
      EXPECT_FALSE(d.active);
      EXPECT_TRUE(d.limits_exceeded);
      EXPECT_GT(h.command[3], 2700);
    }
  }
}

// step() makes no heap allocation (controller.hpp), in both allocation modes, with the allocator
// active: 50 steps at the wing-right thrust limit with a roll demand, after a first step.
TEST(EvtolIndiController, StepDoesNotAllocate) {
  for (const AllocationMethod method : {AllocationMethod::wls, AllocationMethod::pseudo_inverse}) {
    Harness h;
    h.signal("T_wr") = 2690;
    h.signal("phi") = 0.2;
    EvtolIndiParams params;
    params.allocation = method;
    params.actuator_feedback = ActuatorFeedback::measured;
    EvtolIndiController controller(params, EvtolParams{}, h.context);
    h.step(controller, 0);
    std::vector<double> diagnostics(controller.diagnostic_outputs().size());
    g_allocations = 0;
    g_count_allocations = true;
    for (int k = 1; k <= 50; ++k) {
      h.step(controller, k);
      controller.diagnostics(diagnostics);
    }
    g_count_allocations = false;
    EXPECT_EQ(g_allocations.load(), 0);
    if (method == AllocationMethod::wls) {
      EXPECT_GT(controller.allocation_diagnostics().active_steps, 1);
    }
  }
}

// Section 3.2.3, command filter: a body-velocity step of 78 m/s through the 3.9 m/s^2 rate limit
// ramps: after 10 s the command is 39 m/s less the start-up of the second-order filter (w = 1
// rad/s reaches the rate limit within 0.1 s, so between 38 and 39 m/s), its rate 3.9 m/s^2.
TEST(CommandGenerator, RateLimitedFilterRampsTheSpeedCommand) {
  CommandGenerator generator(EvtolIndiParams::default_command_generator_params(), 0.01);
  PilotCommands pilot;
  FlightState state;
  generator.update(pilot, state);
  pilot.u = 78;
  AttitudeVelocityCommands c;
  for (int k = 1; k <= 1000; ++k) c = generator.update(pilot, state);
  EXPECT_GT(c.u.value, 38.0);
  EXPECT_LT(c.u.value, 39.0);
  EXPECT_NEAR(c.u.rate, 3.9, 1e-12);
}

// Eq. (19), hover: below the held altitude the navigation commands a climb (w < 0, w down), at
// most the 5 m/s of w_nav_max; at 20 m below: -(K_h 20) = -10 m/s, clipped to -5 m/s.
TEST(CommandGenerator, AltitudeHoldClimbsWhenBelowAndIsLimited) {
  CommandGenerator generator(EvtolIndiParams::default_command_generator_params(), 0.01);
  PilotCommands pilot;
  pilot.h = 40;
  FlightState state;
  state.h = 40;
  generator.update(pilot, state);
  state.h = 39.9;
  EXPECT_NEAR(generator.update(pilot, state).w.value, -0.5 * 0.1, 1e-12);
  state.h = 20;
  EXPECT_EQ(generator.update(pilot, state).w.value, -5.0);
}

// Section 3.2.3 at cruise (V = 78 m/s, above both blends): the flight-path command is theta =
// gamma + alpha and w = u tan(alpha); the coordinated-turn heading rate is g tan(phi) / V
// (Stevens, Lewis & Johnson) once the roll command has settled: 9.80665 tan(30 deg) / 78 =
// 0.072588 rad/s (1e-9).
TEST(CommandGenerator, CruiseCommandsFlightPathAndCoordinatedTurn) {
  CommandGenerator generator(EvtolIndiParams::default_command_generator_params(), 0.01);
  PilotCommands pilot;
  FlightState state;
  state.u = 78;
  state.airspeed = 78;
  state.ground_speed = 78;
  pilot.alpha = 4 * kDegree;
  pilot.gamma = 2 * kDegree;
  pilot.phi = 30 * kDegree;
  generator.update(pilot, state);  // filters start at rest on the first input
  const AttitudeVelocityCommands c = generator.update(pilot, state);
  EXPECT_NEAR(c.theta.value, 6 * kDegree, 1e-12);
  EXPECT_NEAR(c.w.value, 78 * std::tan(4 * kDegree), 1e-12);
  EXPECT_NEAR(c.psi.rate, kG * std::tan(30 * kDegree) / 78, 1e-9);
}

// The actuator model (Table 4, w = 25 rad/s thrust, 10 rad/s tilt, zeta = 1) follows the
// critically damped step response 1 - (1 + w t) e^(-w t) after 0.1 s (1e-12: the discretisation
// is exact for a held command).
TEST(ActuatorModel, FollowsTheCriticallyDampedStepResponse) {
  ActuatorModel model(EvtolParams{}, 0.01);
  ActuatorModel::Vector start = ActuatorModel::Vector::Zero(),
                        command = ActuatorModel::Vector::Ones();
  model.reset(start);
  for (int k = 0; k < 10; ++k) model.step(command);
  for (const auto& [index, w] : {std::pair{0, 25.0}, std::pair{4, 10.0}}) {
    EXPECT_NEAR(model.position()[index], 1 - (1 + w * 0.1) * std::exp(-w * 0.1), 1e-12);
  }
}

// Bad input (exit 2 at the command line): W_v of the wrong size or with a non-positive entry,
// gamma <= 0 and max_iterations < 1 are refused naming their key path.
TEST(EvtolIndiController, LoaderNamesBadAllocationKeys) {
  auto key_of = [](const char* yaml) -> std::string {
    config::LoadContext context;
    try {
      load_evtol_indi_params(config::ParamReader(YAML::Load(yaml), "controller", context));
    } catch (const config::ConfigError& error) {
      return error.key_path();
    }
    return "";
  };
  EXPECT_EQ(key_of("{wls: {W_v: [1000, 1000, 100, 50, 50]}}"), "");
  EXPECT_EQ(key_of("{wls: {W_v: [1000, 1000, 100, 50]}}"), "controller.wls.W_v");
  EXPECT_EQ(key_of("{wls: {W_v: [1000, 1000, 0, 50, 50]}}"), "controller.wls.W_v");
  EXPECT_EQ(key_of("{wls: {gamma: 0}}"), "controller.wls.gamma");
  EXPECT_EQ(key_of("{wls: {gamma: -1e-4}}"), "controller.wls.gamma");
  EXPECT_EQ(key_of("{wls: {max_iterations: 0}}"), "controller.wls.max_iterations");
}

}  // namespace
}  // namespace indisim::controller::evtol
