// The result of one run: scoring (RMS tracking errors) and its JSON form
// (docs/reference/outputs.md, "summary.json").
//
// rms.<sig> = sqrt(mean over the rows flown of (ref − truth)²) for every signal with a reference;
// rms.total = sum of rms over the scenario's score signals (score.signals, default: every
// referenced signal; seed 000: phi + theta + beta in rad; the linear system: the sum over its
// states); max_abs.<sig> = max over the rows flown of |truth| for every truth signal;
// controller.<name>_<unit> = the final diagnostic outputs of the controller in charge (e.g.
// "controller": { "rate_lag_samples": 9 }); at_crash = the
// truth of the row that crashed.
#pragma once

#include <cmath>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/signals.hpp"
#include "common/time.hpp"
#include "orchestrator/run_status.hpp"

namespace indisim::orchestrator {

class Scorer {
 public:
  Scorer(const SignalLayout& truth, const SignalLayout& references,
         const std::vector<std::string>& score_signals);
  void add_row(std::span<const double> truth, std::span<const double> reference);
  std::int64_t rows() const { return rows_; }
  /// rms per referenced signal, in reference order.
  std::vector<double> rms() const;
  double total() const;
  const std::vector<double>& max_abs() const { return max_abs_; }

 private:
  std::vector<std::size_t> truth_of_reference_;
  std::vector<std::size_t> score_index_;  // indices into the reference list
  std::vector<double> squared_error_sum_;
  std::vector<double> max_abs_;
  std::int64_t rows_ = 0;
};

struct ComponentCounters {
  std::int64_t frames_in = 0;
  std::int64_t out_of_order = 0;
  std::int64_t foreign = 0;
  std::int64_t busy_ns = 0;  // wall time inside the component's library calls (RunTiming)
};

/// Where the wall time of a run went (summary.json "timing"): the wall time each component spent
/// inside its library calls, summed over the run (standby controllers under controller_s), and the
/// trace's copying and formatting. A measurement only: no number of the trace or the score
/// depends on it.
struct RunTiming {
  double plant_s = 0;
  double sensors_s = 0;
  double controller_s = 0;
  double trace_s = 0;
  /// The components ran one after another in one process (inprocess mode), so wall time over
  /// their sum says what delivery and bookkeeping cost (overhead_ratio); in processes mode they
  /// overlap and no such ratio exists.
  bool in_process = false;
  /// wall_time_s / (plant_s + sensors_s + controller_s) in process, else nullopt (also when
  /// nothing was measured).
  std::optional<double> overhead_ratio(double wall_time_s) const;
};

struct SwapRecord {
  double t_s = 0;
  std::int64_t step = 0;
  std::string to;
};

/// A controller hot-plugged into the run.
struct JoinRecord {
  std::string name;
  std::int64_t step = 0;   // the row at which it was ready
  std::string block_yaml;  // the block it runs, as YAML ("" when it did not say)
  std::string file;        // where the run records that block, relative to the run directory
};

/// A signal of the trace: its name, unit (as in column names) and trace column.
struct TraceSignal {
  std::string name;
  std::string unit;
  std::string column;
};

/// What the trace's columns are, so that a reader (indisim plot) needs no vehicle knowledge.
struct TraceSignals {
  std::vector<TraceSignal> truth;                 // column <sig>_<unit>
  std::vector<TraceSignal> references;            // column <sig>_ref_<unit>
  std::vector<std::string> score;                 // score.signals
  std::vector<TraceSignal> actuators;             // column <act>_cmd_<unit>
  std::vector<std::pair<double, double>> ranges;  // per actuator its travel {min, max}
};

struct RunResult {
  RunStatus status = RunStatus::failed;
  std::string reason;
  std::string run_id;
  std::string scenario;
  std::uint64_t seed = 0;
  std::int64_t steps = 0;  // rows written
  double sim_time_s = 0;
  double wall_time_s = 0;
  double startup_s = 0;
  bool crashed = false;
  std::string crash_reason;
  // The truth at the row where the run crashed, keyed "<sig>_at_crash_<unit>" (e.g.
  // "V_wind_at_crash_m_s", seed 001's wind speed at the loss of control); empty without a crash.
  std::vector<std::pair<std::string, double>> at_crash;
  std::vector<std::pair<std::string, double>> rms;      // signal -> rms, then "total"
  std::vector<std::pair<std::string, double>> max_abs;  // signal -> max |truth|
  // The diagnostic outputs (controller/controller.hpp) of the controller in charge at the last row
  // written, "<name>_<unit>" -> value in that unit; empty when it declares none.
  std::vector<std::pair<std::string, double>> controller;
  std::vector<SwapRecord> swaps;
  std::vector<JoinRecord> joins;  // controllers hot-plugged mid-run
  TraceSignals signals;
  /// Components whose heartbeat fell silent (a hang): their processes are killed at once. Not in
  /// summary.json (the reason names them).
  std::vector<std::string> unresponsive;
  /// The run's trace could not be written (OutputError, e.g. a full disk): the failure says
  /// nothing about the scenario, so a batch stores no row for it. Not in summary.json.
  bool output_failed = false;
  std::map<std::string, std::string> standbys;        // standby -> "shadowing" | "not ready" ...
  std::map<std::string, ComponentCounters> lockstep;  // component -> counters
  RunTiming timing;
  std::vector<std::string> warnings;

  std::string to_json() const;
};

/// JSON number (shortest round trip) or null when not finite.
std::string json_number(double value);
std::string json_string(const std::string& text);

}  // namespace indisim::orchestrator
