// `indisim batch BATCH.yaml ...`: sweeps and Monte Carlo over lanes of processes, with a result
// store that loses nothing (DESIGN.md "Batches"; orchestrator/batch/ holds the parts).
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "common/random.hpp"
#include "orchestrator/batch/batch_spec.hpp"
#include "orchestrator/batch/lane.hpp"
#include "orchestrator/batch/progress.hpp"
#include "orchestrator/batch/report.hpp"
#include "orchestrator/batch/result_store.hpp"
#include "orchestrator/batch/worker_pool.hpp"
#include "orchestrator/cli/commands.hpp"
#include "orchestrator/scenario.hpp"

namespace indisim::cli {
namespace fs = std::filesystem;

namespace {

// Consecutive restarts of a lane for dead children, without a completed run between them, after
// which the lane counts as failing; when every lane fails, the batch stops.
constexpr int kLaneDeathLimit = 3;

struct BatchOptions {
  std::string batch_file;
  std::string out_dir;
  int lanes = -1;  // -1: the core count, or none with --workers
  int workers = 0;
  double workers_timeout_s = 30;
  int runs_per_lane = 1;
  bool resume = false;
  std::string keep_traces = "failed";
  int domain = 0;
};

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& line : lines) out += line + "\n";
  return out;
}

// The build fingerprint: a hash of this executable's bytes, so rows of different builds never pass
// as one another.
std::string build_fingerprint() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx",
                static_cast<unsigned long long>(hash_name(bytes.str())));
  return text;
}

// The scenario of one run exactly as `indisim run` resolves it (overrides, seed recorded in the
// text).
std::shared_ptr<orchestrator::Scenario> resolve_run(const batch::BatchSpec& spec,
                                                    const batch::RunPoint& point) {
  config::LoadContext context;
  const YAML::Node root = orchestrator::resolve_scenario_file(spec.base, point.overrides, context);
  auto scenario = std::make_shared<orchestrator::Scenario>(
      orchestrator::load_scenario(root, context, static_cast<std::int64_t>(point.seed)));
  YAML::Node resolved = YAML::Clone(scenario->root);
  resolved["seed"] = scenario->seed;
  scenario->root = resolved;
  scenario->text = orchestrator::emit_yaml(resolved);
  return scenario;
}

batch::StoredRun stored_row(const batch::BatchSpec& spec, const batch::RunPoint& point,
                            const orchestrator::RunResult& result, const std::string& build) {
  batch::StoredRun row;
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
  row.command = batch::run_command_line(spec, point);
  return row;
}

