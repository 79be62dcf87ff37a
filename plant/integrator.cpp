#include "plant/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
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

// z = c_0 x_0 + c_1 x_1 + ... + c_{k-1} x_{k-1}: CVODE's interpolated output (CVodeGetDky) at every
// truth grid point. Debian's SUNDIALS builds its serial vector without optimisation (every operand
// through the stack: about 25 instructions per element and term). Unset, N_VLinearCombination
// composes N_VScale(c_0, x_0, z) and then N_VLinearSum(c_i, x_i, 1, z, z), i.e. z = c_0 x_0 and
// z = z + c_i x_i in order for each element; this is the same arithmetic, compiled with the
// project's flags (-ffp-contract=off: no fused multiply-add), so the results are the same to the
// bit. An x_i (i >= 1) that is z itself would be read after the update: that case is left to the
// composition.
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

// CVodeGetReturnFlagName returns the name in a buffer it mallocs for the caller to free (a leak
// per failed step otherwise, which LeakSanitizer reports).
std::string take_flag_name(char* name) {
  const std::unique_ptr<char, decltype(&std::free)> owned(name, &std::free);
  return owned ? std::string(owned.get()) : std::string("unnamed flag");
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
  std::string flag_name(int flag) const override {
    return take_flag_name(CVodeGetReturnFlagName(flag));
  }

 private:
  IntegratorParams params_;
  void* cvode_ = nullptr;
  SUNNonlinearSolver nonlinear_ = nullptr;
  SUNMatrix matrix_ = nullptr;
  SUNLinearSolver linear_ = nullptr;
  bool initialised_ = false;
};

// Dormand & Prince (1980, J. Comp. Appl. Math. 6(1), "A family of embedded Runge-Kutta formulae"),
// RK5(4)7M, the method of MATLAB's ode45 and of ARKODE's ARKODE_DORMAND_PRINCE_7_4_5 table: seven
// stages, the fifth-order solution carried on, the fourth-order one only for the error estimate;
// the last stage is at the step's end with the new solution, so it is the next step's first stage
// (six new right-hand sides per step).
//
// Step control, error norm and outputs are those of ARKODE ERKStep with its defaults (SUNDIALS
// 6.4: arkode.c, arkode_adapt.c, arkode_erkstep.c, arkode_interp.c), operation for operation in
// the same order, so the results are ARKODE's to the bit. What is gone is the machinery around
// them: generic vector operations through function pointers (unoptimised in Debian's build) and
// the bookkeeping of options this integrator never uses, which cost half of a Citation period's
// instructions, more than the model's right-hand sides (callgrind, bench/components_bench.cpp).
// - Error weights w_i = 1 / (rtol |y_n,i| + atol) at the start of each step, error estimate
//   dsm = WRMS norm of h sum_j (b_j - b^_j) k_j; a step is accepted when dsm <= 1.
// - The PI controller h' = h (bias dsm)^(-k1/p) (bias dsm_previous)^(k2/p), p = 4 (the
//   embedding's order), k1 = 0.8, k2 = 0.31, bias 1.2, safety factor 0.99; growth at most 25 per
//   step (10^4 from the first to the second), a ratio in [1, 1.5] keeps h, a rejected step
//   shrinks to no less than 0.1 of itself and to at most 0.3 from its second rejection on; seven
//   rejections end the integration.
// - A step never passes the stop time: the one that would is shortened to end on it.
// - Outputs inside a step come from the cubic Hermite interpolant through the step's end values
//   and slopes (Hairer, Norsett & Wanner, "Solving Ordinary Differential Equations I", II.6),
//   which costs no right-hand side; ARKODE's default degree 5 evaluates the right-hand side again
//   at every output, twice the cost of a Citation period. The cubic's error, h^4/384 max|y''''|
//   with h <= 10 ms, is at most 2e-7 of the amplitude of the fastest state (the 13 rad/s
//   actuator), four orders below seed 000 Table 2's smallest noise on it
//   (tests/plant/integrator_test.cpp checks the bound). The state carried from period to period
//   is the interpolant at its own node, the step end, so the integration error stays within rtol.
// - The first step is ARKODE's estimate (arkHin): the step whose term h^2 |y''| / 2 has unit
//   weighted norm, y'' from a difference of right-hand sides, within a tenth of the distance to
//   the first output.
// A jump of the command restarts at the current point as ERKStepReset does: only the first stage
// is evaluated again; the step size and the controller's error history are kept.
class DormandPrinceSolver final : public Integrator::Solver {
 public:
  DormandPrinceSolver(const PlantModel& model, const Eigen::VectorXd& command,
                      const IntegratorParams& params)
      : model_(model),
        command_(command),
        rtol_(params.rtol),
        atol_(params.atol),
        max_steps_(params.max_internal_steps),
        inverse_max_step_(params.max_step_s > 0 ? 1.0 / params.max_step_s : 0.0) {
    const Eigen::Index n = model.state_size();
    for (Eigen::VectorXd* v : {&y_, &yn_, &y_old_, &f_old_, &weights_, &work_}) v->resize(n);
    for (Eigen::VectorXd& k : k_) k.resize(n);
  }

