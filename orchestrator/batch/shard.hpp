// Shards of a batch (`indisim batch FILE --shard I/N`): shard I of N runs the run indices i with
// i mod N = I, into a result store of its own, OUT/shards/I/results.sqlite, whose meta records
// "shard" = "I/N" beside the batch file, so that a resume and `indisim batch merge OUT`
// (shard_merge.hpp) can check where the store belongs. Every run is the run a single-host batch of
// the same file makes with that index: the shard only chooses which indices this invocation runs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "orchestrator/batch/result_store.hpp"

namespace indisim::batch {

/// Meta keys of a shard store: "I/N", and the absolute path of the batch file (for the resume
/// command a merge prints).
inline constexpr char kShardMeta[] = "shard";
inline constexpr char kBatchPathMeta[] = "batch_path";

struct ShardSelection {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
  bool sharded = false;  // false: the whole batch into OUT itself

  bool contains(std::uint64_t run_index) const { return run_index % count == index; }
  /// How many of the indices 0 .. total-1 this selection holds.
  std::uint64_t run_count(std::uint64_t total) const;
  /// "I/N".
  std::string text() const;
};

/// "" gives the whole batch; "I/N" with integers N >= 1 and 0 <= I < N a shard. Throws
/// std::invalid_argument saying what is wrong.
ShardSelection parse_shard(const std::string& text);

/// Where the selection's store, logs, traces and results.csv go: `out` for the whole batch,
/// `out`/shards/I for shard I.
std::filesystem::path shard_directory(const std::filesystem::path& out,
                                      const ShardSelection& shard);

/// Why `store` (which holds a batch already) is not the store of `shard`, or nullopt when it is.
std::optional<std::string> shard_mismatch(const ResultStore& store, const ShardSelection& shard);

/// Records the shard (and the batch file it runs) in a new shard store; nothing for the whole
/// batch.
void record_shard(ResultStore& store, const ShardSelection& shard,
                  const std::filesystem::path& batch_file);

}  // namespace indisim::batch
