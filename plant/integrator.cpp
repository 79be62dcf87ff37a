#include "plant/integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>
#include <utility>
#include <vector>

namespace indisim::plant {
namespace {

void check(int flag, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("SUNDIALS: ") + what + " failed (" + std::to_string(flag) +
                             ")");
}

// z = c_0 x_0 + c_1 x_1 + ... + c_{k-1} x_{k-1}: every stage of ARKODE's explicit Runge-Kutta step
// and its Hermite interpolant at every truth grid point. Debian's SUNDIALS builds its serial vector
// without optimisation (every operand through the stack: about 25 instructions per element and
// term, 44 % of a Citation period). Unset, N_VLinearCombination composes N_VScale(c_0, x_0, z) and
// then N_VLinearSum(c_i, x_i, 1, z, z), i.e. z = c_0 x_0 and z = z + c_i x_i in order for each
// element; this is the same arithmetic, compiled with the project's flags (-ffp-contract=off: no
// fused multiply-add), so the results are the same to the bit. An x_i (i >= 1) that is z itself
// would be read after the update: that case is left to the composition.
int linear_combination(int count, sunrealtype* c, N_Vector* x, N_Vector z) {
  bool composed = false;
  for (int i = 1; i < count && !composed; ++i) composed = x[i] == z;
  if (composed) {
    N_VScale_Serial(c[0], x[0], z);
    for (int i = 1; i < count; ++i) N_VLinearSum_Serial(c[i], x[i], 1.0, z, z);
    return 0;
  }
  // NV_DATA_S and NV_LENGTH_S read the serial vector's content directly: the accessor functions
  // are unoptimised calls too.
  double* out = NV_DATA_S(z);
  const sunindextype n = NV_LENGTH_S(z);
  const double* first = NV_DATA_S(x[0]);
  const double first_coefficient = c[0];
  for (sunindextype j = 0; j < n; ++j) out[j] = first_coefficient * first[j];
  for (int i = 1; i < count; ++i) {
    const double* term = NV_DATA_S(x[i]);
    const double coefficient = c[i];
    for (sunindextype j = 0; j < n; ++j) out[j] = out[j] + coefficient * term[j];
  }
  return 0;
}

}  // namespace

// What the integrator needs of a method: start from a state, run to an output time without passing
// the stop time, report its counters.
class Integrator::Solver {
 public:
  Solver() = default;
  virtual ~Solver() = default;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  virtual Eigen::Map<Eigen::VectorXd> state() = 0;
  /// (Re)starts at t from state(): the held command may have jumped there.
  virtual void start(Nanoseconds t) = 0;
  /// Integrates to t_out, never stepping past t_stop; state() is then x(t_out). Returns the
  /// method's flag (negative: failure) and sets t_reached_s.
  virtual int evolve(Nanoseconds t_out, Nanoseconds t_stop, double& t_reached_s) = 0;
  virtual std::string flag_name(int flag) const = 0;
  virtual long rhs_evaluations() const = 0;
};

namespace {

// A SUNDIALS package: owns the context and the state vector, and calls the model's derivatives.
class SundialsSolver : public Integrator::Solver {
 public:
  SundialsSolver(const PlantModel& model, const Eigen::VectorXd& command)
      : model_(model), command_(command) {
    check(SUNContext_Create(nullptr, &context_), "SUNContext_Create");
    y_ = N_VNew_Serial(model.state_size(), context_);
    if (y_ == nullptr) throw std::runtime_error("SUNDIALS: N_VNew_Serial failed");
    // Set before the package clones y_ for its workspace: clones copy the operations.
    y_->ops->nvlinearcombination = linear_combination;
  }
  ~SundialsSolver() override {
    N_VDestroy(y_);
    SUNContext_Free(&context_);
  }

  Eigen::Map<Eigen::VectorXd> state() override {
    return {N_VGetArrayPointer(y_), static_cast<Eigen::Index>(model_.state_size())};
  }
  // Counted here: the packages reset their own counters when re-initialised.
  long rhs_evaluations() const override { return rhs_evaluations_; }

