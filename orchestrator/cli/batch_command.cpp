// `indisim batch BATCH.yaml ...`: sweeps and Monte Carlo over lanes of processes, with a result
// store that loses nothing (orchestrator/batch/batch_driver.hpp).
#include <iostream>

#include "orchestrator/batch/batch_driver.hpp"
#include "orchestrator/cli/batch_cluster_command.hpp"
#include "orchestrator/cli/commands.hpp"

namespace indisim::cli {

void register_batch_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<batch::BatchRequest>();
  CLI::App* command = app.add_subcommand("batch", "run a sweep or Monte Carlo batch");
  command->footer("Example: indisim batch config/studies/example_sweep.yaml --lanes 2");
  // Not required: `indisim batch merge OUT` has none.
  command->add_option("batch", options->batch_file, "batch YAML file")->check(CLI::ExistingFile);
  command->add_option("--out", options->out_dir, "output directory")
      ->default_str("out/<batch name>");
  command->add_option("--lanes", options->lanes, "sets of component processes on this host")
      ->default_str("the core count; 0 with --workers")
      ->check(CLI::Range(0, 256));
  command
      ->add_option("--workers", options->workers,
                   "also use every lane of W workers (indisim node worker, other hosts): wait "
                   "for W free workers first")
      ->check(CLI::Range(0, 256));
  command
      ->add_option("--workers-timeout", options->workers_timeout_s,
                   "seconds to wait for the --workers (then exit 1)")
      ->check(CLI::PositiveNumber);
  add_discovery_options(*command);
  add_security_option(*command, {"batch", "orchestrator", "plant", "sensors", "controller"});
  command->add_option("--runs-per-lane", options->runs_per_lane, "runs each lane steps at once")
      ->check(CLI::Range(1, 4096));
  command
      ->add_option("--lane-mode", options->lane_mode,
                   "processes (a process per component) | inprocess (a lane's components in one "
                   "process; local lanes only)")
      ->check(CLI::IsMember({"processes", "inprocess"}));
  command->add_flag("--resume", options->resume,
                    "continue the batch in --out, running only missing runs");
  command
      ->add_option("--keep-traces", options->keep_traces,
                   "none | failed | all (into DIR/traces/<index>/)")
      ->check(CLI::IsMember({"none", "failed", "all"}));
  command->add_flag("--no-plots", options->skip_plots,
                    "write the report's tables without its plots (indisim report DIR draws them)");
  command->add_option("--domain", options->domain, "DDS domain")->check(CLI::Range(0, 232));
  add_shard_options(*command, options->shard, options->slurm);
  const CLI::App* merge = register_batch_merge_command(*command, exit_code);
  command->callback([options, merge, &exit_code] {
    if (merge->parsed()) return;
    if (options->batch_file.empty()) {
      std::cerr << "indisim: batch: give a batch file (or `indisim batch merge OUT`)\n";
      exit_code = kExitUsage;
      return;
    }
    install_interrupt_handlers();
    exit_code = batch::execute_batch(*options, interrupt_signal);
  });
}

}  // namespace indisim::cli
