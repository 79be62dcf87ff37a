// Integration of a PlantModel between switching instants (SUNDIALS 6.4 CVODE, an own
// Dormand-Prince).
//
// The command is held constant inside each call (zero-order hold). The solver stops exactly at the
// interval end (stop time) and is restarted only when the held command changed, i.e. when the input
// jumped; otherwise it continues with its step-size history. Method and tolerances from config:
//   plant.integrator.method   adams: CVODE Adams-Moulton, fixed-point iteration (non-stiff)
//                             bdf: CVODE BDF, Newton with a dense solver (stiff)
//                             dormand_prince: explicit Dormand-Prince 5(4), the method of MATLAB's
//                               ode45 and Simulink's default solver (non-stiff), with ARKODE
//                               ERKStep's step control (integrator.cpp)
//                             exact: the matrix exponential of a linear time-invariant model
//                               (PlantModel::linear_system), exact to rounding; tolerances unused
//   plant.integrator.rtol     relative tolerance
//   plant.integrator.atol     absolute tolerance
//   plant.integrator.max_step_s  largest internal step (0: unlimited)
//   plant.integrator.max_internal_steps  internal steps allowed per call
// Why a one-step method: the controller changes the command every period, and a multistep method
// (Adams, BDF) loses its history at every jump and restarts at order 1 with a tiny step; an
// explicit Runge-Kutta method has no history to lose and keeps its step size across the jump.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "common/config.hpp"
#include "common/time.hpp"
#include "plant/plant_model.hpp"

namespace indisim::plant {

// The names of load_integrator_params.
enum class IntegrationMethod { adams, bdf, dormand_prince, exact };

struct IntegratorParams {
  IntegrationMethod method = IntegrationMethod::adams;
  double rtol = 1e-10;  // tight enough for the linear demo's 1e-7 exactness contract
  double atol = 1e-12;
  double max_step_s = 0;  // s, 0: unlimited
  long max_internal_steps = 100000;
};

IntegratorParams load_integrator_params(const config::ParamReader& integrator_block,
                                        const IntegratorParams& defaults = {});

class Integrator {
 public:
  /// Throws std::invalid_argument for `exact` with a model that has no linear_system().
  Integrator(const PlantModel& model, IntegratorParams params);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  void reset(Nanoseconds t0, const Eigen::VectorXd& x0);
  /// Sets the command held from now on; a change restarts the solver at the next advance.
  void hold_command(std::span<const double> command);
  /// Integrates to `t_out` (<= `t_stop`, the end of the current hold interval) and writes x(t_out).
  /// Returns an error text when the solver fails (the caller decides between crash and failure).
  std::optional<std::string> advance(Nanoseconds t_out, Nanoseconds t_stop,
                                     Eigen::Ref<Eigen::VectorXd> x_out);
  const Eigen::VectorXd& command() const { return command_; }
  long reinitialisations() const { return reinitialisations_; }
  /// Right-hand-side evaluations since construction: what the periods cost.
  long rhs_evaluations() const;

  class Solver;  // one per method family, in integrator.cpp

 private:
  const PlantModel& model_;
  IntegratorParams params_;
  Eigen::VectorXd command_;
  bool command_changed_ = true;
  Nanoseconds t_ = 0;
  long reinitialisations_ = 0;
  std::unique_ptr<Solver> solver_;
};

}  // namespace indisim::plant
