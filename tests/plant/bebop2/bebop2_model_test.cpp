// Bebop 2 plant of seed 001 (Sun, Wang, Chu & de Visser): hover trims from Table I, the spinning
// equilibrium of two opposing rotors (eq. (60)), conservation of angular momentum without torques,
// the motor's lag and limits, rotor faults, the aerodynamic loads' directions and the envelope.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "plant/bebop2/bebop2_model.hpp"
#include "plant/integrator.hpp"
#include "tests/allocation_counter.hpp"

namespace indisim::plant::bebop2 {
namespace {

using vehicles::bebop2::Bebop2Params;
using vehicles::bebop2::Bebop2Vehicle;

Bebop2Params table_i(std::vector<int> lost = {}) {
  Bebop2Params p;
  p.faults.rotors_lost = std::move(lost);
  return p;
}

Eigen::VectorXd derivatives_at(const Bebop2Model& model, const Eigen::VectorXd& x, double t = 0) {
  Eigen::VectorXd xdot(kStateSize);
  model.derivatives(t, x, model.initial_command(), xdot);
  return xdot;
}

// Hover on four rotors (Table I): every rotor at sqrt(m g / (4 kappa)), no spin, and the state at
// rest (accelerations zero to round-off, 1e-12 in m/s^2 and rad/s^2).
TEST(Bebop2Model, FourRotorHoverThrustEqualsWeight) {
  const Bebop2Model model(table_i(), nullptr);
  const Bebop2Vehicle& v = model.params().vehicle;
  const double expected = std::sqrt(v.mass * v.gravity / (4 * v.thrust_coefficient));
  for (const double omega : model.initial_equilibrium().omega) {
    EXPECT_NEAR(omega, expected, 1e-9 * expected);
  }
  EXPECT_EQ(model.initial_equilibrium().yaw_rate, 0.0);
  const Eigen::VectorXd xdot = derivatives_at(model, model.initial_state());
  EXPECT_LT(xdot.segment<3>(kVx).norm(), 1e-12);
  EXPECT_LT(xdot.segment<3>(kP).norm(), 1e-12);
  EXPECT_LT(xdot.segment<4>(kOmega1).norm(), 1e-12);
}

// Two opposing rotors lost (2 and 4, s_n = -1): the relaxed hover of seed 001 section V comes out
// of the model as eq. (60), r = m g sigma / gamma and omega = sqrt(m g / (2 kappa)) to 1e-9, and
// the spinning state is at rest. Against the paper's printed r = 26.4 rad/s and omega = 1015 rad/s
// Table I gives 26.82 and 1028.9 (1.6 % and 1.4 % more; the printed pair fits m g = 3.92 N, e.g.
// 0.40 kg, not Table I's 0.41 kg): 2 % is the tolerance.
TEST(Bebop2Model, TwoOpposingRotorsLostSpinAtTheRelaxedHoverOfEq60) {
  const Bebop2Model model(table_i({1, 3}), nullptr);
  const Bebop2Vehicle& v = model.params().vehicle;
  const auto& trim = model.initial_equilibrium();
  const double r_bar = v.mass * v.gravity * v.drag_thrust_ratio / v.yaw_damping;
  const double omega_bar = std::sqrt(v.mass * v.gravity / (2 * v.thrust_coefficient));
  EXPECT_NEAR(trim.yaw_rate, r_bar, 1e-9 * r_bar);
  EXPECT_NEAR(trim.omega[0], omega_bar, 1e-9 * omega_bar);
  EXPECT_NEAR(trim.omega[2], omega_bar, 1e-9 * omega_bar);
  EXPECT_EQ(trim.omega[1], 0.0);
  EXPECT_EQ(trim.omega[3], 0.0);
  EXPECT_NEAR(trim.yaw_rate, 26.4, 0.02 * 26.4);
  EXPECT_NEAR(trim.omega[0], 1015.0, 0.02 * 1015.0);
  const Eigen::VectorXd xdot = derivatives_at(model, model.initial_state());
  EXPECT_LT(xdot.segment<3>(kVx).norm(), 1e-12);
  EXPECT_LT(xdot.segment<3>(kP).norm(), 1e-12);
}

// With rotors 1 and 3 lost the remaining rotors spin clockwise, so the vehicle spins the other way
// (r = -26.8 rad/s): the sign of eq. (60)'s -s_n.
TEST(Bebop2Model, RotorsOneAndThreeLostSpinTheOtherWay) {
  const Bebop2Model lost_13(table_i({0, 2}), nullptr);
  const Bebop2Model lost_24(table_i({1, 3}), nullptr);
  EXPECT_NEAR(lost_13.initial_equilibrium().yaw_rate, -lost_24.initial_equilibrium().yaw_rate,
              1e-12);
  EXPECT_LT(lost_13.initial_equilibrium().yaw_rate, 0.0);
}

// One rotor lost (4): holding the thrust axis vertical leaves the rotor opposite it (2) without
// thrust and the other two at the two-rotor speed (seed 001 section VII's observation).
TEST(Bebop2Model, SingleRotorLostIdlesTheOppositeRotor) {
  const Bebop2Model model(table_i({3}), nullptr);
  const Bebop2Vehicle& v = model.params().vehicle;
  const double omega_bar = std::sqrt(v.mass * v.gravity / (2 * v.thrust_coefficient));
  const auto& trim = model.initial_equilibrium();
  EXPECT_NEAR(trim.omega[0], omega_bar, 1e-9 * omega_bar);
  EXPECT_NEAR(trim.omega[2], omega_bar, 1e-9 * omega_bar);
  EXPECT_LT(trim.omega[1], 1e-6);
}

// Two adjacent rotors lost (1 and 2) cannot hold the thrust axis vertical: no equilibrium.
TEST(Bebop2Model, AdjacentRotorsLostHaveNoEquilibrium) {
  EXPECT_THROW(Bebop2Model(table_i({0, 1}), nullptr), std::invalid_argument);
}

// The identified aerodynamic model's trim (Gauss-Newton) holds the spinning vehicle at rest:
// residual accelerations below 1e-9 m/s^2 and rad/s^2 (the solver stops at 1e-11 N and N m).
TEST(Bebop2Model, IdentifiedModelEquilibriumIsAtRest) {
  Bebop2Params p = table_i({1, 3});
  p.vehicle.aero.model = vehicles::bebop2::Bebop2Aerodynamics::Model::sun_de_visser;
  const Bebop2Model model(p, nullptr);
  const Eigen::VectorXd xdot = derivatives_at(model, model.initial_state());
  EXPECT_LT(xdot.segment<3>(kVx).norm(), 1e-9);
  EXPECT_LT(xdot.segment<3>(kP).norm(), 1e-9);
  EXPECT_GT(model.initial_equilibrium().yaw_rate, 0.0);
}

// Without external torque the total angular momentum R (I Omega + I_p sum s_i omega_i e_z) is
// constant in earth axes: rotors 2 and 4 (diagonally opposite, same spin) run at one constant
// speed, so their thrusts' moments cancel (sigma = 0, no damping, no aerodynamics), while the body
// tumbles about all three axes: only the gyroscopic terms of eq. (6) act, and they must conserve
// the total. Tolerance 1e-7 relative over 2 s at rtol 1e-11.
TEST(Bebop2Model, TorqueFreeBodyConservesAngularMomentum) {
  Bebop2Params p = table_i();
  Bebop2Vehicle& v = p.vehicle;
  v.drag_thrust_ratio = 0;
  v.yaw_damping = 0;
  v.aero.enabled = false;
  const Bebop2Model model(p, nullptr);
  Eigen::VectorXd x = model.initial_state();
  x.segment<3>(kP) << 2.0, -3.0, 5.0;
  x.segment<4>(kOmega1) << 0.0, 1000.0, 0.0, 1000.0;
  const Eigen::Vector4d hold(0.0, 1000.0, 0.0, 1000.0);
  const auto momentum = [&](const Eigen::VectorXd& s) {
    const Eigen::Matrix3d R = Eigen::Quaterniond(s[kQuatW], s[kQuatX], s[kQuatY], s[kQuatZ])
                                  .normalized()
                                  .toRotationMatrix();
    double spin = 0;
    for (int i = 0; i < kRotorCount; ++i) spin += vehicles::bebop2::kSpinSign[i] * s[kOmega1 + i];
    return Eigen::Vector3d(R * (v.inertia.cwiseProduct(s.segment<3>(kP)) +
                                Eigen::Vector3d(0, 0, v.rotor_inertia * spin)));
  };
  const Eigen::Vector3d before = momentum(x);
  Integrator integrator(
      model, IntegratorParams{IntegrationMethod::dormand_prince, 1e-11, 1e-13, 0, 1000000});
  integrator.reset(0, x);
  integrator.hold_command(std::span<const double>(hold.data(), 4));
  Eigen::VectorXd after(kStateSize);
  ASSERT_FALSE(integrator.advance(2'000'000'000, 2'000'000'000, after));
  EXPECT_LT((momentum(after) - before).norm(), 1e-7 * before.norm());
  // It did tumble: the body rates changed by far more than the tolerance.
  EXPECT_GT((after.segment<3>(kP) - x.segment<3>(kP)).norm(), 0.1);
}

// The motor is a first-order lag (tau = 1/30 s): a command step from the hover speed to 1100 rad/s
// gives omega(t) = 1100 + (omega_0 - 1100) exp(-t/tau) (1e-6 relative at rtol 1e-11); commands
// beyond the speed limits are clipped to 0..1200 rad/s, and the acceleration limit of 5e4 rad/s^2
// bounds omega' (it binds only with a faster motor: 1200/tau = 36000 < 5e4).
TEST(Bebop2Model, MotorFollowsItsLagWithinItsLimits) {
  const Bebop2Model model(table_i(), nullptr);
  const auto& motor = model.params().vehicle.motor;
  const Eigen::VectorXd x0 = model.initial_state();
  const double omega0 = x0[kOmega1];
  Integrator integrator(
      model, IntegratorParams{IntegrationMethod::dormand_prince, 1e-11, 1e-13, 0, 1000000});
  integrator.reset(0, x0);
  const Eigen::Vector4d command = Eigen::Vector4d::Constant(1100.0);
  integrator.hold_command(std::span<const double>(command.data(), 4));
  Eigen::VectorXd x(kStateSize);
  ASSERT_FALSE(integrator.advance(50'000'000, 50'000'000, x));
  const double expected = 1100.0 + (omega0 - 1100.0) * std::exp(-0.05 / motor.time_constant_s);
  EXPECT_NEAR(x[kOmega1], expected, 1e-6 * expected);

  Eigen::VectorXd xdot(kStateSize);
  model.derivatives(0, x0, Eigen::Vector4d(1500.0, -100.0, omega0, omega0), xdot);
  EXPECT_NEAR(xdot[kOmega1], (motor.omega_max - omega0) / motor.time_constant_s, 1e-9);
  EXPECT_NEAR(xdot[kOmega2], (motor.omega_min - omega0) / motor.time_constant_s, 1e-9);

  Bebop2Params fast = table_i();
  fast.vehicle.motor.time_constant_s = 1e-3;
  const Bebop2Model fast_model(fast, nullptr);
  fast_model.derivatives(0, x0, Eigen::Vector4d(1200.0, 0.0, omega0, omega0), xdot);
  EXPECT_EQ(xdot[kOmega1], motor.acceleration_max);
  EXPECT_EQ(xdot[kOmega2], -motor.acceleration_max);
}

// A rotor lost at t_s: from t_s on its thrust, drag torque and gyroscopic moment vanish and nothing
// else changes, so the loads just before and at t_s differ by exactly that rotor's contribution
// (eq. (5)-(6) terms of rotor 2, to 1e-12 N and N m); a partial effectiveness of 0.5 halves it.
TEST(Bebop2Model, FaultRemovesExactlyThatRotorsThrustAndTorque) {
  Bebop2Params p = table_i({1});
  p.faults.t_s = 1.0;
  p.vehicle.aero.enabled = false;
  const Bebop2Model model(p, nullptr);
  const Bebop2Vehicle& v = p.vehicle;
  Eigen::VectorXd x = model.initial_state();
  x.segment<3>(kP) << 0.3, -0.2, 0.1;
  const Eigen::Vector4d omega_dot(0.0, 10.0, 0.0, 0.0);
  const auto before = model.loads(0.999, x, omega_dot);
  const auto after = model.loads(1.0, x, omega_dot);
  const double omega = x[kOmega2];
  const double thrust = v.thrust_coefficient * omega * omega;
  // Rotor 2 at (+b cos beta, +b sin beta), spinning clockwise (s = +1).
  const Eigen::Vector3d rates = x.segment<3>(kP);
  const Eigen::Vector3d rotor_moment =
      Eigen::Vector3d(-v.arm_y() * thrust, v.arm_x() * thrust, -v.drag_thrust_ratio * thrust) -
      rates.cross(Eigen::Vector3d(0, 0, v.rotor_inertia * omega)) -
      Eigen::Vector3d(0, 0, v.rotor_inertia * omega_dot[1]);
  EXPECT_LT((before.force - after.force - Eigen::Vector3d(0, 0, -thrust)).norm(), 1e-12);
  EXPECT_LT((before.moment - after.moment - rotor_moment).norm(), 1e-12);

  Bebop2Params half = table_i();
  half.faults.t_s = 1.0;
  half.faults.effectiveness = {1.0, 0.5, 1.0, 1.0};
  half.vehicle.aero.enabled = false;
  const Bebop2Model partial(half, nullptr);
  const auto nominal = partial.loads(0.5, x, Eigen::Vector4d::Zero());
  const auto damaged = partial.loads(1.5, x, Eigen::Vector4d::Zero());
  EXPECT_NEAR(damaged.force.z() - nominal.force.z(), 0.5 * thrust, 1e-12);
}

// In a wind the rotor in-plane forces and the airframe drag push the vehicle downwind: at rest in
// 5 m/s from the north (air moving towards +x), the body force along x is positive and equals
// sum_i k4 u omega_i + (rho S / 2) k2 terms with u = -5 m/s (eq. (5)'s F_a of Sun & de Visser);
// the wind's speed is the V_wind output.
TEST(Bebop2Model, WindDragsTheVehicleDownwind) {
  DisturbanceParams d;
  d.wind_earth = Eigen::Vector3d(5.0, 0.0, 0.0);
  const Disturbances wind(d, 1);
  const Bebop2Model model(table_i(), &wind);
  const Bebop2Vehicle& v = model.params().vehicle;
  const Eigen::VectorXd x = model.initial_state();
  const auto load = model.loads(0.0, x, Eigen::Vector4d::Zero());
  const double u = -5.0;
  const double rotors = v.aero.k4 * u * x.segment<4>(kOmega1).sum();
  const double airframe = 0.5 * v.air_density * 4 * v.arm_x() * v.arm_y() *
                          (v.aero.k2[0] * u * 5.0 + v.aero.k2[1] * u * std::fabs(u));
  EXPECT_GT(load.force.x(), 0.0);
  EXPECT_NEAR(load.force.x(), rotors + airframe, 1e-12);
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, x, model.initial_command(), y);
  EXPECT_DOUBLE_EQ(y[model.truth_signals().index("V_wind")], 5.0);
}

// A wind profile ramp (plant.disturbances.wind_profile_m_s) grows the wind linearly: V_wind at 50 s
// of a ramp to 20 m/s over 200 s is 5 m/s (exact arithmetic, 1e-12).
TEST(Bebop2Model, WindProfileRampsTheWind) {
  DisturbanceParams d;
  d.wind_profile[0].pieces.push_back({TimeProfile::Shape::ramp, 0.0, 200.0, -20.0});
  const Disturbances wind(d, 1);
  const Bebop2Model model(table_i(), &wind);
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(50.0, model.initial_state(), model.initial_command(), y);
  EXPECT_NEAR(y[model.truth_signals().index("V_wind")], 5.0, 1e-12);
}

// The specific force the accelerometers measure in hover is -g along z_B (thrust = weight).
TEST(Bebop2Model, HoverSpecificForceIsMinusGravityAlongZ) {
  const Bebop2Model model(table_i({1, 3}), nullptr);
  Eigen::VectorXd y(model.truth_signals().size());
  model.outputs(0.0, model.initial_state(), model.initial_command(), y);
  const auto& layout = model.truth_signals();
  EXPECT_NEAR(y[layout.index("Az")], -model.params().vehicle.gravity, 1e-12);
  EXPECT_NEAR(y[layout.index("Ax")], 0.0, 1e-15);
  EXPECT_NEAR(y[layout.index("r")], model.initial_equilibrium().yaw_rate, 0.0);
}

// The envelope ends the run on the ground (Z > 0 moving down), beyond the tilt bound and beyond
// the distance bound, and not in hover.
TEST(Bebop2Model, EnvelopeJudgesGroundTiltAndDistance) {
  const Bebop2Model model(table_i(), nullptr);
  const auto& layout = model.truth_signals();
  Eigen::VectorXd y(layout.size());
  model.outputs(0.0, model.initial_state(), model.initial_command(), y);
  EXPECT_FALSE(model.envelope_violation(y));
  Eigen::VectorXd ground = y;
  ground[layout.index("Z")] = 0.01;
  ground[layout.index("Vz")] = 1.0;
  EXPECT_NE(model.envelope_violation(ground).value_or("").find("ground"), std::string::npos);
  Eigen::VectorXd tilted = y;
  tilted[layout.index("phi")] = 1.5;
  EXPECT_NE(model.envelope_violation(tilted).value_or("").find("tilt"), std::string::npos);
  Eigen::VectorXd away = y;
  away[layout.index("X")] = 10.5;
  EXPECT_NE(model.envelope_violation(away).value_or("").find("from its start"), std::string::npos);
}

// derivatives() and outputs() allocate nothing, on both aerodynamic models, with a wind.
TEST(Bebop2Model, DerivativesAndOutputsDoNotAllocate) {
  DisturbanceParams d;
  d.wind_earth = Eigen::Vector3d(3.0, 1.0, 0.0);
  const Disturbances wind(d, 1);
  Bebop2Params identified = table_i({1, 3});
  identified.vehicle.aero.model = vehicles::bebop2::Bebop2Aerodynamics::Model::sun_de_visser;
  const Bebop2Model simple(table_i({1, 3}), &wind);
  const Bebop2Model full(identified, &wind);
  Eigen::VectorXd xdot(kStateSize), y(simple.truth_signals().size());
  const Eigen::VectorXd x = full.initial_state();
  const Eigen::VectorXd u = full.initial_command();
  g_allocations = 0;
  g_count_allocations = true;
  for (const Bebop2Model* model : {&simple, &full}) {
    model->derivatives(0.1, x, u, xdot);
    model->outputs(0.1, x, u, y);
  }
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(xdot.sum() + y.sum()));
}

}  // namespace
}  // namespace indisim::plant::bebop2
