// The plant integrator against the closed-form solution of the seed 000 linear plant (eqs.
// (13)-(14), F = 2 1/s, K_u = 13 1/s) under a command that jumps at every 10 ms period: z = [x; u;
// u_c] obeys z' = A z while u_c is held, so z(t + s) = exp(A s) z(t) (zero-order hold).
#include "plant/integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <Eigen/Dense>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "plant/citation/citation_model.hpp"
#include "plant/linear/linear_model.hpp"

namespace indisim::plant {
namespace {

using linear::LinearModel;
using linear::LinearParams;

constexpr Nanoseconds kPeriod = 10'000'000;  // ns
constexpr int kPeriods = 200;

// The command held on period k: a jump at every period, of both signs and varying size.
double command_at(int k) {
  return std::sin(0.7 * k) + 0.5 * ((k % 3) - 1);
}

struct ExactLinear {
  LinearModel model{LinearParams{}};
  Eigen::Matrix3d A;
  ExactLinear() {
    const LinearParams& p = model.params();
    A << p.F(0, 0), p.G(0, 0), 0, 0, -p.K_u(0), p.K_u(0), 0, 0, 0;
  }
  // State [x; u] after `s` seconds from `state` with `command` held.
  Eigen::Vector2d propagate(const Eigen::VectorXd& state, double command, double s) const {
    const Eigen::Vector3d z(state(0), state(1), command);
    return ((A * s).exp() * z).head<2>();
  }
};

// Integrates kPeriods periods, each ended at the period end, with `outputs_per_period` outputs
// (the last one at the period end); calls `check(k, start, t_offset_ns, x)` at every output.
template <class Check>
void integrate_periods(Integrator& integrator, const ExactLinear& plant, int outputs_per_period,
                       Check&& check) {
  Eigen::VectorXd x = plant.model.initial_state();
  x << 0.1, 0.0;
  integrator.reset(0, x);
  for (int k = 0; k < kPeriods; ++k) {
    const double u_c = command_at(k);
    integrator.hold_command(std::span<const double>(&u_c, 1));
    const Eigen::VectorXd start = x;
    const Nanoseconds t_start = k * kPeriod;
    for (int j = 1; j <= outputs_per_period; ++j) {
      const Nanoseconds offset = kPeriod * j / outputs_per_period;
      ASSERT_FALSE(integrator.advance(t_start + offset, t_start + kPeriod, x));
      check(k, start, offset, x);
    }
  }
}

class EveryMethod : public ::testing::TestWithParam<IntegrationMethod> {};

// Each method's period-end state matches exp(A T) applied to the period's start state and held
// command within 1e-8 relative (tolerances rtol 1e-10, atol 1e-12, over a 10 ms period), with two
// outputs inside each period as the plant runner asks for them: the held command, the restart at
// each jump, the stop time at the period end and the state carried on (a step end, never an
// interpolated value) are all right.
TEST_P(EveryMethod, PeriodEndStateFollowsTheExactZeroOrderHoldSolutionAcrossJumps) {
  const ExactLinear plant;
  IntegratorParams params;
  params.method = GetParam();
  Integrator integrator(plant.model, params);
  integrate_periods(
      integrator, plant, 3,
      [&](int k, const Eigen::VectorXd& start, Nanoseconds offset, const Eigen::VectorXd& x) {
        if (offset != kPeriod) return;
        const Eigen::Vector2d exact = plant.propagate(start, command_at(k), ns_to_seconds(offset));
        for (int i = 0; i < 2; ++i) {
          EXPECT_NEAR(x(i), exact(i), 1e-8 * std::max(1.0, std::abs(exact(i))))
              << "state " << i << " period " << k;
        }
      });
  EXPECT_EQ(integrator.reinitialisations(), kPeriods);  // every period jumps, the first from u0 = 0
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod,
                         ::testing::Values(IntegrationMethod::adams, IntegrationMethod::bdf,
                                           IntegrationMethod::dormand_prince,
                                           IntegrationMethod::exact));

// The exact method's every output, inside a period too, is the closed-form solution to rounding:
// within 1e-13 relative (a few hundred roundings of 1.1e-16 over the 200 periods of an error that
// the stable actuator damps and F = 2 amplifies by at most e^{F T} = 1.02 per period), and it
// evaluates no right-hand side.
TEST(ExactMethod, EveryOutputIsTheZeroOrderHoldSolutionToRounding) {
  const ExactLinear plant;
  IntegratorParams params;
  params.method = IntegrationMethod::exact;
  Integrator integrator(plant.model, params);
  integrate_periods(
      integrator, plant, 10,
      [&](int k, const Eigen::VectorXd& start, Nanoseconds offset, const Eigen::VectorXd& x) {
        const Eigen::Vector2d exact = plant.propagate(start, command_at(k), ns_to_seconds(offset));
        for (int i = 0; i < 2; ++i) {
          EXPECT_NEAR(x(i), exact(i), 1e-13 * std::max(1.0, std::abs(exact(i))))
              << "state " << i << " period " << k << " offset " << offset;
        }
      });
  EXPECT_EQ(integrator.rhs_evaluations(), 0);
}

class TightTolerance : public ::testing::TestWithParam<double> {};

// CVODE Adams at rtol 1e-12 to 1e-9 (atol rtol / 100) converges on the exact method: started from
// the exact state at each period, its outputs (three per period) differ from the exact ones by
// at most 10 rtol max(1, |x|). CVODE bounds its local error estimate by rtol in the weighted RMS
// norm of every step; a 10 ms period takes a few steps, and the estimate may understate the true
// local error a few times, hence the factor 10. So the exact method is what CVODE approaches when
// its tolerances are tightened.
TEST_P(TightTolerance, AdamsAgreesWithTheExactMethod) {
  const double rtol = GetParam();
  const ExactLinear plant;
  IntegratorParams adams_params;
  adams_params.rtol = rtol;
  adams_params.atol = rtol / 100;
  IntegratorParams exact_params;
  exact_params.method = IntegrationMethod::exact;
  Integrator adams(plant.model, adams_params);
  Integrator exact(plant.model, exact_params);
  Eigen::VectorXd x_exact = plant.model.initial_state();
  x_exact << 0.1, 0.0;
  exact.reset(0, x_exact);
  Eigen::VectorXd x_adams = x_exact;
  double largest_difference = 0;
  for (int k = 0; k < kPeriods; ++k) {
    const double u_c = command_at(k);
    const Nanoseconds t_start = k * kPeriod;
    adams.reset(t_start, x_exact);
    adams.hold_command(std::span<const double>(&u_c, 1));
    exact.hold_command(std::span<const double>(&u_c, 1));
    for (int j = 1; j <= 3; ++j) {
      const Nanoseconds t = t_start + kPeriod * j / 3;
      ASSERT_FALSE(adams.advance(t, t_start + kPeriod, x_adams));
      ASSERT_FALSE(exact.advance(t, t_start + kPeriod, x_exact));
      for (int i = 0; i < 2; ++i) {
        const double difference = std::abs(x_adams(i) - x_exact(i));
        largest_difference = std::max(largest_difference, difference);
        EXPECT_LE(difference, 10 * rtol * std::max(1.0, std::abs(x_exact(i))))
            << "state " << i << " period " << k << " output " << j;
      }
    }
  }
  EXPECT_GT(largest_difference, 0.0);  // two different computations, not one
}

INSTANTIATE_TEST_SUITE_P(Rtol, TightTolerance, ::testing::Values(1e-12, 1e-11, 1e-10, 1e-9));

// Dormand-Prince outputs inside a step come from the cubic Hermite interpolant: each is within its
// error bound h^4/384 max|z''''| of the exact solution, with h <= T (no step crosses a period end)
// and z'''' = A^4 z, bounded here by |A^4| times the largest |z| of the run (about 3).
TEST(DormandPrince, OutputsInsideAPeriodAreWithinTheCubicHermiteErrorBound) {
  const ExactLinear plant;
  IntegratorParams params;
  params.method = IntegrationMethod::dormand_prince;
  params.rtol = 1e-8;
  params.atol = 1e-10;
  Integrator integrator(plant.model, params);
  const double T = ns_to_seconds(kPeriod);
  const Eigen::Matrix3d A4 = plant.A * plant.A * plant.A * plant.A;
  const double bound = std::pow(T, 4) / 384 * A4.cwiseAbs().rowwise().sum().maxCoeff() * 3.0;
  double largest_error = 0;
  integrate_periods(
      integrator, plant, 3,
      [&](int k, const Eigen::VectorXd& start, Nanoseconds offset, const Eigen::VectorXd& x) {
        const Eigen::Vector2d exact = plant.propagate(start, command_at(k), ns_to_seconds(offset));
        largest_error = std::max(largest_error, (x - exact).cwiseAbs().maxCoeff());
      });
  EXPECT_LT(largest_error, bound);
  EXPECT_GT(largest_error, 0.0);  // outputs inside a step are interpolated, not step ends
}

// ARKODE ERKStep (SUNDIALS 6.4) driven as the plant runner drives an integrator: the Dormand-Prince
// table with its default step control, cubic Hermite outputs, a stop time at every period end and
// ERKStepReset at every command jump. The reference the own Dormand-Prince solver is compared with.
class ArkodeDormandPrince {
 public:
  ArkodeDormandPrince(const PlantModel& model, double rtol, double atol, const Eigen::VectorXd& x0)
      : model_(model), command_(model.initial_command()) {
    SUNContext_Create(nullptr, &context_);
    y_ = N_VNew_Serial(model.state_size(), context_);
    state() = x0;
    erk_ = ERKStepCreate(right_hand_side, 0.0, y_, context_);
    ERKStepSetUserData(erk_, this);
    ERKStepSetTableNum(erk_, ARKODE_DORMAND_PRINCE_7_4_5);
    ERKStepSetInterpolantDegree(erk_, 3);
    ERKStepSStolerances(erk_, rtol, atol);
  }
  ~ArkodeDormandPrince() {
    ERKStepFree(&erk_);
    N_VDestroy(y_);
    SUNContext_Free(&context_);
  }
  ArkodeDormandPrince(const ArkodeDormandPrince&) = delete;
  ArkodeDormandPrince& operator=(const ArkodeDormandPrince&) = delete;

