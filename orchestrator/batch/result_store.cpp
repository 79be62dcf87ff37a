#include "orchestrator/batch/result_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/config.hpp"
#include "common/output_file.hpp"

namespace indisim::batch {
namespace fs = std::filesystem;

namespace {

// SQLite's message for the last failure on `db`, with the system's reason when a file operation
// failed ("database or disk is full (No space left on device)"), so that a full disk or an I/O
// error reads as one.
std::string last_error(sqlite3* db) {
  std::string message = sqlite3_errmsg(db);
  const int code = sqlite3_errcode(db);
  const int system_error = sqlite3_system_errno(db);
  if ((code == SQLITE_FULL || code == SQLITE_IOERR || code == SQLITE_CANTOPEN) && system_error != 0)
    message += std::string(" (") + std::strerror(system_error) + ")";
  return message;
}

// "result store FILE: MESSAGE": every failure names the file it concerns.
[[noreturn]] void fail_on(sqlite3* db, const std::string& message) {
  const char* file = sqlite3_db_filename(db, "main");
  throw std::runtime_error(std::string("result store ") + (file != nullptr ? file : "") + ": " +
                           message);
}

// A prepared statement that finalises itself; every step's result is checked.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) fail();
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t value) {
    return check(sqlite3_bind_int64(statement_, i, value));
  }
  Statement& bind(int i, double value) {
    return check(std::isfinite(value) ? sqlite3_bind_double(statement_, i, value)
                                      : sqlite3_bind_null(statement_, i));
  }
  Statement& bind(int i, const std::string& value) {
    return check(sqlite3_bind_text(statement_, i, value.c_str(), static_cast<int>(value.size()),
                                   SQLITE_TRANSIENT));
  }
  /// True while a row is available.
  bool step() {
    const int result = sqlite3_step(statement_);
    if (result == SQLITE_ROW) return true;
    if (result != SQLITE_DONE) fail();
    return false;
  }
  void reset() {
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(statement_, column); }
  double real(int column) const {
    return sqlite3_column_type(statement_, column) == SQLITE_NULL
               ? NAN
               : sqlite3_column_double(statement_, column);
  }
  std::string text(int column) const {
    const auto* bytes = sqlite3_column_text(statement_, column);
    return bytes == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(bytes));
  }

 private:
  Statement& check(int result) {
    if (result != SQLITE_OK) fail();
    return *this;
  }
  [[noreturn]] void fail() const { fail_on(db_, last_error(db_)); }
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

// While alive, the statements on `db` read one snapshot of the store: a read transaction (a
// savepoint, so that it also nests in a transaction already open). Released after the statements
// declared after it are finalised.
class ReadSnapshot {
 public:
  explicit ReadSnapshot(sqlite3* db) : db_(db) {
    if (sqlite3_exec(db_, "SAVEPOINT read_snapshot", nullptr, nullptr, nullptr) != SQLITE_OK)
      fail_on(db_, last_error(db_));
  }
  ~ReadSnapshot() { sqlite3_exec(db_, "RELEASE read_snapshot", nullptr, nullptr, nullptr); }
  ReadSnapshot(const ReadSnapshot&) = delete;
  ReadSnapshot& operator=(const ReadSnapshot&) = delete;

 private:
  sqlite3* db_;
};

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string csv_number(double value) {
  return std::isfinite(value) ? config::format_double(value) : "";
}

}  // namespace

bool ResultStore::exists(const fs::path& directory) {
  return fs::exists(directory / kFileName);
}

