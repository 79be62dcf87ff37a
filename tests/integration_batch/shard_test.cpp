// `indisim batch FILE --shard I/N` and `indisim batch merge OUT` end to end: three shards of a
// 30-run batch merge into the rows of one host, twice without a change; shards running at once on
// one DDS domain keep their samples apart; a killed shard resumes; a missing shard is listed (exit
// 1); shards of another batch file, of another build or with another result refuse to merge
// (exit 2).
#include <gtest/gtest.h>
#include <sqlite3.h>

#include "batch_helpers.hpp"

namespace indisim::test {
namespace {

// Volatile columns aside, every row of the merged results.csv equals the single-host row: the
// doubles are printed in shortest round-trip form, so equal text is equal bits.
class BatchShards : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    file_ = write_batch(dir_->path(), 6, 2.0);  // 5 gains x 6 samples = 30 runs
    const auto single = run_batch(file_, *dir_ / "single", domain_options(), *dir_ / "log_single");
    ASSERT_EQ(single.exit_code, 0) << single.standard_error;
    reference_ = stable_rows(*dir_ / "single" / "results.csv");
    ASSERT_EQ(reference_.size(), 30u);
    for (int shard = 0; shard < 3; ++shard) {
      const auto ran = run_shard(*dir_ / "sharded", shard, 3);
      ASSERT_EQ(ran.exit_code, 0) << ran.standard_error;
    }
  }
  static void TearDownTestSuite() { delete dir_; }

  static std::vector<std::string> domain_options() {
    return {"--lanes", "1", "--domain", std::to_string(own_domain())};
  }
  static Completed run_shard(const fs::path& out, int shard, int count,
                             const fs::path& file = file_) {
    auto options = domain_options();
    options.insert(options.end(), {"--shard", std::to_string(shard) + "/" + std::to_string(count)});
    return run_batch(file, out, options, out.string() + "_log" + std::to_string(shard));
  }
  // Merges `out`, which must give the single-host rows (exit 0).
  static void expect_merge_gives_the_reference(const fs::path& out) {
    const auto merged = merge(out);
    ASSERT_EQ(merged.exit_code, 0) << merged.standard_output << merged.standard_error;
    EXPECT_EQ(stable_rows(out / "results.csv"), reference_);
  }
  static Completed merge(const fs::path& out) {
    const fs::path log = out.string() + "_merge_log";
    fs::create_directories(log);
    return run_indisim({"batch", "merge", out.string()}, log, 60);
  }
  // A copy of shard `shard` of the fixture's three in `out`.
  static void copy_shard(int shard, const fs::path& out) {
    const fs::path to = out / "shards" / std::to_string(shard);
    fs::create_directories(to);
    fs::copy(*dir_ / "sharded" / "shards" / std::to_string(shard), to, fs::copy_options::recursive);
  }
  static void execute_sql(const fs::path& store, const std::string& sql) {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((store / "results.sqlite").c_str(), &db), SQLITE_OK);
    char* error = nullptr;
    EXPECT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
        << (error ? error : "");
    sqlite3_free(error);
    sqlite3_close(db);
  }

  static TempDir* dir_;
  static fs::path file_;
  static std::map<std::string, Row> reference_;
};

TempDir* BatchShards::dir_ = nullptr;
fs::path BatchShards::file_;
std::map<std::string, Row> BatchShards::reference_;

