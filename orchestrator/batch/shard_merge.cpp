#include "orchestrator/batch/shard_merge.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "common/random.hpp"
#include "orchestrator/batch/batch_spec.hpp"
#include "orchestrator/batch/report.hpp"
#include "orchestrator/batch/result_store.hpp"
#include "orchestrator/batch/shard.hpp"
#include "orchestrator/batch/slurm_job.hpp"

namespace indisim::batch {
namespace fs = std::filesystem;

namespace {

// How many missing indices a shard's line lists before it only counts the rest.
constexpr std::size_t kListedIndices = 20;

struct ShardStore {
  std::uint64_t index = 0;
  fs::path directory;
  std::string batch_file;
  ShardSelection selection;
  std::vector<StoredRun> rows;
};

std::string text_hash(const std::string& text) {
  char out[32];
  std::snprintf(out, sizeof out, "fnv1a64:%016llx",
                static_cast<unsigned long long>(hash_name(text)));
  return out;
}

std::optional<std::uint64_t> directory_index(const std::string& name) {
  if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  return std::stoull(name);
}

ShardStore read_shard(const fs::path& directory) {
  const std::string where = directory.string();
  const auto index = directory_index(directory.filename().string());
  if (!index) throw MergeRefused(where + " holds a result store but is not named by a shard index");
  const ResultStore store(directory);
  const auto batch_file = store.meta("batch_file");
  const auto shard = store.meta(kShardMeta);
  if (!batch_file || !shard) {
    throw MergeRefused(where + " is not the store of a shard (made without --shard I/N)");
  }
  ShardStore out{*index, directory, *batch_file, parse_shard(*shard), store.rows()};
  if (out.selection.index != out.index) {
    throw MergeRefused(where + " holds shard " + *shard + ", not shard " + std::to_string(*index));
  }
  for (const auto& row : out.rows) {
    if (!out.selection.contains(row.run_id)) {
      throw MergeRefused(where + " holds run " + std::to_string(row.run_id) +
                         ", which is not of shard " + *shard);
    }
  }
  return out;
}

bool same_double(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) ||
         std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same_pairs(const std::vector<std::pair<std::string, double>>& a,
                const std::vector<std::pair<std::string, double>>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.first == y.first && same_double(x.second, y.second);
  });
}

// The same result: every field but the timings.
bool same_result(const StoredRun& a, const StoredRun& b) {
  return a.run_id == b.run_id && a.seed == b.seed && a.status == b.status && a.reason == b.reason &&
         a.varied == b.varied && a.steps == b.steps && a.crashed == b.crashed &&
         same_pairs(a.metrics, b.metrics) && same_pairs(a.diagnostics, b.diagnostics) &&
         a.build == b.build && a.command == b.command;
}

std::string list_of(const std::vector<std::uint64_t>& values, std::size_t listed) {
  std::string out;
  for (std::size_t i = 0; i < values.size() && i < listed; ++i)
    out += (i ? ", " : "") + std::to_string(values[i]);
  if (values.size() > listed) out += " and " + std::to_string(values.size() - listed) + " more";
  return out;
}

}  // namespace