std::string ResultStore::damage(const fs::path& directory) {
  const std::string file = (directory / kFileName).string();
  std::error_code error;
  if (fs::file_size(file, error) == 0 || error) return "it is empty";
  sqlite3* db = nullptr;
  std::string why;
  // The first column of the first row of `sql`, or "" with `why` set.
  const auto first_value = [&](const char* sql) {
    sqlite3_stmt* query = nullptr;
    std::string value;
    if (sqlite3_prepare_v2(db, sql, -1, &query, nullptr) != SQLITE_OK ||
        sqlite3_step(query) != SQLITE_ROW) {
      why = last_error(db);
    } else if (const auto* text = sqlite3_column_text(query, 0); text != nullptr) {
      value = reinterpret_cast<const char*>(text);
    }
    sqlite3_finalize(query);
    return value;
  };
  if (sqlite3_open_v2(file.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    why = db != nullptr ? last_error(db) : "out of memory";
  } else {
    // A file that is no database fails here ("file is not a database"), not at open; a store cut
    // short or overwritten in the middle usually still has its schema on the first page and shows
    // only in the integrity check, which reads every page.
    const std::string tables =
        first_value("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'runs'");
    if (why.empty() && tables != "1") why = "it has no result store schema (no table runs)";
    if (why.empty()) {
      const std::string integrity = first_value("PRAGMA integrity_check(1)");
      if (why.empty() && integrity != "ok") {
        // Its first finding, on one line ("*** in database main ***\nPage 2: ...").
        std::string finding = integrity;
        std::replace(finding.begin(), finding.end(), '\n', ' ');
        why = "it fails the integrity check: " + finding;
      }
    }
  }
  sqlite3_close(db);
  return why;
}

ResultStore::ResultStore(const fs::path& directory) {
  fs::create_directories(directory);
  const std::string file = (directory / kFileName).string();
  if (sqlite3_open(file.c_str(), &db_) != SQLITE_OK) {
    const std::string message = db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw std::runtime_error("cannot open the result store " + file + ": " + message);
  }
  sqlite3_busy_timeout(db_, 5000);
  execute("PRAGMA journal_mode=WAL");
  execute("PRAGMA synchronous=FULL");
  execute(
      "CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
      "CREATE TABLE IF NOT EXISTS runs(run_id INTEGER PRIMARY KEY, seed INTEGER NOT NULL, status "
      "TEXT NOT NULL,"
      " reason TEXT NOT NULL, steps INTEGER NOT NULL, crashed INTEGER NOT NULL, wall_time_s REAL,"
      " startup_s REAL, build TEXT NOT NULL, command TEXT NOT NULL);"
      "CREATE TABLE IF NOT EXISTS run_values(run_id INTEGER NOT NULL, position INTEGER NOT NULL,"
      " key TEXT NOT NULL, value TEXT NOT NULL, PRIMARY KEY(run_id, position));"
      "CREATE TABLE IF NOT EXISTS run_metrics(run_id INTEGER NOT NULL, position INTEGER NOT NULL,"
      " name TEXT NOT NULL, value REAL, PRIMARY KEY(run_id, position));"
      "CREATE TABLE IF NOT EXISTS run_diagnostics(run_id INTEGER NOT NULL, position INTEGER NOT"
      " NULL, name TEXT NOT NULL, value REAL, PRIMARY KEY(run_id, position));");
}

ResultStore::~ResultStore() {
  sqlite3_close(db_);
}

void ResultStore::execute(const std::string& sql) const {
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK)
    fail_on(db_, last_error(db_));
}

std::optional<std::string> ResultStore::meta(const std::string& key) const {
  Statement query(db_, "SELECT value FROM meta WHERE key = ?");
  query.bind(1, key);
  if (!query.step()) return std::nullopt;
  return query.text(0);
}

