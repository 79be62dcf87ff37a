// Tests of the seed 002 longitudinal missile model (plant/missile/missile_model.hpp).
#include "plant/missile/missile_model.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <string>

#include "vehicles/vehicle_catalogue.hpp"

namespace indisim::plant::missile {
namespace {

using vehicles::missile::aerodynamic_coefficients;
using vehicles::missile::AerodynamicCoefficients;

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::VectorXd truth(const MissileModel& model, const Eigen::VectorXd& x, double command) {
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, x, Eigen::VectorXd::Constant(1, command), y);
  return y;
}

Eigen::VectorXd derivative(const MissileModel& model, const Eigen::VectorXd& x, double command) {
  Eigen::VectorXd xdot(model.state_size());
  model.derivatives(0.0, x, Eigen::VectorXd::Constant(1, command), xdot);
  return xdot;
}

// At α = 0 the missile is at rest in pitch: zero state, zero command and all derivatives zero.
TEST(MissileModel, EquilibriumAtZeroAlphaIsAtRest) {
  const MissileModel model(MissileParams{}, nullptr);
  const Eigen::VectorXd x0 = model.initial_state();
  EXPECT_EQ(x0, Eigen::VectorXd::Zero(kMissileStateSize));
  EXPECT_EQ(model.initial_command()(0), 0.0);
  const Eigen::VectorXd xdot = derivative(model, x0, model.initial_command()(0));
  EXPECT_LT(xdot.lpNorm<Eigen::Infinity>(), 1e-15);
}

// A trimmed start at α = 5 deg is a steady pull-up: α' = q' = δ' = 0 (residuals below 1e-12), with
// a positive pitch rate (lift along −z turns the velocity upwards) and θ' = q.
TEST(MissileModel, PullUpEquilibriumAtFiveDegreesHasZeroResiduals) {
  MissileParams params;
  params.initial_alpha_rad = 5.0 * kDeg;
  const MissileModel model(params, nullptr);
  const Eigen::VectorXd x0 = model.initial_state();
  const Eigen::VectorXd xdot = derivative(model, x0, model.initial_command()(0));
  EXPECT_LT(std::fabs(xdot(kAlpha)), 1e-12);
  EXPECT_LT(std::fabs(xdot(kPitchRate)), 1e-12);
  EXPECT_LT(std::fabs(xdot(kFinDeflection)), 1e-12);
  EXPECT_GT(x0(kPitchRate), 0.0);
  EXPECT_EQ(xdot(kPitchAttitude), x0(kPitchRate));
}

// Az is the normal specific force of eq. (31a): α' − q = Az/V_T at any state (to 1e-12 relative).
TEST(MissileModel, SpecificForceIsConsistentWithAlphaRate) {
  const MissileModel model(MissileParams{}, nullptr);
  Eigen::VectorXd x(kMissileStateSize);
  x << 0.07, -0.3, 0.1, 0.02;
  const Eigen::VectorXd xdot = derivative(model, x, 0.01);
  const Eigen::VectorXd y = truth(model, x, 0.01);
  const double Az = y(model.truth_signals().index("Az"));
  EXPECT_NEAR((xdot(kAlpha) - x(kPitchRate)) * model.condition().airspeed_m_s / Az, 1.0, 1e-12);
  // Positive α gives lift, i.e. specific force towards −z (up).
  EXPECT_LT(Az, 0.0);
}

// The fin follows the first-order actuator of eq. (5): δ' = (K_a·u_c − δ)/τ_a with τ_a = 0.01 s.
TEST(MissileModel, FinActuatorIsFirstOrderLag) {
  const MissileModel model(MissileParams{}, nullptr);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kMissileStateSize);
  x(kFinDeflection) = 0.01;
  const Eigen::VectorXd xdot = derivative(model, x, 0.05);
  EXPECT_NEAR(xdot(kFinDeflection), (0.05 - 0.01) / 0.01, 1e-12);
}

// ∂q'/∂δ is g2 = C2·b_m of eq. (32b), which the controllers use as ĝ2 (central difference, exact
// for a linear term up to round-off: 1e-7 relative).
TEST(MissileModel, PitchAccelerationPerFinIsG2) {
  const MissileModel model(MissileParams{}, nullptr);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kMissileStateSize);
  x(kAlpha) = 0.05;
  const double h = 1e-4;
  x(kFinDeflection) = h;
  const double up = derivative(model, x, 0.0)(kPitchRate);
  x(kFinDeflection) = -h;
  const double down = derivative(model, x, 0.0)(kPitchRate);
  const double g2 = model.condition().pitch_effectiveness();
  EXPECT_NEAR((up - down) / (2 * h) / g2, 1.0, 1e-7);
  EXPECT_LT(g2, 0.0);  // b_m < 0 at M = 2: a positive fin deflection pitches nose down
}

