// Shards of a batch and the Slurm job script (orchestrator/batch/shard.hpp, slurm_job.hpp): the
// shards of N partition the run indices, their stores sit apart, bad --shard text is refused, and
// the job script runs task I as shard I/N with the task's CPUs as lanes.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "orchestrator/batch/shard.hpp"
#include "orchestrator/batch/slurm_job.hpp"

namespace indisim::batch {
namespace {

// Every index 0 .. total-1 belongs to exactly one of the N shards, and run_count counts it.
TEST(ShardSelection, ShardsOfNPartitionTheIndices) {
  for (const std::uint64_t total : {0u, 1u, 7u, 30u, 31u}) {
    for (const std::uint64_t count : {1u, 2u, 3u, 5u, 40u}) {
      std::vector<int> owners(total, 0);
      for (std::uint64_t i = 0; i < count; ++i) {
        const ShardSelection shard = parse_shard(std::to_string(i) + "/" + std::to_string(count));
        std::uint64_t held = 0;
        for (std::uint64_t index = 0; index < total; ++index) {
          if (shard.contains(index)) ++owners[index], ++held;
        }
        EXPECT_EQ(shard.run_count(total), held) << shard.text() << " of " << total;
      }
      for (std::uint64_t index = 0; index < total; ++index) EXPECT_EQ(owners[index], 1);
    }
  }
}

// No --shard is the whole batch in OUT itself; shard I goes to OUT/shards/I.
TEST(ShardSelection, TheWholeBatchStaysInOutAndAShardGoesBelowIt) {
  const ShardSelection whole = parse_shard("");
  EXPECT_FALSE(whole.sharded);
  EXPECT_EQ(whole.run_count(30), 30u);
  EXPECT_EQ(shard_directory("out", whole), std::filesystem::path("out"));
  EXPECT_EQ(shard_directory("out", parse_shard("2/3")), std::filesystem::path("out/shards/2"));
}

// I must be below N, N at least 1, both plain integers.
TEST(ShardSelection, BadShardTextIsRefused) {
  for (const char* text : {"3/3", "1/0", "1", "/3", "a/3", "1/3x", "-1/3", "1/-3"})
    EXPECT_THROW(parse_shard(text), std::invalid_argument) << text;
  EXPECT_EQ(parse_shard("0/1").text(), "0/1");
}

// Blanks separate words, quotes group them, an unterminated quote is an error.
TEST(SlurmJob, SbatchArgumentsSplitAsTheShellWould) {
  EXPECT_EQ(split_shell_words("  --partition=short  -t 30 "),
            (std::vector<std::string>{"--partition=short", "-t", "30"}));
  EXPECT_EQ(split_shell_words("--comment='two words' --x=\"a \\\"b\\\"\""),
            (std::vector<std::string>{"--comment=two words", "--x=a \"b\""}));
  EXPECT_TRUE(split_shell_words("").empty());
  EXPECT_THROW(split_shell_words("--comment='open"), std::invalid_argument);
}

// One array task per shard, each running its shard of the batch with --resume into OUT, lanes from
// SLURM_CPUS_PER_TASK, a domain from the task id, and the options passed on.
TEST(SlurmJob, ScriptRunsTaskIAsShardIOfN) {
  SlurmJob job;
  job.executable = "/opt/indisim/bin/indisim";
  job.batch_file = "/home/me/study/batch.yaml";
  job.out_dir = "/scratch/me/out";
  job.shards = 4;
  job.domain = 7;
  job.batch_arguments = {"--runs-per-lane", "8"};
  const std::string script = slurm_script(job);
  EXPECT_EQ(script.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(script.find("\n#SBATCH --array=0-3\n"), std::string::npos) << script;
  EXPECT_NE(script.find("\n#SBATCH --output=/scratch/me/out/logs/slurm-%A_%a.out\n"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("lanes=\"${SLURM_CPUS_PER_TASK:-1}\""), std::string::npos) << script;
  EXPECT_NE(script.find("domain=$(( (7 + SLURM_ARRAY_TASK_ID) % 233 ))"), std::string::npos)
      << script;
  EXPECT_NE(script.find("\nexec /opt/indisim/bin/indisim batch /home/me/study/batch.yaml --shard "
                        "\"$SLURM_ARRAY_TASK_ID/4\" --out /scratch/me/out --resume --lanes "
                        "\"$lanes\" --domain \"$domain\" --runs-per-lane 8\n"),
            std::string::npos)
      << script;
}

}  // namespace
}  // namespace indisim::batch