// Three shards merged give the single-host rows; merging again adds nothing and rewrites
// results.csv to the same bytes; `indisim report` reads the merged store as a single-host one.
TEST_F(BatchShards, ThreeShardsMergedGiveTheRowsOfOneHostAndMergingTwiceChangesNothing) {
  const fs::path out = *dir_ / "sharded";
  for (int shard = 0; shard < 3; ++shard)
    EXPECT_EQ(stored_rows(out / "shards" / std::to_string(shard)), 10u) << "shard " << shard;
  const auto first = merge(out);
  ASSERT_EQ(first.exit_code, 0) << first.standard_output << first.standard_error;
  EXPECT_NE(first.standard_output.find("30 of 30 runs have a row (30 added)"), std::string::npos)
      << first.standard_output;
  EXPECT_EQ(stable_rows(out / "results.csv"), reference_);
  const std::string csv = read_text(out / "results.csv");

  const auto second = merge(out);
  ASSERT_EQ(second.exit_code, 0) << second.standard_error;
  EXPECT_NE(second.standard_output.find("(0 added)"), std::string::npos) << second.standard_output;
  EXPECT_EQ(read_text(out / "results.csv"), csv);
  EXPECT_EQ(stored_rows(out), 30u);

  fs::remove(out / "report.md");
  fs::create_directories(*dir_ / "log_report");
  const auto report = run_indisim({"report", out.string()}, *dir_ / "log_report", 60);
  ASSERT_EQ(report.exit_code, 0) << report.standard_error;
  EXPECT_NE(read_text(out / "report.md").find("30 runs in the store of 30."), std::string::npos);
}

// Two shards started at once with the same --domain (so only the lanes' session partitions keep
// them apart) overlap in time and still merge into the single-host rows: no sample crossed over.
TEST_F(BatchShards, TwoShardsAtOnceOnOneDomainDoNotMixSamples) {
  const fs::path out = *dir_ / "at_once";
  std::vector<std::unique_ptr<IndisimProcess>> shards;
  for (int shard = 0; shard < 2; ++shard) {
    fs::create_directories(*dir_ / ("log_at_once" + std::to_string(shard)));
    shards.push_back(std::make_unique<IndisimProcess>(
        std::vector<std::string>{"batch", file_.string(), "--out", out.string(), "--shard",
                                 std::to_string(shard) + "/2", "--lanes", "1", "--domain",
                                 std::to_string(own_domain()), "--no-plots"},
        *dir_ / ("log_at_once" + std::to_string(shard))));
  }
  // Both hold rows while neither has finished: they ran at the same time.
  EXPECT_TRUE(wait_until(
      [&] {
        return stored_rows(out / "shards" / "0") > 0 && stored_rows(out / "shards" / "1") > 0;
      },
      120));
  EXPECT_TRUE(shards[0]->running() && shards[1]->running())
      << "one shard ended before the other stored a row";
  for (auto& shard : shards) EXPECT_EQ(shard->wait(300), 0) << shard->standard_error();
  expect_merge_gives_the_reference(out);
}

// A shard killed (SIGKILL) after a few rows resumes with --resume to the single-host rows of its
// indices, and then merges with the other shards into the single-host batch.
TEST_F(BatchShards, KilledShardResumesToTheRowsOfOneHost) {
  const fs::path out = *dir_ / "killed";
  const fs::path store = out / "shards" / "1";
  fs::create_directories(*dir_ / "log_killed");
  {
    IndisimProcess shard({"batch", file_.string(), "--out", out.string(), "--shard", "1/3",
                          "--lanes", "1", "--domain", std::to_string(own_domain()), "--no-plots"},
                         *dir_ / "log_killed");
    ASSERT_TRUE(wait_until([&] { return stored_rows(store) >= 3 || !shard.running(); }, 120));
    kill(shard.pid(), SIGKILL);
    EXPECT_EQ(shard.wait(10), 128 + SIGKILL);
  }
  const std::size_t before = stored_rows(store);
  EXPECT_LT(before, 10u) << "the shard ended before it was killed";
  const auto again = run_shard(out, 1, 3);
  EXPECT_EQ(again.exit_code, 2) << "a shard store without --resume is refused";
  auto options = domain_options();
  options.insert(options.end(), {"--shard", "1/3", "--resume"});
  const auto resumed = run_batch(file_, out, options, *dir_ / "log_resumed");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.standard_error;
  const auto rows = stable_rows(store / "results.csv");
  ASSERT_EQ(rows.size(), 10u);
  for (const auto& [run_id, row] : rows) {
    EXPECT_EQ(std::stoi(run_id) % 3, 1) << run_id;
    EXPECT_EQ(row, reference_.at(run_id)) << "run " << run_id;
  }
  copy_shard(0, out);
  copy_shard(2, out);
  expect_merge_gives_the_reference(out);
}