// The truth layout uses the shared signal vocabulary and the outputs carry the state and the
// condition.
TEST(MissileModel, TruthSignalsCarryStateAndFlightCondition) {
  const MissileModel model(MissileParams{}, nullptr);
  const SignalLayout& layout = model.truth_signals();
  for (const auto& signal : layout)
    EXPECT_TRUE(vehicles::is_vocabulary_signal(signal.name)) << signal.name;
  EXPECT_EQ(model.actuators().size(), 1u);
  EXPECT_EQ(model.actuators()[0].name, "delta_e");
  Eigen::VectorXd x(kMissileStateSize);
  x << 0.03, 0.2, 0.4, -0.01;
  const Eigen::VectorXd y = truth(model, x, 0.0);
  EXPECT_EQ(y(layout.index("alpha")), 0.03);
  EXPECT_EQ(y(layout.index("q")), 0.2);
  EXPECT_EQ(y(layout.index("theta")), 0.4);
  EXPECT_EQ(y(layout.index("delta_e")), -0.01);
  EXPECT_EQ(y(layout.index("Mach")), 2.0);
  EXPECT_EQ(y(layout.index("V")), model.condition().airspeed_m_s);
  EXPECT_EQ(column_name(layout[layout.index("q")]), "q_rad_s");
}

// Injected loads enter eq. (31) as forces and moments do: a body pitch moment M adds M/I_yy to q',
// a body z force Z adds Z/(m·V_T) to α' and Z/m to Az (to 1e-12).
TEST(MissileModel, InjectedLoadsAddToEq31) {
  DisturbanceParams loads;
  loads.moment_body[1].pieces.push_back({TimeProfile::Shape::step, 0.0, 0.0, 100.0});
  loads.force_body[2].pieces.push_back({TimeProfile::Shape::step, 0.0, 0.0, -500.0});
  const Disturbances disturbances(loads, 1);
  const MissileModel disturbed(MissileParams{}, &disturbances);
  const MissileModel calm(MissileParams{}, nullptr);
  Eigen::VectorXd x(kMissileStateSize);
  x << 0.02, 0.1, 0.0, -0.01;
  const Eigen::VectorXd difference = derivative(disturbed, x, 0.0) - derivative(calm, x, 0.0);
  EXPECT_NEAR(difference(kPitchRate), 100.0 / 247.44, 1e-12);
  EXPECT_NEAR(difference(kAlpha), -500.0 / (204.02 * calm.condition().airspeed_m_s), 1e-12);
  const std::size_t az = calm.truth_signals().index("Az");
  EXPECT_NEAR(truth(disturbed, x, 0.0)(az) - truth(calm, x, 0.0)(az), -500.0 / 204.02, 1e-12);
}

// A vertical gust w_g changes the aerodynamic angle of attack to α − atan(w_g/V_T): the truth alpha
// is relative to the air and the coefficients of eq. (31) are evaluated there.
TEST(MissileModel, VerticalGustShiftsAerodynamicAlpha) {
  DisturbanceParams turbulent;
  turbulent.turbulence.enabled = true;
  turbulent.turbulence.sigma_w = 5.0;
  Disturbances disturbances(turbulent, 3);
  disturbances.prepare_until(seconds_to_ns(1.0));
  const MissileModel model(MissileParams{}, &disturbances);
  const double t = 0.5;
  const double gust_w = disturbances.gust_body(t)(2);
  ASSERT_GT(std::fabs(gust_w), 1e-3);
  Eigen::VectorXd x(kMissileStateSize);
  x << 0.02, 0.1, 0.0, -0.01;
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(t, x, Eigen::VectorXd::Zero(1), y);
  const double alpha_air = 0.02 - std::atan2(gust_w, model.condition().airspeed_m_s);
  EXPECT_NEAR(y(model.truth_signals().index("alpha")), alpha_air, 1e-15);
  Eigen::VectorXd xdot(kMissileStateSize);
  model.derivatives(t, x, Eigen::VectorXd::Zero(1), xdot);
  const AerodynamicCoefficients c = aerodynamic_coefficients(alpha_air, 2.0);
  EXPECT_NEAR(xdot(kPitchRate), model.condition().C2 * (c.C_m + model.condition().b_m * -0.01),
              1e-12);
}

// |α| beyond the 10 deg validity of eq. (31) is an envelope violation; inside it is not.
TEST(MissileModel, EnvelopeViolatedBeyondTenDegrees) {
  const MissileModel model(MissileParams{}, nullptr);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kMissileStateSize);
  x(kAlpha) = 9.9 * kDeg;
  EXPECT_FALSE(model.envelope_violation(truth(model, x, 0.0)).has_value());
  x(kAlpha) = -10.1 * kDeg;
  EXPECT_TRUE(model.envelope_violation(truth(model, x, 0.0)).has_value());
}

}  // namespace
}  // namespace indisim::plant::missile
