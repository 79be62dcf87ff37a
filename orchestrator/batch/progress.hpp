// The batch progress line: runs done (of the total), failed, rate and ETA. On a terminal a bar with
// the percentage, rewritten in place; otherwise plain lines, at most one every `plain_interval_s`
// (and the last one), which a log file or a pipe keeps readable.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace indisim::batch {

class ProgressLine {
 public:
  /// `total` runs in the batch, `already` of them done before this invocation (resume).
  ProgressLine(std::FILE* out, std::uint64_t total, std::uint64_t already,
               double plain_interval_s = 5.0);
  /// Reports the counts (done includes failed); prints when due.
  void update(std::uint64_t done, std::uint64_t failed);
  /// Prints the final state and ends the line.
  void finish(std::uint64_t done, std::uint64_t failed);
  /// The text of the line (no control characters), for the counts at `elapsed_s` of this
  /// invocation.
  std::string text(std::uint64_t done, std::uint64_t failed, double elapsed_s) const;
  /// What a terminal shows for the same counts: "[####------] 40% 16/40 runs, 1 failed, 2.00
  /// runs/s, ETA 0:00:12", the bar `width` cells wide (cells and percentage rounded down, so 100%
  /// and a full bar mean every run is done).
  std::string bar(std::uint64_t done, std::uint64_t failed, double elapsed_s, int width = 30) const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Pace {
    double rate;      // runs/s of this invocation
    std::string eta;  // h:mm:ss, "--" before a rate is known
  };
  Pace pace(std::uint64_t done, double elapsed_s) const;
  std::string line(std::uint64_t done, std::uint64_t failed) const;
  std::FILE* out_;
  bool terminal_;
  std::uint64_t total_, already_;
  double plain_interval_s_;
  Clock::time_point started_ = Clock::now();
  Clock::time_point last_print_{};
};

}  // namespace indisim::batch
