// The Bebop 2 controllers of seed 001 (Sun, Wang, Chu & de Visser) on hand-worked inputs: the
// INDI fault-tolerant control law (eqs. (22)-(45)), its modes, the relaxed-hover LQR (its gain
// solves the Riccati equation), and the building blocks (low-pass filter, Riccati solver,
// complementary filter).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <complex>
#include <numbers>

#include "controller/bebop2/indi_ftc.hpp"
#include "controller/bebop2/internal_dynamics.hpp"
#include "controller/bebop2/lqr_relaxed_hover.hpp"
#include "controller/complementary_filter.hpp"
#include "controller/first_order_low_pass.hpp"
#include "controller/riccati.hpp"
#include "plant/bebop2/bebop2_model.hpp"
#include "tests/allocation_counter.hpp"

namespace indisim::controller::bebop2 {
namespace {

using vehicles::bebop2::Bebop2Params;
using vehicles::bebop2::kDegree;

constexpr Nanoseconds kPeriod = 2'000'000;  // 500 Hz
constexpr double kT = 0.002;                // s

// The measurement frame of the Bebop 2 model, references X Y Z, actuators omega1..4.
struct Harness {
  plant::bebop2::Bebop2Model model{Bebop2Params{}, nullptr};
  SignalLayout references{{{"X", "m"}, {"Y", "m"}, {"Z", "m"}}};
  ControllerContext context{model.truth_signals(), references, model.actuators(), kPeriod, nullptr};
  std::vector<double> measured = std::vector<double>(model.truth_signals().size(), 0.0);
  std::vector<std::uint8_t> stale = std::vector<std::uint8_t>(measured.size(), 0);
  std::vector<double> reference = std::vector<double>(3, 0.0);
  std::vector<double> applied = std::vector<double>(4, 0.0);
  std::vector<double> command = std::vector<double>(4, 0.0);

