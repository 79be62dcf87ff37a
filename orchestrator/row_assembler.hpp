// Trace rows from the frames the orchestrator overhears (docs/reference/outputs.md "trace.csv"):
// row k holds the truth, the measurement and the reference at t_k and the command the controller in
// charge computed at t_k; rows are scored and written in step order as soon as their three frames
// are in, in whatever order those arrive.
//
// Frames wait in a window of slots from the next row on; the grant lookahead bounds how far ahead
// of the next row a frame can be. A frame outside the window, a second one for a step, or one whose
// size does not fit the run is refused (the caller counts it out of order).
// A row also records which controller was in charge and, for every standby the scenario declares,
// the command it computed for that step: a row waits for those too, except from a standby left out
// (not ready at the start, failed or silent), whose columns are NaN from then on.
// Each truth frame carries the command the plant applied over the period it ends: truth frame k+1
// must hold row k's command, or the trace would record another command than the plant integrated;
// complete() reports it (End::inconsistent).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common/swap_schedule.hpp"
#include "idl/ActuatorCommands.h"
#include "idl/MeasurementFrames.h"
#include "idl/TruthFrames.h"
#include "orchestrator/run_result.hpp"
#include "orchestrator/trace_writer.hpp"
#include "scenario/reference.hpp"
#include "scenario/scenario.hpp"

namespace indisim::orchestrator {

class RowAssembler {
 public:
  /// What complete() did.
  struct Outcome {
    enum class End { none, last_row, crashed, inconsistent };
    std::int64_t rows = 0;  // rows written by this call
    End end = End::none;    // the run is over: its last row, a crash row, or an inconsistency
    std::string reason;     // the crash reason or the inconsistency
    // End::crashed: the truth of the crash row, keyed "<sig>_at_crash_<unit>".
    std::vector<std::pair<std::string, double>> at_crash;
  };

  /// `trace_file` empty: no trace. `window`: slots from the next row on.
  RowAssembler(const scenario::Scenario& scenario, const std::filesystem::path& trace_file,
               std::size_t window);

  bool add_truth(const TruthFrame& frame);
  bool add_measurement(const MeasurementFrame& frame);
  /// A command computed by controller `from` while `in_charge` is in charge at its step; nullopt
  /// when the trace does not record it (neither in charge nor a standby it waits for).
  std::optional<bool> add_command(const std::string& from, const std::string& in_charge,
                                  const ActuatorCommand& command);
  /// Rows from next_row() on no longer wait for standby `name`'s commands; false when they did
  /// not wait for it already.
  bool leave_out(const std::string& name);
  /// Scores and writes every row whose frames are all in, in step order, until the run is over.
  Outcome complete();

  /// The next row to write (= rows written).
  std::int64_t next_row() const { return next_row_; }
  /// Which component's frame row next_row() waits for: "plant", "sensors", the controller in
  /// charge at that step or a standby.
  std::string waiting_for(const SwapSchedule& schedule) const;
  /// The diagnostic outputs that came with the command of the last row written.
  std::vector<std::pair<std::string, double>> last_diagnostics() const;
  const Scorer& scorer() const { return scorer_; }
  /// Formats what is queued and closes the trace; throws when it could not be written completely.
  void close_trace();
  /// The wall time spent on the trace (TraceWriter::busy_s), s; 0 without a trace.
  double trace_busy_s() const { return trace_ ? trace_->busy_s() : 0.0; }

 private:
  struct Slot {
    std::int64_t step = -1;
    bool has_truth = false, has_measurement = false, has_command = false;
    bool crashed = false;
    std::string crash_reason;
    std::string in_charge;
    std::vector<double> truth, measured, command, applied;
    std::vector<double> standby_commands;   // standby by standby, NaN until it came
    std::vector<std::uint8_t> has_standby;  // per standby
    std::vector<std::uint8_t> stale;
    std::vector<std::string> diagnostic_names;  // of the command's controller, "<name>_<unit>"
    std::vector<double> diagnostic_values;
  };
  Slot& slot(std::int64_t step) { return slots_[static_cast<std::size_t>(step) % slots_.size()]; }
  const Slot& slot(std::int64_t step) const {
    return slots_[static_cast<std::size_t>(step) % slots_.size()];
  }
  /// The slot of `step` when it is inside the window (emptied when it held an older step).
  Slot* slot_for(std::int64_t step);
  /// The index of standby `name` in scenario.facts.standby_controllers, or -1.
  std::ptrdiff_t standby_index(const std::string& name) const;
  /// The first standby whose command the slot still waits for, or -1.
  std::ptrdiff_t missing_standby(const Slot& s) const;

  const scenario::Scenario& scenario_;
  scenario::ReferenceGenerator reference_;
  Scorer scorer_;
  std::unique_ptr<TraceWriter> trace_;
  std::vector<Slot> slots_;
  std::vector<double> reference_values_;
  std::vector<double> diagnostic_values_;  // trace.diagnostics columns of the row being written
  std::vector<double> previous_command_;   // the command of row next_row - 1
  std::vector<std::uint8_t> recorded_;     // per standby: rows wait for its commands
  std::int64_t next_row_ = 0;
};

}  // namespace indisim::orchestrator