// Without shard 1 the merge stores the other 20 rows, names shard 1 with its ten indices and the
// command that runs them, and exits 1; once shard 1 is there the merge completes (exit 0).
TEST_F(BatchShards, MergeWithAMissingShardListsItsRunsAndExits1) {
  const fs::path out = *dir_ / "missing";
  copy_shard(0, out);
  copy_shard(2, out);
  const auto partial = merge(out);
  EXPECT_EQ(partial.exit_code, 1) << partial.standard_error;
  EXPECT_NE(partial.standard_output.find("20 of 30 runs have a row"), std::string::npos)
      << partial.standard_output;
  EXPECT_NE(partial.standard_output.find(
                "shard 1/3: no store; 10 runs without a row: 1, 4, 7, 10, 13, 16, 19, 22, 25, 28"),
            std::string::npos)
      << partial.standard_output;
  EXPECT_NE(partial.standard_output.find("--shard 1/3 --out"), std::string::npos)
      << partial.standard_output;
  EXPECT_EQ(stable_rows(out / "results.csv").size(), 20u);
  copy_shard(1, out);
  expect_merge_gives_the_reference(out);
}

// A shard of another batch file (another seed) among the fixture's shards refuses the merge with
// exit 2 and writes no merged store.
TEST_F(BatchShards, ShardsOfDifferentBatchFilesRefuseToMerge) {
  const fs::path out = *dir_ / "other_file";
  fs::create_directories(*dir_ / "other");
  const fs::path other = write_batch(*dir_ / "other", 1, 2.0);  // 5 runs
  {
    std::string text = read_text(other);
    text.replace(text.find("seed: 7"), 7, "seed: 8");
    std::ofstream(other, std::ios::trunc) << text;
  }
  const auto ran = run_shard(out, 1, 3, other);
  ASSERT_EQ(ran.exit_code, 0) << ran.standard_error;
  copy_shard(0, out);
  copy_shard(2, out);
  const auto merged = merge(out);
  EXPECT_EQ(merged.exit_code, 2) << merged.standard_output;
  EXPECT_NE(merged.standard_error.find("another batch file"), std::string::npos)
      << merged.standard_error;
  EXPECT_FALSE(batch::ResultStore::exists(out));
}

// A row of another build in one shard refuses the merge (exit 2); so does a merged row whose
// result differs from its shard's row.
TEST_F(BatchShards, ShardsOfAnotherBuildOrAnotherResultRefuseToMerge) {
  const fs::path out = *dir_ / "tampered";
  for (int shard = 0; shard < 3; ++shard) copy_shard(shard, out);
  execute_sql(out / "shards" / "2", "UPDATE runs SET build = 'fnv1a64:0' WHERE run_id = 5");
  const auto other_build = merge(out);
  EXPECT_EQ(other_build.exit_code, 2) << other_build.standard_output;
  EXPECT_NE(other_build.standard_error.find("different builds"), std::string::npos)
      << other_build.standard_error;
  EXPECT_FALSE(batch::ResultStore::exists(out));

  fs::remove_all(out / "shards" / "2");
  copy_shard(2, out);
  ASSERT_EQ(merge(out).exit_code, 0);
  execute_sql(out, "UPDATE run_metrics SET value = value * 2 WHERE run_id = 4 AND position = 0");
  const auto other_result = merge(out);
  EXPECT_EQ(other_result.exit_code, 2) << other_result.standard_output;
  EXPECT_NE(other_result.standard_error.find("run 4 has another result in shard 1"),
            std::string::npos)
      << other_result.standard_error;
}

}  // namespace
}  // namespace indisim::test