void ResultStore::set_meta(const std::string& key, const std::string& value) {
  Statement insert(db_, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
  insert.bind(1, key).bind(2, value);
  insert.step();
}

std::map<std::string, std::string> ResultStore::meta_with_prefix(const std::string& prefix) const {
  std::map<std::string, std::string> out;
  Statement query(db_, "SELECT key, value FROM meta WHERE substr(key, 1, length(?1)) = ?1");
  query.bind(1, prefix);
  while (query.step()) out.emplace(query.text(0), query.text(1));
  return out;
}

std::set<std::uint64_t> ResultStore::indices() const {
  std::set<std::uint64_t> out;
  Statement query(db_, "SELECT run_id FROM runs");
  while (query.step()) out.insert(static_cast<std::uint64_t>(query.integer(0)));
  return out;
}

void ResultStore::insert(const StoredRun& run) {
  // A savepoint: its own transaction, or part of insert_all's.
  execute("SAVEPOINT insert_run");
  try {
    const auto id = static_cast<std::int64_t>(run.run_id);
    Statement row(db_,
                  "INSERT INTO runs(run_id, seed, status, reason, steps, crashed, wall_time_s, "
                  "startup_s, build,"
                  " command) VALUES(?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    row.bind(1, id)
        .bind(2, static_cast<std::int64_t>(run.seed))
        .bind(3, std::string(orchestrator::to_string(run.status)))
        .bind(4, run.reason);
    row.bind(5, run.steps)
        .bind(6, std::int64_t{run.crashed})
        .bind(7, run.wall_time_s)
        .bind(8, run.startup_s);
    row.bind(9, run.build).bind(10, run.command);
    row.step();
    // One row per (run, position) in a key/value side table, in the order the batch defines.
    const auto insert_pairs = [&](const char* sql, const auto& pairs) {
      Statement statement(db_, sql);
      for (std::size_t i = 0; i < pairs.size(); ++i) {
        statement.bind(1, id)
            .bind(2, static_cast<std::int64_t>(i))
            .bind(3, pairs[i].first)
            .bind(4, pairs[i].second);
        statement.step();
        statement.reset();
      }
    };
    insert_pairs("INSERT INTO run_values(run_id, position, key, value) VALUES(?, ?, ?, ?)",
                 run.varied);
    insert_pairs("INSERT INTO run_metrics(run_id, position, name, value) VALUES(?, ?, ?, ?)",
                 run.metrics);
    insert_pairs("INSERT INTO run_diagnostics(run_id, position, name, value) VALUES(?, ?, ?, ?)",
                 run.diagnostics);
    // The commit of a row of its own: where a full disk shows (the WAL grows only now).
    execute("RELEASE insert_run");
  } catch (...) {
    // After SQLITE_FULL or an I/O error SQLite may have rolled the whole transaction back
    // already, savepoint included: then there is nothing left to undo, and the error to report is
    // the one caught, not that of a rollback.
    if (sqlite3_get_autocommit(db_) == 0) {
      sqlite3_exec(db_, "ROLLBACK TO insert_run; RELEASE insert_run", nullptr, nullptr, nullptr);
    }
    throw;
  }
}

void ResultStore::insert_all(const std::vector<StoredRun>& runs) {
  execute("BEGIN IMMEDIATE");
  try {
    for (const auto& run : runs) insert(run);
  } catch (...) {
    if (sqlite3_get_autocommit(db_) == 0) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  execute("COMMIT");
}

std::vector<StoredRun> ResultStore::rows() const {
  // The four queries see the same rows: each on its own would also see the rows another
  // connection (a batch running meanwhile) committed after the one before, values of a run it did
  // not return.
  const ReadSnapshot snapshot(db_);
  std::vector<StoredRun> out;
  std::map<std::int64_t, std::size_t> position_of;
  Statement runs(
      db_,
      "SELECT run_id, seed, status, reason, steps, crashed, wall_time_s, startup_s, build, command"
      " FROM runs ORDER BY run_id");
  while (runs.step()) {
    StoredRun run;
    run.run_id = static_cast<std::uint64_t>(runs.integer(0));
    run.seed = static_cast<std::uint64_t>(runs.integer(1));
    run.status =
        orchestrator::run_status_named(runs.text(2)).value_or(orchestrator::RunStatus::failed);
    run.reason = runs.text(3);
    run.steps = runs.integer(4);
    run.crashed = runs.integer(5) != 0;
    run.wall_time_s = runs.real(6);
    run.startup_s = runs.real(7);
    run.build = runs.text(8);
    run.command = runs.text(9);
    position_of[runs.integer(0)] = out.size();
    out.push_back(std::move(run));
  }
  Statement values(db_, "SELECT run_id, key, value FROM run_values ORDER BY run_id, position");
  while (values.step())
    out[position_of.at(values.integer(0))].varied.emplace_back(values.text(1), values.text(2));
  Statement metrics(db_, "SELECT run_id, name, value FROM run_metrics ORDER BY run_id, position");
  while (metrics.step())
    out[position_of.at(metrics.integer(0))].metrics.emplace_back(metrics.text(1), metrics.real(2));
  Statement diagnostics(
      db_, "SELECT run_id, name, value FROM run_diagnostics ORDER BY run_id, position");
  while (diagnostics.step()) {
    out[position_of.at(diagnostics.integer(0))].diagnostics.emplace_back(diagnostics.text(1),
                                                                         diagnostics.real(2));
  }
  return out;
}

std::vector<std::string> csv_columns(const std::vector<StoredRun>& rows,
                                     const std::vector<std::string>& varied_keys) {
  std::vector<std::string> columns{"run_id", "seed", "status", "reason"};
  columns.insert(columns.end(), varied_keys.begin(), varied_keys.end());
  columns.insert(columns.end(), {"steps", "crashed", "rms.total"});
  std::vector<std::string> rms, max_abs;
  auto add_unique = [](std::vector<std::string>& list, const std::string& name) {
    for (const auto& existing : list) {
      if (existing == name) return;
    }
    list.push_back(name);
  };
  for (const auto& row : rows) {
    for (const auto& [name, value] : row.metrics) {
      if (name == "rms.total") continue;
      add_unique(name.rfind("max_abs.", 0) == 0 ? max_abs : rms, name);
    }
  }
  columns.insert(columns.end(), rms.begin(), rms.end());
  columns.insert(columns.end(), max_abs.begin(), max_abs.end());
  columns.insert(columns.end(), {"wall_time_s", "startup_s", "build", "command"});
  return columns;
}

void write_results_csv(const std::vector<StoredRun>& rows,
                       const std::vector<std::string>& varied_keys, const fs::path& file) {
  const auto columns = csv_columns(rows, varied_keys);
  std::ostringstream out;
  {
    for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << csv_field(columns[i]);
    out << "\n";
    for (const auto& row : rows) {
      std::map<std::string, std::string> cells{
          {"run_id", std::to_string(row.run_id)},
          {"seed", std::to_string(row.seed)},
          {"status", std::string(orchestrator::to_string(row.status))},
          {"reason", row.reason},
          {"steps", std::to_string(row.steps)},
          {"crashed", row.crashed ? "true" : "false"},
          {"wall_time_s", csv_number(row.wall_time_s)},
          {"startup_s", csv_number(row.startup_s)},
          {"build", row.build},
          {"command", row.command}};
      for (const auto& [key, value] : row.varied) cells[key] = value;
      for (const auto& [name, value] : row.metrics) cells[name] = csv_number(value);
      for (std::size_t i = 0; i < columns.size(); ++i) {
        const auto found = cells.find(columns[i]);
        out << (i ? "," : "") << csv_field(found == cells.end() ? std::string() : found->second);
      }
      out << "\n";
    }
  }
  // Readers never see a half-written results.csv.
  write_file_atomically(file, out.str());
}

}  // namespace indisim::batch
