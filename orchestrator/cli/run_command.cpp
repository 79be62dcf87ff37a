// `indisim run SCENARIO.yaml ...` and `indisim node orchestrator SCENARIO.yaml ...`: one run.
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <thread>

#include "common/dds/participant.hpp"
#include "controller/node/controller_node.hpp"
#include "orchestrator/cli/commands.hpp"
#include "orchestrator/node/orchestrator_node.hpp"
#include "orchestrator/process_supervisor.hpp"
#include "orchestrator/scenario.hpp"
#include "plant/node/plant_node.hpp"
#include "sensors/node/sensors_node.hpp"

namespace indisim::cli {
namespace fs = std::filesystem;

std::atomic<int> interrupt_signal{0};

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = [](int signal) { interrupt_signal = signal; };
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

namespace {

struct RunOptions {
  std::string scenario_file;
  std::vector<std::string> sets;
  std::int64_t seed = -1;
  std::string mode = "processes";
  std::string out_dir;
  std::vector<std::string> swaps;
  double pace = 0;
  int domain = 0;
  std::string test_slow;  // component:microseconds, test only
};

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

// The three component nodes in this process (inprocess mode), over the same topics as processes
// mode.
struct InProcessComponents {
  dds::Dispatcher& dispatcher;
  dds::Participant plant_participant, sensors_participant, controller_participant;
  plant::PlantNode plant;
  sensors::SensorsNode sensors;
  controller::ControllerNode controller;
  std::vector<std::unique_ptr<controller::ControllerNode>> standbys;

  InProcessComponents(dds::Dispatcher& d, const dds::NodeOptions& options,
                      const std::map<std::string, int>& slow,
                      const std::vector<std::string>& standby_names)
      : dispatcher(d),
        plant_participant({options.domain, options.session, "plant", true}),
        sensors_participant({options.domain, options.session, "sensors", true}),
        controller_participant({options.domain, options.session, "controller", true}),
        plant(plant_participant, d, with_sleep(options, slow, "plant")),
        sensors(sensors_participant, d, with_sleep(options, slow, "sensors")),
        controller(controller_participant, d, with_sleep(options, slow, "controller")) {
    // Standbys share the main controller's participant: in one process a participant per controller
    // would only add discovery traffic.
    for (const auto& name : standby_names) {
      dds::NodeOptions standby_options = with_sleep(options, slow, "controller:" + name);
      standby_options.controller_name = name;
      standbys.push_back(
          std::make_unique<controller::ControllerNode>(controller_participant, d, standby_options));
    }
  }

