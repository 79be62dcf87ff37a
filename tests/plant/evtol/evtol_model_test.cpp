// The seed 004 eVTOL plant (plant/evtol/): hover trim, the section force and moment equations on
// hand-worked inputs, the aerodynamic models and their blend, the actuator dynamics with position
// and rate limits, the saturation count, the envelope and the no-allocation contract (the loader's
// own tests are in tests/vehicles/evtol/).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "plant/evtol/evtol_model.hpp"
#include "plant/integrator.hpp"
#include "plant/plant_runner.hpp"
#include "tests/allocation_counter.hpp"

namespace indisim::plant::evtol {
namespace {

using vehicles::evtol::kDegree;
constexpr double kG = 9.80665;  // m/s^2

// Truth indices used below (order of EvtolModel::truth_signals()).
std::size_t truth_index(const EvtolModel& model, const char* name) {
  return model.truth_signals().index(name);
}

Eigen::VectorXd derivatives(const EvtolModel& model, const Eigen::VectorXd& x,
                            const Eigen::VectorXd& command) {
  Eigen::VectorXd xdot(kStateSize);
  model.derivatives(0.0, x, command, xdot);
  return xdot;
}

// Hover trim (seed 004 section 2.4: the EDF distribution balances pitch at hover): every tilt at
// 90 deg, total thrust = m g = 4903.3 N, front and wing totals in the ratio of the lever arms
// 0.85 : 2.1, left = right, and every state derivative zero (1e-9 m/s^2, rad/s^2).
TEST(EvtolModel, HoverTrimHoldsAllThrustVerticalAtWeight) {
  const EvtolModel model(EvtolParams{}, nullptr);
  const Eigen::VectorXd x = model.initial_state();
  const Eigen::VectorXd u = model.initial_command();
  double total = 0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(x[kTilt + i], 90 * kDegree);
    EXPECT_DOUBLE_EQ(u[kCmdThrust + i], x[kThrust + i]);
    total += x[kThrust + i];
  }
  EXPECT_NEAR(total, 500 * kG, 1e-9 * 500 * kG);
  const double front = x[kThrust + 0] + x[kThrust + 1];
  const double wing = x[kThrust + 2] + x[kThrust + 3];
  EXPECT_NEAR(front / wing, 0.85 / 2.1, 1e-12);
  EXPECT_NEAR(x[kThrust + 0], x[kThrust + 1], 1e-9);
  EXPECT_NEAR(x[kThrust + 2], x[kThrust + 3], 1e-9);
  EXPECT_LT(derivatives(model, x, u).cwiseAbs().maxCoeff(), 1e-9);
}

// Eqs. (7)-(8) on hand-worked inputs. Front left (r = [2.1, -0.8, 0] m, td = +1) at T = 1000 N,
// d = 30 deg: F = 1000 [cos 30, 0, -sin 30] = [866.025, 0, -500] N; r x F = [(-0.8)(-500),
// -(2.1)(-500), (2.1)(0) - (-0.8)(866.025)] = [400, 1050, 692.820]; EDF torque C_Q T td [cos 30, 0,
// -sin 30] = [34.641, 0, -20]; M = [434.641, 1050, 672.820] N m. Wing right (r = [-0.85, 2.05, 0],
// td = +1) at T = 500 N, d = 0: F = [500, 0, 0], r x F = [0, 0, -1025], torque [20, 0, 0].
// Tolerance 1e-9 N (N m): the products are exact to rounding.
TEST(EvtolModel, SectionLoadsMatchHandWorkedValues) {
  const EvtolModel model(EvtolParams{}, nullptr);
  Eigen::Vector3d force, moment;
  model.section_loads(vehicles::evtol::kFrontLeft, 1000, 30 * kDegree, force, moment);
  EXPECT_LT((force - Eigen::Vector3d(1000 * std::cos(30 * kDegree), 0, -500)).norm(), 1e-9);
  EXPECT_LT((moment - Eigen::Vector3d(400 + 40 * std::cos(30 * kDegree), 1050,
                                      800 * std::cos(30 * kDegree) - 20))
                .norm(),
            1e-9);
  model.section_loads(vehicles::evtol::kWingRight, 500, 0.0, force, moment);
  EXPECT_LT((force - Eigen::Vector3d(500, 0, 0)).norm(), 1e-9);
  EXPECT_LT((moment - Eigen::Vector3d(20, 0, -1025)).norm(), 1e-9);
}

// Eq. (9) in the state equations: with the sections of the test above as the state (the others
// at zero thrust), the body accelerations are the summed loads over mass and inertia plus gravity
// (level attitude, at rest, so no aerodynamics): u_dot = 866.025/500, w_dot = -500/500 + g,
// p_dot = 434.641/353, q_dot = 1050/732, r_dot = 672.820/1017 (1e-9).
TEST(EvtolModel, SummedSectionLoadsDriveTheRigidBody) {
  const EvtolModel model(EvtolParams{}, nullptr);
  Eigen::VectorXd x = model.initial_state();
  x.segment<4>(kThrust) << 1000, 0, 0, 0;
  x.segment<4>(kTilt) << 30 * kDegree, 90 * kDegree, 90 * kDegree, 90 * kDegree;
  const Eigen::VectorXd xdot = derivatives(model, x, model.initial_command());
  const double c30 = std::cos(30 * kDegree);
  EXPECT_NEAR(xdot[kU], 1000 * c30 / 500, 1e-9);
  EXPECT_NEAR(xdot[kW], -500.0 / 500 + kG, 1e-9);
  EXPECT_NEAR(xdot[kP], (400 + 40 * c30) / 353, 1e-9);
  EXPECT_NEAR(xdot[kQ], 1050.0 / 732, 1e-9);
  EXPECT_NEAR(xdot[kR], (800 * c30 - 20) / 1017, 1e-9);
}

/// A level state moving with body velocity (u, v, w) at sea level, actuators at hover trim.
Eigen::VectorXd moving_state(const EvtolModel& model, double u, double v, double w) {
  Eigen::VectorXd x = model.initial_state();
  x[kU] = u;
  x[kV] = v;
  x[kW] = w;
  return x;
}

// Eqs. (3)-(4) below u = 10 m/s (k_aero = 1): F = -sign(u) rho u^2 S C_d / 2 with S_x = pi h^2/4 =
// pi m^2, C_d,x = 0.74; S_z = l h + S = 10.7 m^2, C_d,z = 1.2; rho = 1.225 kg/m^3 (ISA sea level).
// At u = 5, w = -3 m/s: F_x = -0.6125 25 pi 0.74 = -35.60 N, F_z = +0.6125 9 10.7 1.2 = 70.78 N;
// no aerodynamic moment. Tolerance 1e-9 N.
TEST(EvtolModel, HoverDragOpposesTheMotion) {
  const EvtolModel model(EvtolParams{}, nullptr);
  const EvtolLoads loads = model.loads(moving_state(model, 5, 0, -3));
  EXPECT_EQ(loads.blend, 1.0);
  EXPECT_NEAR(loads.aero_force.x(), -0.6125 * 25 * M_PI * 0.74, 1e-9);
  EXPECT_NEAR(loads.aero_force.y(), 0.0, 1e-12);
  EXPECT_NEAR(loads.aero_force.z(), 0.6125 * 9 * 10.7 * 1.2, 1e-9);
  EXPECT_EQ(loads.aero_moment.norm(), 0.0);
}

// Eqs. (1)-(2) above u = 20 m/s (k_aero = 0), at u = 30 m/s, alpha = beta = 0, no rates, sea level:
// M = 30 / 340.294 (ISA a0 = sqrt(1.4 287.05 288.15)), C_D = 0.1425 - 0.3395 M + 0.5479 M^2,
// q_bar S = 0.6125 900 2.7 = 1488.375 N: F_x = -q_bar S C_D = -173.884 N, no lift, side force or
// moment. Tolerance 1e-9 N.
TEST(EvtolModel, ForwardFlightDragFollowsFigure3) {
  const EvtolModel model(EvtolParams{}, nullptr);
  const EvtolLoads loads = model.loads(moving_state(model, 30, 0, 0));
  const double mach = 30 / std::sqrt(1.4 * 287.05 * 288.15);
  const double CD = 0.1425 - 0.3395 * mach + 0.5479 * mach * mach;
  EXPECT_EQ(loads.blend, 0.0);
  EXPECT_NEAR(loads.aero_force.x(), -1488.375 * CD, 1e-9);
  EXPECT_NEAR(loads.aero_force.z(), 0.0, 1e-9);
  EXPECT_NEAR(loads.aero_moment.norm(), 0.0, 1e-9);
}

// The same at alpha = 4 deg (w = u tan 4 deg, u = 78 m/s, the paper's cruise): C_L = 0.1128 4 =
// 0.4512, C_m = -0.0425 4 = -0.17, with q_bar S from V = 78 / cos 4 deg: lift -q_bar S C_L along -z
// and M = q_bar S c C_m (1e-9 relative).
TEST(EvtolModel, ForwardFlightLiftAndPitchMomentFollowFigure3) {
  const EvtolModel model(EvtolParams{}, nullptr);
  const double u = 78, w = 78 * std::tan(4 * kDegree);
  const EvtolLoads loads = model.loads(moving_state(model, u, 0, w));
  const double V = std::hypot(u, w);
  const double pressure_area = 0.5 * 1.225 * V * V * 2.7;
  EXPECT_NEAR(loads.aero_force.z(), -pressure_area * 0.1128 * 4, 1e-9 * pressure_area);
  EXPECT_NEAR(loads.aero_moment.y(), pressure_area * 0.45 * (-0.0425 * 4), 1e-9 * pressure_area);
}

// Eq. (5): k_aero is 1, 0.5 and 0 at u = 9, 15 and 21 m/s, and the aerodynamic force is continuous
// where the blend ends (20 m/s) and starts (10 m/s): over +-1e-6 m/s it changes by at most
// 1e-3 N (the force's slope there is of order 10 N per m/s, the blend's kink adds about 150 N per
// m/s at 20 m/s).
TEST(EvtolModel, AerodynamicBlendIsContinuousAt20And10MetresPerSecond) {
  const EvtolModel model(EvtolParams{}, nullptr);
  EXPECT_EQ(model.loads(moving_state(model, 9, 0, 0)).blend, 1.0);
  EXPECT_DOUBLE_EQ(model.loads(moving_state(model, 15, 0, 0)).blend, 0.5);
  EXPECT_EQ(model.loads(moving_state(model, 21, 0, 0)).blend, 0.0);
  for (const double edge : {20.0, 10.0}) {
    for (const double w : {0.0, 1.5}) {
      const EvtolLoads below = model.loads(moving_state(model, edge - 1e-6, 0.4, w));
      const EvtolLoads above = model.loads(moving_state(model, edge + 1e-6, 0.4, w));
      EXPECT_LT((above.aero_force - below.aero_force).norm(), 1e-3) << "u = " << edge;
      EXPECT_LT((above.aero_moment - below.aero_moment).norm(), 1e-3) << "u = " << edge;
    }
  }
}

// Section 2.5: the thrust actuator is w^2/(s^2 + 2 zeta w s + w^2), w = 25 rad/s: from rest, a 100
// N command step gives T'' = 625 100 N/s^2; a command above T_max = 1200 N pulls towards 1200 N
// only; a thrust state past the limit (a critically damped actuator started with a rate towards it
// can pass it by a little) delivers T_max to the loads and the outputs.
TEST(EvtolModel, ThrustActuatorIsSecondOrderWithinItsRange) {
  const EvtolModel model(EvtolParams{}, nullptr);
  Eigen::VectorXd x = model.initial_state();
  Eigen::VectorXd command = model.initial_command();
  const double trim = x[kThrust + 0];
  command[kCmdThrust + 0] = trim + 100;
  EXPECT_NEAR(derivatives(model, x, command)[kThrustRate + 0], 625 * 100, 1e-9);
  command[kCmdThrust + 0] = 5000;
  EXPECT_NEAR(derivatives(model, x, command)[kThrustRate + 0], 625 * (1200 - trim), 1e-9);
  x[kThrust + 0] = 1210;
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, x, command, y);
  EXPECT_EQ(y[truth_index(model, "T_fl")], 1200.0);
  Eigen::Vector3d force, moment;
  model.section_loads(vehicles::evtol::kFrontLeft, 1200, 90 * kDegree, force, moment);
  EXPECT_NEAR(model.loads(x).propulsion_force.z(),
              force.z() - (x[kThrust + 1] + x[kThrust + 2] + x[kThrust + 3]), 1e-9);
}

