// Helpers of the batch integration tests: write a batch of the linear demo, run `indisim batch`,
// read results.csv without the columns that differ between invocations.
#pragma once

#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "../integration/indisim_process.hpp"
#include "orchestrator/batch/result_store.hpp"

namespace indisim::test {

using Row = std::map<std::string, std::string>;

// Columns that legitimately differ between invocations (timing, the build).
inline const std::set<std::string> kVolatile{"wall_time_s", "startup_s", "build"};

// results.csv without the volatile columns, keyed by run_id.
inline std::map<std::string, Row> stable_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto header = split_csv_line(line);
  std::map<std::string, Row> rows;
  while (std::getline(in, line)) {
    const auto fields = split_csv_line(line);
    Row row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) {
      if (!kVolatile.contains(header[i])) row[header[i]] = fields[i];
    }
    rows[row["run_id"]] = row;
  }
  return rows;
}

// Polls `condition` every 10 ms until it holds (true) or `timeout_s` passed (its last value).
inline bool wait_until(const std::function<bool()>& condition, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return condition();
}

// A DDS domain of this test process alone: other tests' workers never answer its batches.
inline int own_domain() {
  return 100 + getpid() % 100;
}

inline std::size_t stored_rows(const fs::path& dir) {
  if (!batch::ResultStore::exists(dir)) return 0;
  return batch::ResultStore(dir).indices().size();
}

// A batch of the linear demo (seed 000 section III) in `dir`: 5 gains x `samples` Monte Carlo
// samples of the actuator bandwidth and the sensor noise (so every run's seed matters);
// `extra_set`: more "KEY: VALUE" entries of its `set`.
inline fs::path write_batch(const fs::path& dir, int samples, double duration_s,
                            const std::string& extra_set = "") {
  const fs::path file = dir / "batch.yaml";
  std::ofstream(file) << "base: " << scenario_path("linear_siso") << "\n"
                      << "seed: 7\n"
                      << "set: { duration_s: " << duration_s
                      << (extra_set.empty() ? "" : ", " + extra_set) << " }\n"
                      << "sweep: { controller.K_x: [3, 5, 7, 9, 12] }\n"
                      << "monte_carlo:\n  samples: " << samples << "\n"
                      << "  vary: { plant.actuator.K_u: { uniform: [10.0, 16.0] },"
                      << " sensors.x.noise_variance: { uniform: [0.0, 1.0e-4] } }\n";
  return file;
}

inline Completed run_batch(const fs::path& batch_file, const fs::path& out,
                           const std::vector<std::string>& extra, const fs::path& log_dir,
                           double timeout_s = 300) {
  fs::create_directories(log_dir);
  // The report's tables only: its plots cost about a second and a half of CPU per batch, and
  // Report.* draws them.
  std::vector<std::string> arguments{"batch", batch_file.string(), "--out", out.string(),
                                     "--no-plots"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return run_indisim(arguments, log_dir, timeout_s);
}

}  // namespace indisim::test
