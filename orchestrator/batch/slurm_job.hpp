// A batch as a Slurm job array (`indisim batch FILE --slurm [--shards N] [--sbatch-args "..."]
// [--submit]`): OUT/batch.sbatch runs array task I as `indisim batch FILE --shard I/N --out OUT
// --resume` (shard.hpp) with one lane per CPU Slurm gives the task ($SLURM_CPUS_PER_TASK, 1 when
// unset); `indisim batch merge OUT` (shard_merge.hpp) joins the shards when the array has ended.
//
// Assumptions: OUT, the batch file, its scenarios and the indisim executable are on a file system
// every node sees under the same path (they are written as absolute paths). Task logs go to
// OUT/logs/slurm-<array job>_<task>.out, the lanes' component logs to OUT/shards/I/logs/.
// Every task resumes its shard, so resubmitting the script (`sbatch --array=I,J OUT/batch.sbatch`)
// runs only the runs of those shards that have no row yet.
//
// DDS: each task's lanes are on its own node. Task I uses DDS domain (D + I) mod 233 (D: --domain),
// so simultaneous tasks, on one node or across nodes, do not even discover each other; the session
// partition every lane draws (lane.hpp) keeps them apart also where two tasks share a domain. The
// domain is used in no number, so rows stay those of a single-host batch.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace indisim::batch {

struct SlurmOptions {
  bool enabled = false;
  std::uint64_t shards = 0;  // 0: min(run count, kDefaultShards)
  std::string sbatch_args;   // extra sbatch options, shell words ("--partition=short -t 30")
  bool submit = false;       // submit the array and the merge (afterany) with sbatch
};

inline constexpr std::uint64_t kDefaultShards = 10;
inline constexpr char kSlurmScript[] = "batch.sbatch";

/// What the job script needs: absolute paths, the shard count and the options every task passes on.
struct SlurmJob {
  std::filesystem::path executable;
  std::filesystem::path batch_file;
  std::filesystem::path out_dir;
  std::uint64_t shards = 1;
  int domain = 0;
  std::vector<std::string> batch_arguments;  // e.g. {"--runs-per-lane", "4"}
};

/// The text of OUT/batch.sbatch.
std::string slurm_script(const SlurmJob& job);

/// Splits `text` into shell words (blanks separate; single and double quotes group; backslash
/// escapes). Throws std::invalid_argument on an unterminated quote.
std::vector<std::string> split_shell_words(const std::string& text);

/// Writes OUT/batch.sbatch for `run_count` runs of `batch_file`, then submits it with the merge as
/// a dependent job (options.submit) or prints how to. Refuses (exit 2) an OUT that already holds
/// result stores unless `resume`. Returns the exit status: 0 written (and submitted), 2 bad options
/// or sbatch refused the array, 1 the array was submitted but the merge job was not.
int prepare_slurm_job(const SlurmOptions& options, const std::filesystem::path& batch_file,
                      std::uint64_t run_count, const std::filesystem::path& out_dir, bool resume,
                      const std::vector<std::string>& batch_arguments, int domain);

}  // namespace indisim::batch
