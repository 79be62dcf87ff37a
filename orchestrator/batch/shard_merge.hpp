// `indisim batch merge OUT`: joins the shard stores OUT/shards/I/results.sqlite (shard.hpp) into
// OUT/results.sqlite, then writes OUT/results.csv and the report as a single-host batch does, so
// `indisim report OUT` and `indisim batch FILE --out OUT --resume` work on the merged store.
//
// Checks, each refusing the merge (nothing written) when it fails:
//   - every shard store comes from the same batch file (its text; messages show its FNV-1a hash),
//     records the same shard count N, sits in the directory of its shard index, and holds only the
//     indices i with i mod N = I;
//   - every row (shards and an existing merged store) carries one build fingerprint;
//   - an index with a row in more than one store has the same result in each: every field except
//     wall_time_s and startup_s, doubles bit for bit.
// A merged row is never rewritten; merging again adds only the rows that were missing, so merging
// twice changes nothing. The outcome lists the indices that still have no row, by shard.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace indisim::batch {

/// The shards do not belong together (or not with the merged store): the message says why.
class MergeRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MissingShardRuns {
  std::uint64_t shard = 0;
  bool has_store = false;              // false: the shard never wrote a store
  std::vector<std::uint64_t> indices;  // run indices of this shard without a row
};

struct MergeOutcome {
  std::uint64_t shards = 0;     // N
  std::uint64_t run_count = 0;  // runs in the batch
  std::uint64_t rows = 0;       // rows in the merged store
  std::uint64_t added = 0;      // rows this merge added
  std::string batch_path;       // the batch file the shards recorded (for resume commands)
  std::vector<MissingShardRuns> missing;  // shards with runs that have no row
  bool complete() const { return rows == run_count; }
};

/// Merges as described above. Throws MergeRefused when the stores do not belong together or no
/// shard store is found, std::runtime_error on a store that cannot be read or written.
MergeOutcome merge_shards(const std::filesystem::path& out_dir);

/// A human-readable account of `outcome`: rows, and per incomplete shard its missing indices and
/// the command that resumes it.
std::string describe_merge(const MergeOutcome& outcome, const std::filesystem::path& out_dir);

}  // namespace indisim::batch
