// indisim: one executable for runs, batches, single nodes and tools (docs/reference/cli.md).
#include <spdlog/spdlog.h>

#include <iostream>

#include "common/config.hpp"
#include "common/dds/security.hpp"
#include "orchestrator/build_info.hpp"
#include "orchestrator/cli/analyze_command.hpp"
#include "orchestrator/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"indisim: distributed co-simulation for INDI flight-control research"};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    std::string text = indisim::version_text();
    text.pop_back();  // CLI11 ends the line itself
    return text;
  });
  // Every --help shows each option's default (inherited by the subcommands registered below).
  app.option_defaults()->always_capture_default();
  app.footer("Example: indisim run config/scenarios/linear_siso.yaml --mode inprocess");
  int exit_code = indisim::kExitCompleted;
  indisim::cli::register_node_command(app, exit_code);  // before run: run adds `node orchestrator`
  indisim::cli::register_run_command(app, exit_code);
  indisim::cli::register_keys_command(app, exit_code);
  indisim::cli::register_swap_command(app, exit_code);
  indisim::cli::register_batch_command(app, exit_code);
  indisim::cli::register_report_command(app, exit_code);
  indisim::cli::register_plot_command(app, exit_code);
  indisim::cli::register_pki_command(app, exit_code);
  indisim::cli::register_echo_command(app, exit_code);
  indisim::analysis::register_analyze_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? 0 : indisim::kExitUsage;
  } catch (const indisim::config::ConfigError& error) {
    std::cerr << "indisim: configuration error: " << error.what() << "\n";
    return indisim::kExitUsage;
  } catch (const indisim::dds::SecurityError& error) {
    std::cerr << "indisim: security: " << error.what() << "\n";
    return indisim::kExitUsage;
  } catch (const std::exception& error) {
    std::cerr << "indisim: " << error.what() << "\n";
    return indisim::kExitFailed;
  }
  return exit_code;
}
