// The command path between controller and actuators (docs/reference/scenarios.md "sensors": delayed
// commands switch at their own instants; the plant splits its integration interval there). Runs
// inside the plant node.
//
// Inputs:  the command u_c computed at each control instant t_k (held from t_k on).
// Outputs: the command delivered to the actuators at any t: per actuator a, the controller's
//          command sampled at the actuator's instants t_m = phase + m·Ts (every t_k when
//          Ts = 0), held, and seen d later; before anything has arrived, the initial command.
//          In formulas, with u_c(τ) the command pushed at the latest t_k ≤ τ (the initial
//          command when there is none):
//            Ts = 0: delivered_a(t) = u_c,a(t − d);
//            Ts > 0: delivered_a(t) = u_c,a(phase + m·Ts), m = floor((t − d − phase)/Ts),
//                    and the initial command while t − d < phase.
//          Right-continuous: at a switching instant, the new value.
// States:  the commands of the recent past (the longest delay plus the longest sample time),
//          stored flat, so that push() does not allocate once the storage has grown to that.
// Parameters: per actuator, CommandChannelParams (sensors.cmd.<actuator>.*, see
//          command_path_params.hpp).
// Queries (delivered, next_switch) are for instants t at or after the latest push, with a limit
// not beyond the next push: the plant pushes u_c(t_k), then integrates [t_k, t_k+1].
#pragma once

#include <span>
#include <vector>

#include "command_path/command_path_params.hpp"
#include "common/time.hpp"

namespace indisim::command_path {

class CommandPath {
 public:
  /// One channel per actuator; `initial_command` (u_c(t_-1)) has one entry per channel
  /// (std::invalid_argument otherwise).
  CommandPath(std::vector<CommandChannelParams> channels, std::span<const double> initial_command);

  /// Records the command computed at t_k; t_k strictly increasing (std::invalid_argument
  /// otherwise).
  void push(Nanoseconds t_k, std::span<const double> command);
  /// The command delivered at t (right-continuous: at a switching instant, the new value).
  void delivered(Nanoseconds t, std::span<double> out) const;
  /// The first instant in (t, limit] at which any delivered command may change; `limit` if none.
  /// Every instant where a channel takes a new sample (t_m + d) or a pushed command arrives (t_k +
  /// d) counts, whether or not the value differs.
  Nanoseconds next_switch(Nanoseconds t, Nanoseconds limit) const;
  /// True when every channel is a pass-through (no delay, no own sample time).
  bool transparent() const;

 private:
  /// Component `channel` of u_c(τ).
  double command_at(Nanoseconds tau, std::size_t channel) const;

  std::vector<CommandChannelParams> channels_;
  std::vector<double> initial_;
  Nanoseconds retention_ = 0;       // how far back of the latest push delivered() may look
  std::vector<Nanoseconds> times_;  // push instants, increasing
  std::vector<double> commands_;    // row-major [push][channel]
};

}  // namespace indisim::command_path
