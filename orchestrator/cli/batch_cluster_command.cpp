// `indisim batch FILE --shard I/N`, `--slurm`, and `indisim batch merge OUT`.
#include "orchestrator/cli/batch_cluster_command.hpp"

#include <iostream>

#include "orchestrator/batch/report.hpp"
#include "orchestrator/batch/shard.hpp"
#include "orchestrator/batch/shard_merge.hpp"
#include "orchestrator/cli/commands.hpp"

namespace indisim::cli {

void add_shard_options(CLI::App& batch, std::string& shard, batch::SlurmOptions& slurm) {
  batch
      .add_option("--shard", shard,
                  "run only the indices i with i mod N = I, into OUT/shards/I (merge with "
                  "`indisim batch merge OUT`)")
      ->check([](const std::string& text) {
        try {
          batch::parse_shard(text);
          return std::string();
        } catch (const std::invalid_argument& error) {
          return std::string(error.what());
        }
      });
  CLI::Option* enabled =
      batch.add_flag("--slurm", slurm.enabled,
                     "write OUT/batch.sbatch, a Slurm job array of --shards shards, instead of "
                     "running the batch");
  batch.add_option("--shards", slurm.shards, "array tasks of --slurm")
      ->default_str("the run count, at most " + std::to_string(batch::kDefaultShards))
      ->check(CLI::Range(1, 100000))
      ->needs(enabled);
  batch.add_option("--sbatch-args", slurm.sbatch_args, "extra sbatch options for --slurm")
      ->needs(enabled);
  batch
      .add_flag("--submit", slurm.submit,
                "with --slurm: submit the array, and the merge as a job that runs after it")
      ->needs(enabled);
  batch.get_option("--shard")->excludes(enabled);
}

const CLI::App* register_batch_merge_command(CLI::App& batch, int& exit_code) {
  auto out_dir = std::make_shared<std::string>();
  CLI::App* command = batch.add_subcommand(
      "merge", "merge the shard stores OUT/shards/*/ into OUT/results.sqlite and results.csv");
  command->footer("Example: indisim batch merge out/example_sweep");
  command->add_option("out", *out_dir, "the --out directory of the shards")->required();
  auto skip_plots = std::make_shared<bool>(false);
  command->add_flag("--no-plots", *skip_plots,
                    "write the report's tables without its plots (indisim report DIR draws them)");
  command->callback([out_dir, skip_plots, &exit_code] {
    try {
      const auto outcome = batch::merge_shards(*out_dir);
      std::cout << batch::describe_merge(outcome, *out_dir);
      if (const auto warning = batch::write_report(
              *out_dir, *skip_plots ? batch::ReportPlots::skipped : batch::ReportPlots::drawn);
          !warning.empty()) {
        std::cerr << "indisim: warning: " << warning << "\n";
      }
      std::cout << "results in " << (std::filesystem::path(*out_dir) / "results.csv").string()
                << "\n";
      exit_code = outcome.complete() ? kExitCompleted : kExitFailed;
    } catch (const batch::MergeRefused& error) {
      std::cerr << "indisim: batch merge: " << error.what() << "\n";
      exit_code = kExitUsage;
    }
  });
  return command;
}

}  // namespace indisim::cli
