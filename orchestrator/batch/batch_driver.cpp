#include "orchestrator/batch/batch_driver.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "common/dds/node_support.hpp"
#include "common/output_file.hpp"
#include "common/random.hpp"
#include "orchestrator/batch/batch_spec.hpp"
#include "orchestrator/batch/lane.hpp"
#include "orchestrator/batch/progress.hpp"
#include "orchestrator/batch/report.hpp"
#include "orchestrator/batch/result_store.hpp"
#include "orchestrator/batch/run_resolution.hpp"
#include "orchestrator/batch/shard.hpp"
#include "orchestrator/batch/worker_pool.hpp"
#include "orchestrator/build_info.hpp"
#include "orchestrator/exit_codes.hpp"
#include "orchestrator/process_supervisor.hpp"

namespace indisim::batch {
namespace fs = std::filesystem;
using orchestrator::RunStatus;

namespace {

// Consecutive restarts of a lane for dead children, without a completed run between them, after
// which the lane counts as failing; when every lane fails, the batch stops.
constexpr int kLaneDeathLimit = 3;

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) out += line + "\n";
  return out;
}

// What validating the shard's runs leaves: the scenario of its first run (metric units, and its
// warnings are printed), the longest heartbeat timeout among them (the lanes' lease) and a hash
// of each run's resolved text. No other scenario is kept (about 80 kB each, 800 MB for 10^4
// runs): each is resolved again when its run is submitted, and its hash says that it is still
// the one validated.
struct Validated {
  std::shared_ptr<scenario::Scenario> first;
  double heartbeat_s = 0;
  std::vector<std::size_t> text_hashes;  // by run index (0 for those of other shards)
};

// Every run of the shard, validated before anything starts.
Validated validate_runs(const BatchSpec& spec, const std::vector<RunPoint>& points,
                        const ShardSelection& shard) {
  Validated validated;
  validated.text_hashes.resize(points.size());
  for (const auto& point : points) {
    if (!shard.contains(point.index)) continue;
    auto s = resolve_named(spec, point);
    validated.heartbeat_s = std::max(validated.heartbeat_s, s->timeouts.heartbeat_s);
    validated.text_hashes[point.index] = scenario_text_hash(*s);
    if (point.index == shard.index) {
      for (const auto& warning : s->warnings) std::cerr << "indisim: warning: " << warning << "\n";
      validated.first = std::move(s);
    }
  }
  return validated;
}

StoredRun stored_row(const BatchSpec& spec, const RunPoint& point,
                     const orchestrator::RunResult& result, const std::string& build) {
  StoredRun row;
  row.run_id = point.index;
  row.seed = point.seed;
  row.status = result.status;
  row.reason = result.reason;
  row.varied = point.varied;
  row.steps = result.steps;
  row.crashed = result.crashed;
  for (const auto& [name, value] : result.rms) {
    if (name == "total")
      row.metrics.insert(row.metrics.begin(), {"rms.total", value});
    else
      row.metrics.emplace_back("rms." + name, value);
  }
  for (const auto& [name, value] : result.max_abs)
    row.metrics.emplace_back("max_abs." + name, value);
  row.diagnostics = result.controller;
  row.wall_time_s = result.wall_time_s;
  row.startup_s = result.startup_s;
  row.build = build;
  row.command = run_command_line(spec, point);
  return row;
}

// The first `request.workers` free workers, or why they were not found (empty: found).
std::string find_workers(const BatchRequest& request, std::unique_ptr<WorkerPool>& pool,
                         std::vector<WorkerPool::Worker>& workers,
                         const std::atomic<int>& interrupt_signal) {
  if (request.workers == 0) return "";
  pool = std::make_unique<WorkerPool>(request.domain, dds::draw_session_id());
  workers = pool->wait_for(request.workers, request.workers_timeout_s,
                           [&] { return interrupt_signal != 0; });
  if (interrupt_signal != 0 || static_cast<int>(workers.size()) >= request.workers) return "";
  std::ostringstream why;
  why << "found " << workers.size() << " of " << request.workers << " free workers on domain "
      << request.domain << " within " << request.workers_timeout_s
      << " s: is `indisim node worker` running there with the same --domain and discovery option "
         "(--peers or --discovery-server)?";
  return why.str();
}