 protected:
  static int right_hand_side(double t, N_Vector y, N_Vector ydot, void* user_data) {
    auto* self = static_cast<SundialsSolver*>(user_data);
    ++self->rhs_evaluations_;
    const auto n = static_cast<Eigen::Index>(self->model_.state_size());
    Eigen::Map<const Eigen::VectorXd> state(N_VGetArrayPointer(y), n);
    Eigen::Map<Eigen::VectorXd> derivative(N_VGetArrayPointer(ydot), n);
    self->model_.derivatives(t, state, self->command_, derivative);
    return derivative.allFinite() ? 0 : 1;  // recoverable: the solver retries with a smaller step
  }
  const PlantModel& model_;
  const Eigen::VectorXd& command_;
  SUNContext context_ = nullptr;
  N_Vector y_ = nullptr;
  long rhs_evaluations_ = 0;
};

// CVODE: Adams-Moulton with fixed-point iteration, or BDF with Newton and a dense linear solver. A
// multistep method: its history is only valid while the input is smooth, so a jump re-initialises
// it (CVodeReInit), which restarts at order 1.
class CvodeSolver final : public SundialsSolver {
 public:
  CvodeSolver(const PlantModel& model, const Eigen::VectorXd& command,
              const IntegratorParams& params)
      : SundialsSolver(model, command), params_(params) {
    cvode_ = CVodeCreate(params.method == IntegrationMethod::bdf ? CV_BDF : CV_ADAMS, context_);
    if (cvode_ == nullptr) throw std::runtime_error("SUNDIALS: CVodeCreate failed");
  }
  ~CvodeSolver() override {
    CVodeFree(&cvode_);
    if (nonlinear_) SUNNonlinSolFree(nonlinear_);
    if (linear_) SUNLinSolFree(linear_);
    if (matrix_) SUNMatDestroy(matrix_);
  }
  void start(Nanoseconds t) override {
    const double t_s = ns_to_seconds(t);
    if (initialised_) {
      check(CVodeReInit(cvode_, t_s, y_), "CVodeReInit");
      return;
    }
    check(CVodeInit(cvode_, right_hand_side, t_s, y_), "CVodeInit");
    check(CVodeSetUserData(cvode_, this), "CVodeSetUserData");
    check(CVodeSStolerances(cvode_, params_.rtol, params_.atol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(cvode_, params_.max_internal_steps), "CVodeSetMaxNumSteps");
    if (params_.max_step_s > 0)
      check(CVodeSetMaxStep(cvode_, params_.max_step_s), "CVodeSetMaxStep");
    if (params_.method == IntegrationMethod::bdf) {
      const auto n = model_.state_size();
      matrix_ = SUNDenseMatrix(n, n, context_);
      linear_ = SUNLinSol_Dense(y_, matrix_, context_);
      check(CVodeSetLinearSolver(cvode_, linear_, matrix_), "CVodeSetLinearSolver");
    } else {
      nonlinear_ = SUNNonlinSol_FixedPoint(y_, 0, context_);
      check(CVodeSetNonlinearSolver(cvode_, nonlinear_), "CVodeSetNonlinearSolver");
    }
    initialised_ = true;
  }
  int evolve(Nanoseconds t_out, Nanoseconds t_stop, double& t_reached_s) override {
    check(CVodeSetStopTime(cvode_, ns_to_seconds(t_stop)), "CVodeSetStopTime");
    return CVode(cvode_, ns_to_seconds(t_out), y_, &t_reached_s, CV_NORMAL);
  }
  std::string flag_name(int flag) const override { return CVodeGetReturnFlagName(flag); }

 private:
  IntegratorParams params_;
  void* cvode_ = nullptr;
  SUNNonlinearSolver nonlinear_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver linear_ = nullptr;
  bool initialised_ = false;
};

// ARKODE ERKStep with the Dormand-Prince 5(4) table (Dormand & Prince 1980, J. Comp. Appl. Math.
// 6). A one-step method keeps nothing that a jump invalidates except the right-hand side at the
// current point, so a jump is an ERKStepReset: counters and the step-size history are kept (ARKODE
// 5 manual, ERKStepReset), and the next step starts from the size the error controller last chose.
class DormandPrinceSolver final : public SundialsSolver {
 public:
  DormandPrinceSolver(const PlantModel& model, const Eigen::VectorXd& command,
                      const IntegratorParams& params)
      : SundialsSolver(model, command) {
    erk_ = ERKStepCreate(right_hand_side, 0.0, y_, context_);
    if (erk_ == nullptr) throw std::runtime_error("SUNDIALS: ERKStepCreate failed");
    check(ERKStepSetUserData(erk_, this), "ERKStepSetUserData");
    check(ERKStepSetTableNum(erk_, ARKODE_DORMAND_PRINCE_7_4_5), "ERKStepSetTableNum");
    // Outputs inside a step (the 1 kHz truth grid) come from the cubic Hermite interpolant through
    // the step's end values and slopes, which ARKODE already holds. The default degree 5 evaluates
    // the right-hand side again at every output: twice the cost of a Citation period (20.4 against
    // 10.5 evaluations, bench/components_bench.cpp). The cubic's error, h^4/384 max|y''''| with
    // h <= 10 ms, is at most 2e-7 of the amplitude of the fastest state (the 13 rad/s actuator),
    // four orders below seed 000 Table 2's smallest noise on it (tests/plant/integrator_test.cpp
    // checks the bound). The state carried from period to period is the interpolant at its own
    // node, the step end, so the integration error itself stays within rtol.
    check(ERKStepSetInterpolantDegree(erk_, 3), "ERKStepSetInterpolantDegree");
    check(ERKStepSStolerances(erk_, params.rtol, params.atol), "ERKStepSStolerances");
    check(ERKStepSetMaxNumSteps(erk_, params.max_internal_steps), "ERKStepSetMaxNumSteps");
    if (params.max_step_s > 0)
      check(ERKStepSetMaxStep(erk_, params.max_step_s), "ERKStepSetMaxStep");
  }
  ~DormandPrinceSolver() override { ERKStepFree(&erk_); }
  void start(Nanoseconds t) override {
    check(ERKStepReset(erk_, ns_to_seconds(t), y_), "ERKStepReset");
  }
  int evolve(Nanoseconds t_out, Nanoseconds t_stop, double& t_reached_s) override {
    check(ERKStepSetStopTime(erk_, ns_to_seconds(t_stop)), "ERKStepSetStopTime");
    return ERKStepEvolve(erk_, ns_to_seconds(t_out), y_, &t_reached_s, ARK_NORMAL);
  }
  std::string flag_name(int flag) const override { return ERKStepGetReturnFlagName(flag); }