  void jump(Nanoseconds t, const Eigen::VectorXd& command) {
    command_ = command;
    ERKStepReset(erk_, ns_to_seconds(t), y_);
  }
  Eigen::Map<Eigen::VectorXd> advance(Nanoseconds t_out, Nanoseconds t_stop) {
    double reached = 0;
    ERKStepSetStopTime(erk_, ns_to_seconds(t_stop));
    EXPECT_GE(ERKStepEvolve(erk_, ns_to_seconds(t_out), y_, &reached, ARK_NORMAL), 0);
    return state();
  }
  long rhs_evaluations() const { return rhs_evaluations_; }

 private:
  Eigen::Map<Eigen::VectorXd> state() {
    return {N_VGetArrayPointer(y_), static_cast<Eigen::Index>(model_.state_size())};
  }
  static int right_hand_side(double t, N_Vector y, N_Vector ydot, void* user_data) {
    auto* self = static_cast<ArkodeDormandPrince*>(user_data);
    ++self->rhs_evaluations_;
    const auto n = static_cast<Eigen::Index>(self->model_.state_size());
    Eigen::Map<Eigen::VectorXd> derivative(N_VGetArrayPointer(ydot), n);
    self->model_.derivatives(t, Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(y), n),
                             self->command_, derivative);
    return 0;
  }
  const PlantModel& model_;
  Eigen::VectorXd command_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  void* erk_ = nullptr;
  long rhs_evaluations_ = 0;
};

// The Dormand-Prince method is ARKODE ERKStep's to the bit (tolerance zero: the same operations in
// the same order) on the Citation (18 states, trimmed at 100 m/s and 6000 m) under an elevator and
// aileron command that jumps at every 10 ms period, with the eleven outputs per period of the 1 kHz
// truth grid, and on the linear plant: every output, and the number of right-hand sides, equal. So
// the step control (error weights, PI controller, rejected steps, the first step's estimate), the
// restart at each jump, the stop time and the Hermite outputs are ARKODE's.
TEST(DormandPrince, EveryOutputIsArkodeErkStepsToTheBit) {
  const citation::CitationModel citation(citation::CitationParams{}, nullptr);
  const ExactLinear linear;
  for (const PlantModel* model :
       {static_cast<const PlantModel*>(&citation), static_cast<const PlantModel*>(&linear.model)}) {
    IntegratorParams params;
    params.method = IntegrationMethod::dormand_prince;
    params.rtol = 1e-8;
    params.atol = 1e-10;
    Integrator own(*model, params);
    const Eigen::VectorXd x0 = model->initial_state();
    own.reset(0, x0);
    ArkodeDormandPrince arkode(*model, params.rtol, params.atol, x0);
    Eigen::VectorXd x(x0.size());
    constexpr int kOutputs = 10;
    for (int k = 0; k < kPeriods; ++k) {
      Eigen::VectorXd command = model->initial_command();
      command(0) += 0.02 * command_at(k);
      command(command.size() > 1 ? 1 : 0) += 0.01 * command_at(k + 7);
      own.hold_command(std::span<const double>(command.data(), command.size()));
      const Nanoseconds t_start = k * kPeriod;
      arkode.jump(t_start, command);
      for (int j = 1; j <= kOutputs; ++j) {
        const Nanoseconds t = t_start + kPeriod * j / kOutputs;
        ASSERT_FALSE(own.advance(t, t_start + kPeriod, x));
        const Eigen::VectorXd reference = arkode.advance(t, t_start + kPeriod);
        for (Eigen::Index i = 0; i < x.size(); ++i)
          ASSERT_EQ(x(i), reference(i)) << "state " << i << " period " << k << " output " << j;
      }
    }
    EXPECT_EQ(own.rhs_evaluations(), arkode.rhs_evaluations());
  }
}

}  // namespace
}  // namespace indisim::plant