// "<metric>\t<unit>" per metric a run of `s` stores: rms.<sig> and max_abs.<sig> in the signal's
// unit, rms.total in that of the score signals when they share one (else none).
std::vector<std::string> metric_units(const scenario::Scenario& s) {
  std::vector<std::string> lines;
  std::string total_unit;
  for (std::size_t i = 0; i < s.score_signals.size(); ++i) {
    const std::string& unit =
        s.facts.references[s.facts.references.index(s.score_signals[i])].unit_suffix;
    if (i == 0) total_unit = unit;
    if (unit != total_unit) total_unit.clear();
  }
  lines.push_back("rms.total\t" + total_unit);
  for (const auto& signal : s.facts.references)
    lines.push_back("rms." + signal.name + "\t" + signal.unit_suffix);
  for (const auto& signal : s.facts.truth)
    lines.push_back("max_abs." + signal.name + "\t" + signal.unit_suffix);
  return lines;
}

// Records the batch in a new store (with the metrics' units from `first`, one of its runs); a
// store of another batch file is refused (false).
bool open_store(ResultStore& store, const BatchSpec& spec, const scenario::Scenario* first) {
  if (const auto text = store.meta("batch_file")) return *text == spec.text;
  std::vector<std::string> sweep_keys;
  for (const auto& axis : spec.sweep) sweep_keys.push_back(axis.key);
  store.set_meta("batch_file", spec.text);
  store.set_meta("varied_keys", join_lines(spec.varied_keys()));
  store.set_meta("sweep_keys", join_lines(sweep_keys));
  store.set_meta("run_count", std::to_string(spec.run_count()));
  if (first != nullptr) store.set_meta("metric_units", join_lines(metric_units(*first)));
  for (const auto& [name, value] : build_info().fields()) store.set_meta("build." + name, value);
  return true;
}

// The lanes: the local ones, then every lane of each worker, no more than the pending runs need.
std::vector<std::unique_ptr<Lane>> make_lanes(const BatchRequest& request, WorkerPool* pool,
                                              const std::vector<WorkerPool::Worker>& workers,
                                              std::size_t pending, const fs::path& logs) {
  const LaneMode mode =
      request.lane_mode == "inprocess" ? LaneMode::inprocess : LaneMode::processes;
  std::vector<std::unique_ptr<LaneHost>> hosts;
  for (int i = 0; i < request.lanes; ++i) {
    hosts.push_back(std::make_unique<LocalHost>(i, request.domain, logs, mode, request.batch_file));
  }
  for (const auto& worker : workers) {
    for (int slot = 0; slot < worker.lanes; ++slot)
      hosts.push_back(std::make_unique<RemoteHost>(*pool, worker, slot));
  }
  const auto needed = (pending + request.runs_per_lane - 1) / request.runs_per_lane;
  hosts.resize(std::min(hosts.size(), needed));
  std::vector<std::unique_ptr<Lane>> lanes;
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    lanes.push_back(std::make_unique<Lane>(static_cast<int>(i),
                                           LaneOptions{request.domain, request.runs_per_lane, mode},
                                           std::move(hosts[i])));
  }
  return lanes;
}

// Runs the pending runs over the lanes, storing the results of each pass over them together;
// returns false when the batch stopped early because every lane keeps losing its components.
class BatchRunner {
 public:
  BatchRunner(const BatchRequest& request, const BatchSpec& spec,
              const std::vector<RunPoint>& points, const std::vector<std::size_t>& text_hashes,
              ResultStore& store, const fs::path& out_dir)
      : request_(request),
        spec_(spec),
        points_(points),
        text_hashes_(text_hashes),
        store_(store),
        out_dir_(out_dir),
        build_(build_info().executable) {}