// Section 2.5 and Table 4 through the plant runner: a tilt command step from 90 to 0 deg moves the
// wing tilt at the 90 deg/s rate limit (an unlimited 10 rad/s critically damped response would
// peak at 330 deg/s): no 10 ms period moves it more than 0.9 deg, and after 0.5 s it has moved 45
// deg less the ramp-up (within 1 deg). A command of -40 deg (below the 0 deg limit) is reported
// saturated at every step and brings the wing tilt to its 0 deg limit (1e-6 rad).
TEST(EvtolModel, TiltActuatorRespectsRateAndPositionLimits) {
  auto model = std::make_unique<EvtolModel>(EvtolParams{}, nullptr);
  PlantRunner runner(nullptr, std::move(model),
                     IntegratorParams{IntegrationMethod::dormand_prince, 1e-8, 1e-10, 0, 100000},
                     std::vector<command_path::CommandChannelParams>(kCommandSize), 10'000'000,
                     1'000'000);
  const std::size_t tilt = runner.model().truth_signals().index("tilt_wl");
  Eigen::VectorXd command = runner.model().initial_command();
  TruthSegment segment;
  runner.initial_segment(segment);
  double position = segment.values[tilt];
  double largest_step = 0;
  const std::size_t signals = runner.model().truth_signals().size();
  command[kCmdTilt + 2] = 0.0;
  for (int k = 0; k < 50; ++k) {
    ASSERT_FALSE(runner.step(k, std::span<const double>(command.data(), command.size()), segment));
    const double next = segment.values[segment.values.size() - signals + tilt];
    largest_step = std::max(largest_step, std::abs(next - position));
    position = next;
  }
  EXPECT_LE(largest_step, 0.9 * kDegree * (1 + 1e-9));
  EXPECT_NEAR(position, 45 * kDegree, 1 * kDegree);
  command[kCmdTilt + 2] = -40 * kDegree;
  const std::size_t saturated = runner.model().truth_signals().index("n_saturated");
  for (int k = 50; k < 300; ++k) {
    ASSERT_FALSE(runner.step(k, std::span<const double>(command.data(), command.size()), segment));
    EXPECT_GE(segment.values[segment.values.size() - signals + saturated], 1.0);
  }
  EXPECT_NEAR(segment.values[segment.values.size() - signals + tilt], 0.0, 1e-6);
}