 private:
  void* erk_ = nullptr;
};

// x' = A x + B u_c with u_c held over [t, t + h] has the solution x(t + h) = Phi(h) x(t) + Gamma(h)
// u_c, Phi(h) = e^{A h}, Gamma(h) = (integral over [0, h] of e^{A s} ds) B. Van Loan (1978, IEEE
// Trans. Autom. Control 23(3), "Computing integrals involving the matrix exponential") obtains both
// from one exponential of the augmented matrix: e^{[A B; 0 0] h} = [Phi(h) Gamma(h); 0 I]. Eigen's
// exponential (Pade approximant with scaling and squaring, Higham 2005) is accurate to rounding, so
// every output is exact to rounding whatever the interval; no right-hand side is evaluated. A run
// meets few distinct interval lengths (the grid interval, the command path's switching offsets),
// so the pairs are computed once per length and kept.
class ExactSolver final : public Integrator::Solver {
 public:
  ExactSolver(LinearSystem system, const Eigen::VectorXd& command)
      : system_(std::move(system)), command_(command), x_(system_.A.rows()), next_(x_.size()) {}

  Eigen::Map<Eigen::VectorXd> state() override { return {x_.data(), x_.size()}; }
  void start(Nanoseconds t) override { t_ = t; }
  int evolve(Nanoseconds t_out, Nanoseconds, double& t_reached_s) override {
    if (t_out != t_) {
      const Transition& transition = transition_over(t_out - t_);
      next_.noalias() = transition.phi * x_;
      next_.noalias() += transition.gamma * command_;
      x_.swap(next_);
      t_ = t_out;
    }
    t_reached_s = ns_to_seconds(t_);
    return 0;
  }
  std::string flag_name(int) const override { return "exact"; }
  long rhs_evaluations() const override { return 0; }

 private:
  struct Transition {
    Nanoseconds h;
    Eigen::MatrixXd phi, gamma;
  };
  // More lengths than this (a command path switching at ever new offsets) are computed each time
  // past the cache instead of growing it.
  static constexpr std::size_t kCachedLengths = 16;