  bool run(std::vector<std::unique_ptr<Lane>>& lanes, std::deque<std::uint64_t>& pending,
           ProgressLine& progress, std::uint64_t& done, std::uint64_t& failed,
           const std::atomic<int>& interrupt_signal) {
    std::size_t active = 0;
    while ((!pending.empty() || active > 0) && interrupt_signal == 0) {
      for (auto& lane : lanes) {
        if (!submit(*lane, pending)) return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      active = 0;
      bool all_failing = true;
      std::vector<EndedRun> ended;
      for (auto& lane : lanes) {
        for (auto& run : lane->poll()) ended.push_back(std::move(run));
        active += lane->active();
        all_failing = all_failing && (lane->retired() || lane->death_streak() >= kLaneDeathLimit);
      }
      const std::size_t stored = store(ended);
      done += stored;
      for (std::size_t i = 0; i < stored; ++i)
        failed += ended[i].result.status != RunStatus::completed;
      if (stored < ended.size()) return false;
      progress.update(done, failed);
      if (all_failing) {
        std::cerr << "\nindisim: every lane lost a component " << kLaneDeathLimit
                  << " times in a row without completing a run, or lost its worker: stopping the "
                     "batch (see "
                  << (out_dir_ / "logs").string() << ")\n";
        return false;
      }
    }
    return true;
  }

  /// Why the batch stopped because an output could not be written ("" when it did not).
  const std::string& output_failure() const { return output_failure_; }

 private:
  fs::path trace_dir(std::uint64_t index) const {
    return out_dir_ / "traces" / std::to_string(index);
  }

  // False (the batch stops) when a run's trace directory cannot be made.
  bool submit(Lane& lane, std::deque<std::uint64_t>& pending) {
    while (!pending.empty() && lane.accepts()) {
      const std::uint64_t index = pending.front();
      fs::path trace;
      if (request_.keep_traces != "none") {
        std::error_code error;
        fs::create_directories(trace_dir(index), error);
        if (error) {
          output_failure_ = "run " + std::to_string(index) + " could not start: cannot create " +
                            trace_dir(index).string() + ": " + error.message();
          spdlog::error("{}", output_failure_);
          return false;
        }
        trace = trace_dir(index) / "trace.csv";
      }
      pending.pop_front();
      const RunPoint& point = points_[index];
      const std::size_t text_hash = text_hashes_[index];
      lane.submit(RunOrder{
          index, point.seed, text_hash,
          [this, &point, text_hash] { return resolve_validated(spec_, point, text_hash); }, trace});
    }
    return true;
  }

  // Stores the runs' rows last, after their kept files: a row stands for complete outputs, so a
  // run whose outputs could not be written has none and runs again with --resume. The rows of the
  // runs that ended together are one transaction: one sync of the store for them all (about 3 ms
  // on these VMs, so a commit per row would bound a batch near 300 runs per second). Returns how
  // many of `runs`, from the first, have their row; fewer than all (the batch stops) when an
  // output cannot be written: on a full disk every later run would fail as well.
  std::size_t store(const std::vector<EndedRun>& runs) {
    std::vector<StoredRun> rows;
    for (const auto& run : runs) {
      if (!keep_files(run)) break;
      rows.push_back(stored_row(spec_, points_[run.index], run.result, build_));
    }
    if (rows.empty()) return 0;
    try {
      store_.insert_all(rows);
    } catch (const std::exception& error) {
      std::string indices;
      for (const auto& row : rows)
        indices += (indices.empty() ? "" : ", ") + std::to_string(row.run_id);
      output_failure_ = "run " + indices + " could not be stored: " + error.what();
      spdlog::error("{}", output_failure_);
      return 0;
    }
    for (const auto& row : rows)
      spdlog::info("run {} {} {}", row.run_id, orchestrator::to_string(row.status), row.reason);
    return rows.size();
  }

  // Writes the run's summary.json or removes its trace, as --keep-traces says; false (the batch
  // stops) when that fails, or when the run's trace could not be written: a row would say the run
  // failed, and --resume would never run it again.
  bool keep_files(const EndedRun& run) {
    const std::uint64_t index = run.index;
    const orchestrator::RunResult& result = run.result;
    if (result.output_failed) {
      output_failure_ = "run " + std::to_string(index) + ": " + result.reason;
      spdlog::error("{}", output_failure_);
      return false;
    }
    try {
      if (request_.keep_traces == "failed" && result.status == RunStatus::completed) {
        fs::remove_all(trace_dir(index));
      } else if (request_.keep_traces != "none") {
        write_file_atomically(trace_dir(index) / "summary.json", run.summary_json);
      }
    } catch (const std::exception& error) {
      output_failure_ = "run " + std::to_string(index) + " could not be stored: " + error.what();
      spdlog::error("{}", output_failure_);
      return false;
    }
    return true;
  }

  const BatchRequest& request_;
  const BatchSpec& spec_;
  const std::vector<RunPoint>& points_;
  const std::vector<std::size_t>& text_hashes_;
  ResultStore& store_;
  fs::path out_dir_;
  std::string build_;
  std::string output_failure_;
};

}  // namespace

