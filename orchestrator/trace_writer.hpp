// trace.csv (docs/reference/outputs.md): row k holds the truth, measurement and reference at t_k
// and the command computed at t_k and held on [t_k, t_k+1). Column `t` is printed exactly from ns
// with 9 decimals; then <sig> (truth), <sig>_ref, <sig>_meas, <sig>_stale, <act>_cmd, each with its
// unit appended where it has one; when the scenario asks for them (trace.diagnostics), one column
// per diagnostic output of the main controller, named by its key; `in_charge`, the name of the
// controller whose command the row holds; and per standby NAME its own command, <act>_cmd@NAME.
// Doubles in shortest round-trip form. Rows are streamed: memory does not grow with the run.
//
// Formatting a row (about 70 doubles in shortest form) costs more than a Citation control step's
// integration, so it runs on a thread of its own: write_row copies the values into a block, full
// blocks go to the formatter thread, and the simulation thread never waits for text or disk unless
// the formatter falls `kQueuedBlocks` blocks behind. The file's bytes are those of formatting in
// order.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "common/output_file.hpp"
#include "common/signals.hpp"
#include "common/time.hpp"

namespace indisim::orchestrator {

class TraceWriter {
 public:
  TraceWriter(const std::filesystem::path& file, const SignalLayout& truth,
              const SignalLayout& references, const SignalLayout& measured,
              const SignalLayout& actuators, const std::vector<std::string>& diagnostics = {},
              const std::vector<std::string>& standbys = {});
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  /// Queues one row; throws once a write of the file has failed (a full disk): the run learns
  /// it when it happens, not only at close(). `standby_commands`: the standbys' commands, standby
  /// by standby in the constructor's order.
  void write_row(Nanoseconds t, std::span<const double> truth, std::span<const double> reference,
                 std::span<const double> measured, std::span<const std::uint8_t> stale,
                 std::span<const double> command, std::span<const double> diagnostics,
                 const std::string& in_charge, std::span<const double> standby_commands);
  /// Formats what is queued, flushes, closes and renames the file into place (it is written
  /// under a temporary name until then); throws with the path and the system's reason when it
  /// could not be written completely, and the trace is then removed.
  void close();
  /// Wall time spent on the trace: copying rows in write_row() and formatting and writing them on
  /// the formatter thread, s (summary.json timing.trace_s). Complete once close() returned.
  double busy_s() const { return ns_to_seconds(queueing_ns_ + formatting_ns_); }

 private:
  // Rows as written: per row its time, then the doubles in column order, the stale flags and
  // the controller in charge.
  struct Block {
    std::vector<Nanoseconds> times;
    std::vector<double> values;
    std::vector<std::uint8_t> stale;
    std::vector<std::string> in_charge;
  };
  static constexpr std::size_t kRowsPerBlock = 64;
  static constexpr std::size_t kQueuedBlocks = 16;

  void hand_over_filling_block();
  void format_blocks();
  void format(const Block& block);
  void append(double value);

  std::unique_ptr<OutputFile> file_;  // null once closed
  std::atomic<int> write_error_{0};   // errno of the first failed write (formatter thread)
  std::vector<char> buffer_;
  std::size_t command_columns_ = 0;  // between the stale flags and in_charge: commands, diagnostics
  std::size_t standby_columns_ = 0;  // after in_charge
  std::string line_;                 // formatter thread only
  std::int64_t formatting_ns_ = 0;   // formatter thread only (read once it has ended)
  std::int64_t queueing_ns_ = 0;     // simulation thread only

  Block filling_;  // simulation thread only
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Block> queued_;  // oldest first
  std::vector<Block> spare_;   // formatted blocks kept for reuse: no allocation per block
  bool closing_ = false;
  std::thread formatter_;
};

}  // namespace indisim::orchestrator