int execute_batch(BatchOptions options) {
  if (options.lanes < 0) {
    options.lanes = options.workers > 0
                        ? 0
                        : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  if (options.lanes == 0 && options.workers == 0) {
    std::cerr << "indisim: --lanes 0 leaves no lane: give --workers W or at least one lane\n";
    return kExitUsage;
  }
  const batch::BatchSpec spec = batch::load_batch_file(options.batch_file);
  const fs::path out_dir = options.out_dir.empty()
                               ? fs::path("out") / fs::path(options.batch_file).stem()
                               : fs::path(options.out_dir);
  if (batch::ResultStore::exists(out_dir) && !options.resume) {
    std::cerr
        << "indisim: " << out_dir.string()
        << " already holds a result store: continue it with --resume or choose another --out\n";
    return kExitUsage;
  }
  // Every run's configuration is validated before anything starts.
  const std::uint64_t total = spec.run_count();
  std::vector<batch::RunPoint> points;
  points.reserve(total);
  for (std::uint64_t index = 0; index < total; ++index) points.push_back(spec.point(index));

  std::map<std::uint64_t, std::shared_ptr<orchestrator::Scenario>> scenarios;
  for (const auto& point : points) {
    auto scenario = resolve_run(spec, point);
    if (point.index == 0) {
      for (const auto& warning : scenario->warnings)
        std::cerr << "indisim: warning: " << warning << "\n";
    }
    scenarios[point.index] = std::move(scenario);
  }

  // Lanes on other hosts: the first `workers` free workers found, with every lane they offer.
  install_interrupt_handlers();
  std::unique_ptr<batch::WorkerPool> pool;
  std::vector<batch::WorkerPool::Worker> workers;
  if (options.workers > 0) {
    pool = std::make_unique<batch::WorkerPool>(options.domain, dds::draw_session_id());
    workers = pool->wait_for(options.workers, options.workers_timeout_s,
                             [] { return interrupt_signal != 0; });
    if (interrupt_signal != 0) return kExitInterrupted;
    if (static_cast<int>(workers.size()) < options.workers) {
      std::cerr << "indisim: found " << workers.size() << " of " << options.workers
                << " free workers on domain " << options.domain << " within "
                << options.workers_timeout_s
                << " s: is `indisim node worker` running there with the same --domain and "
                   "discovery option (--peers or --discovery-server)?\n";
      return kExitFailed;
    }
    for (const auto& worker : workers) {
      std::printf("worker %08x on %s: %d lanes\n", worker.id, worker.host.c_str(), worker.lanes);
    }
  }

  batch::ResultStore store(out_dir);
  const auto varied_keys = spec.varied_keys();
  if (const auto text = store.meta("batch_file")) {
    if (*text != spec.text) {
      std::cerr << "indisim: the result store in " << out_dir.string()
                << " belongs to another batch file\n";
      return kExitUsage;
    }
  }
  const std::set<std::uint64_t> done_before = store.indices();
  std::deque<std::uint64_t> pending;
  for (const auto& point : points) {
    if (done_before.contains(point.index))
      scenarios.erase(point.index);
    else
      pending.push_back(point.index);
  }
  if (!store.meta("batch_file")) {
    std::vector<std::string> sweep_keys;
    for (const auto& axis : spec.sweep) sweep_keys.push_back(axis.key);
    store.set_meta("batch_file", spec.text);
    store.set_meta("varied_keys", join_lines(varied_keys));
    store.set_meta("sweep_keys", join_lines(sweep_keys));
    store.set_meta("run_count", std::to_string(total));
  }

  fs::create_directories(out_dir / "logs");
  auto logger = spdlog::basic_logger_mt("batch", (out_dir / "logs" / "batch.log").string(), false);
  spdlog::set_default_logger(logger);
  spdlog::flush_every(std::chrono::seconds(1));
  const std::string build = build_fingerprint();
  spdlog::info("batch {}: {} runs, {} to do, {} local lanes + {} workers, {} runs per lane",
               options.batch_file, total, pending.size(), options.lanes, workers.size(),
               options.runs_per_lane);

  std::uint64_t done = done_before.size();
  std::uint64_t failed = 0;
  for (const auto& row : store.rows()) failed += row.status != "completed";
  batch::ProgressLine progress(stdout, total, done);
  bool stopped_early = false;
  if (!pending.empty()) {
    std::vector<std::unique_ptr<batch::LaneHost>> hosts;
    for (int i = 0; i < options.lanes; ++i) {
      hosts.push_back(std::make_unique<batch::LocalHost>(i, options.domain, out_dir / "logs"));
    }
    for (const auto& worker : workers) {
      for (int slot = 0; slot < worker.lanes; ++slot)
        hosts.push_back(std::make_unique<batch::RemoteHost>(*pool, worker, slot));
    }
    const auto needed = (pending.size() + options.runs_per_lane - 1) / options.runs_per_lane;
    hosts.resize(std::min(hosts.size(), needed));
    std::vector<std::unique_ptr<batch::Lane>> lanes;
    for (std::size_t i = 0; i < hosts.size(); ++i) {
      lanes.push_back(std::make_unique<batch::Lane>(
          static_cast<int>(i), batch::LaneOptions{options.domain, options.runs_per_lane},
          std::move(hosts[i])));
    }
    std::size_t active = 0;
    while ((!pending.empty() || active > 0) && interrupt_signal == 0) {
      for (auto& lane : lanes) {
        while (!pending.empty() && lane->accepts()) {
          const std::uint64_t index = pending.front();
          pending.pop_front();
          fs::path trace;
          if (options.keep_traces != "none") {
            fs::create_directories(out_dir / "traces" / std::to_string(index));
            trace = out_dir / "traces" / std::to_string(index) / "trace.csv";
          }
          lane->submit(index, scenarios.at(index), trace);
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      active = 0;
      bool all_failing = true;
      for (auto& lane : lanes) {
        for (auto& [index, result] : lane->poll()) {
          store.insert(stored_row(spec, points[index], result, build));
          ++done;
          failed += result.status != "completed";
          const fs::path trace_dir = out_dir / "traces" / std::to_string(index);
          if (options.keep_traces == "failed" && result.status == "completed") {
            fs::remove_all(trace_dir);
          } else if (options.keep_traces != "none") {
            std::ofstream(trace_dir / "summary.json", std::ios::trunc) << result.to_json();
          }
          scenarios.erase(index);
          spdlog::info("run {} {} {}", index, result.status, result.reason);
        }
        active += lane->active();
        all_failing = all_failing && (lane->retired() || lane->death_streak() >= kLaneDeathLimit);
      }
      progress.update(done, failed);
      if (all_failing) {
        std::cerr << "\nindisim: every lane lost a component " << kLaneDeathLimit
                  << " times in a row without completing a run, or lost its worker: stopping the "
                     "batch (see "
                  << (out_dir / "logs").string() << ")\n";
        stopped_early = true;
        break;
      }
    }
    // Runs still active (SIGINT, stop) get no row: --resume runs them again.
    for (auto& lane : lanes) lane->stop();
  }
  progress.finish(done, failed);
  batch::write_results_csv(store.rows(), varied_keys, out_dir / "results.csv");
  if (const auto warning = batch::write_report(out_dir); !warning.empty()) {
    std::cerr << "indisim: warning: " << warning << "\n";
  }
  std::printf("results in %s\n", (out_dir / "results.csv").string().c_str());
  spdlog::info("batch ended: {} of {} runs have a row, {} failed", done, total, failed);
  spdlog::shutdown();
  if (interrupt_signal != 0) return kExitInterrupted;
  return !stopped_early && store.indices().size() == total ? kExitCompleted : kExitFailed;
}

}  // namespace

void register_batch_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<BatchOptions>();
  CLI::App* command = app.add_subcommand("batch", "run a sweep or Monte Carlo batch");
  command->add_option("batch", options->batch_file, "batch YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", options->out_dir, "output directory (default out/<batch name>)");
  command
      ->add_option("--lanes", options->lanes,
                   "sets of component processes on this host (default: the core count; 0 with "
                   "--workers)")
      ->check(CLI::Range(0, 256));
  command
      ->add_option("--workers", options->workers,
                   "also use every lane of W workers (indisim node worker, other hosts): wait "
                   "for W free workers first")
      ->check(CLI::Range(0, 256));
  command
      ->add_option("--workers-timeout", options->workers_timeout_s,
                   "seconds to wait for the --workers (default 30; then exit 1)")
      ->check(CLI::PositiveNumber);
  add_discovery_options(*command);
  command->add_option("--runs-per-lane", options->runs_per_lane, "runs each lane steps at once")
      ->check(CLI::Range(1, 4096));
  command->add_flag("--resume", options->resume,
                    "continue the batch in --out, running only missing runs");
  command
      ->add_option("--keep-traces", options->keep_traces,
                   "none | failed | all (into DIR/traces/<index>/)")
      ->check(CLI::IsMember({"none", "failed", "all"}));
  command->add_option("--domain", options->domain, "DDS domain")->check(CLI::Range(0, 232));
  command->callback([options, &exit_code] { exit_code = execute_batch(*options); });
}

}  // namespace indisim::cli