int execute_batch(BatchRequest request, const std::atomic<int>& interrupt_signal) {
  if (request.lanes < 0) {
    request.lanes = request.workers > 0
                        ? 0
                        : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  if (request.lanes == 0 && request.workers == 0) {
    std::cerr << "indisim: --lanes 0 leaves no lane: give --workers W or at least one lane\n";
    return kExitUsage;
  }
  if (request.lane_mode == "inprocess" && request.workers > 0) {
    // A worker starts the processes of its lanes from a lane request, which names no lane mode.
    std::cerr << "indisim: --lane-mode inprocess runs local lanes only: leave out --workers, or "
                 "use --lane-mode processes with them\n";
    return kExitUsage;
  }
  const BatchSpec spec = load_batch_file(request.batch_file);
  const fs::path batch_out = request.out_dir.empty()
                                 ? fs::path("out") / fs::path(request.batch_file).stem()
                                 : fs::path(request.out_dir);
  const ShardSelection shard = parse_shard(request.shard);
  const fs::path out_dir = shard_directory(batch_out, shard);
  if (ResultStore::exists(out_dir) && !request.resume) {
    std::cerr
        << "indisim: " << out_dir.string()
        << " already holds a result store: continue it with --resume or choose another --out\n";
    return kExitUsage;
  }
  if (ResultStore::exists(out_dir)) {
    // Continuing a store that lost its contents would silently run every index again.
    if (const std::string why = ResultStore::damage(out_dir); !why.empty()) {
      std::cerr << "indisim: " << (out_dir / ResultStore::kFileName).string()
                << " is not a result store that can be continued (" << why
                << "); it is left as it is: restore it or choose another --out\n";
      return kExitUsage;
    }
  }
  const std::uint64_t total = spec.run_count();
  std::vector<RunPoint> points;
  points.reserve(total);
  for (std::uint64_t index = 0; index < total; ++index) points.push_back(spec.point(index));
  const Validated validated = validate_runs(spec, points, shard);
  if (request.slurm.enabled) {
    std::vector<std::string> shard_options{"--runs-per-lane", std::to_string(request.runs_per_lane),
                                           "--lane-mode",     request.lane_mode,
                                           "--keep-traces",   request.keep_traces};
    if (request.skip_plots) shard_options.push_back("--no-plots");
    return prepare_slurm_job(request.slurm, request.batch_file, total, batch_out, request.resume,
                             shard_options, request.domain);
  }

  orchestrator::clean_stale_shared_memory_at_start();
  // The lanes' participants serve every run of the shard: their lease fits the longest heartbeat
  // timeout among them (workers started by hand take theirs from their own environment).
  if (validated.first) dds::set_lease_for(validated.heartbeat_s);
  std::unique_ptr<WorkerPool> pool;
  std::vector<WorkerPool::Worker> workers;
  if (const auto missing = find_workers(request, pool, workers, interrupt_signal);
      !missing.empty()) {
    std::cerr << "indisim: " << missing << "\n";
    return kExitFailed;
  }
  if (interrupt_signal != 0) return kExitInterrupted;
  for (const auto& worker : workers) {
    std::printf("worker %08x on %s: %d lanes\n", worker.id, worker.host.c_str(), worker.lanes);
  }

  ResultStore store(out_dir);
  const bool fresh = !store.meta("batch_file");
  if (!open_store(store, spec, validated.first.get())) {
    std::cerr << "indisim: the result store in " << out_dir.string()
              << " belongs to another batch file\n";
    return kExitUsage;
  }
  if (fresh) record_shard(store, shard, request.batch_file);
  if (const auto mismatch = shard_mismatch(store, shard)) {
    std::cerr << "indisim: the result store in " << out_dir.string()
              << " is not this one: " << *mismatch << "\n";
    return kExitUsage;
  }
  const std::set<std::uint64_t> done_before = store.indices();
  std::deque<std::uint64_t> pending;
  for (const auto& point : points) {
    if (shard.contains(point.index) && !done_before.contains(point.index))
      pending.push_back(point.index);
  }

  fs::create_directories(out_dir / "logs");
  auto logger = spdlog::basic_logger_mt("batch", (out_dir / "logs" / "batch.log").string(), false);
  spdlog::set_default_logger(logger);
  spdlog::flush_every(std::chrono::seconds(1));
  spdlog::info("batch {}: {} runs, {} to do, {} local lanes ({}) + {} workers, {} runs per lane",
               request.batch_file, total, pending.size(), request.lanes, request.lane_mode,
               workers.size(), request.runs_per_lane);

  std::uint64_t done = done_before.size();
  std::uint64_t failed = 0;
  for (const auto& row : store.rows()) failed += row.status != RunStatus::completed;
  ProgressLine progress(stdout, shard.run_count(total), done);
  bool stopped_early = false;
  std::string output_failure;
  if (!pending.empty()) {
    auto lanes = make_lanes(request, pool.get(), workers, pending.size(), out_dir / "logs");
    BatchRunner runner(request, spec, points, validated.text_hashes, store, out_dir);
    stopped_early = !runner.run(lanes, pending, progress, done, failed, interrupt_signal);
    output_failure = runner.output_failure();
    // Runs still active (SIGINT, stop) get no row: --resume runs them again.
    for (auto& lane : lanes) lane->stop();
  }
  orchestrator::remove_orphan_ports_at_exit();
  progress.finish(done, failed);
  if (!output_failure.empty()) {
    // results.csv and the report would not fit either, and the store holds every row stored.
    std::cerr << "\nindisim: " << output_failure << "\nindisim: the batch stops with " << done
              << " of " << shard.run_count(total)
              << " runs stored; once the outputs can be written, continue it with --resume\n";
    spdlog::shutdown();
    return kExitFailed;
  }
  write_results_csv(store.rows(), spec.varied_keys(), out_dir / "results.csv");
  if (const auto warning =
          write_report(out_dir, request.skip_plots ? ReportPlots::skipped : ReportPlots::drawn);
      !warning.empty()) {
    std::cerr << "indisim: warning: " << warning << "\n";
  }
  std::printf("results in %s\n", (out_dir / "results.csv").string().c_str());
  spdlog::info("batch ended: {} of {} runs have a row, {} failed", done, shard.run_count(total),
               failed);
  spdlog::shutdown();
  if (interrupt_signal != 0) return kExitInterrupted;
  return !stopped_early && store.indices().size() == shard.run_count(total) ? kExitCompleted
                                                                            : kExitFailed;
}

}  // namespace indisim::batch
