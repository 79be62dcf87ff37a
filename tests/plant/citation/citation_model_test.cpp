// Tests of the Citation 6-DOF plant: trim, linearised modes against the derivatives, inertia
// coupling, actuators, thrust loop, envelope, open-loop behaviour and the no-allocation contract.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdlib>

#include "plant/citation/citation_model.hpp"
#include "plant/plant_registry.hpp"
#include "tests/allocation_counter.hpp"

namespace indisim::plant::citation {
namespace {

using vehicles::isa_density;
using vehicles::citation::citation_phlab_defaults;
using vehicles::citation::CitationAeroDerivatives;

struct Mode {
  double natural_frequency;  // rad/s
  double damping_ratio;
};

/// The oscillatory mode (complex pair) of highest natural frequency among the eigenvalues of
/// `system`.
template <typename Matrix>
Mode fastest_oscillatory_mode(const Matrix& system) {
  const Eigen::VectorXcd eigenvalues = Eigen::EigenSolver<Eigen::MatrixXd>(system).eigenvalues();
  Mode mode{0.0, 0.0};
  for (const std::complex<double>& lambda : eigenvalues) {
    if (std::abs(lambda.imag()) < 1e-9 || std::abs(lambda) <= mode.natural_frequency) continue;
    mode = Mode{std::abs(lambda), -lambda.real() / std::abs(lambda)};
  }
  return mode;
}

Eigen::MatrixXd subsystem(const Eigen::Matrix<double, 9, 9>& A, const std::vector<int>& states) {
  Eigen::MatrixXd out(states.size(), states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    for (std::size_t j = 0; j < states.size(); ++j) out(i, j) = A(states[i], states[j]);
  }
  return out;
}

/// Fixed-step classical Runge-Kutta, enough for open-loop checks of a smooth model.
Eigen::VectorXd simulate(const CitationModel& model, Eigen::VectorXd x,
                         const Eigen::VectorXd& command, double duration_s, double step_s = 0.002) {
  Eigen::VectorXd k1(x.size()), k2(x.size()), k3(x.size()), k4(x.size());
  const int steps = static_cast<int>(std::lround(duration_s / step_s));
  for (int i = 0; i < steps; ++i) {
    const double t = i * step_s;
    model.derivatives(t, x, command, k1);
    model.derivatives(t + step_s / 2, x + step_s / 2 * k1, command, k2);
    model.derivatives(t + step_s / 2, x + step_s / 2 * k2, command, k3);
    model.derivatives(t + step_s, x + step_s * k3, command, k4);
    x += step_s / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

std::size_t truth_index(const CitationModel& model, const char* name) {
  return model.truth_signals().index(name);
}

CitationParams params_of_set(const std::string& aero_set) {
  return aero_set == "citation_phlab" ? citation_phlab_defaults() : CitationParams{};
}

class CitationSets : public ::testing::TestWithParam<std::string> {};
INSTANTIATE_TEST_SUITE_P(AeroSets, CitationSets,
                         ::testing::Values("citation500", "citation_phlab"));

// The trim at 100 m/s and 6000 m is an equilibrium: residual accelerations below 1e-6 (m/s^2,
// rad/s^2).
TEST_P(CitationSets, LevelFlightTrimResidualsBelowOneMillionth) {
  const CitationModel model(params_of_set(GetParam()), nullptr);
  const TrimResult& trim = model.trim();
  EXPECT_TRUE(trim.converged);
  EXPECT_LT(trim.residual_accelerations.lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_EQ(trim.state[kThrust], trim.thrust);
}

// The DASMAT trim derived for the vehicle file: alpha 0.07504 rad, delta_e -0.04099 rad, thrust
// 3182 N, printed with 4 significant digits, from the same derivatives whose reference point it is.
// The tolerances are that rounding propagated: CL0 = 0.5325 +- 5e-5 moves alpha by 9e-6 rad (and
// delta_e by Cm_alpha / Cm_delta_e times that), CD0 = 0.0385 +- 5e-5 moves the thrust by 4 N.
TEST(CitationTrim, MatchesModelsDerivedTrim) {
  const CitationModel model(CitationParams{}, nullptr);
  EXPECT_NEAR(model.trim().alpha, 0.07504, 2e-5);
  EXPECT_NEAR(model.trim().delta_e, -0.04099, 2e-5);
  EXPECT_NEAR(model.trim().thrust, 3182.0, 5.0);
}

// Trimmed flight is an equilibrium: every state derivative is zero except the north position rate,
// which is the airspeed (zero wind, level flight, heading north).
TEST_P(CitationSets, StateDerivativeAtTrimIsZero) {
  const CitationModel model(params_of_set(GetParam()), nullptr);
  Eigen::VectorXd xdot(model.state_size());
  model.derivatives(0.0, model.initial_state(), model.initial_command(), xdot);
  EXPECT_NEAR(xdot[kNorth], 100.0, 1e-9);
  xdot[kNorth] = 0;
  EXPECT_LT(xdot.lpNorm<Eigen::Infinity>(), 1e-6);
}

// In unaccelerated level flight the specific force is minus gravity in body axes: Ax = g
// sin(theta), Az = -g cos(theta), Ay = 0, with theta = alpha; V and h are the trim condition.
TEST(CitationTrim, SpecificForceAtTrimBalancesGravity) {
  const CitationModel model(CitationParams{}, nullptr);
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, model.initial_state(), model.initial_command(), y);
  const double g = 9.80665;
  const double theta = y[truth_index(model, "theta")];
  EXPECT_NEAR(theta, model.trim().alpha, 1e-12);
  EXPECT_NEAR(y[truth_index(model, "alpha")], model.trim().alpha, 1e-12);
  EXPECT_NEAR(y[truth_index(model, "Ax")], g * std::sin(theta), 1e-6);
  EXPECT_NEAR(y[truth_index(model, "Ay")], 0.0, 1e-9);
  EXPECT_NEAR(y[truth_index(model, "Az")], -g * std::cos(theta), 1e-6);
  EXPECT_NEAR(y[truth_index(model, "V")], 100.0, 1e-9);
  EXPECT_NEAR(y[truth_index(model, "h")], 6000.0, 1e-9);
  EXPECT_NEAR(y[truth_index(model, "Vx")], 100.0, 1e-9);
  EXPECT_NEAR(y[truth_index(model, "delta_e")], model.trim().delta_e, 1e-12);
}

// The short period of the linearised nonlinear model (4-state longitudinal subsystem u w q theta)
// has the frequency and damping of the classical two-state approximation built from Z_alpha, Z_q,
// M_alpha, M_q and M_alpha_dot (e.g. Stevens & Lewis section 4.4), within 5 %.
TEST_P(CitationSets, ShortPeriodMatchesDerivativeApproximation) {
  const CitationParams params = params_of_set(GetParam());
  const CitationModel model(params, nullptr);
  const RigidBodyLinearisation linear = model.linearise(model.trim());
  const Mode measured = fastest_oscillatory_mode(subsystem(linear.A, {0, 2, 4, 7}));

  const double V = 100.0;
  const double qS = 0.5 * isa_density(6000.0) * V * V * params.geometry.wing_area;
  const double c = params.geometry.chord;
  const double m = params.mass.mass;
  const double Iyy = params.mass.Iyy;
  const CitationAeroDerivatives& a = params.aero;
  const double Z_alpha = -qS * (a.CL_alpha + a.CD0) / (m * V);         // 1/s
  const double Z_q = -qS * a.CL_q * c / (m * V * V);                   // dimensionless
  const double M_alpha = qS * c * a.Cm_alpha / Iyy;                    // 1/s^2
  const double M_q = qS * c * a.Cm_q * (c / V) / Iyy;                  // 1/s
  const double M_alpha_dot = qS * c * a.Cm_alpha_dot * (c / V) / Iyy;  // 1/s
  Eigen::Matrix2d short_period;
  short_period << Z_alpha, 1.0 + Z_q, M_alpha + M_alpha_dot * Z_alpha,
      M_q + M_alpha_dot * (1.0 + Z_q);
  const Mode expected = fastest_oscillatory_mode(short_period);

  RecordProperty("short_period_omega_rad_s", std::to_string(measured.natural_frequency));
  RecordProperty("short_period_zeta", std::to_string(measured.damping_ratio));
  RecordProperty("short_period_expected_omega_rad_s", std::to_string(expected.natural_frequency));
  RecordProperty("short_period_expected_zeta", std::to_string(expected.damping_ratio));
  ASSERT_GT(expected.natural_frequency, 0.0);
  EXPECT_NEAR(measured.natural_frequency, expected.natural_frequency,
              0.05 * expected.natural_frequency);
  EXPECT_NEAR(measured.damping_ratio, expected.damping_ratio, 0.05 * expected.damping_ratio);
}

// The dutch roll of the linearised nonlinear model (lateral subsystem v p r phi) has the frequency
// and damping of the textbook small-perturbation lateral model assembled from the derivatives (body
// axes, Y_beta, Y_p, Y_r, L_*, N_* through the inertia tensor with Ixz, gravity at theta0), within
// 5 %.
TEST_P(CitationSets, DutchRollMatchesDerivativeModel) {
  const CitationParams params = params_of_set(GetParam());
  const CitationModel model(params, nullptr);
  const RigidBodyLinearisation linear = model.linearise(model.trim());
  const Mode measured = fastest_oscillatory_mode(subsystem(linear.A, {1, 3, 5, 6}));

  const double V = 100.0;
  const double g = params.atmosphere.g0;
  const double alpha0 = model.trim().alpha;  // = theta0 in level flight
  const double qS = 0.5 * isa_density(6000.0) * V * V * params.geometry.wing_area;
  const double b = params.geometry.span;
  const double m = params.mass.mass;
  const CitationAeroDerivatives& a = params.aero;
  const double half_span_over_V = b / (2.0 * V);
  Eigen::Matrix<double, 2, 3> moment_derivatives;  // rolling and yawing moment per (v, p, r)
  moment_derivatives << a.Cl_beta / V, a.Cl_p * half_span_over_V, a.Cl_r * half_span_over_V,
      a.Cn_beta / V, a.Cn_p * half_span_over_V, a.Cn_r * half_span_over_V;
  Eigen::Matrix2d roll_yaw_inertia;
  roll_yaw_inertia << params.mass.Ixx, -params.mass.Ixz, -params.mass.Ixz, params.mass.Izz;
  const Eigen::Matrix<double, 2, 3> angular =
      roll_yaw_inertia.inverse() * (qS * b * moment_derivatives);
  Eigen::Matrix4d lateral = Eigen::Matrix4d::Zero();
  lateral(0, 0) = qS * a.CY_beta / (m * V);
  lateral(0, 1) = qS * a.CY_p * half_span_over_V / m + V * std::sin(alpha0);
  lateral(0, 2) = qS * a.CY_r * half_span_over_V / m - V * std::cos(alpha0);
  lateral(0, 3) = g * std::cos(alpha0);
  lateral.block<2, 3>(1, 0) = angular;
  lateral(3, 1) = 1.0;
  lateral(3, 2) = std::tan(alpha0);
  const Mode expected = fastest_oscillatory_mode(lateral);

  RecordProperty("dutch_roll_omega_rad_s", std::to_string(measured.natural_frequency));
  RecordProperty("dutch_roll_zeta", std::to_string(measured.damping_ratio));
  RecordProperty("dutch_roll_expected_omega_rad_s", std::to_string(expected.natural_frequency));
  RecordProperty("dutch_roll_expected_zeta", std::to_string(expected.damping_ratio));
  ASSERT_GT(expected.natural_frequency, 0.0);
  EXPECT_NEAR(measured.natural_frequency, expected.natural_frequency,
              0.05 * expected.natural_frequency);
  EXPECT_NEAR(measured.damping_ratio, expected.damping_ratio, 0.05 * expected.damping_ratio);
  EXPECT_GT(measured.damping_ratio, 0.0);  // the Citation's dutch roll is stable
}

// The linearised control effectiveness of the angular accelerations is seed 000 eq. (18):
// G = I^-1 q S [b Cl_da 0 b Cl_dr; 0 c Cm_de 0; b Cn_da 0 b Cn_dr], plus, where Cm_alpha_dot is
// non-zero (PH-LAB set), the path eq. (18) neglects: the elevator's lift gives alpha_dot = -q S
// CL_de / (m V) per rad, which Cm_alpha_dot c / V turns into pitching moment. Tolerance 1e-5
// relative: central differences and the cos(alpha), CD_de terms left out of that small correction.
TEST_P(CitationSets, ControlEffectivenessIsSeed000Equation18) {
  const CitationParams params = params_of_set(GetParam());
  const CitationModel model(params, nullptr);
  const RigidBodyLinearisation linear = model.linearise(model.trim());
  const CitationAeroDerivatives& a = params.aero;
  const double b = params.geometry.span;
  const double c = params.geometry.chord;
  Eigen::Matrix3d coefficients;
  coefficients << b * a.Cl_delta_a, 0, b * a.Cl_delta_r, 0, c * a.Cm_delta_e, 0, b * a.Cn_delta_a,
      0, b * a.Cn_delta_r;
  const double V = 100.0;
  const double qS = 0.5 * isa_density(6000.0) * V * V * params.geometry.wing_area;
  const double alpha_dot_per_elevator = -qS * a.CL_delta_e / (params.mass.mass * V);
  coefficients(1, 1) += c * a.Cm_alpha_dot * (c / V) * alpha_dot_per_elevator;
  const Eigen::Matrix3d G = inertia_matrix(params.mass).inverse() * qS * coefficients;
  const Eigen::Matrix3d measured = linear.B.block<3, 3>(3, 0);
  EXPECT_LT((measured - G).lpNorm<Eigen::Infinity>(), 1e-5 * G.lpNorm<Eigen::Infinity>());
}

// A pure rolling moment (aileron with the rudder that cancels its yawing moment) gives r_dot /
// p_dot = Ixz / Izz (from inverting the tensor with -Ixz off-diagonal): positive for DASMAT's Ixz >
// 0, and the sign follows Ixz when it is flipped.
TEST(CitationCoupling, RollMomentCouplesIntoYawWithSignOfIxz) {
  for (const double sign : {1.0, -1.0}) {
    CitationParams params;
    params.mass.Ixz *= sign;
    const CitationModel model(params, nullptr);
    Eigen::VectorXd x = model.initial_state();
    const double aileron = 0.02;
    const double rudder = -params.aero.Cn_delta_a / params.aero.Cn_delta_r * aileron;
    x[kDeltaA] = aileron;
    x[kDeltaR] = rudder;
    Eigen::VectorXd command = model.initial_command();
    command[kCmdDeltaA] = aileron;
    command[kCmdDeltaR] = rudder;
    Eigen::VectorXd xdot(model.state_size());
    model.derivatives(0.0, x, command, xdot);
    EXPECT_NEAR(xdot[kR] / xdot[kP], params.mass.Ixz / params.mass.Izz, 1e-9);
    EXPECT_GT(sign * xdot[kR] * xdot[kP], 0.0);
  }
}

// The surfaces follow 1/(s/13 + 1) (seed 000 section III): a small step moves at 13 rad/s x error;
// a large one at the rate limit; a command beyond the travel drives the surface to the limit, not
// past it.
TEST(CitationActuators, FirstOrderLagWithRateAndPositionLimits) {
  const CitationParams params;
  const CitationModel model(params, nullptr);
  const Eigen::VectorXd x = model.initial_state();
  Eigen::VectorXd command = model.initial_command();
  Eigen::VectorXd xdot(model.state_size());

  command[kCmdDeltaA] = 0.01;
  model.derivatives(0.0, x, command, xdot);
  EXPECT_NEAR(xdot[kDeltaA], 13.0 * 0.01, 1e-12);

  command[kCmdDeltaA] = 0.5;
  model.derivatives(0.0, x, command, xdot);
  EXPECT_NEAR(xdot[kDeltaA], params.actuators.delta_a.rate_max, 1e-12);

  Eigen::VectorXd at_limit = x;
  at_limit[kDeltaE] = params.actuators.delta_e.max;
  command = model.initial_command();
  command[kCmdDeltaE] = 1.0;
  model.derivatives(0.0, at_limit, command, xdot);
  EXPECT_EQ(xdot[kDeltaE], 0.0);

  // After 0.077 s (one time constant) a small step reaches 1 - 1/e of its final value.
  command = model.initial_command();
  command[kCmdDeltaR] = 0.01;
  const Eigen::VectorXd later = simulate(model, x, command, 1.0 / 13.0, 1.0 / 13.0 / 200);
  EXPECT_NEAR(later[kDeltaR], 0.01 * (1.0 - std::exp(-1.0)), 1e-6);
}

// `actuators.model: ideal` (seed 003 section V's ideal actuators): the aerodynamics see the command
// itself, clipped to the travel, at once. So the ideal plant's derivatives equal those of the
// first-order plant whose surface states already sit at the clipped command, the surface states do
// not move, and the measured surface positions are the clipped command.
TEST(CitationActuators, IdealSurfacesAreTheClippedCommandWithoutLag) {
  CitationParams ideal_params;
  ideal_params.actuators.ideal = true;
  const CitationModel ideal(ideal_params, nullptr);
  const CitationModel lagged(CitationParams{}, nullptr);
  Eigen::VectorXd command = ideal.initial_command();
  command[kCmdDeltaA] += 0.02;
  command[kCmdDeltaE] = 1.0;  // beyond the travel
  command[kCmdDeltaR] -= 0.01;
  const auto& limits = ideal_params.actuators;
  const Eigen::Vector3d clipped(
      std::clamp(command[kCmdDeltaA], limits.delta_a.min, limits.delta_a.max),
      std::clamp(command[kCmdDeltaE], limits.delta_e.min, limits.delta_e.max),
      std::clamp(command[kCmdDeltaR], limits.delta_r.min, limits.delta_r.max));
  ASSERT_LT(clipped[1], command[kCmdDeltaE]);

  const Eigen::VectorXd x = ideal.initial_state();
  Eigen::VectorXd x_lagged = lagged.initial_state();
  x_lagged.segment<3>(kDeltaA) = clipped;
  Eigen::VectorXd xdot_ideal(ideal.state_size()), xdot_lagged(lagged.state_size());
  ideal.derivatives(0.0, x, command, xdot_ideal);
  lagged.derivatives(0.0, x_lagged, clipped, xdot_lagged);
  EXPECT_EQ(xdot_ideal.segment<3>(kDeltaA), Eigen::Vector3d::Zero());
  for (int i = 0; i < kStateSize; ++i) {
    if (i >= kDeltaA && i <= kDeltaR) continue;
    EXPECT_NEAR(xdot_ideal[i], xdot_lagged[i], 1e-12 * std::max(1.0, std::abs(xdot_lagged[i])))
        << "state " << i;
  }
  EXPECT_NE(xdot_ideal[kQ], 0.0);  // the elevator step acts on the pitch rate at once

  Eigen::VectorXd y(static_cast<Eigen::Index>(ideal.truth_signals().size()));
  ideal.outputs(0.0, x, command, y);
  EXPECT_EQ(y[truth_index(ideal, "delta_a")], clipped[0]);
  EXPECT_EQ(y[truth_index(ideal, "delta_e")], clipped[1]);
  EXPECT_EQ(y[truth_index(ideal, "delta_r")], clipped[2]);
}

// The airspeed-hold loop: 1 m/s below the reference the integrator grows at ki and the thrust at kp
// / tau.
TEST(CitationThrust, SpeedErrorDrivesIntegratorAndThrustLag) {
  const CitationParams params;
  const CitationModel model(params, nullptr);
  Eigen::VectorXd x = model.initial_state();
  x.segment<3>(kU) *= 99.0 / 100.0;
  Eigen::VectorXd xdot(model.state_size());
  model.derivatives(0.0, x, model.initial_command(), xdot);
  EXPECT_NEAR(xdot[kSpeedIntegrator], params.thrust.speed_ki * 1.0, 1e-9);
  EXPECT_NEAR(xdot[kThrust], params.thrust.speed_kp * 1.0 / params.thrust.time_constant, 1e-9);
}

// Back-calculation anti-windup keeps the integrator's derivative continuous across the thrust
// limit: at a demand 1 N inside and 1 N outside the idle limit (speed error held, integrator moved)
// the derivatives differ by (1 N + 1 N clipped) / tau, not by ki * error as a frozen integrator
// would make them; beyond the limit the clipped surplus bleeds the integrator at 1/tau.
TEST(CitationThrust, AntiWindupKeepsIntegratorDerivativeContinuousAtTheLimit) {
  const CitationParams params;
  const CitationModel model(params, nullptr);
  Eigen::VectorXd x = model.initial_state();
  x.segment<3>(kU) *= 101.0 / 100.0;  // 1 m/s fast: the loop asks for less thrust
  const double speed_error = -1.0;    // m/s, V_ref - V
  Eigen::VectorXd inside(model.state_size()), outside(model.state_size());
  x[kSpeedIntegrator] = params.thrust.min + 1.0 - params.thrust.speed_kp * speed_error;
  model.derivatives(0.0, x, model.initial_command(), inside);
  x[kSpeedIntegrator] = params.thrust.min - 1.0 - params.thrust.speed_kp * speed_error;
  model.derivatives(0.0, x, model.initial_command(), outside);
  EXPECT_NEAR(inside[kSpeedIntegrator], params.thrust.speed_ki * speed_error, 1e-6);
  EXPECT_NEAR(outside[kSpeedIntegrator],
              params.thrust.speed_ki * speed_error + 1.0 / params.thrust.time_constant, 1e-6);
}

// Open loop from trim with the trim command the aircraft stays in level flight (an equilibrium,
// also under integration); from 5 m/s below the trim speed, with the elevator at trim, the
// speed-hold loop brings the airspeed back to 100 m/s (the only equilibrium with that elevator is
// the trim itself).
TEST(CitationOpenLoop, StaysTrimmedAndSpeedHoldRecoversAirspeed) {
  const CitationModel model(CitationParams{}, nullptr);
  Eigen::VectorXd y(model.truth_signals().size());
  const Eigen::VectorXd held =
      simulate(model, model.initial_state(), model.initial_command(), 20.0);
  model.outputs(20.0, held, model.initial_command(), y);
  EXPECT_NEAR(y[truth_index(model, "h")], 6000.0, 1e-3);
  EXPECT_NEAR(y[truth_index(model, "V")], 100.0, 1e-6);
  EXPECT_NEAR(y[truth_index(model, "theta")], model.trim().alpha, 1e-7);
  EXPECT_NEAR(y[truth_index(model, "X")], 2000.0, 1e-3);

  Eigen::VectorXd slow = model.initial_state();
  slow.segment<3>(kU) *= 0.95;
  const Eigen::VectorXd recovered = simulate(model, slow, model.initial_command(), 60.0, 0.005);
  model.outputs(60.0, recovered, model.initial_command(), y);
  // 1 % of the initial 5 m/s error left after 60 s (the PI zero is at ki/kp = 0.2 rad/s).
  EXPECT_NEAR(y[truth_index(model, "V")], 100.0, 0.05);
}

// Under rotation the attitude stays a unit quaternion (the drift term works) and a positive roll
// rate of 0.5 rad/s from trim (then damped by Cl_p) rolls the aircraft right wing down (phi > 0).
TEST(CitationKinematics, QuaternionStaysUnitUnderRotation) {
  const CitationModel model(CitationParams{}, nullptr);
  Eigen::VectorXd x = model.initial_state();
  x[kP] = 0.5;
  const Eigen::VectorXd later = simulate(model, x, model.initial_command(), 2.0, 0.001);
  EXPECT_NEAR(later.segment<4>(kQuatW).norm(), 1.0, 1e-9);
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(2.0, later, model.initial_command(), y);
  EXPECT_GT(y[truth_index(model, "phi")], 0.05);
}

// Leaving the envelope gives a reason that names the signal.
TEST(CitationEnvelope, ViolationsNameTheSignal) {
  const CitationModel model(CitationParams{}, nullptr);
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, model.initial_state(), model.initial_command(), y);
  EXPECT_FALSE(model.envelope_violation(y).has_value());
  Eigen::VectorXd stalled = y;
  stalled[truth_index(model, "alpha")] = 0.5;
  ASSERT_TRUE(model.envelope_violation(stalled).has_value());
  EXPECT_NE(model.envelope_violation(stalled)->find("alpha"), std::string::npos);
  Eigen::VectorXd ground = y;
  ground[truth_index(model, "h")] = -1.0;
  ASSERT_TRUE(model.envelope_violation(ground).has_value());
  EXPECT_NE(model.envelope_violation(ground)->find("h = "), std::string::npos);
  Eigen::VectorXd inverted = y;
  inverted[truth_index(model, "phi")] = 2.0;
  ASSERT_TRUE(model.envelope_violation(inverted).has_value());
  EXPECT_NE(model.envelope_violation(inverted)->find("phi"), std::string::npos);
}

// The registered model reads the plant block: a different trim speed gives a different trimmed
// state, and a trim that needs more elevator than the travel allows is refused with a reason.
TEST(CitationFactory, ReadsPlantBlockAndRefusesImpossibleTrim) {
  config::LoadContext context;
  const YAML::Node root = YAML::Load("plant: {trim: {V_m_s: 150, altitude_m: 3000}}");
  const auto model =
      citation::model().build(config::ParamReader(root["plant"], "plant", context), nullptr);
  Eigen::VectorXd y(model->truth_signals().size());
  model->outputs(0.0, model->initial_state(), model->initial_command(), y);
  EXPECT_NEAR(y[model->truth_signals().index("V")], 150.0, 1e-9);
  EXPECT_NEAR(y[model->truth_signals().index("h")], 3000.0, 1e-9);
  EXPECT_EQ(model->actuators().size(), 3u);
  EXPECT_EQ(model->actuators()[1].name, "delta_e");

  const YAML::Node slow =
      YAML::Load("plant: {trim: {V_m_s: 40}, actuators: {delta_e: {max_deg: 1, min_deg: -1}}}");
  EXPECT_THROW(
      citation::model().build(config::ParamReader(slow["plant"], "plant", context), nullptr),
      std::runtime_error);
}

// A constant wind (earth frame) moves the ground velocity but not the air-relative trim: V, alpha
// and beta stay at the trim values, the ground speed is the vector sum, and the trim is still an
// equilibrium.
TEST(CitationDisturbances, ConstantWindLeavesAirRelativeTrimUnchanged) {
  DisturbanceParams wind;
  wind.wind_earth = Eigen::Vector3d(10.0, 5.0, 0.0);
  const Disturbances disturbances(wind, 1);
  const CitationModel model(CitationParams{}, &disturbances);
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, model.initial_state(), model.initial_command(), y);
  EXPECT_NEAR(y[truth_index(model, "V")], 100.0, 1e-9);
  EXPECT_NEAR(y[truth_index(model, "alpha")], model.trim().alpha, 1e-12);
  EXPECT_NEAR(y[truth_index(model, "beta")], 0.0, 1e-12);
  EXPECT_NEAR(y[truth_index(model, "Vx")], 110.0, 1e-9);
  EXPECT_NEAR(y[truth_index(model, "Vy")], 5.0, 1e-9);
  Eigen::VectorXd xdot(model.state_size());
  model.derivatives(0.0, model.initial_state(), model.initial_command(), xdot);
  EXPECT_LT(xdot.segment<kStateSize - kU>(kU).lpNorm<Eigen::Infinity>(), 1e-6);
}

// Trimmed in still air (trim.in_wind false), the aircraft meets the wind at t = 0 as a step: the
// ground velocity is the still-air trim's, so the air-relative velocity is that minus the wind (a
// 10 m/s tailwind and 5 m/s from the left: V = |(100 cos a - 10, -5, 100 sin a)|, beta < 0).
TEST(CitationDisturbances, StillAirTrimMeetsTheWindAsAStep) {
  DisturbanceParams wind;
  wind.wind_earth = Eigen::Vector3d(10.0, 5.0, 0.0);
  const Disturbances disturbances(wind, 1);
  CitationParams params;
  params.trim.in_wind = false;
  const CitationModel model(params, &disturbances);
  const Eigen::VectorXd x = model.initial_state();
  const CitationModel still_air(params, nullptr);
  EXPECT_EQ(x, still_air.initial_state());
  const double alpha = model.trim().alpha;
  const Eigen::Vector3d ground(100 * std::cos(alpha), 0, 100 * std::sin(alpha));
  // The body x axis is pitched by theta = alpha: the earth wind in body axes.
  const Eigen::Vector3d wind_body(10 * std::cos(alpha), 5, 10 * std::sin(alpha));
  const Eigen::Vector3d air = ground - wind_body;
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, x, model.initial_command(), y);
  EXPECT_NEAR(y[truth_index(model, "V")], air.norm(), 1e-9);
  EXPECT_NEAR(y[truth_index(model, "beta")], std::asin(air.y() / air.norm()), 1e-12);
  EXPECT_LT(y[truth_index(model, "beta")], 0.0);
}

// Turbulence is the motion of the air (disturbances.hpp): V, alpha and beta are those of the body
// velocity minus the gust velocity.
TEST(CitationDisturbances, TurbulenceEntersAsAirRelativeMotion) {
  DisturbanceParams turbulent;
  turbulent.turbulence.enabled = true;
  turbulent.turbulence.sigma_u = turbulent.turbulence.sigma_v = turbulent.turbulence.sigma_w = 3.0;
  Disturbances disturbances(turbulent, 7);
  disturbances.prepare_until(1'000'000'000);
  const CitationModel model(CitationParams{}, &disturbances);
  const Eigen::VectorXd x = model.initial_state();
  const double t = 0.5;
  const Disturbances::Gust gust = disturbances.gust_body(t);
  ASSERT_GT(gust.head<3>().norm(), 0.0);
  const Eigen::Vector3d air = x.segment<3>(kU) - gust.head<3>();
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(t, x, model.initial_command(), y);
  EXPECT_NEAR(y[truth_index(model, "V")], air.norm(), 1e-9);
  EXPECT_NEAR(y[truth_index(model, "alpha")], std::atan2(air.z(), air.x()), 1e-12);
  EXPECT_NEAR(y[truth_index(model, "beta")], std::asin(air.y() / air.norm()), 1e-12);
}

// Injected loads enter Newton's and Euler's equations directly: a 1000 N m rolling moment adds
// I^-1 [1000 0 0] to the angular acceleration (so r_dot / p_dot = Ixz / Izz) and -1000 N along z
// adds -1000 / m to w_dot.
TEST(CitationDisturbances, InjectedLoadsAddTheirAccelerations) {
  DisturbanceParams loads;
  loads.moment_body[0].pieces.push_back({TimeProfile::Shape::step, 0.0, 0.0, 1000.0});
  loads.force_body[2].pieces.push_back({TimeProfile::Shape::step, 0.0, 0.0, -1000.0});
  const Disturbances disturbances(loads, 1);
  const CitationParams params;
  const CitationModel model(params, &disturbances);
  Eigen::VectorXd xdot(model.state_size());
  model.derivatives(0.5, model.initial_state(), model.initial_command(), xdot);
  const Eigen::Vector3d expected =
      inertia_matrix(params.mass).inverse() * Eigen::Vector3d(1000.0, 0, 0);
  EXPECT_NEAR(xdot[kP], expected.x(), 1e-9);
  EXPECT_NEAR(xdot[kQ], 0.0, 1e-9);
  EXPECT_NEAR(xdot[kR], expected.z(), 1e-9);
  EXPECT_NEAR(xdot[kR] / xdot[kP], params.mass.Ixz / params.mass.Izz, 1e-9);
  EXPECT_NEAR(xdot[kW], -1000.0 / params.mass.mass, 1e-9);
}

// plant_model.hpp: derivatives and outputs run in the integrator's inner loop and must
// not allocate.
TEST(CitationModel, DerivativesAndOutputsDoNotAllocate) {
  DisturbanceParams loads;
  loads.wind_earth = Eigen::Vector3d(3.0, -2.0, 0.5);
  loads.moment_body[1].pieces.push_back({TimeProfile::Shape::pulse, 0.0, 1.0, 50.0});
  const Disturbances disturbances(loads, 1);
  const CitationModel model(CitationParams{}, &disturbances);
  const Eigen::VectorXd x = model.initial_state();
  const Eigen::VectorXd command = model.initial_command();
  Eigen::VectorXd xdot(model.state_size());
  Eigen::VectorXd y(model.truth_signals().size());
  g_allocations = 0;
  g_count_allocations = true;
  model.derivatives(0.0, x, command, xdot);
  model.outputs(0.0, x, command, y);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(xdot.allFinite());
}

}  // namespace
}  // namespace indisim::plant::citation
