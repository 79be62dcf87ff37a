// `indisim run SCENARIO.yaml ...` and `indisim node orchestrator SCENARIO.yaml ...`: one run
// (orchestrator/run_driver.hpp).
#include <csignal>

#include "orchestrator/cli/commands.hpp"
#include "orchestrator/run_driver.hpp"

namespace indisim::cli {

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
  orchestrator::RunRequest request;
  std::string mode = "processes";
  std::string test_slow;  // COMPONENT:MICROSECONDS, test only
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

int run(RunOptions options, bool spawn_components) {
  install_interrupt_handlers();
  options.request.in_process = options.mode == "inprocess";
  options.request.spawn_components = spawn_components;
  options.request.test_slow = parse_slow(options.test_slow);
  return orchestrator::execute_run(options.request, interrupt_signal);
}

void add_run_options(CLI::App& command, RunOptions& options, bool with_mode) {
  orchestrator::RunRequest& request = options.request;
  command.add_option("scenario", request.scenario_file, "scenario YAML file")->required();
  command.add_option("--set", request.sets, "override KEY=VALUE (VALUE is YAML flow)");
  command.add_option("--seed", request.seed, "run seed")
      ->default_str("the scenario's")
      ->check(CLI::NonNegativeNumber);
  if (with_mode) {
    command.add_option("--mode", options.mode, "processes | inprocess")
        ->check(CLI::IsMember({"processes", "inprocess"}));
  }
  command.add_option("--out", request.out_dir, "output directory")
      ->default_str("out/<scenario name>");
  command
      .add_option("--swap", request.swaps, "T:NAME[,T:NAME...] hand control to controllers.NAME")
      ->delimiter(',');
  command
      .add_option("--pace", request.pace, "hold the run to F times real time (changes no number)")
      ->default_str("as fast as possible")
      ->check(CLI::PositiveNumber);
  command.add_option("--domain", request.domain, "DDS domain")->check(CLI::Range(0, 232));
  command.add_option("--test-slow", options.test_slow,
                     "test only: COMPONENT:MICROSECONDS sleep per step");
  add_discovery_options(command);
  if (with_mode) {
    add_security_option(command, {"orchestrator", "plant", "sensors", "controller"});
  } else {
    add_security_option(command, {"orchestrator"});
  }
}

}  // namespace

void register_run_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "run one scenario");
  command->footer(
      "Example: indisim run config/scenarios/missile_pitch_rate.yaml --swap 2.5:pi_incremental "
      "--mode inprocess");
  add_run_options(*command, *options, true);
  command->callback([options, &exit_code] { exit_code = run(*options, true); });

  // `indisim node orchestrator SCENARIO`: the orchestrator alone, with components started
  // elsewhere.
  CLI::App* node = app.get_subcommand("node");
  CLI::App* orchestrator =
      node->add_subcommand("orchestrator", "orchestrate one run whose components run elsewhere");
  orchestrator->footer(
      "Example: indisim node orchestrator config/scenarios/linear_siso.yaml --peers "
      "10.0.0.2,10.0.0.3");
  add_run_options(*orchestrator, *options, false);
  orchestrator->callback([options, &exit_code] { exit_code = run(*options, false); });
}

}  // namespace indisim::cli
