// Subcommands of the one `indisim` executable (docs/reference/cli.md). Each parses its options,
// hands them to its driver, and stores the driver's exit status (exit_codes.hpp) in `exit_code`.
#pragma once

#include <CLI/CLI.hpp>
#include <atomic>
#include <string>
#include <vector>

#include "orchestrator/exit_codes.hpp"

namespace indisim::cli {

/// Set by the SIGINT/SIGTERM handler; every long-running command polls it.
extern std::atomic<int> interrupt_signal;
void install_interrupt_handlers();

/// Adds --peers IP[,IP...] and --discovery-server IP:PORT (common/dds/participant.hpp) to
/// `command`: a given value is checked (exit 2 when bad) and put into the environment, where every
/// participant of this process and of its children reads it.
void add_discovery_options(CLI::App& command);
/// Adds --secure DIR (common/dds/security.hpp) to `command`: the files of each of `roles` (those
/// of the participants this command and its children create) are verified (exit 2 naming the bad
/// file) and DIR is put into the environment, where every participant of this process and of its
/// children reads it.
void add_security_option(CLI::App& command, std::vector<std::string> roles);

void register_run_command(CLI::App& app, int& exit_code);
void register_node_command(CLI::App& app, int& exit_code);
void register_keys_command(CLI::App& app, int& exit_code);
void register_swap_command(CLI::App& app, int& exit_code);
void register_batch_command(CLI::App& app, int& exit_code);
void register_report_command(CLI::App& app, int& exit_code);
void register_plot_command(CLI::App& app, int& exit_code);
void register_pki_command(CLI::App& app, int& exit_code);
void register_echo_command(CLI::App& app, int& exit_code);

}  // namespace indisim::cli