  static dds::NodeOptions with_sleep(dds::NodeOptions options,
                                     const std::map<std::string, int>& slow,
                                     const std::string& name) {
    if (auto found = slow.find(name); found != slow.end())
      options.test_step_sleep_us = found->second;
    return options;
  }
};

std::map<std::string, int> parse_slow(const std::string& text) {
  std::map<std::string, int> out;
  if (text.empty()) return out;
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw CLI::ValidationError("--test-slow", "expected COMPONENT:MICROSECONDS");
  out[text.substr(0, colon)] = std::stoi(text.substr(colon + 1));
  return out;
}

void print_summary(const orchestrator::RunResult& result, const fs::path& out_dir) {
  std::printf("run %s  scenario %s  seed %llu\n", result.run_id.c_str(), result.scenario.c_str(),
              static_cast<unsigned long long>(result.seed));
  std::printf("status %s%s%s\n", result.status.c_str(), result.reason.empty() ? "" : ": ",
              result.reason.c_str());
  std::printf("steps %lld  sim %.3f s  wall %.3f s  startup %.3f s  (%.0fx real time)\n",
              static_cast<long long>(result.steps), result.sim_time_s, result.wall_time_s,
              result.startup_s,
              result.wall_time_s > 0 ? result.sim_time_s / result.wall_time_s : 0.0);
  if (result.crashed) std::printf("crashed: %s\n", result.crash_reason.c_str());
  for (const auto& [name, value] : result.rms) {
    std::printf("rms.%-10s %s\n", name.c_str(), orchestrator::json_number(value).c_str());
  }
  std::printf(
      "score (rms.total) %s\n",
      orchestrator::json_number(result.rms.empty() ? 0.0 : result.rms.back().second).c_str());
  std::printf("outputs in %s\n", out_dir.string().c_str());
}

int execute_run(const RunOptions& options, bool spawn_components) {
  install_interrupt_handlers();
  config::LoadContext context;
  YAML::Node root =
      orchestrator::resolve_scenario_file(options.scenario_file, options.sets, context);
  orchestrator::append_swaps(root, options.swaps);
  auto scenario = std::make_shared<orchestrator::Scenario>(
      orchestrator::load_scenario(root, context, options.seed));
  for (const auto& warning : scenario->warnings)
    std::cerr << "indisim: warning: " << warning << "\n";
  // The resolved scenario records the seed actually used, so the file alone repeats the run.
  YAML::Node resolved = YAML::Clone(scenario->root);
  resolved["seed"] = scenario->seed;
  scenario->root = resolved;
  scenario->text = orchestrator::emit_yaml(resolved);

  const fs::path out_dir =
      options.out_dir.empty() ? fs::path("out") / scenario->name : fs::path(options.out_dir);
  fs::create_directories(out_dir / "logs");
  write_text(out_dir / "scenario.yaml", scenario->text);
  for (const char* stale : {"summary.json", "trace.csv"}) fs::remove(out_dir / stale);

  auto logger = spdlog::basic_logger_mt("orchestrator",
                                        (out_dir / "logs" / "orchestrator.log").string(), true);
  spdlog::set_default_logger(logger);
  spdlog::flush_every(std::chrono::seconds(1));

  const std::uint32_t session = dds::draw_session_id();
  const dds::RunKey key{session, 0};
  const std::string run_id = dds::format_run_id(key);
  const auto slow = parse_slow(options.test_slow);
  spdlog::info("run {} scenario {} mode {} domain {}", run_id, scenario->name, options.mode,
               options.domain);
  // Printed first, so a user can hot-plug a controller or request a swap while the run goes on.
  std::printf("run %s started: scenario %s, %s mode, outputs in %s\n", run_id.c_str(),
              scenario->name.c_str(), options.mode.c_str(), out_dir.string().c_str());
  std::fflush(stdout);

  orchestrator::ProcessSupervisor supervisor;
  const bool processes = options.mode == "processes";
  if (spawn_components && processes) {
    for (const std::string component : {"plant", "sensors", "controller"}) {
      std::vector<std::string> arguments{"node",      component,
                                         "--session", std::to_string(session),
                                         "--domain",  std::to_string(options.domain)};
      if (auto found = slow.find(component); found != slow.end()) {
        arguments.push_back("--test-step-sleep-us");
        arguments.push_back(std::to_string(found->second));
      }
      supervisor.spawn(component, arguments, out_dir / "logs" / (component + ".log"));
    }
    for (const auto& name : scenario->standby_controllers) {
      std::vector<std::string> arguments{"node",      "controller",
                                         "--name",    name,
                                         "--session", std::to_string(session),
                                         "--domain",  std::to_string(options.domain)};
      supervisor.spawn("controller:" + name, arguments,
                       out_dir / "logs" / ("controller-" + name + ".log"));
    }
  }
  dds::Dispatcher dispatcher(processes || !spawn_components
                                 ? dds::Dispatcher::Mode::inline_in_listener
                                 : dds::Dispatcher::Mode::dedicated_thread);
  std::unique_ptr<InProcessComponents> in_process;
  if (spawn_components && !processes) {
    in_process = std::make_unique<InProcessComponents>(
        dispatcher, dds::NodeOptions{options.domain, session, "controller", -1, "", true, 0}, slow,
        scenario->standby_controllers);
  }
  orchestrator::RunResult result;
  auto participant = std::make_unique<dds::Participant>(dds::ParticipantOptions{
      options.domain, session, "orchestrator", spawn_components && !processes});
  auto node = std::make_unique<orchestrator::OrchestratorNode>(*participant, dispatcher);
  node->start(orchestrator::RunSpec{key, scenario, out_dir / "trace.csv", options.pace, run_id});
  bool finished = false;
  bool component_died = false;
  while (!finished) {
    std::this_thread::sleep_for(std::chrono::milliseconds(options.pace > 0 ? 1 : 5));
    if (interrupt_signal != 0)
      node->fail(key, "interrupted by signal " + std::to_string(interrupt_signal.load()));
    if (auto death = supervisor.check()) {
      // A standby that dies only leaves the run without it; if it was in charge, its silence fails
      // the run through the orchestrator's heartbeat watch.
      if (death->rfind("controller:", 0) == 0) {
        spdlog::warn("run {}: {}", run_id, *death);
      } else {
        node->abandon(key, *death);
        component_died = true;
      }
    }
    for (auto& [finished_key, run_result] : node->poll()) {
      result = std::move(run_result);
      finished = true;
    }
  }
  if (component_died) {
    // Not told over DDS (OrchestratorNode::abandon says why), the others are terminated. Nor are
    // this process's DDS entities deleted: that sends to every matched peer, the dead one too, and
    // a port mutex the dead process left locked makes each of those sends wait 1 s (1 to 3 s
    // measured, past the 5 s bound with the rest). They go with the process; its shared memory and
    // the dead processes' is removed here.
    supervisor.stop_all(1.0);  // after a reported death: SIGTERM at once
    orchestrator::clean_stale_shared_memory();
    orchestrator::remove_own_shared_memory();
  } else {
    node->shutdown(session);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    // No dispatched work may run once a node it belongs to is gone: stop the dispatcher first.
    dispatcher.stop();
    node.reset();
    participant.reset();
    in_process.reset();
    supervisor.stop_all(1.0);  // children exit within ~0.3 s of RUN_SHUTDOWN
    if (supervisor.any_abnormal_exit()) orchestrator::clean_stale_shared_memory();
  }
  result.run_id = run_id;
  write_text(out_dir / "summary.json", result.to_json());
  print_summary(result, out_dir);
  spdlog::info("run {} ended: {} {}", run_id, result.status, result.reason);
  spdlog::shutdown();
  const int exit_code = interrupt_signal != 0          ? kExitInterrupted
                        : result.status == "completed" ? kExitCompleted
                                                       : kExitFailed;
  if (component_died) {
    std::fflush(nullptr);
    std::_Exit(exit_code);  // without the DDS teardown, as said above
  }
  return exit_code;
}

void add_run_options(CLI::App& command, RunOptions& options, bool with_mode) {
  command.add_option("scenario", options.scenario_file, "scenario YAML file")->required();
  command.add_option("--set", options.sets, "override KEY=VALUE (VALUE is YAML flow)");
  command.add_option("--seed", options.seed, "run seed (default: the scenario's)")
      ->check(CLI::NonNegativeNumber);
  if (with_mode) {
    command.add_option("--mode", options.mode, "processes | inprocess")
        ->check(CLI::IsMember({"processes", "inprocess"}));
  }
  command.add_option("--out", options.out_dir, "output directory (default out/<scenario name>)");
  command
      .add_option("--swap", options.swaps, "T:NAME[,T:NAME...] hand control to controllers.NAME")
      ->delimiter(',');
  command
      .add_option("--pace", options.pace, "hold the run to F times real time (changes no number)")
      ->check(CLI::PositiveNumber);
  command.add_option("--domain", options.domain, "DDS domain")->check(CLI::Range(0, 232));
  command.add_option("--test-slow", options.test_slow,
                     "test only: COMPONENT:MICROSECONDS sleep per step");
  add_discovery_options(command);
}

}  // namespace

void register_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "run one scenario");
  add_run_options(*command, *options, true);
  command->callback([options, &exit_code] { exit_code = execute_run(*options, true); });

  // `indisim node orchestrator SCENARIO`: the orchestrator alone, with components started
  // elsewhere.
  CLI::App* node = app.get_subcommand("node");
  CLI::App* orchestrator =
      node->add_subcommand("orchestrator", "orchestrate one run whose components run elsewhere");
  add_run_options(*orchestrator, *options, false);
  orchestrator->callback([options, &exit_code] { exit_code = execute_run(*options, false); });
}

}  // namespace indisim::cli
