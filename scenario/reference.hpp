// Reference signals: pure functions of the scenario's `reference` block and time
// (docs/reference/scenarios.md "reference"). The controller node evaluates them itself and the
// orchestrator evaluates the same code for scoring, so neither waits on the other.
//
// Block `reference`, in one of two forms:
//   single signal: reference: { signal: x, type: step, t_step_s: 0, value: 1 }
//                  (signal defaults to the model's first truth signal)
//   several:       reference: { phi: { type: multistep_3211, ... }, theta: {...},
//                               beta: { type: constant } }
// Shapes (`type`), all values in the signal's unit, times in s:
//   constant        value (default 0)
//   step            initial (0), value (1), t_step_s (0): initial before t_step, value from it on
//   doublet         t_start_s, half_width_s, amplitude: +A on [t0, t0+w), -A on [t0+w, t0+2w),
//                   else 0; repeats (1), gap_s (0) and alternate_sign (false) repeat it (doublets
//                   and 3211s)
//   multistep_3211  t_start_s, unit_s (Δt), amplitude, repeats (1), gap_s (0): +A for 3Δt, -A for
//                   2Δt, +A for Δt, -A for Δt (a 3211 maneuver), repeated with gap_s between
//                   the repeats
//   smooth_doublet  t_start_s, half_width_s, amplitude, rise_s: a doublet whose edges are cosine
//                   ramps of duration rise_s (smooth pitch-rate doublets, seed 002 Fig. 2)
//   setpoints       times_s [t_1 < t_2 < ...] (s, >= 0) and values [v_1, v_2, ...] (as many):
//                   initial (default 0) before t_1, v_j from t_j on; time_constant_s tau (>= 0,
//                   default 0) smooths the steps by a first-order filter started at rest on
//                   `initial`: initial + sum_j (v_j - v_j-1)(1 - exp(-(t - t_j)/tau)) for t >= t_j
//                   (seed 001 VIII.A: set points every 3 s through a 1 s filter)
// Every shape also takes `relative_to_initial` (default false): when true, the signal's initial
// truth (the trimmed value at t = 0, itself a pure function of the scenario) is added, so a pitch
// maneuver is flown about the trim attitude instead of about zero.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "common/config.hpp"
#include "common/signals.hpp"
#include "common/time.hpp"

namespace indisim::scenario {

struct ReferenceShape {
  enum class Kind { constant, step, doublet, multistep_3211, smooth_doublet, setpoints };
  Kind kind = Kind::constant;
  double value = 0;         // constant / step final value
  double initial = 0;       // step initial value
  double t_start_s = 0;     // s (t_step_s for a step)
  double half_width_s = 1;  // s
  double unit_s = 1;        // s, Δt of a 3211
  double amplitude = 0;
  int repeats = 1;
  double gap_s = 0;     // s
  double rise_s = 0.1;  // s
  bool relative_to_initial = false;
  bool alternate_sign = false;
  std::vector<double> times_s;  // setpoints: s, ascending
  std::vector<double> values;   // setpoints: one per time
  double time_constant_s = 0;   // s, setpoints smoothing (0: steps)

  double value_at(double t_s) const;
};

class ReferenceGenerator {
 public:
  /// Reads the `reference` block; signals must be truth signals of the model. `initial_truth` is
  /// the model's truth at t = 0 (truth-layout order), for shapes relative to it.
  ReferenceGenerator(const config::ParamReader& block, const SignalLayout& truth,
                     std::span<const double> initial_truth);

  const SignalLayout& signals() const { return signals_; }
  /// Reference values at t, in signals() order.
  void evaluate(Nanoseconds t, std::span<double> out) const;

 private:
  SignalLayout signals_;
  std::vector<ReferenceShape> shapes_;
  std::vector<double> offsets_;
};

}  // namespace indisim::scenario