// Saturation is reported per step: n_saturated counts the actuators whose command is outside its
// range, whose rate demand exceeds the rate limit or whose position is clipped: none at hover trim,
// two with T_fl over 1200 N and tilt_wl below 0 deg commanded.
TEST(EvtolModel, SaturatedActuatorsAreCounted) {
  const EvtolModel model(EvtolParams{}, nullptr);
  const std::size_t saturated = truth_index(model, "n_saturated");
  Eigen::VectorXd y(model.truth_signals().size());
  Eigen::VectorXd command = model.initial_command();
  model.outputs(0.0, model.initial_state(), command, y);
  EXPECT_EQ(y[saturated], 0.0);
  command[kCmdThrust + 0] = 1300;
  command[kCmdTilt + 2] = -10 * kDegree;
  model.outputs(0.0, model.initial_state(), command, y);
  EXPECT_EQ(y[saturated], 2.0);
}

// The outputs are the ones the controller and the sensors read: at a state with u = 30, w = 2 m/s,
// theta = 0.1 rad, the body velocities pass through, h = -Z, alpha = atan(2/30), and the
// flight-path angle is atan2(-Vz, ground speed) of the NED velocity (1e-12).
TEST(EvtolModel, OutputsCarryBodyVelocitiesAndFlightPathAngle) {
  const EvtolModel model(EvtolParams{}, nullptr);
  Eigen::VectorXd x = moving_state(model, 30, 0, 2);
  x[kTheta] = 0.1;
  x[kDown] = -40;
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, x, model.initial_command(), y);
  EXPECT_EQ(y[truth_index(model, "u_body")], 30.0);
  EXPECT_EQ(y[truth_index(model, "w_body")], 2.0);
  EXPECT_EQ(y[truth_index(model, "h")], 40.0);
  EXPECT_NEAR(y[truth_index(model, "alpha")], std::atan2(2.0, 30.0), 1e-12);
  // NED: Vx = 30 cos 0.1 + 2 sin 0.1, Vz = -30 sin 0.1 + 2 cos 0.1.
  const double vx = 30 * std::cos(0.1) + 2 * std::sin(0.1);
  const double vz = -30 * std::sin(0.1) + 2 * std::cos(0.1);
  EXPECT_NEAR(y[truth_index(model, "gamma")], std::atan2(-vz, vx), 1e-12);
}

