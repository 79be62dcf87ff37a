// The result store (exactly once, durable across reopen), the CSV columns, report statistics,
// progress.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "orchestrator/batch/progress.hpp"
#include "orchestrator/batch/report.hpp"
#include "orchestrator/batch/result_store.hpp"

namespace indisim::batch {
namespace {
namespace fs = std::filesystem;

class StoreDir : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device device;
    dir_ = fs::temp_directory_path() / ("indisim_store_test_" + std::to_string(device()));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

StoredRun make_run(std::uint64_t index, double total) {
  StoredRun run;
  run.run_id = index;
  run.seed = 1000 + index;
  run.status = orchestrator::RunStatus::completed;
  run.varied = {{"controller.K_x", std::to_string(index % 2)}, {"plant.G", "1.5"}};
  run.steps = 1000;
  run.metrics = {{"rms.total", total}, {"rms.x", total}, {"max_abs.x", 1.25}, {"max_abs.u", NAN}};
  run.diagnostics = {{"rate_lag_samples", 3.0 + static_cast<double>(index)}, {"gain", 0.5}};
  run.wall_time_s = 0.5;
  run.startup_s = 0.25;
  run.build = "test";
  run.command = "indisim run a.yaml --set 'plant.F=[[0, 1]]' --seed 7";
  return run;
}

// A committed row survives closing and reopening the store, field for field (NaN comes back as
// NaN), with the controller's diagnostic outputs in their order.
TEST_F(StoreDir, RowsSurviveReopening) {
  {
    ResultStore store(dir_);
    store.insert(make_run(3, 0.125));
    store.set_meta("sweep_keys", "controller.K_x\n");
  }
  EXPECT_TRUE(ResultStore::exists(dir_));
  const ResultStore store(dir_);
  const auto rows = store.rows();
  ASSERT_EQ(rows.size(), 1u);
  const auto expected = make_run(3, 0.125);
  EXPECT_EQ(rows[0].run_id, 3u);
  EXPECT_EQ(rows[0].seed, expected.seed);
  EXPECT_EQ(rows[0].varied, expected.varied);
  EXPECT_EQ(rows[0].command, expected.command);
  ASSERT_EQ(rows[0].metrics.size(), 4u);
  EXPECT_EQ(rows[0].metrics[0], expected.metrics[0]);
  EXPECT_TRUE(std::isnan(rows[0].metrics[3].second));
  EXPECT_EQ(rows[0].diagnostics, expected.diagnostics);
  EXPECT_EQ(store.meta("sweep_keys").value_or(""), "controller.K_x\n");
  EXPECT_EQ(store.indices(), (std::set<std::uint64_t>{3}));
}

// A run index has at most one row: a second insert throws and leaves the first row untouched.
TEST_F(StoreDir, EachRunIsStoredExactlyOnce) {
  ResultStore store(dir_);
  store.insert(make_run(0, 0.5));
  EXPECT_THROW(store.insert(make_run(0, 0.75)), std::runtime_error);
  const auto rows = store.rows();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].metrics[0].second, 0.5);
  EXPECT_EQ(rows[0].varied.size(), 2u);  // the failed insert left no stray values behind
}

// results.csv has the contract's columns in the contract's order and quotes fields with commas.
// insert_all stores every row at once, or, when one index already has a row, none of them.
TEST_F(StoreDir, InsertAllStoresEveryRowOrNone) {
  ResultStore store(dir_);
  store.insert(make_run(1, 0.5));
  EXPECT_THROW(store.insert_all({make_run(0, 0.25), make_run(1, 0.5), make_run(2, 0.75)}),
               std::runtime_error);
  EXPECT_EQ(store.indices(), (std::set<std::uint64_t>{1}));
  store.insert_all({make_run(0, 0.25), make_run(2, 0.75)});
  EXPECT_EQ(store.indices(), (std::set<std::uint64_t>{0, 1, 2}));
  const auto rows = store.rows();
  EXPECT_EQ(rows[2].seed, make_run(2, 0.75).seed);
  EXPECT_EQ(rows[2].diagnostics, make_run(2, 0.75).diagnostics);
}

// A batch inserts rows while another process reads its store (a test or a script watching the
// batch's progress): every row read has all its values, metrics and diagnostics, since rows() reads
// the runs and their side tables in one snapshot; each query on its own would see the rows
// committed between them, values of a run the first query did not see. The store starts with 2000
// rows, so that each read lasts milliseconds, and the writer commits a row after another until the
// reader has read 10 times.
TEST_F(StoreDir, RowsReadWhileAnotherConnectionInsertsAreWhole) {
  constexpr std::uint64_t kRows = 2000;
  {
    std::vector<StoredRun> runs;
    for (std::uint64_t i = 0; i < kRows; ++i) runs.push_back(make_run(i, 0.5));
    ResultStore(dir_).insert_all(runs);
  }
  std::atomic<int> reads{0};
  std::thread writer([&] {
    ResultStore store(dir_);
    for (std::uint64_t i = kRows; reads < 10 && i < 10 * kRows; ++i) store.insert(make_run(i, 0.5));
  });
  const ResultStore reader(dir_);
  std::size_t partial = 0, seen = 0;
  std::string error;
  while (reads < 10) {
    try {
      const auto rows = reader.rows();
      for (const auto& row : rows) {
        partial += row.varied.size() != 2 || row.metrics.size() != 4 || row.diagnostics.size() != 2;
      }
      seen = rows.size();
    } catch (const std::exception& thrown) {
      error = thrown.what();
      reads = 10;  // the writer stops too
    }
    ++reads;
  }
  writer.join();
  EXPECT_EQ(error, "");
  EXPECT_EQ(partial, 0u);
  EXPECT_GT(seen, kRows) << "no insert fell within the reads";
}