  void set(const char* name, double value) { measured[model.truth_signals().index(name)] = value; }
  void step(Controller& controller, std::int64_t k) {
    controller.step({k, k * kPeriod, measured, stale, reference, applied}, command);
  }
};

Bebop2Params with_lost(std::vector<int> lost, double t_s = 0.0) {
  Bebop2Params p;
  p.faults.rotors_lost = std::move(lost);
  p.faults.t_s = t_s;
  return p;
}

// A state away from hover: tilted, spinning, offset, with unequal rotor speeds.
void set_state(Harness& h) {
  const std::pair<const char*, double> values[] = {
      {"X", 0.1},      {"Y", -0.05},  {"Z", -1.45},      {"Vx", 0.05},    {"Vy", 0.02},
      {"Vz", 0.05},    {"phi", 0.01}, {"theta", -0.01},  {"psi", 0.3},    {"p", 0.05},
      {"q", -0.03},    {"r", 26.0},   {"omega1", 1030.}, {"omega2", 0.0}, {"omega3", 1025.},
      {"omega4", 0.0}, {"Ax", 0.02},  {"Ay", -0.01},     {"Az", -9.8}};
  for (const auto& [name, value] : values) h.set(name, value);
  h.reference = {0.0, 0.0, -1.5};
}

// Eqs. (22)-(45) worked by hand for rotors 2 and 4 lost (s_l = 1, chi = |chi| = 105 deg) at the
// first step (filters start on their input, so u_f = omega^2, Zdd_f = (R f)_z + g and
// y2dd_f = 0; the position integral is one period of error). Each quantity is recomputed here from
// the paper's equations, independently of the controller's code; the rotor commands agree to
// 1e-9 relative (round-off of two different evaluation orders).
TEST(IndiFtc, TwoOpposingFirstStepIsEqs22To45) {
  Harness h;
  set_state(h);
  const Bebop2Params onboard = with_lost({1, 3});
  IndiFtcController controller(IndiFtcParams{}, onboard, h.context);
  h.step(controller, 0);

  const auto& v = onboard.vehicle;
  const double g = v.gravity;
  // Eq. (23): e = P - P_ref, de = V, integral = e T; eq. (24).
  const Eigen::Vector3d a_ref(-1.0 * 0.1 - 1.0 * 0.05 - 0.1 * 0.1 * kT,
                              -1.0 * -0.05 - 1.0 * 0.02 - 0.1 * -0.05 * kT, 0.0);
  const Eigen::Vector3d n_d = (a_ref - Eigen::Vector3d(0, 0, g)).normalized();
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-0.01, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const Eigen::Vector3d h3 = R.transpose() * n_d;  // [h1 h2 h3], eq. (7)
  const double chi = 105 * kDegree;
  const double y2 = h3.x() * std::cos(chi) + h3.y() * std::sin(chi);  // eq. (32)
  const double p = 0.05, q = -0.03, r = 26.0;
  const double y2dot = std::cos(chi) * (-h3.z() * q + h3.y() * r) +
                       std::sin(chi) * (h3.z() * p - h3.x() * r);  // eq. (42), lambda = 0
  const double nu1 = -15.0 * (-1.45 + 1.5) - 10.0 * 0.05;          // eq. (45)
  const double nu2 = -50.0 * y2 - 30.0 * y2dot;
  const double zdd = (R * Eigen::Vector3d(0.02, -0.01, -9.8)).z() + g;  // eq. (41)
  const double B1 = -v.thrust_coefficient * R(2, 2) / v.mass;           // eq. (36)
  // Eq. (37), second form, with zeta of eq. (38).
  const double zeta = std::atan(v.inertia.x() / v.inertia.y() / std::tan(v.arm_angle));
  const double B2 = -h3.z() * v.thrust_coefficient * v.arm * std::sin(v.arm_angle) /
                    (v.inertia.x() * std::cos(zeta)) * std::sin(zeta - chi);
  EXPECT_NEAR(controller.B1(), B1, 1e-12 * std::fabs(B1));
  EXPECT_NEAR(controller.B2(), B2, 1e-9 * std::fabs(B2));
  // Eq. (22) with B_hat of eq. (39): u = B^-1 (nu - y_dd_f) + u_f.
  const double sum = (nu1 - zdd) / B1;
  const double difference = (nu2 - 0.0) / B2;
  const double u1 = 1030.0 * 1030.0 + 0.5 * (sum + difference);
  const double u3 = 1025.0 * 1025.0 + 0.5 * (sum - difference);
  ASSERT_LT(std::sqrt(u1), 1200.0);  // inside the motor's range: the law itself is compared
  EXPECT_NEAR(h.command[0], std::sqrt(u1), 1e-9 * std::sqrt(u1));
  EXPECT_NEAR(h.command[2], std::sqrt(u3), 1e-9 * std::sqrt(u3));
  EXPECT_EQ(h.command[1], 0.0);
  EXPECT_EQ(h.command[3], 0.0);
  // Eq. (48): eta1 = -h1 sin chi + h2 cos chi, reported as a diagnostic.
  std::vector<double> diagnostics(2);
  controller.diagnostics(diagnostics);
  EXPECT_NEAR(diagnostics[0], -h3.x() * std::sin(chi) + h3.y() * std::cos(chi), 1e-12);
  EXPECT_NEAR(diagnostics[1], y2, 1e-12);
}

// The second step brings in the filters of eq. (22): with tau = 0.02 s and T = 2 ms each filtered
// signal moves by a = 1 - exp(-T/tau) of its change, and y2dd_f is the backward difference of the
// filtered y2dot. A change of the measured rotor speed alone (everything else held) therefore
// moves the command by a times that change in u, and a rate change by the filtered difference
// over T, divided by B2 (1e-9 relative).
TEST(IndiFtc, SecondStepUsesTheSameFilterOnRatesAndRotorSpeeds) {
  Harness h;
  set_state(h);
  const Bebop2Params onboard = with_lost({1, 3});
  IndiFtcController held(IndiFtcParams{}, onboard, h.context);
  IndiFtcController moved(IndiFtcParams{}, onboard, h.context);
  h.step(held, 0);
  Harness h2 = h;
  h2.step(moved, 0);
  h.step(held, 1);
  const std::vector<double> reference_command = h.command;
  h2.set("omega1", 1040.0);
  h2.step(moved, 1);
  const double a = 1.0 - std::exp(-kT / 0.02);
  const double du = a * (1040.0 * 1040.0 - 1030.0 * 1030.0);
  const double u1 = reference_command[0] * reference_command[0] + du;
  EXPECT_NEAR(h2.command[0], std::sqrt(u1), 1e-9 * std::sqrt(u1));
  const double u3 = reference_command[2] * reference_command[2];
  EXPECT_NEAR(h2.command[2], std::sqrt(u3), 1e-9 * std::sqrt(u3));
}

// At the relaxed-hover equilibrium every increment of eq. (22) vanishes (nu = 0, y_dd_f = 0,
// Zdd_f = 0), so INDI commands the rotor speeds it measures, in each of its three modes.
TEST(IndiFtc, AtEquilibriumCommandsTheMeasuredSpeeds) {
  for (const auto& lost : {std::vector<int>{1, 3}, std::vector<int>{2}, std::vector<int>{}}) {
    const Bebop2Params onboard = with_lost(lost);
    const plant::bebop2::Bebop2Model model(onboard, nullptr);
    Harness h;
    Eigen::VectorXd y(model.truth_signals().size());
    model.outputs(0, model.initial_state(), model.initial_command(), y);
    h.measured.assign(y.data(), y.data() + y.size());
    h.reference = {0.0, 0.0, -1.5};
    IndiFtcController controller(IndiFtcParams{}, onboard, h.context);
    for (std::int64_t k = 0; k < 3; ++k) h.step(controller, k);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(h.command[i], model.initial_equilibrium().omega[i], 1e-6)
          << mode_name(controller.fault_mode()) << " rotor " << i + 1;
    }
  }
}

// The mode comes from the fault: two opposing rotors lost -> two_opposing, one -> single, none ->
// nominal, two adjacent -> no mode; before the fault time the controller flies nominal.
TEST(IndiFtc, ModeFollowsTheConfiguredFault) {
  EXPECT_EQ(mode_for_fault(with_lost({1, 3}).faults), FlightMode::two_opposing);
  EXPECT_EQ(mode_for_fault(with_lost({0, 2}).faults), FlightMode::two_opposing);
  EXPECT_EQ(mode_for_fault(with_lost({2}).faults), FlightMode::single);
  EXPECT_EQ(mode_for_fault(with_lost({}).faults), FlightMode::nominal);
  EXPECT_THROW(mode_for_fault(with_lost({0, 1}).faults), std::invalid_argument);
  Harness h;
  const IndiFtcController later(IndiFtcParams{}, with_lost({1, 3}, 2.0), h.context);
  EXPECT_EQ(later.mode_at(1.999), FlightMode::nominal);
  EXPECT_EQ(later.mode_at(2.0), FlightMode::two_opposing);
  IndiFtcParams explicit_mode;
  explicit_mode.mode = FlightMode::two_opposing;
  EXPECT_THROW(IndiFtcController(explicit_mode, with_lost({0, 1}), h.context),
               std::invalid_argument);
}

// step() allocates nothing, in each INDI mode, across a mode switch at the fault time, with the
// on-board estimator, and for the LQR.
TEST(IndiFtc, SteppingDoesNotAllocate) {
  Harness h;
  set_state(h);
  IndiFtcParams estimated;
  estimated.estimator.kind = EstimatorKind::complementary;
  std::vector<std::unique_ptr<Controller>> controllers;
  controllers.push_back(
      std::make_unique<IndiFtcController>(IndiFtcParams{}, with_lost({1, 3}, 0.004), h.context));
  controllers.push_back(
      std::make_unique<IndiFtcController>(IndiFtcParams{}, with_lost({2}), h.context));
  controllers.push_back(std::make_unique<IndiFtcController>(estimated, with_lost({}), h.context));
  controllers.push_back(std::make_unique<LqrRelaxedHoverController>(LqrRelaxedHoverParams{},
                                                                    with_lost({1, 3}), h.context));
  g_allocations = 0;
  g_count_allocations = true;
  for (std::int64_t k = 0; k < 10; ++k) {
    h.set("X", 0.1 + 0.01 * static_cast<double>(k));  // new position samples for the estimator
    for (auto& controller : controllers) h.step(*controller, k);
  }
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

// Rotors 1 and 3 lost instead (s_l = -1, chi = -|chi|, eq. (33)): the remaining rotors 2 and 4 are
// driven, 1 and 3 commanded to zero.
TEST(IndiFtc, RotorsOneAndThreeLostDriveRotorsTwoAndFour) {
  Harness h;
  set_state(h);
  h.set("omega1", 0.0);
  h.set("omega3", 0.0);
  h.set("omega2", 1000.0);
  h.set("omega4", 1010.0);
  IndiFtcController controller(IndiFtcParams{}, with_lost({0, 2}), h.context);
  h.step(controller, 0);
  EXPECT_EQ(h.command[0], 0.0);
  EXPECT_EQ(h.command[2], 0.0);
  EXPECT_GT(h.command[1], 500.0);
  EXPECT_GT(h.command[3], 500.0);
}

// The LQR gain of the relaxed-hover model solves A'P + PA - P B R^-1 B' P + Q = 0 to 1e-9 (the
// Newton refinement reaches round-off), its closed loop is stable, and a larger attitude cost gives
// a larger gain.
TEST(LqrRelaxedHover, GainSolvesTheRiccatiEquation) {
  Harness h;
  const LqrRelaxedHoverController controller(LqrRelaxedHoverParams{}, with_lost({1, 3}), h.context);
  const auto& m = controller.linearisation();
  const auto& s = controller.riccati();
  const Eigen::MatrixXd residual =
      m.A.transpose() * s.P + s.P * m.A - s.P * m.B * m.R.inverse() * m.B.transpose() * s.P + m.Q;
  EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(s.residual, 1e-9);
  EXPECT_LT(((s.K - m.R.inverse() * m.B.transpose() * s.P).cwiseAbs().maxCoeff()), 1e-12);
  const Eigen::MatrixXd closed_loop = m.A - m.B * s.K;
  EXPECT_LT(closed_loop.eigenvalues().real().maxCoeff(), 0.0);
  LqrRelaxedHoverParams cheap;
  cheap.Q_attitude = 1.0;
  const LqrRelaxedHoverController soft(cheap, with_lost({1, 3}), h.context);
  EXPECT_GT(s.K.norm(), soft.riccati().K.norm());
  // Eq. (60) operating point of the linearisation.
  const auto& v = vehicles::bebop2::Bebop2Vehicle{};
  EXPECT_NEAR(m.yaw_rate, v.mass * v.gravity * v.drag_thrust_ratio / v.yaw_damping, 1e-12);
}

// The Riccati solver on a scalar system matches the closed form P = r (a + sqrt(a^2 + b^2 q / r))
// / b^2 (1e-12 relative).
TEST(Riccati, ScalarSystemMatchesClosedForm) {
  const double a = 0.7, b = 2.0, q = 3.0, r = 0.5;
  const auto solution = solve_continuous_riccati(
      Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b),
      Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r));
  const double expected = r * (a + std::sqrt(a * a + b * b * q / r)) / (b * b);
  EXPECT_NEAR(solution.P(0, 0), expected, 1e-12 * expected);
}

