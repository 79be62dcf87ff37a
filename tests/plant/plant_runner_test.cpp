// PlantRunner's verdict when the solver gives up (docs/reference/outputs.md "summary.json" and the
// exit status of docs/reference/cli.md): a
// solver failure with the truth non-finite or outside the envelope is a crash (the run completes,
// crashed), wherever inside the period it happens; only a failure with the truth finite and inside
// the envelope is an error (the run fails).
#include "plant/plant_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace indisim::plant {
namespace {

// A runaway test double: its state (a, b) has a' = kRate and b' = 0 until t_fail, where the
// derivative stops being finite, so the solver cannot pass t_fail. Its truth lists the state in
// the other order, y = (b, a), and the envelope bounds y[1] = a: by t_fail, a = kRate * t_fail is
// far outside it while b = 0 stays inside any bound, so judging the state vector instead of the
// truth would see nothing wrong.
class RunawayModel final : public PlantModel {
 public:
  static constexpr double kRate = 1e6;  // 1/s
  static constexpr double kBound = 1000;

  explicit RunawayModel(double t_fail_s) : t_fail_s_(t_fail_s) {}
  const SignalLayout& actuators() const override { return actuators_; }
  const SignalLayout& truth_signals() const override { return truth_; }
  int state_size() const override { return 2; }
  Eigen::VectorXd initial_state() const override { return Eigen::VectorXd::Zero(2); }
  Eigen::VectorXd initial_command() const override { return Eigen::VectorXd::Zero(1); }
  void derivatives(double t_s, const Eigen::Ref<const Eigen::VectorXd>&,
                   const Eigen::Ref<const Eigen::VectorXd>&,
                   Eigen::Ref<Eigen::VectorXd> xdot) const override {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    xdot(0) = t_s < t_fail_s_ ? kRate : nan;
    xdot(1) = t_s < t_fail_s_ ? 0.0 : nan;
  }
  void outputs(double, const Eigen::Ref<const Eigen::VectorXd>& x,
               const Eigen::Ref<const Eigen::VectorXd>&,
               Eigen::Ref<Eigen::VectorXd> y) const override {
    y(0) = x(1);
    y(1) = x(0);
  }
  std::optional<std::string> envelope_violation(
      const Eigen::Ref<const Eigen::VectorXd>& y) const override {
    if (std::abs(y(1)) > kBound) return "|a| above " + std::to_string(kBound);
    return std::nullopt;
  }

 private:
  double t_fail_s_;
  SignalLayout actuators_{{{"u", ""}}};
  SignalLayout truth_{{{"x1", ""}, {"x2", ""}}};
};

constexpr Nanoseconds kPeriod = 10'000'000;     // ns, 10 ms control period
constexpr Nanoseconds kOutputStep = 1'000'000;  // ns, 1 ms truth grid

PlantRunner runaway_runner(double t_fail_s, Nanoseconds command_delay) {
  std::vector<command_path::CommandChannelParams> command_path(1);
  command_path[0].delay = command_delay;
  return PlantRunner(nullptr, std::make_unique<RunawayModel>(t_fail_s), IntegratorParams{},
                     command_path, kPeriod, kOutputStep);
}

void expect_crash(PlantRunner& runner) {
  TruthSegment segment;
  runner.initial_segment(segment);
  ASSERT_FALSE(segment.crashed);
  const std::vector<double> command{0.0};
  const auto error = runner.step(0, command, segment);
  EXPECT_FALSE(error.has_value()) << "reported as a failed run: " << *error;
  EXPECT_TRUE(segment.crashed);
  EXPECT_FALSE(segment.crash_reason.empty());
}

// The solver stops at t = 3.25 ms, between the grid points 3 ms and 4 ms, with no switching instant
// in the period: the truth there is outside the envelope (a = 3250 > 1000), so the period ends as a
// crash, judged on the truth y = (b, a), not on the state (a, b), whose second entry b = 0 is
// inside the bound.
TEST(PlantRunnerSolverFailure, OnTheGridIsACrashWhenTheTruthLeftTheEnvelope) {
  PlantRunner runner = runaway_runner(3.25e-3, 0);
  expect_crash(runner);
}

// A command delay of 3.5 ms puts a switching instant between the grid points 3 ms and 4 ms; the
// solver stops at 3.25 ms on its way from 3 ms to that instant. The same truth outside the
// envelope makes it a crash there too.
TEST(PlantRunnerSolverFailure, AtAnOffGridSwitchingInstantIsACrashWhenTheTruthLeftTheEnvelope) {
  PlantRunner runner = runaway_runner(3.25e-3, 3'500'000);
  expect_crash(runner);
}

// A failure while the truth is finite and inside the envelope is the integrator's fault, not the
// vehicle's: step() returns the error (the run fails). At t_fail = 0.5 ms, a = 500 <= 1000.
TEST(PlantRunnerSolverFailure, InsideTheEnvelopeIsAnError) {
  PlantRunner runner = runaway_runner(0.5e-3, 0);
  TruthSegment segment;
  runner.initial_segment(segment);
  const std::vector<double> command{0.0};
  EXPECT_TRUE(runner.step(0, command, segment).has_value());
  EXPECT_FALSE(segment.crashed);
}

}  // namespace
}  // namespace indisim::plant
