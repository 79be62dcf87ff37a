// `indisim node plant|sensors|controller ...`: one component alone (multi-host deployments, the
// children of `indisim run --mode processes`, hot-plugged controllers); `indisim node lane`: the
// three and their orchestrator, an in-process batch lane, in one process; `indisim node worker`: a
// host offering batch lanes.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "common/component_names.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/security.hpp"
#include "controller/node/controller_node.hpp"
#include "orchestrator/batch/in_process_lane.hpp"
#include "orchestrator/batch/worker.hpp"
#include "orchestrator/cli/commands.hpp"
#include "orchestrator/node_driver.hpp"
#include "plant/node/plant_node.hpp"
#include "scenario/composition.hpp"
#include "sensors/node/sensors_node.hpp"

namespace indisim::cli {
namespace {

int serve(dds::NodeFactory* make_node, const std::string& name, const dds::NodeOptions& options,
          double join_timeout_s = 10, const std::string& join = "") {
  install_interrupt_handlers();
  return orchestrator::serve_node({make_node, name, options, join_timeout_s, join},
                                  interrupt_signal);
}

// Checks a discovery option's value with `parse`, then makes it the process's discovery (the other
// variable is removed: the option given wins over the environment).
template <class Parse>
std::function<void(const std::string&)> set_discovery(const std::string& option,
                                                      const char* variable, const char* other,
                                                      Parse parse) {
  return [option, variable, other, parse](const std::string& text) {
    try {
      parse(text);
    } catch (const std::invalid_argument& error) {
      throw CLI::ValidationError(option, error.what());
    }
    setenv(variable, text.c_str(), 1);
    unsetenv(other);
  };
}

int serve_worker(const batch::WorkerOptions& options) {
  install_interrupt_handlers();
  if (!dds::security_dir_from_environment()) {
    std::fprintf(stderr,
                 "indisim node worker: warning: without --secure, anyone who reaches DDS domain %d "
                 "can run simulations on the lanes of this host\n",
                 options.domain);
  }
  std::filesystem::create_directories(options.log_dir);
  batch::Worker worker(options);
  worker.serve([] { return interrupt_signal != 0; });
  return interrupt_signal == SIGINT ? kExitInterrupted : kExitCompleted;
}

}  // namespace

void add_discovery_options(CLI::App& command) {
  auto* peers = command.add_option_function<std::string>(
      "--peers",
      set_discovery("--peers", dds::kPeersVariable, dds::kDiscoveryServerVariable,
                    dds::parse_peers),
      "IP[,IP...]: discover the processes of these hosts by unicast, without multicast");
  auto* server = command.add_option_function<std::string>(
      "--discovery-server",
      set_discovery("--discovery-server", dds::kDiscoveryServerVariable, dds::kPeersVariable,
                    dds::parse_discovery_server),
      "IP:PORT: discover through this Fast DDS discovery server (fastdds discovery -i 0 -l IP "
      "-p PORT)");
  peers->excludes(server);
}

void register_node_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<dds::NodeOptions>();
  CLI::App* node = app.add_subcommand("node", "run one component alone");
  node->footer("Example: indisim node plant --peers 10.0.0.1");
  node->require_subcommand(1);
  auto add_common = [options](CLI::App* command, const std::vector<std::string>& roles) {
    command->add_option("--domain", options->domain, "DDS domain")->check(CLI::Range(0, 232));
    command->add_option("--session", options->session,
                        "serve only this invocation and exit with it (0: serve any)");
    command
        ->add_option("--test-step-sleep-us", options->test_step_sleep_us,
                     "test only: sleep before each output")
        ->check(CLI::NonNegativeNumber);
    add_discovery_options(*command);
    add_security_option(*command, roles);
  };
  CLI::App* plant = node->add_subcommand("plant", "the plant (vehicle dynamics, command path)");
  plant->footer("Example: indisim node plant --peers 10.0.0.1");
  add_common(plant, {"plant"});
  plant->callback(
      [options, &exit_code] { exit_code = serve(plant::make_plant_node, "plant", *options); });
  CLI::App* sensors = node->add_subcommand("sensors", "the sensor and data-bus emulator");
  sensors->footer("Example: indisim node sensors --peers 10.0.0.1");
  add_common(sensors, {"sensors"});
  sensors->callback([options, &exit_code] {
    exit_code = serve(sensors::make_sensors_node, "sensors", *options);
  });
  CLI::App* controller = node->add_subcommand("controller", "a controller");
  controller->footer(
      "Example: indisim node controller --join 3fa9c2d1-0 --name dev --controller-file "
      "my_controller.yaml");
  add_common(controller, {"controller"});
  controller->add_option("--name", options->controller_name,
                         "controller: the `controller` block, or NAME for `controllers.NAME`");
  auto join = std::make_shared<std::string>();
  auto join_timeout_s = std::make_shared<double>(10);
  auto controller_file = std::make_shared<std::string>();
  controller
      ->add_option("--controller-file", *controller_file,
                   "with --join: a YAML file whose `controller:` block defines this controller")
      ->check(CLI::ExistingFile);
  controller->add_option(
      "--join", *join,
      "RUN: hot-plug into a running run (the id `indisim run` prints) as a standby");
  controller
      ->add_option("--timeout", *join_timeout_s,
                   "with --join: seconds to wait for the run to answer (then exit 2)")
      ->check(CLI::PositiveNumber);
  controller->callback([options, join, join_timeout_s, controller_file, &exit_code] {
    if (!controller_file->empty()) {
      std::ifstream in(*controller_file);
      options->controller_yaml.assign(std::istreambuf_iterator<char>(in),
                                      std::istreambuf_iterator<char>());
      // A plug-in library named relative to the file is found from the file, as in a scenario.
      try {
        YAML::Node document = YAML::Load(options->controller_yaml);
        scenario::resolve_library_paths(document,
                                        std::filesystem::path(*controller_file).parent_path());
        options->controller_yaml = scenario::emit_yaml(document);
      } catch (const YAML::Exception&) {
        // Left as read: the node reports the file's syntax error when it configures.
      }
    }
    if (!join->empty()) {
      const auto key = dds::parse_run_id(*join);
      if (!key)
        throw CLI::ValidationError("--join", "'" + *join + "' is not a run id like 3fa9c2d1-0");
      options->session = key->session;
      options->join_run = key->run;
      if (options->controller_name == "controller") {
        throw CLI::ValidationError(
            "--name", "a joining controller needs the NAME of a controllers.NAME block");
      }
    }
    exit_code =
        serve(controller::make_controller_node, controller_component(options->controller_name),
              *options, *join_timeout_s, *join);
  });