// The first-order filter's step response at the samples is 1 - exp(-k T / tau) exactly (1e-15),
// after a first sample that initialises it.
TEST(FirstOrderLowPass, StepResponseIsTheExactDiscretisation) {
  FirstOrderLowPass filter(0.02, kT);
  filter.step(0.0);
  for (int k = 1; k <= 20; ++k) {
    EXPECT_NEAR(filter.step(1.0), 1.0 - std::exp(-k * kT / 0.02), 1e-15);
  }
}

// The complementary filter pulls a 0.3 rad roll error back at the accelerometer gain's rate: at
// rest (gyro 0, specific force -g e_z) the error after 5 s is 0.3 exp(-5 k_a) to 10 % (the
// small-angle rate; sin(0.3) = 0.296 makes the start slightly slower).
TEST(ComplementaryFilter, RollErrorDecaysAtTheAccelerometerGain) {
  ComplementaryFilterGains gains;
  gains.accelerometer = 1.0;
  ComplementaryFilter filter(gains, kT);
  filter.initialise(Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())));
  for (int k = 0; k < 2500; ++k) {
    filter.step(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -9.81));
  }
  const Eigen::Matrix3d R = filter.attitude().toRotationMatrix();
  const double roll = std::atan2(R(2, 1), R(2, 2));
  EXPECT_NEAR(roll, 0.3 * std::exp(-5.0), 0.1 * 0.3 * std::exp(-5.0));
}

