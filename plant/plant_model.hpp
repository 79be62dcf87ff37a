// The interface every vehicle model implements (agilib ModelBase style): derivatives from state and
// input, truth outputs from state and input, and an envelope check. Models are pure: no DDS, no
// clocks, no randomness of their own (turbulence comes in through Disturbances, a pure function of
// time once drawn).
//
// Conventions shared by all models:
// - One flat state vector; each model documents its index enum in its header.
// - `command` is the actuator command u_c as delivered to the actuators (after the command path),
//   held constant by the integrator between switching instants. Actuator dynamics and limits are
//   part of the model's state and derivatives.
// - `outputs` returns the truth signals in the order of `truth_signals()`; they include the
//   actuator positions (measured signals too) and everything the sensor emulator may sample
//   (specific forces...).
// - Time arguments are seconds (double) inside the equations; the integrator converts from int64
//   ns.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/signals.hpp"

namespace indisim::plant {

/// The travel of one actuator, in its unit: an infinite bound where the model has none.
struct ActuatorRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

/// A model whose derivatives are x' = A x + B u_c, linear in state and command and independent of
/// time: between switching instants its solution is a matrix exponential (the `exact` integrator).
struct LinearSystem {
  Eigen::MatrixXd A;  // state_size() x state_size()
  Eigen::MatrixXd B;  // state_size() x actuators().size()
};

class PlantModel {
 public:
  virtual ~PlantModel() = default;

  /// The actuator commands this model takes, in order (names from the shared vocabulary,
  /// docs/reference/scenarios.md "Signal names": u, delta_e, omega1 ...).
  virtual const SignalLayout& actuators() const = 0;
  /// The travel of each actuator, in actuators() order, so that results can show the commands
  /// against it; unbounded unless the model limits it.
  virtual std::vector<ActuatorRange> actuator_ranges() const {
    return std::vector<ActuatorRange>(actuators().size());
  }
  /// The truth signals `outputs` produces, in order.
  virtual const SignalLayout& truth_signals() const = 0;
  virtual int state_size() const = 0;

  /// The state at t = 0 (trimmed where the model has a trim routine).
  virtual Eigen::VectorXd initial_state() const = 0;
  /// The command that holds the initial state (actuators at rest): u_c(t_-1).
  virtual Eigen::VectorXd initial_command() const = 0;

  /// xdot = f(t, x, u_c). Called in the integrator's inner loop: must not allocate.
  virtual void derivatives(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& command,
                           Eigen::Ref<Eigen::VectorXd> xdot) const = 0;

  /// Truth signals y = h(t, x, u_c).
  virtual void outputs(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& command,
                       Eigen::Ref<Eigen::VectorXd> y) const = 0;

  /// Checked on the truth at every control instant: a reason when it is outside the scenario's
  /// envelope (the run then ends as `crashed`). Non-finite values are caught by the caller before
  /// this is called.
  virtual std::optional<std::string> envelope_violation(
      const Eigen::Ref<const Eigen::VectorXd>& y) const = 0;

  /// A and B when derivatives() is exactly x' = A x + B u_c for every t (no disturbances, no
  /// limits); nullopt for every other model.
  virtual std::optional<LinearSystem> linear_system() const { return std::nullopt; }
};

}  // namespace indisim::plant