  CLI::App* lane = node->add_subcommand(
      "lane",
      "plant, sensors, controller and orchestrator in one process, running the runs a batch "
      "orders (the in-process lanes of indisim batch --lane-mode inprocess)");
  lane->footer("Example: indisim node lane --session 1068090065 --domain 0 --batch sweep.yaml");
  add_common(lane, {"plant", "sensors", "controller", "orchestrator"});
  auto lane_batch_file = std::make_shared<std::string>();
  lane->add_option("--batch", *lane_batch_file, "the batch file the ordered runs are part of")
      ->required()
      ->check(CLI::ExistingFile);
  lane->callback([options, lane_batch_file, &exit_code] {
    install_interrupt_handlers();
    exit_code = batch::serve_in_process_lane({options->domain, options->session, *lane_batch_file},
                                             interrupt_signal);
  });

  auto worker_options = std::make_shared<batch::WorkerOptions>();
  worker_options->lanes = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  worker_options->log_dir = "out/worker";
  CLI::App* worker = node->add_subcommand(
      "worker",
      "offer lanes of this host to batches (indisim batch --workers): runs their plant, sensors "
      "and controller processes");
  worker->footer("Example: indisim node worker --lanes 2 --peers 10.0.0.1");
  worker->add_option("--lanes", worker_options->lanes, "lanes offered")
      ->default_str("the core count")
      ->check(CLI::Range(1, 256));
  worker->add_option("--domain", worker_options->domain, "DDS domain")->check(CLI::Range(0, 232));
  worker->add_option("--log-dir", worker_options->log_dir,
                     "component logs, lane<N>-<component>.log");
  add_discovery_options(*worker);
  add_security_option(*worker, {"worker", "plant", "sensors", "controller"});
  worker->callback([worker_options, &exit_code] { exit_code = serve_worker(*worker_options); });
}

}  // namespace indisim::cli
