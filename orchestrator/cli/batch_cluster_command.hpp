// The cluster options of `indisim batch` (--shard, --slurm and its options) and the
// `indisim batch merge OUT` subcommand (orchestrator/batch/shard.hpp, slurm_job.hpp,
// shard_merge.hpp).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "orchestrator/batch/slurm_job.hpp"

namespace indisim::cli {

/// Adds --shard I/N (into `shard`, checked) and --slurm, --shards, --sbatch-args, --submit (into
/// `slurm`) to the batch command.
void add_shard_options(CLI::App& batch, std::string& shard, batch::SlurmOptions& slurm);

/// Adds `merge OUT` under the batch command; returns it, so the batch command can tell it ran.
const CLI::App* register_batch_merge_command(CLI::App& batch, int& exit_code);

}  // namespace indisim::cli