// The envelope: |phi| beyond 80 deg or h below -2 m ends the run as crashed.
TEST(EvtolModel, EnvelopeViolationsAreNamed) {
  const EvtolModel model(EvtolParams{}, nullptr);
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, model.initial_state(), model.initial_command(), y);
  EXPECT_FALSE(model.envelope_violation(y));
  y[truth_index(model, "phi")] = 81 * kDegree;
  ASSERT_TRUE(model.envelope_violation(y));
  EXPECT_NE(model.envelope_violation(y)->find("phi"), std::string::npos);
  y[truth_index(model, "phi")] = 0;
  y[truth_index(model, "h")] = -3;
  EXPECT_NE(model.envelope_violation(y)->find("h"), std::string::npos);
}

// derivatives() and outputs() make no heap allocation (plant_model.hpp: called in the
// integrator's inner loop).
TEST(EvtolModel, DerivativesAndOutputsDoNotAllocate) {
  const EvtolModel model(EvtolParams{}, nullptr);
  const Eigen::VectorXd x = moving_state(model, 15, 1, 2);
  const Eigen::VectorXd command = model.initial_command();
  Eigen::VectorXd xdot(kStateSize), y(model.truth_signals().size());
  g_allocations = 0;
  g_count_allocations = true;
  model.derivatives(0.0, x, command, xdot);
  model.outputs(0.0, x, command, y);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

}  // namespace
}  // namespace indisim::plant::evtol
