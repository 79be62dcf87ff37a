// The batch result store DIR/results.sqlite (docs/reference/batches.md): one row per run, written
// once as the run finishes and never rewritten.
//
// SQLite in WAL mode with synchronous=FULL: a row whose insert returned survives a crash of this
// process or of the machine. Each row is one transaction over three tables:
//   runs(run_id PRIMARY KEY, seed, status, reason, steps, crashed, wall_time_s, startup_s, build,
//   command) run_values(run_id, position, key, value)    the varied key paths and their YAML values
//   run_metrics(run_id, position, name, value)  rms.total, rms.<sig>..., max_abs.<sig>... (NULL:
//   not finite)
//   run_diagnostics(run_id, position, name, value)  the controller's final diagnostic outputs,
//   "<name>_<unit>" (summary.json "controller"; not a results.csv column)
// and meta(key, value) holds the batch's identity (its file text, the varied keys) so that a resume
// can be checked against the batch file it continues. The primary key makes "exactly once" a
// database invariant: inserting a run index twice throws.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "orchestrator/run_status.hpp"

struct sqlite3;

namespace indisim::batch {

struct StoredRun {
  std::uint64_t run_id = 0;  // the run index
  std::uint64_t seed = 0;
  orchestrator::RunStatus status = orchestrator::RunStatus::failed;
  std::string reason;
  std::vector<std::pair<std::string, std::string>> varied;  // key path -> YAML value text
  std::int64_t steps = 0;
  bool crashed = false;
  std::vector<std::pair<std::string, double>> metrics;  // "rms.total", "rms.x", "max_abs.x", ...
  std::vector<std::pair<std::string, double>> diagnostics;  // "rate_lag_samples", ...
  double wall_time_s = 0;
  double startup_s = 0;
  std::string build;
  std::string command;
};

class ResultStore {
 public:
  static constexpr const char* kFileName = "results.sqlite";

  /// Opens or creates the store in `directory` (created when missing). Throws std::runtime_error.
  explicit ResultStore(const std::filesystem::path& directory);
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  /// True when `directory` holds a result store file.
  static bool exists(const std::filesystem::path& directory);
  /// Why the store file in `directory` cannot be continued ("" when it can): it is not an SQLite
  /// database (empty, another file), has no result store schema, or fails SQLite's integrity
  /// check (truncated, overwritten in the middle). Opens it read-only, so a damaged store is never
  /// overwritten.
  static std::string damage(const std::filesystem::path& directory);

  std::optional<std::string> meta(const std::string& key) const;
  void set_meta(const std::string& key, const std::string& value);
  /// The meta entries whose key starts with `prefix` ("build." for the build fingerprint).
  std::map<std::string, std::string> meta_with_prefix(const std::string& prefix) const;
  /// Run indices that have a row.
  std::set<std::uint64_t> indices() const;
  /// Commits one row durably, or nothing: throws, naming the file and the reason (a full disk:
  /// "database or disk is full (No space left on device)"), when it cannot, and when the run index
  /// already has a row.
  void insert(const StoredRun& run);
  /// Commits `runs` in one durable transaction, all or none (a merge of many rows pays one sync,
  /// not one per row). Throws when a run index already has a row.
  void insert_all(const std::vector<StoredRun>& runs);
  /// Every row, by run index.
  std::vector<StoredRun> rows() const;

 private:
  void execute(const std::string& sql) const;
  sqlite3* db_ = nullptr;
};

/// The CSV columns in their documented order (docs/reference/batches.md): run_id, seed, status,
/// reason, the varied keys, steps, crashed, rms.total, rms.<sig>..., max_abs.<sig>..., wall_time_s,
/// startup_s, build, command. Metric columns are the union over the rows, in first-seen order
/// within their group.
std::vector<std::string> csv_columns(const std::vector<StoredRun>& rows,
                                     const std::vector<std::string>& varied_keys);
/// Writes DIR/results.csv from the rows (RFC 4180 quoting; doubles in shortest round-trip form; an
/// empty cell for a metric a run does not have).
void write_results_csv(const std::vector<StoredRun>& rows,
                       const std::vector<std::string>& varied_keys,
                       const std::filesystem::path& file);

}  // namespace indisim::batch