  Eigen::Map<Eigen::VectorXd> state() override { return {y_.data(), y_.size()}; }
  void start(Nanoseconds t) override {
    tn_ = t_current_ = ns_to_seconds(t);
    yn_ = y_;
    restarted_ = true;
  }
  int evolve(Nanoseconds t_out_ns, Nanoseconds t_stop_ns, double& t_reached_s) override;
  std::string flag_name(int flag) const override {
    switch (flag) {
      case kTooMuchWork:
        return "more than plant.integrator.max_internal_steps steps in one call";
      case kErrorTestFailures:
        return "the error test failed " + std::to_string(kMaxErrorTestFailures) +
               " times on one step";
      case kRhsNotFinite:
        return "the right-hand side is not finite";
      default:
        return "Dormand-Prince flag " + std::to_string(flag);
    }
  }
  long rhs_evaluations() const override { return rhs_evaluations_; }

 private:
  enum Flag : int { kSuccess = 0, kTooMuchWork = -1, kErrorTestFailures = -2, kRhsNotFinite = -3 };
  static constexpr int kStages = 7;
  // The tableau (Dormand & Prince 1980, RK5(4)7M): nodes c, coefficients a, fifth-order weights
  // b (b_7 = 0), fourth-order weights b^.
  static constexpr double kC[kStages] = {0.0,       1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0,
                                         8.0 / 9.0, 1.0,       1.0};
  static constexpr double kA[kStages][kStages - 1] = {
      {},
      {1.0 / 5.0},
      {3.0 / 40.0, 9.0 / 40.0},
      {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
      {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
      {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
      {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0}};
  static constexpr double kB[kStages] = {
      35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0, 0.0};
  static constexpr double kBHat[kStages] = {
      5179.0 / 57600.0, 0.0,       7571.0 / 16695.0, 393.0 / 640.0, -92097.0 / 339200.0,
      187.0 / 2100.0,   1.0 / 40.0};
  static constexpr double kEmbeddingOrder = 4;
  // ARKODE ERKStep's defaults (ERKStepSetDefaults; arkode_adapt_impl.h, arkode_impl.h).
  static constexpr double kK1 = 0.8, kK2 = 0.31, kBias = 1.2, kSafety = 0.99, kGrowth = 25.0;
  static constexpr double kFirstGrowth = 10000.0, kFailureShrink = 0.3, kMinShrink = 0.1;
  static constexpr double kKeepLower = 1.0, kKeepUpper = 1.5;
  static constexpr int kMaxErrorTestFailures = 7, kFailuresBeforeShrink = 2;
  static constexpr double kTinyError = 1.0e-10;
  static constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon();
  static constexpr double kFuzz = 100.0;

  bool derivatives(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
    ++rhs_evaluations_;
    model_.derivatives(t, y, command_, f);
    return f.allFinite();
  }
  void set_weights() { weights_ = ((rtol_ * yn_.array().abs()) + atol_).inverse().matrix(); }
  // Summed in order, as ARKODE does (a vectorised reduction would reassociate).
  double weighted_rms(const Eigen::VectorXd& v) const {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      const double product = v[i] * weights_[i];
      sum += product * product;
    }
    return std::sqrt(sum / static_cast<double>(v.size()));
  }
  // c_0 k_0 + ... + c_{n-1} k_{n-1}, evaluated left to right for each element as ARKODE's linear
  // combinations are: Eigen evaluates the sum element by element (two at a time), not reassociated.
  template <int... J>
  auto combination(const double* c, std::integer_sequence<int, J...>) const {
    return (... + (c[J] * k_[J]));
  }
  template <int Terms>
  auto combination(const double* c) const {
    return combination(c, std::make_integer_sequence<int, Terms>{});
  }
  // The cubic Hermite interpolant over the last step [tn - h, tn] (y_old_, f_old_ at its start,
  // yn_, k_[0] at its end), at tau = (t - tn) / h in [-1, 0].
  void interpolate(double t, Eigen::VectorXd& out) const {
    const double tau = (t - t_current_) / h_;
    const double tau2 = tau * tau, tau3 = tau * tau2;
    const double old_value = 3.0 * tau2 + 2.0 * tau3;
    const double new_value = 1.0 - 3.0 * tau2 - 2.0 * tau3;
    const double old_slope = h_ * (tau2 + tau3);
    const double new_slope = h_ * (tau + 2.0 * tau2 + tau3);
    out.noalias() = old_value * y_old_ + new_value * yn_ + old_slope * f_old_ + new_slope * k_[0];
  }
  int initial_step(double t_out);
  // Stages Stage to 7 of a step from tn_ with h_ (the first is k_[0]).
  template <int Stage>
  int stages_from() {
    if constexpr (Stage < kStages) {
      t_current_ = tn_ + kC[Stage] * h_;
      double c[Stage];
      for (int j = 0; j < Stage; ++j) c[j] = h_ * kA[Stage][j];
      y_.noalias() = combination<Stage>(c) + yn_;
      if (!derivatives(t_current_, y_, k_[Stage])) return kRhsNotFinite;
      return stages_from<Stage + 1>();
    } else {
      return kSuccess;
    }
  }
  int take_step(double& dsm);
  void adapt(double dsm);
  bool at_stop(double t_stop) const {
    return std::abs(t_current_ - t_stop) <=
           kFuzz * kUnitRoundoff * (std::abs(t_current_) + std::abs(h_));
  }
  void limit_to_stop(double t_stop) {
    if ((t_current_ + h_next_ - t_stop) * h_ > 0) {
      h_next_ = (t_stop - t_current_) * (1.0 - 4.0 * kUnitRoundoff);
      eta_ = h_next_ / h_;
    }
  }
  // After a step: an output inside it is interpolated, the stop time returns its state.
  bool output_ready(double t_out, double t_stop, double& t_reached_s) {
    if ((t_current_ - t_out) * h_ >= 0) {
      interpolate(t_out, y_);
      t_reached_s = t_out;
      return true;
    }
    if (at_stop(t_stop)) {
      interpolate(t_stop, y_);
      t_reached_s = t_stop;
      return true;
    }
    limit_to_stop(t_stop);
    return false;
  }
  int fail(int flag, double& t_reached_s) {
    y_ = yn_;
    t_reached_s = t_current_;
    return flag;
  }

  const PlantModel& model_;
  const Eigen::VectorXd& command_;
  double rtol_, atol_;
  long max_steps_;
  double inverse_max_step_;
  // y_: the output and the stages' scratch; yn_ the solution at tn_ and k_[0] = f(tn_, yn_);
  // y_old_, f_old_: the same at the last step's start, for the interpolant.
  Eigen::VectorXd y_, yn_, y_old_, f_old_, weights_, work_;
  std::array<Eigen::VectorXd, kStages> k_;
  double tn_ = 0, t_current_ = 0;
  // h_: the last step; h_next_ = eta_ h_ the next one.
  double h_ = 0, h_next_ = 0, eta_ = 1, max_growth_ = kFirstGrowth;
  double previous_error_ = 1.0;  // bias dsm of the last accepted step, 1 before the first
  bool first_step_chosen_ = false;
  bool restarted_ = true;
  long rhs_evaluations_ = 0;
};

int DormandPrinceSolver::initial_step(double t_out) {
  // arkHin with arkUpperBoundH0: at most a tenth of the distance to the output, and no forward
  // Euler step changing a component by more than a tenth of its size plus its tolerance.
  const double distance = std::abs(t_out - t_current_);
  const double round = kUnitRoundoff * std::max(std::abs(t_current_), std::abs(t_out));
  const double lower = 100.0 * round;
  double inverse_upper = 0.0;
  for (Eigen::Index i = 0; i < yn_.size(); ++i) {
    const double scale = 1.0 / weights_[i] + 0.1 * std::abs(yn_[i]);
    inverse_upper = std::max(inverse_upper, std::abs(k_[0][i]) / scale);
  }
  double upper = 0.1 * distance;
  if (upper * inverse_upper > 1.0) upper = 1.0 / inverse_upper;
  double guess = std::sqrt(lower * upper);
  if (upper < lower) {
    h_ = guess;
    return kSuccess;
  }
  double proposed = guess;
  constexpr int kIterations = 4;
  for (int iteration = 1; iteration <= kIterations; ++iteration) {
    for (Eigen::Index i = 0; i < yn_.size(); ++i) y_[i] = guess * k_[0][i] + yn_[i];
    if (!derivatives(t_current_ + guess, y_, work_)) return kRhsNotFinite;
    const double inverse_guess = 1.0 / guess;
    for (Eigen::Index i = 0; i < yn_.size(); ++i) work_[i] = inverse_guess * (work_[i] - k_[0][i]);
    const double second_derivative = weighted_rms(work_);
    proposed = second_derivative * upper * upper > 2.0 ? std::sqrt(2.0 / second_derivative)
                                                       : std::sqrt(guess * upper);
    if (iteration == kIterations) break;
    const double ratio = proposed / guess;
    if (ratio > 0.5 && ratio < 2.0) break;
    if (iteration > 1 && ratio > 2.0) {
      proposed = guess;
      break;
    }
    guess = proposed;
  }
  h_ = std::clamp(0.5 * proposed, lower, upper);
  return kSuccess;
}

int DormandPrinceSolver::take_step(double& dsm) {
  if (const int flag = stages_from<1>(); flag != kSuccess) return flag;
  double c[kStages];
  for (int j = 0; j < kStages; ++j) c[j] = h_ * kB[j];
  y_.noalias() = combination<kStages>(c) + yn_;
  for (int j = 0; j < kStages; ++j) c[j] = h_ * (kB[j] - kBHat[j]);
  work_.noalias() = combination<kStages>(c);
  dsm = weighted_rms(work_);
  return kSuccess;
}

void DormandPrinceSolver::adapt(double dsm) {
  // arkAdapt with arkAdaptPI; an explicit method without a stability limit of its own.
  const double error = std::max(kBias * dsm, kTinyError);
  const double previous = std::max(previous_error_, kTinyError);
  double h_accepted =
      h_ * std::pow(error, -kK1 / kEmbeddingOrder) * std::pow(previous, kK2 / kEmbeddingOrder);
  h_accepted *= kSafety;
  h_accepted = std::min(std::abs(h_accepted), std::abs(max_growth_ * h_));
  h_accepted = std::max(h_accepted, std::abs(kMinShrink * h_));
  // ARKODE's comparison margins (ONEMSM, ONEPSM).
  if (dsm <= 1.0 && h_accepted > h_ * kKeepLower * 0.999999 &&
      h_accepted < h_ * kKeepUpper * 1.000001)
    h_accepted = h_;
  eta_ = h_accepted / h_;
  eta_ /= std::max(1.0, std::abs(h_) * inverse_max_step_ * eta_);
}

int DormandPrinceSolver::evolve(Nanoseconds t_out_ns, Nanoseconds t_stop_ns, double& t_reached_s) {
  const double t_out = ns_to_seconds(t_out_ns);
  const double t_stop = ns_to_seconds(t_stop_ns);
  if (restarted_) {
    // arkInitialSetup after ERKStepReset: the slope at the new start, then the step size.
    restarted_ = false;
    set_weights();
    if (!derivatives(tn_, yn_, k_[0])) return fail(kRhsNotFinite, t_reached_s);
    if (!first_step_chosen_) {
      if (const int flag = initial_step(t_out); flag != kSuccess) return fail(flag, t_reached_s);
      max_growth_ = kFirstGrowth;
      const double ratio = std::abs(h_) * inverse_max_step_;
      if (ratio > 1.0) h_ /= ratio;
      if ((t_current_ + h_ - t_stop) * h_ > 0)
        h_ = (t_stop - t_current_) * (1.0 - 4.0 * kUnitRoundoff);
      first_step_chosen_ = true;
      eta_ = 1.0;
      h_next_ = h_;
    } else {
      limit_to_stop(t_stop);
    }
  } else if (output_ready(t_out, t_stop, t_reached_s)) {
    return kSuccess;  // arkStopTests: within the last step
  }

  for (long steps = 0;; ++steps) {
    set_weights();
    if (steps >= max_steps_) return fail(kTooMuchWork, t_reached_s);
    if (h_next_ != h_) h_ *= eta_;
    double dsm = 0;
    for (int failures = 0;;) {
      if (const int flag = take_step(dsm); flag != kSuccess) return fail(flag, t_reached_s);
      adapt(dsm);
      const bool accepted = dsm <= 1.0;
      if (!accepted) {
        if (++failures == kMaxErrorTestFailures) return fail(kErrorTestFailures, t_reached_s);
        max_growth_ = 1.0;
        if (failures >= kFailuresBeforeShrink) eta_ = std::min(eta_, kFailureShrink);
      }
      eta_ = std::min(eta_, max_growth_);
      eta_ /= std::max(1.0, std::abs(h_) * inverse_max_step_ * eta_);
      if (accepted) break;
      h_ *= eta_;
      h_next_ = h_;
    }
    // arkCompleteStep: the interpolant moves on to the new step, whose last stage is the next
    // step's first.
    t_current_ = tn_ + h_;
    if (at_stop(t_stop)) t_current_ = t_stop;
    y_old_.swap(yn_);
    yn_ = y_;
    f_old_.swap(k_[0]);
    k_[0].swap(k_[kStages - 1]);
    previous_error_ = dsm * kBias;
    tn_ = t_current_;
    h_next_ = h_ * eta_;
    max_growth_ = kGrowth;
    if (output_ready(t_out, t_stop, t_reached_s)) return kSuccess;
  }
}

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
