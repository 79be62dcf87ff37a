#include "orchestrator/batch/shard.hpp"

#include <charconv>
#include <stdexcept>

namespace indisim::batch {
namespace fs = std::filesystem;

namespace {

std::optional<std::uint64_t> parse_count(const std::string& text) {
  std::uint64_t value = 0;
  const auto* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end) return std::nullopt;
  return value;
}

}  // namespace

std::uint64_t ShardSelection::run_count(std::uint64_t total) const {
  return index < total ? (total - index + count - 1) / count : 0;
}

std::string ShardSelection::text() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

ShardSelection parse_shard(const std::string& text) {
  if (text.empty()) return {};
  const auto slash = text.find('/');
  const auto index = parse_count(text.substr(0, slash));
  const auto count =
      slash == std::string::npos ? std::nullopt : parse_count(text.substr(slash + 1));
  if (!index || !count) {
    throw std::invalid_argument("--shard " + text + ": expected I/N with integers, e.g. 0/4");
  }
  if (*count < 1 || *index >= *count) {
    throw std::invalid_argument("--shard " + text + ": needs N >= 1 and 0 <= I < N");
  }
  return ShardSelection{*index, *count, true};
}

fs::path shard_directory(const fs::path& out, const ShardSelection& shard) {
  return shard.sharded ? out / "shards" / std::to_string(shard.index) : out;
}

std::optional<std::string> shard_mismatch(const ResultStore& store, const ShardSelection& shard) {
  const auto recorded = store.meta(kShardMeta);
  if (!store.meta("batch_file") || recorded.value_or("") == (shard.sharded ? shard.text() : "")) {
    return std::nullopt;
  }
  if (!recorded) return std::string("it holds a whole batch, not shard ") + shard.text();
  if (!shard.sharded) return "it holds shard " + *recorded + ": give --shard " + *recorded;
  return "it holds shard " + *recorded + ", not " + shard.text();
}

void record_shard(ResultStore& store, const ShardSelection& shard, const fs::path& batch_file) {
  if (!shard.sharded) return;
  store.set_meta(kShardMeta, shard.text());
  store.set_meta(kBatchPathMeta, fs::absolute(batch_file).lexically_normal().string());
}

}  // namespace indisim::batch