MergeOutcome merge_shards(const fs::path& out_dir) {
  std::vector<ShardStore> shards;
  std::error_code ignored;
  for (const auto& entry : fs::directory_iterator(out_dir / "shards", ignored)) {
    if (entry.is_directory() && ResultStore::exists(entry.path()))
      shards.push_back(read_shard(entry.path()));
  }
  if (shards.empty()) {
    throw MergeRefused("no shard store in " + (out_dir / "shards").string() +
                       ": run `indisim batch FILE --shard I/N --out " + out_dir.string() +
                       "` first");
  }
  std::sort(shards.begin(), shards.end(),
            [](const ShardStore& a, const ShardStore& b) { return a.index < b.index; });
  const ShardStore& first = shards.front();
  for (const auto& shard : shards) {
    if (shard.batch_file != first.batch_file) {
      throw MergeRefused(
          "shard " + std::to_string(shard.index) + " ran another batch file than shard " +
          std::to_string(first.index) + " (batch file hash " + text_hash(shard.batch_file) +
          ", not " + text_hash(first.batch_file) + "): only the shards of one batch file merge");
    }
    if (shard.selection.count != first.selection.count) {
      throw MergeRefused("shard " + shard.selection.text() + " and shard " +
                         first.selection.text() +
                         " split the batch differently: merge shards of one --shard I/N count");
    }
  }

  const ResultStore source(first.directory);
  const auto run_count = std::stoull(source.meta("run_count").value_or("0"));
  const auto varied_keys = split_lines(source.meta("varied_keys").value_or(""));
  std::optional<ResultStore> merged;
  std::map<std::uint64_t, StoredRun> existing;
  if (ResultStore::exists(out_dir)) {
    merged.emplace(out_dir);
    if (merged->meta("batch_file").value_or(first.batch_file) != first.batch_file) {
      throw MergeRefused((out_dir / ResultStore::kFileName).string() +
                         " belongs to another batch file (batch file hash " +
                         text_hash(*merged->meta("batch_file")) + ", the shards' " +
                         text_hash(first.batch_file) + ")");
    }
    for (auto& row : merged->rows()) existing.emplace(row.run_id, std::move(row));
  }

  // One build for every row: a result of one build never passes as one of another.
  std::map<std::string, std::set<std::string>> builds;  // fingerprint -> where its rows are
  for (const auto& [index, row] : existing) builds[row.build].insert(ResultStore::kFileName);
  for (const auto& shard : shards) {
    for (const auto& row : shard.rows)
      builds[row.build].insert("shard " + std::to_string(shard.index));
  }
  if (builds.size() > 1) {
    std::string message = "the rows come from different builds:";
    for (const auto& [build, where] : builds) {
      message += " " + build + " (";
      for (const auto& place : where) message += (place == *where.begin() ? "" : ", ") + place;
      message += ")";
    }
    throw MergeRefused(message + "; rerun the shards of the other builds with one build");
  }

  std::vector<StoredRun> to_add;
  for (const auto& shard : shards) {
    for (const auto& row : shard.rows) {
      const auto found = existing.find(row.run_id);
      if (found == existing.end()) {
        to_add.push_back(row);
      } else if (!same_result(found->second, row)) {
        throw MergeRefused("run " + std::to_string(row.run_id) + " has another result in shard " +
                           std::to_string(shard.index) + " than in " +
                           (out_dir / ResultStore::kFileName).string());
      }
    }
  }

  if (!merged) merged.emplace(out_dir);
  if (!merged->meta("batch_file")) {
    for (const char* key : {"batch_file", "varied_keys", "sweep_keys", "run_count", "metric_units"})
      merged->set_meta(key, source.meta(key).value_or(""));
    for (const auto& [key, value] : source.meta_with_prefix("build.")) merged->set_meta(key, value);
  }
  std::sort(to_add.begin(), to_add.end(),
            [](const StoredRun& a, const StoredRun& b) { return a.run_id < b.run_id; });
  merged->insert_all(to_add);
  const auto rows = merged->rows();
  write_results_csv(rows, varied_keys, out_dir / "results.csv");

  MergeOutcome outcome;
  outcome.shards = first.selection.count;
  outcome.run_count = run_count;
  outcome.rows = rows.size();
  outcome.added = to_add.size();
  outcome.batch_path = source.meta(kBatchPathMeta).value_or("FILE");
  std::set<std::uint64_t> present;
  for (const auto& row : rows) present.insert(row.run_id);
  for (std::uint64_t shard = 0; shard < outcome.shards; ++shard) {
    MissingShardRuns missing{shard, false, {}};
    for (const auto& store : shards) missing.has_store = missing.has_store || store.index == shard;
    for (std::uint64_t index = shard; index < run_count; index += outcome.shards) {
      if (!present.contains(index)) missing.indices.push_back(index);
    }
    if (!missing.indices.empty()) outcome.missing.push_back(std::move(missing));
  }
  return outcome;
}

std::string describe_merge(const MergeOutcome& outcome, const fs::path& out_dir) {
  std::ostringstream out;
  out << "merged " << outcome.shards << " shards into "
      << (out_dir / ResultStore::kFileName).string() << ": " << outcome.rows << " of "
      << outcome.run_count << " runs have a row (" << outcome.added << " added)\n";
  std::string tasks;
  for (const auto& missing : outcome.missing) {
    const std::string shard = std::to_string(missing.shard) + "/" + std::to_string(outcome.shards);
    out << "shard " << shard << ": " << (missing.has_store ? "" : "no store; ")
        << missing.indices.size()
        << " runs without a row: " << list_of(missing.indices, kListedIndices) << "\n"
        << "  run them: indisim batch " << shell_word(outcome.batch_path) << " --shard " << shard
        << " --out " << shell_word(out_dir.string()) << " --resume\n";
    tasks += (tasks.empty() ? "" : ",") + std::to_string(missing.shard);
  }
  if (!tasks.empty() && fs::exists(out_dir / kSlurmScript)) {
    out << "on Slurm: sbatch --array=" << tasks << " "
        << shell_word((out_dir / kSlurmScript).string()) << ", then merge again\n";
  }
  return out.str();
}

}  // namespace indisim::batch