TEST_F(StoreDir, CsvColumnsFollowTheContractOrder) {
  ResultStore store(dir_);
  store.insert(make_run(1, 0.25));
  store.insert(make_run(0, 0.5));
  const std::vector<std::string> varied{"controller.K_x", "plant.G"};
  EXPECT_EQ(
      csv_columns(store.rows(), varied),
      (std::vector<std::string>{"run_id", "seed", "status", "reason", "controller.K_x", "plant.G",
                                "steps", "crashed", "rms.total", "rms.x", "max_abs.x", "max_abs.u",
                                "wall_time_s", "startup_s", "build", "command"}));
  write_results_csv(store.rows(), varied, dir_ / "results.csv");
  std::ifstream in(dir_ / "results.csv");
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header,
            "run_id,seed,status,reason,controller.K_x,plant.G,steps,crashed,rms.total,rms.x,max_"
            "abs.x,max_abs.u,"
            "wall_time_s,startup_s,build,command");
  EXPECT_EQ(first,
            "0,1000,completed,,0,1.5,1000,false,0.5,0.5,1.25,,0.5,0.25,test,"
            "\"indisim run a.yaml --set 'plant.F=[[0, 1]]' --seed 7\"");
}

// Statistics of 1..5: mean 3, sample std sqrt(2.5), type-7 percentiles p5 = 1.2, p50 = 3, p95
// = 4.8.
TEST(Report, StatisticsUseSampleStdAndInterpolatedPercentiles) {
  const auto s = describe("rms.total", {5, 1, 4, 2, 3, NAN});
  EXPECT_EQ(s.count, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(2.5));
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.p5, 1.2);
  EXPECT_DOUBLE_EQ(s.p50, 3.0);
  EXPECT_DOUBLE_EQ(s.p95, 4.8);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
}

// Rows are grouped by sweep point; failed runs count in the group but add no metric values.
TEST(Report, GroupsBySweepPointAndLeavesFailedRunsOut) {
  std::vector<StoredRun> rows{make_run(0, 1.0), make_run(1, 2.0), make_run(2, 3.0),
                              make_run(3, 9.0)};
  rows[3].status = orchestrator::RunStatus::failed;
  const auto groups = build_report(rows, {"controller.K_x"});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].sweep[0].second, "0");
  EXPECT_EQ(groups[0].runs, 2u);
  EXPECT_DOUBLE_EQ(groups[0].metrics[0].mean, 2.0);  // runs 0 and 2
  EXPECT_EQ(groups[1].runs, 2u);
  EXPECT_EQ(groups[1].failed, 1u);
  EXPECT_DOUBLE_EQ(groups[1].metrics[0].mean, 2.0);  // run 1 only
}

// The progress line counts this invocation's runs for the rate: 10 new runs in 5 s, 20 left: 2
// runs/s, 10 s.
TEST(ProgressLine, RateAndEtaCountOnlyThisInvocation) {
  const ProgressLine progress(stderr, 40, 10);
  EXPECT_EQ(progress.text(20, 3, 5.0), "20/40 runs done, 3 failed, 2.00 runs/s, ETA 0:00:10");
  EXPECT_EQ(progress.text(10, 0, 0.0), "10/40 runs done, 0 failed, 0.00 runs/s, ETA --");
}

// The terminal bar: 20 of 40 runs fill half of a 10-cell bar and read 50%; 39 of 40 round down
// to 97% and 9 cells (a full bar only when every run is done); the counts, rate and ETA are the
// plain line's.
TEST(ProgressLine, TerminalBarShowsThePercentageDoneRoundedDown) {
  const ProgressLine progress(stderr, 40, 10);
  EXPECT_EQ(progress.bar(20, 3, 5.0, 10),
            "[#####-----]  50% 20/40 runs, 3 failed, 2.00 runs/s, ETA 0:00:10");
  EXPECT_EQ(progress.bar(39, 0, 14.5, 10),
            "[#########-]  97% 39/40 runs, 0 failed, 2.00 runs/s, ETA 0:00:01");
  EXPECT_EQ(progress.bar(40, 1, 15.0, 10),
            "[##########] 100% 40/40 runs, 1 failed, 2.00 runs/s, ETA 0:00:00");
}

}  // namespace
}  // namespace indisim::batch
