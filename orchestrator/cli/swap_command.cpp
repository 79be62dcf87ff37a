// `indisim swap RUN NAME --at T`: asks a running run to hand control to controller NAME at
// simulated time T. The run's orchestrator accepts it (the swap happens at the first control
// instant at or after T) or refuses it (T has passed, no such ready controller). Exit 0 accepted, 1
// refused or no answer, 2 usage.
#include <cstdio>

#include "orchestrator/cli/commands.hpp"
#include "orchestrator/swap_client.hpp"

namespace indisim::cli {

void register_swap_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string run;
    std::string name;
    double at_s = 0;
    int domain = 0;
    double timeout_s = 5;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      app.add_subcommand("swap", "hand control of a running run to another controller");
  command->footer("Example: indisim swap 3fa9c2d1-0 pi_incremental --at 6.0");
  command->add_option("run", options->run, "run id, as `indisim run` prints it")->required();
  command->add_option("name", options->name, "controller name (controllers.NAME, or controller)")
      ->required();
  command->add_option("--at", options->at_s, "simulated time T in s")
      ->required()
      ->check(CLI::NonNegativeNumber);
  command->add_option("--domain", options->domain, "DDS domain")->check(CLI::Range(0, 232));
  command->add_option("--timeout", options->timeout_s, "seconds to wait for the answer")
      ->check(CLI::PositiveNumber);
  add_discovery_options(*command);
  add_security_option(*command, {"swap"});
  command->callback([options, &exit_code] {
    const auto key = dds::parse_run_id(options->run);
    if (!key)
      throw CLI::ValidationError("run", "'" + options->run + "' is not a run id like 3fa9c2d1-0");
    const auto decision = orchestrator::request_swap(
        *key, options->name, seconds_to_ns(options->at_s), options->domain, options->timeout_s);
    if (!decision) {
      std::fprintf(stderr, "indisim swap: no answer from run %s within %.1f s\n",
                   options->run.c_str(), options->timeout_s);
      exit_code = kExitFailed;
      return;
    }
    if (decision->accepted) {
      std::printf("swap to %s accepted: step %lld (t = %s s)\n", options->name.c_str(),
                  static_cast<long long>(decision->step),
                  format_seconds_exact(decision->t).c_str());
      exit_code = kExitCompleted;
    } else {
      std::fprintf(stderr, "indisim swap: refused: %s\n", decision->reason.c_str());
      exit_code = kExitFailed;
    }
  });
}

}  // namespace indisim::cli
