#include "orchestrator/run_driver.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <thread>

#include "common/component_names.hpp"
#include "common/dds/participant.hpp"
#include "common/output_file.hpp"
#include "orchestrator/component_builders.hpp"
#include "orchestrator/exit_codes.hpp"
#include "orchestrator/in_process_components.hpp"
#include "orchestrator/node/orchestrator_node.hpp"
#include "orchestrator/process_supervisor.hpp"
#include "scenario/composition.hpp"

namespace indisim::orchestrator {
namespace fs = std::filesystem;
namespace {

// The validated scenario of the run, with the seed it uses recorded in its text.
std::shared_ptr<scenario::Scenario> validated_scenario(const RunRequest& request) {
  auto s = std::make_shared<scenario::Scenario>(
      load_scenario_file(request.scenario_file, request.sets, request.swaps, request.seed));
  for (const auto& warning : s->warnings) std::cerr << "indisim: warning: " << warning << "\n";
  scenario::record_seed(*s);
  return s;
}

void spawn_children(ProcessSupervisor& supervisor, const RunRequest& request, std::uint32_t session,
                    const scenario::Scenario& s, const fs::path& logs) {
  auto node_arguments = [&](const std::string& component) {
    return std::vector<std::string>{"node",      component,
                                    "--session", std::to_string(session),
                                    "--domain",  std::to_string(request.domain)};
  };
  for (const std::string component : {"plant", "sensors", "controller"}) {
    auto arguments = node_arguments(component);
    if (auto found = request.test_slow.find(component); found != request.test_slow.end()) {
      arguments.push_back("--test-step-sleep-us");
      arguments.push_back(std::to_string(found->second));
    }
    supervisor.spawn(component, arguments, logs / (component + ".log"));
  }
  for (const auto& name : s.facts.standby_controllers) {
    auto arguments = node_arguments("controller");
    arguments.insert(arguments.end(), {"--name", name});
    supervisor.spawn(controller_component(name), arguments, logs / ("controller-" + name + ".log"));
  }
}

void print_summary(const RunResult& result, const fs::path& out_dir) {
  std::printf("run %s  scenario %s  seed %llu\n", result.run_id.c_str(), result.scenario.c_str(),
              static_cast<unsigned long long>(result.seed));
  std::printf("status %s%s%s\n", std::string(to_string(result.status)).c_str(),
              result.reason.empty() ? "" : ": ", result.reason.c_str());
  std::printf("steps %lld  sim %.3f s  wall %.3f s  startup %.3f s  (%.0fx real time)\n",
              static_cast<long long>(result.steps), result.sim_time_s, result.wall_time_s,
              result.startup_s,
              result.wall_time_s > 0 ? result.sim_time_s / result.wall_time_s : 0.0);
  if (result.crashed) std::printf("crashed: %s\n", result.crash_reason.c_str());
  for (const auto& [name, value] : result.rms) {
    std::printf("rms.%-10s %s\n", name.c_str(), json_number(value).c_str());
  }
  std::printf("score (rms.total) %s\n",
              json_number(result.rms.empty() ? 0.0 : result.rms.back().second).c_str());
  std::printf("outputs in %s\n", out_dir.string().c_str());
}

void write_outputs(const RunResult& result, const fs::path& out_dir) {
  for (const auto& join : result.joins) {
    if (join.file.empty()) continue;
    fs::create_directories((out_dir / join.file).parent_path());
    write_file_atomically(out_dir / join.file, join.block_yaml);
  }
  write_file_atomically(out_dir / "summary.json", result.to_json());
}

}  // namespace

int execute_run(const RunRequest& request, const std::atomic<int>& interrupt_signal) {
  const auto scenario = validated_scenario(request);
  if (request.pace > 0) {
    // Paced, a control step takes period / pace of wall time; the step timeout must not take
    // that for a stall (half of it leaves room for a late step).
    const double step_wall_s = ns_to_seconds(scenario->facts.period) / request.pace;
    if (step_wall_s > scenario->timeouts.step_s / 2) {
      throw config::ConfigError(
          "--pace", config::format_double(request.pace) + " makes a control step last " +
                        config::format_double(step_wall_s) +
                        " s of wall time, more than half of timeouts.step_s (" +
                        config::format_double(scenario->timeouts.step_s) + " s): give at least " +
                        config::format_double(2 * ns_to_seconds(scenario->facts.period) /
                                              scenario->timeouts.step_s) +
                        " or raise timeouts.step_s");
    }
  }
  const fs::path out_dir =
      request.out_dir.empty() ? fs::path("out") / scenario->name() : fs::path(request.out_dir);
  fs::create_directories(out_dir / "logs");
  write_file_atomically(out_dir / "scenario.yaml", scenario->text);
  for (const char* stale : {"summary.json", "trace.csv", "joins"}) fs::remove_all(out_dir / stale);

  auto logger = spdlog::basic_logger_mt("orchestrator",
                                        (out_dir / "logs" / "orchestrator.log").string(), true);
  spdlog::set_default_logger(logger);
  spdlog::flush_every(std::chrono::seconds(1));

  const std::uint32_t session = dds::draw_session_id();
  const dds::RunKey key{session, 0};
  const std::string run_id = dds::format_run_id(key);
  const char* mode = request.in_process ? "inprocess" : "processes";
  spdlog::info("run {} scenario {} mode {} domain {}", run_id, scenario->name(), mode,
               request.domain);
  // Printed first, so a user can hot-plug a controller or request a swap while the run goes on.
  std::printf("run %s started: scenario %s, %s mode, outputs in %s\n", run_id.c_str(),
              scenario->name().c_str(), mode, out_dir.string().c_str());
  std::fflush(stdout);

  clean_stale_shared_memory_at_start();
  // Before any participant or child exists: they all announce a lease the heartbeat watch fits.
  dds::set_lease_for(scenario->timeouts.heartbeat_s);
  ProcessSupervisor supervisor;
  const bool in_process = request.spawn_components && request.in_process;
  if (request.spawn_components && !request.in_process) {
    spawn_children(supervisor, request, session, *scenario, out_dir / "logs");
  }
  SessionNodes nodes({request.domain, session, in_process, request.test_slow,
                      scenario->facts.standby_controllers});
  OrchestratorNode& node = nodes.orchestrator();
  node.start(RunSpec{key, scenario, out_dir / "trace.csv", request.pace, run_id, in_process});

  RunResult result;
  bool finished = false;
  bool component_died = false;
  while (!finished) {
    std::this_thread::sleep_for(std::chrono::milliseconds(request.pace > 0 ? 1 : 5));
    if (interrupt_signal != 0)
      node.fail(key, "interrupted by signal " + std::to_string(interrupt_signal.load()));
    if (auto death = supervisor.check()) {
      // A standby that dies only leaves the run without it; if it was in charge, its silence fails
      // the run through the orchestrator's heartbeat watch.
      if (controller_of_component(*death)) {
        spdlog::warn("run {}: {}", run_id, *death);
      } else {
        node.abandon(key, *death);
        component_died = true;
      }
    }
    for (auto& [finished_key, run_result] : node.poll()) {
      result = std::move(run_result);
      finished = true;
    }
  }
  // A hung component is killed at once, and the run then ends as if it had died: waiting for the
  // usual shutdown would only wait for a process that cannot act.
  std::vector<std::string> hung;  // as the supervisor names its children
  for (const auto& name : result.unresponsive)
    hung.push_back(controller_of_component(name) == kMainController ? std::string(kMainController)
                                                                    : name);
  if (!component_died && supervisor.kill_hung(hung)) component_died = true;
  if (component_died) {
    // Not told over DDS (OrchestratorNode::abandon says why), the others are terminated. Nor are
    // this process's DDS entities deleted: that sends to every matched peer, the dead one too, and
    // a port mutex the dead process left locked makes each of those sends wait 1 s (1 to 3 s
    // measured, past the 5 s bound with the rest). They go with the process; its shared memory and
    // the dead processes' is removed here.
    supervisor.stop_all(1.0);  // after a reported death: SIGTERM at once
    clean_stale_shared_memory();
    remove_own_shared_memory();
  } else {
    nodes.shut_down();
    supervisor.stop_all(1.0);  // children exit within ~0.3 s of RUN_SHUTDOWN
    if (supervisor.any_abnormal_exit()) clean_stale_shared_memory();
    remove_orphan_ports_at_exit();
  }
  result.run_id = run_id;
  write_outputs(result, out_dir);
  print_summary(result, out_dir);
  spdlog::info("run {} ended: {} {}", run_id, to_string(result.status), result.reason);
  spdlog::shutdown();
  const int exit_code = interrupt_signal != 0                   ? kExitInterrupted
                        : result.status == RunStatus::completed ? kExitCompleted
                                                                : kExitFailed;
  if (component_died) {
    std::fflush(nullptr);
    std::_Exit(exit_code);  // without the DDS teardown, as said above
  }
  return exit_code;
}

}  // namespace indisim::orchestrator