// A heading sample corrects the heading by k_h e interval about the vertical and leaves roll and
// pitch alone (1e-12).
TEST(ComplementaryFilter, HeadingCorrectionTurnsAboutTheVertical) {
  ComplementaryFilterGains gains;
  gains.heading = 0.5;
  ComplementaryFilter filter(gains, kT);
  const Eigen::Quaterniond start(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  filter.initialise(start);
  filter.correct_heading(0.3, 0.01);
  const Eigen::Matrix3d before = start.toRotationMatrix();
  const Eigen::Matrix3d after = filter.attitude().toRotationMatrix();
  EXPECT_NEAR(std::atan2(after(1, 0), after(0, 0)), 0.1 + 0.5 * 0.2 * 0.01, 1e-12);
  EXPECT_NEAR(after(2, 2), before(2, 2), 1e-12);
  EXPECT_NEAR(after(2, 1), before(2, 1), 1e-12);
}

}  // namespace
}  // namespace indisim::controller::bebop2

namespace indisim::controller::bebop2 {
namespace {

// Transmission zeros from u1 - u2 to y2 of the linearised reduced attitude at the relaxed hover
// (states h1, h2, p, q of eqs. (8) and (27), h3 = -1), from the Rosenbrock pencil.
std::vector<std::complex<double>> zeros_of(const vehicles::bebop2::Bebop2Vehicle& v, double s_l,
                                           double s_n, double chi_abs) {
  const RelaxedHover hover = relaxed_hover(v, s_n);
  const double r = hover.yaw_rate;
  const double G_p = v.thrust_coefficient * v.arm_y() / v.inertia.x();
  const double G_q = v.thrust_coefficient * v.arm_x() / v.inertia.y();
  Eigen::Matrix<double, 5, 5> pencil = Eigen::Matrix<double, 5, 5>::Zero();
  pencil.topLeftCorner<4, 4>() << 0, r, 0, 1,  //
      -r, 0, -1, 0,                            //
      0, 0, 0, hover.a,                        //
      0, 0, hover.c, 0;
  pencil.block<4, 1>(0, 4) << 0, 0, s_l * G_p, G_q;
  pencil.block<1, 2>(4, 0) << std::cos(s_l * chi_abs), std::sin(s_l * chi_abs);
  Eigen::Matrix<double, 5, 5> identity = Eigen::Matrix<double, 5, 5>::Zero();
  identity.topLeftCorner<4, 4>().setIdentity();
  Eigen::GeneralizedEigenSolver<Eigen::Matrix<double, 5, 5>> solver(pencil, identity);
  std::vector<std::complex<double>> out;
  for (int i = 0; i < 5; ++i) {
    if (std::fabs(solver.betas()[i]) > 1e-12 * std::fabs(solver.alphas()[i]) + 1e-300) {
      out.push_back(solver.alphas()[i] / solver.betas()[i]);
    }
  }
  return out;
}

// The derived A1 of Proposition 1 has the linearised model's transmission zeros as eigenvalues
// (1e-6 relative) for both failure pairs and |chi| across (zeta, zeta + 180 deg), and Remark 2's
// invariance holds: the same |chi| gives the same eigenvalues for rotors 1, 3 and 2, 4 remaining.
TEST(InternalDynamics, A1EigenvaluesAreTheTransmissionZeros) {
  const vehicles::bebop2::Bebop2Vehicle v;
  for (const double s_l : {1.0, -1.0}) {
    const double s_n = s_l > 0 ? -1.0 : 1.0;  // rotors 1, 3 spin counter-clockwise
    for (double chi_deg = 50; chi_deg < 220; chi_deg += 15) {
      const auto model = internal_dynamics(v, s_l, s_n, chi_deg * kDegree);
      const Eigen::Vector2cd eigenvalues = model.A1.eigenvalues();
      const auto zeros = zeros_of(v, s_l, s_n, chi_deg * kDegree);
      ASSERT_EQ(zeros.size(), 2u) << chi_deg;
      for (int i = 0; i < 2; ++i) {
        double nearest = 1e300;
        for (const auto& z : zeros) nearest = std::min(nearest, std::abs(z - eigenvalues[i]));
        EXPECT_LT(nearest, 1e-6 * std::abs(eigenvalues[i])) << chi_deg << " deg, s_l " << s_l;
      }
      const auto other = internal_dynamics(v, -s_l, -s_n, chi_deg * kDegree);
      EXPECT_NEAR(other.A1.eigenvalues().real().maxCoeff(), eigenvalues.real().maxCoeff(), 1e-9);
    }
  }
}

// Seed 001 sections V.C and VII with Table I: |chi| = 90 and 105 deg give stable internal dynamics,
// 140 and 180 deg unstable ones, 70 deg violates r_B >= 1 (eq. (40)); the printed eq. (51) instead
// makes 90 and 105 deg unstable, which the seed's flights contradict.
TEST(InternalDynamics, DerivedA1ReproducesTheSeedsStableAndUnstableChoices) {
  const vehicles::bebop2::Bebop2Vehicle v;
  const auto at = [&](double deg) { return internal_dynamics(v, 1.0, -1.0, deg * kDegree); };
  for (const double deg : {90.0, 105.0}) {
    EXPECT_LT(at(deg).A1.eigenvalues().real().maxCoeff(), 0.0) << deg;
    EXPECT_GT(at(deg).A1_printed.eigenvalues().real().maxCoeff(), 0.0) << deg;
    EXPECT_GE(at(deg).r_B, 1.0) << deg;
  }
  for (const double deg : {140.0, 180.0}) {
    EXPECT_GT(at(deg).A1.eigenvalues().real().maxCoeff(), 0.0) << deg;
  }
  EXPECT_LT(at(70.0).r_B, 1.0);
}

}  // namespace
}  // namespace indisim::controller::bebop2