  const Transition& transition_over(Nanoseconds h) {
    for (const Transition& cached : cached_)
      if (cached.h == h) return cached;
    const Eigen::Index n = system_.A.rows(), m = system_.B.cols();
    Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
    augmented.topLeftCorner(n, n) = system_.A;
    augmented.topRightCorner(n, m) = system_.B;
    const Eigen::MatrixXd exponential = (augmented * ns_to_seconds(h)).exp();
    Transition computed{h, exponential.topLeftCorner(n, n), exponential.topRightCorner(n, m)};
    if (cached_.size() < kCachedLengths) {
      cached_.push_back(std::move(computed));
      return cached_.back();
    }
    uncached_ = std::move(computed);
    return uncached_;
  }

  LinearSystem system_;
  const Eigen::VectorXd& command_;
  Eigen::VectorXd x_, next_;
  Nanoseconds t_ = 0;
  std::vector<Transition> cached_;
  Transition uncached_;
};

}  // namespace

IntegratorParams load_integrator_params(const config::ParamReader& block,
                                        const IntegratorParams& defaults) {
  // In IntegrationMethod's order.
  static const std::vector<std::string> methods = {"adams", "bdf", "dormand_prince", "exact"};
  IntegratorParams p = defaults;
  const std::string chosen =
      block.text("method",
                 "ODE solver: adams (CVODE Adams-Moulton), bdf (CVODE BDF), dormand_prince (ARKODE "
                 "explicit 5(4)), exact (matrix exponential, linear models)",
                 methods[static_cast<std::size_t>(defaults.method)], methods);
  p.method = static_cast<IntegrationMethod>(std::find(methods.begin(), methods.end(), chosen) -
                                            methods.begin());
  p.rtol =
      block.real("rtol", "relative tolerance of the ODE solver (unused by exact), dimensionless",
                 p.rtol, config::Spec{.min = 1e-14, .max = 1e-1});
  p.atol = block.real(
      "atol", "absolute tolerance of the ODE solver (unused by exact), in the state's units",
      p.atol, config::Spec{.min = 1e-16, .max = 1e-1});
  p.max_step_s = block.real("max_step_s", "longest internal solver step (0: no bound), s",
                            p.max_step_s, config::Spec{.unit = "s", .min = 0});
  p.max_internal_steps =
      block.integer("max_internal_steps", "internal solver steps allowed per control period",
                    p.max_internal_steps, config::Spec{.min = 100, .max = 1e9});
  return p;
}

Integrator::Integrator(const PlantModel& model, IntegratorParams params)
    : model_(model), params_(params), command_(model.initial_command()) {
  if (params.method == IntegrationMethod::exact) {
    std::optional<LinearSystem> system = model.linear_system();
    if (!system)
      throw std::invalid_argument(
          "the exact integrator needs a linear time-invariant model (plant.model linear)");
    solver_ = std::make_unique<ExactSolver>(std::move(*system), command_);
  } else if (params.method == IntegrationMethod::dormand_prince) {
    solver_ = std::make_unique<DormandPrinceSolver>(model_, command_, params_);
  } else {
    solver_ = std::make_unique<CvodeSolver>(model_, command_, params_);
  }
}

Integrator::~Integrator() = default;

void Integrator::reset(Nanoseconds t0, const Eigen::VectorXd& x0) {
  t_ = t0;
  solver_->state() = x0;
  solver_->start(t0);
  command_changed_ = false;
}

void Integrator::hold_command(std::span<const double> command) {
  for (std::size_t i = 0; i < command.size(); ++i) {
    const auto index = static_cast<Eigen::Index>(i);
    if (command_(index) != command[i]) {
      command_(index) = command[i];
      command_changed_ = true;
    }
  }
}

std::optional<std::string> Integrator::advance(Nanoseconds t_out, Nanoseconds t_stop,
                                               Eigen::Ref<Eigen::VectorXd> x_out) {
  if (command_changed_) {
    // The input jumped at t_: only then is the solver re-initialised (CVodeReInit), so smooth
    // stretches keep its step-size history.
    solver_->start(t_);
    ++reinitialisations_;
    command_changed_ = false;
  }
  if (t_out != t_) {
    double t_reached = 0;
    // state() receives x(t_out); after the call at t_stop it is the state the next interval starts
    // from.
    const int flag = solver_->evolve(t_out, t_stop, t_reached);
    if (flag < 0) {
      return "integration failed at t = " + config::format_double(t_reached) +
             " s: " + solver_->flag_name(flag);
    }
    if (t_out == t_stop) t_ = t_stop;
  }
  x_out = solver_->state();
  return std::nullopt;
}

long Integrator::rhs_evaluations() const {
  return solver_->rhs_evaluations();
}

}  // namespace indisim::plant
