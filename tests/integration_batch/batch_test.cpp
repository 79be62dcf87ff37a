// `indisim batch` end to end: lanes, runs per lane and lane modes do not change results, every row
// repeats alone, a killed batch resumes to every run exactly once, a killed component (or
// in-process lane) fails only its run, bad input exits 2; the report's tables and plots.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <random>

#include "batch_helpers.hpp"
#include "common/output_file.hpp"
#include "orchestrator/batch/batch_spec.hpp"
#include "orchestrator/batch/report.hpp"
#include "tests/integration/png_image.hpp"

namespace indisim::test {
namespace {

std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> out;
  for (pid_t pid : all_pids()) {
    if (parent_of(pid) == parent) out.push_back(pid);
  }
  return out;
}

// A raw summary.json field without the spaces around it.
std::string summary_field(const std::string& json, const std::string& key) {
  std::string value = json_raw_field(json, key);
  while (!value.empty() && value.back() == ' ') value.pop_back();
  return value;
}

// 10 runs on 2 lanes (5 gains x 2 Monte Carlo samples) give the rows of 1 lane (timing and build
// aside), and each row's stored command, run alone with `indisim run`, gives the row's status,
// steps and scores exactly (shortest round trip).
TEST(Batch, TwoLanesGiveTheRowsOfOneLaneAndEveryRowRepeatsAlone) {
  TempDir dir;
  const auto file = write_batch(dir.path(), 2, 2.0);
  const auto one = run_batch(file, dir / "one", {"--lanes", "1"}, dir / "log1");
  ASSERT_EQ(one.exit_code, 0) << one.standard_error;
  const auto two = run_batch(file, dir / "two", {"--lanes", "2"}, dir / "log2");
  ASSERT_EQ(two.exit_code, 0) << two.standard_error;
  const auto rows_one = stable_rows(dir / "one" / "results.csv");
  ASSERT_EQ(rows_one.size(), 10u);
  EXPECT_EQ(rows_one, stable_rows(dir / "two" / "results.csv"));
  EXPECT_NE(one.standard_output.find("10/10 runs done"), std::string::npos) << one.standard_output;

  std::set<std::string> distinct_scores;
  for (const auto& [run_id, row] : rows_one) {
    ASSERT_EQ(row.at("status"), "completed") << row.at("reason");
    distinct_scores.insert(row.at("rms.total"));
    const std::string& command = row.at("command");
    ASSERT_EQ(command.rfind("indisim run ", 0), 0u) << command;
    const fs::path out = dir / ("alone" + run_id);
    const std::string shell = std::string(INDISIM_BINARY) +
                              command.substr(std::string("indisim").size()) + " --out '" +
                              out.string() + "' > /dev/null 2>&1";
    ASSERT_EQ(std::system(shell.c_str()), 0) << shell;
    const std::string summary = read_text(out / "summary.json");
    EXPECT_EQ(summary_field(summary, "total"), row.at("rms.total")) << "run " << run_id;
    EXPECT_EQ(summary_field(summary, "steps"), row.at("steps")) << "run " << run_id;
    EXPECT_EQ(summary_field(summary, "seed"), row.at("seed")) << "run " << run_id;
    fs::remove_all(out);
  }
  // The varied parameters and seeds really reach the runs: no two runs score the same.
  EXPECT_EQ(distinct_scores.size(), 10u);
}

// SIGKILL of the batch at several random moments, each followed by --resume, ends with every run
// stored exactly once and the scores of an uninterrupted batch; the killed batch leaves no process
// behind.
TEST(Batch, ResumeAfterSigkillStoresEveryRunOnceWithTheSameScores) {
  TempDir dir;
  const auto file = write_batch(dir.path(), 8, 2.0);  // 40 runs
  const auto reference = run_batch(file, dir / "reference", {"--lanes", "2"}, dir / "logr");
  ASSERT_EQ(reference.exit_code, 0) << reference.standard_error;
  const auto expected = stable_rows(dir / "reference" / "results.csv");
  ASSERT_EQ(expected.size(), 40u);

  std::mt19937 random(20261213);  // fixed: the kill points are random but the test repeatable
  const fs::path out = dir / "killed";
  for (int round = 0; round < 3; ++round) {
    const std::size_t before = stored_rows(out);
    const std::size_t target =
        before + 1 + random() % 4;  // three rounds stay well short of 40 rows
    const auto extra_delay = std::chrono::milliseconds(random() % 150);
    fs::create_directories(dir / "logk");
    IndisimProcess batch(
        {"batch", file.string(), "--out", out.string(), "--lanes", "2", "--resume", "--no-plots"},
        dir / "logk");
    ASSERT_TRUE(wait_until([&] { return stored_rows(out) >= target || !batch.running(); }, 120));
    std::this_thread::sleep_for(extra_delay);
    const auto children = children_of(batch.pid());
    kill(batch.pid(), SIGKILL);
    EXPECT_EQ(batch.wait(10), 128 + SIGKILL);
    EXPECT_TRUE(
        wait_until([&] { return std::none_of(children.begin(), children.end(), alive); }, 10))
        << "round " << round << ": a component outlived its killed batch";
  }
  const auto resumed = run_batch(file, out, {"--lanes", "2", "--resume"}, dir / "logf");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.standard_error;
  const auto indices = batch::ResultStore(out).indices();
  EXPECT_EQ(indices.size(), 40u);
  EXPECT_EQ(*indices.rbegin(), 39u);
  EXPECT_EQ(stable_rows(out / "results.csv"), expected);
}

// SQLite's own verdict on the store in `dir` ("ok" when consistent), read-only.
std::string integrity_of(const fs::path& dir) {
  sqlite3* db = nullptr;
  std::string verdict = "cannot open";
  if (sqlite3_open_v2((dir / "results.sqlite").c_str(), &db, SQLITE_OPEN_READONLY, nullptr) ==
      SQLITE_OK) {
    sqlite3_stmt* query = nullptr;
    if (sqlite3_prepare_v2(db, "PRAGMA integrity_check", -1, &query, nullptr) == SQLITE_OK &&
        sqlite3_step(query) == SQLITE_ROW) {
      verdict = reinterpret_cast<const char*>(sqlite3_column_text(query, 0));
    } else {
      verdict = sqlite3_errmsg(db);
    }
    sqlite3_finalize(query);
  }
  sqlite3_close(db);
  return verdict;
}

// A batch whose store and kept traces are on a small disk that fills up mid-batch stops (exit 1)
// naming what it could not write and the system's reason, instead of going on or storing runs as
// failed that never failed; the store passes SQLite's integrity check; once the space is back,
// --resume runs every run without a row once, and the rows equal those of an uninterrupted batch
// (so no half row and no row of a run whose outputs were lost was kept).
TEST(Batch, FullDiskStopsTheBatchAndResumeCompletesItOnceSpaceIsBack) {
  TempDir dir;
  SmallDisk disk(dir, "2m");
  if (!disk.mounted()) GTEST_SKIP() << "cannot mount a tmpfs (not root?)";
  // A fresh lane's first run may wait longer than the default 4 s for its processes on a loaded
  // machine; the test is about the disk.
  const auto file = write_batch(dir.path(), 2, 2.0, "timeouts.ready_s: 30");  // 10 runs
  const auto reference = run_batch(file, dir / "reference", {"--lanes", "2"}, dir / "logr");
  ASSERT_EQ(reference.exit_code, 0) << reference.standard_error;
  const auto expected = stable_rows(dir / "reference" / "results.csv");
  ASSERT_EQ(expected.size(), 10u);

  const fs::path out = disk.path() / "out";
  fs::create_directories(dir / "log");
  IndisimProcess batch({"batch", file.string(), "--out", out.string(), "--lanes", "1",
                        "--keep-traces", "all", "--no-plots"},
                       dir / "log");
  ASSERT_TRUE(wait_until([&] { return stored_rows(out) >= 2 || !batch.running(); }, 120));
  ASSERT_TRUE(batch.running()) << "the batch ended before the disk was full";
  disk.fill();
  EXPECT_EQ(batch.wait(60), 1) << batch.standard_error();
  const std::string error = batch.standard_error();
  EXPECT_NE(error.find("No space left on device"), std::string::npos) << error;
  EXPECT_NE(error.find(out.string()), std::string::npos) << "names the file: " << error;
  EXPECT_NE(error.find("--resume"), std::string::npos) << error;
  EXPECT_EQ(integrity_of(out), "ok");
  const std::size_t stored = stored_rows(out);
  EXPECT_GE(stored, 2u);
  EXPECT_LT(stored, 10u) << "the batch went on after the disk was full";

  disk.free_space();
  const auto resumed = run_batch(file, out, {"--lanes", "1", "--resume"}, dir / "logf");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.standard_error;
  EXPECT_EQ(integrity_of(out), "ok");
  EXPECT_EQ(batch::ResultStore(out).indices().size(), 10u);
  EXPECT_EQ(stable_rows(out / "results.csv"), expected);
}

// Runs a batch of 5 x `samples` runs of `duration_s` (2000 steps for 20 s) on one lane with
// `runs_per_lane` and `lane_mode`, sends `signal` (SIGKILL unless said) to the lane's `victim`
// child (`plant` of a processes lane, the whole `lane` of an in-process one) while a run is in
// flight once `rows_before` rows are stored, and returns the rows of the finished batch (exit 0),
// checking that each failed run's reason holds `reason` (default: the victim's death) and names
// the lane, that its summary.json names the scenario, and, in a processes lane, that it kept its
// trace (an in-process lane's orchestrator, which writes the trace under a temporary name until
// the run ends, went with its process: the batch removes that file).
std::map<std::string, Row> rows_after_killing(const TempDir& dir, int samples,
                                              const std::string& runs_per_lane,
                                              std::size_t rows_before, const std::string& lane_mode,
                                              const std::string& victim, double duration_s = 20.0,
                                              int signal = SIGKILL, std::string reason = "") {
  if (reason.empty()) reason = victim + " process died";
  const auto file = write_batch(dir.path(), samples, duration_s);
  const fs::path out = dir / "out";
  fs::create_directories(dir / "log");
  IndisimProcess batch({"batch", file.string(), "--out", out.string(), "--lanes", "1",
                        "--runs-per-lane", runs_per_lane, "--lane-mode", lane_mode, "--no-plots"},
                       dir / "log");
  // A run in flight has its trace directory (kept only for failed runs once it ends).
  // The batch removes the directories of completed runs meanwhile: hence the error codes.
  const auto in_flight = [&] {
    std::error_code error;
    for (fs::directory_iterator entry(out / "traces", error), end; !error && entry != end;
         entry.increment(error)) {
      if (!fs::exists(entry->path() / "summary.json", error) && !error) return true;
    }
    return false;
  };
  EXPECT_TRUE(wait_until(
      [&] { return (stored_rows(out) >= rows_before && in_flight()) || !batch.running(); }, 120));
  const pid_t child = child_matching(batch.pid(), "node " + victim);
  EXPECT_GT(child, 0);
  if (child <= 0) return {};
  kill(child, signal);
  EXPECT_EQ(batch.wait(300), 0) << batch.standard_error();
  const auto rows = stable_rows(out / "results.csv");
  for (const auto& [run_id, row] : rows) {
    if (row.at("status") == "completed") continue;
    EXPECT_NE(row.at("reason").find(reason), std::string::npos) << row.at("reason");
    EXPECT_NE(row.at("reason").find("(lane 0)"), std::string::npos) << row.at("reason");
    const fs::path trace = out / "traces" / run_id / "trace.csv";
    if (lane_mode == "processes") {
      EXPECT_TRUE(fs::exists(trace)) << "the failed run's trace is kept";
    } else {
      EXPECT_FALSE(fs::exists(temporary_path_of(trace))) << "no partial trace is left";
    }
    const std::string summary = read_text(out / "traces" / run_id / "summary.json");
    EXPECT_NE(summary.find("\"scenario\": \"linear_siso\""), std::string::npos) << summary;
  }
  return rows;
}

int failed_rows(const std::map<std::string, Row>& rows) {
  return static_cast<int>(std::count_if(rows.begin(), rows.end(), [](const auto& entry) {
    return entry.second.at("status") != "completed";
  }));
}

// Killing a lane's plant mid-run fails that run with the plant's death as reason; the lane is
// restarted and every other run completes.
TEST(Batch, KilledComponentFailsItsRunAndTheRestComplete) {
  TempDir dir;
  const auto rows = rows_after_killing(dir, 2, "1", 2, "processes", "plant");  // 10 runs
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(failed_rows(rows), 1);
}

// With four runs per lane a killed plant fails the runs its lane was stepping (at most four, each
// with the plant's death as reason); the lane is restarted and every other run completes: no run
// waits for a dead one, whether in the same wave or in the next lane.
TEST(Batch, KilledComponentAtFourRunsPerLaneFailsOnlyTheRunsInFlight) {
  TempDir dir;
  const auto rows = rows_after_killing(dir, 4, "4", 4, "processes", "plant");  // 20 runs
  ASSERT_EQ(rows.size(), 20u);
  EXPECT_GE(failed_rows(rows), 1);
  EXPECT_LE(failed_rows(rows), 4);
}

// Killing an in-process lane's one process mid-run fails the run in flight with the lane
// process's death as reason; the lane is restarted and every other run completes. Runs of 20000
// steps (about 0.2 s in process) make the moments between two runs, when no run is in flight, a
// small part of the lane's time.
TEST(Batch, KilledInProcessLaneFailsItsRunAndTheRestComplete) {
  TempDir dir;
  const auto rows = rows_after_killing(dir, 1, "1", 2, "inprocess", "lane", 200.0);  // 5 runs
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(failed_rows(rows), 1);
}

// A stopped in-process lane process (SIGSTOP: alive, but its threads no longer run) fails the run
// in flight once its participant has been silent for a DDS lease, naming the lane; the batch kills
// and restarts the lane, and every other run completes.
TEST(Batch, StoppedInProcessLaneFailsItsRunAndTheRestComplete) {
  TempDir dir;
  const auto rows = rows_after_killing(dir, 1, "1", 2, "inprocess", "lane", 200.0, SIGSTOP,
                                       "lane process stopped answering");  // 5 runs
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(failed_rows(rows), 1);
}

// SIGINT stops the batch cleanly: exit 130, the committed rows are in results.csv, no process is
// left.
TEST(Batch, SigintKeepsCommittedRowsAndLeavesNoProcess) {
  TempDir dir;
  const auto file = write_batch(dir.path(), 8, 2.0);
  const fs::path out = dir / "out";
  fs::create_directories(dir / "log");
  IndisimProcess batch(
      {"batch", file.string(), "--out", out.string(), "--lanes", "2", "--no-plots"}, dir / "log");
  ASSERT_TRUE(wait_until([&] { return stored_rows(out) >= 3 || !batch.running(); }, 120));
  const auto children = children_of(batch.pid());
  ASSERT_FALSE(children.empty());
  kill(batch.pid(), SIGINT);
  EXPECT_EQ(batch.wait(30), 130) << batch.standard_error();
  EXPECT_TRUE(std::none_of(children.begin(), children.end(), alive));
  const std::size_t stored = stored_rows(out);
  EXPECT_GE(stored, 3u);
  EXPECT_LT(stored, 40u);
  EXPECT_EQ(stable_rows(out / "results.csv").size(), stored);
  // The interrupted batch is a result store now: without --resume it is refused.
  const auto again = run_batch(file, out, {}, dir / "log2", 60);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.standard_error.find("--resume"), std::string::npos) << again.standard_error;
}

// One lane's processes serve four runs of one session at once, 40 runs of 1000 steps, and give the
// rows of one run at a time (timing and build aside), every run completed: ended runs leave nothing
// behind that slows the next rounds (unregistered while other runs were in flight, they left
// samples in the writers' histories whose GAPs grew every round until heartbeats were missed).
TEST(Batch, FourRunsAtOnceOnOneLaneGiveTheRowsOfOneAtATime) {
  TempDir dir;
  const auto file = write_batch(dir.path(), 8, 10.0);  // 40 runs
  std::map<std::string, std::map<std::string, Row>> rows;
  for (const std::string per_lane : {"4", "1"}) {
    const fs::path out = dir / ("r" + per_lane);
    const auto result =
        run_batch(file, out, {"--lanes", "1", "--runs-per-lane", per_lane}, dir / "log", 120);
    ASSERT_EQ(result.exit_code, 0) << result.standard_error;
    rows[per_lane] = stable_rows(out / "results.csv");
    for (const auto& [run_id, row] : rows[per_lane]) {
      EXPECT_EQ(row.at("status"), "completed")
          << "R=" << per_lane << " run " << run_id << ": " << row.at("reason");
    }
  }
  EXPECT_EQ(rows["4"].size(), 40u);
  EXPECT_EQ(rows["4"], rows["1"]);
}

// In-process lanes (each lane's plant, sensors and controller in one process) give the rows of
// process lanes, 40 runs on 2 lanes of 4 runs each, timing aside: the same nodes compute the same
// numbers whatever process holds them.
TEST(Batch, InProcessLanesGiveTheRowsOfProcessLanes) {
  TempDir dir;
  const auto file = write_batch(dir.path(), 8, 2.0);  // 40 runs
  std::map<std::string, std::map<std::string, Row>> rows;
  for (const std::string mode : {"processes", "inprocess"}) {
    const fs::path out = dir / mode;
    const auto result = run_batch(
        file, out, {"--lanes", "2", "--runs-per-lane", "4", "--lane-mode", mode}, dir / "log", 120);
    ASSERT_EQ(result.exit_code, 0) << result.standard_error;
    rows[mode] = stable_rows(out / "results.csv");
    for (const auto& [run_id, row] : rows[mode]) {
      EXPECT_EQ(row.at("status"), "completed")
          << mode << " run " << run_id << ": " << row.at("reason");
    }
  }
  EXPECT_EQ(rows["processes"].size(), 40u);
  EXPECT_EQ(rows["inprocess"], rows["processes"]);
}

// SIGKILL of an in-process batch after its first rows, then --resume with in-process lanes, ends
// with every run stored exactly once and the rows of an uninterrupted in-process batch; the lane
// processes die with their batch.
TEST(Batch, ResumeCompletesAKilledInProcessBatch) {
  TempDir dir;
  // 10 runs of 4000 steps, one at a time per lane: rows come one by one, so the kill finds most
  // runs without a row.
  const auto file = write_batch(dir.path(), 2, 40.0);
  const std::vector<std::string> lanes{"--lanes", "2", "--lane-mode", "inprocess"};
  const auto reference = run_batch(file, dir / "reference", lanes, dir / "logr", 120);
  ASSERT_EQ(reference.exit_code, 0) << reference.standard_error;
  const auto expected = stable_rows(dir / "reference" / "results.csv");
  ASSERT_EQ(expected.size(), 10u);

  const fs::path out = dir / "killed";
  fs::create_directories(dir / "logk");
  std::vector<std::string> arguments{"batch", file.string(), "--out", out.string(), "--no-plots"};
  arguments.insert(arguments.end(), lanes.begin(), lanes.end());
  IndisimProcess batch(arguments, dir / "logk");
  ASSERT_TRUE(wait_until([&] { return stored_rows(out) >= 2 || !batch.running(); }, 120));
  const auto children = children_of(batch.pid());
  kill(batch.pid(), SIGKILL);
  EXPECT_EQ(batch.wait(10), 128 + SIGKILL);
  EXPECT_TRUE(wait_until([&] { return std::none_of(children.begin(), children.end(), alive); }, 10))
      << "a lane process outlived its killed batch";
  EXPECT_LT(stored_rows(out), 10u) << "the batch ended before it was killed";

  auto resume = lanes;
  resume.push_back("--resume");
  const auto resumed = run_batch(file, out, resume, dir / "logf", 120);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.standard_error;
  EXPECT_EQ(batch::ResultStore(out).indices().size(), 10u);
  EXPECT_EQ(stable_rows(out / "results.csv"), expected);
}

// In-process lanes run on this host only: with --workers the batch exits 2 before it waits for
// any worker, saying why.
TEST(Batch, InProcessLanesWithWorkersExitTwo) {
  TempDir dir;
  const auto file = write_batch(dir.path(), 1, 1.0);
  const auto result =
      run_batch(file, dir / "out", {"--workers", "1", "--lane-mode", "inprocess"}, dir / "log", 60);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.standard_error.find("--lane-mode inprocess runs local lanes only"),
            std::string::npos)
      << result.standard_error;
}

// Bad batch files exit 2 before anything runs, naming the key path.
TEST(Batch, BadBatchFilesExitTwoWithTheKeyPath) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"sweep: { plant.F: [] }\n", "sweep.plant.F"},
      {"monte_carlo: { vary: { plant.G: { normal: [1, -0.1] } } }\n",
       "monte_carlo.vary.plant.G.normal[1]"},
      {"sweep: { controller.no_such_key: [1, 2] }\n", "controller.no_such_key"},
      {"sweeps: { plant.F: [1] }\n", "sweeps"}};
  int n = 0;
  for (const auto& [body, path] : cases) {
    const fs::path file = dir / ("bad" + std::to_string(n++) + ".yaml");
    std::ofstream(file) << "base: " << scenario_path("linear_siso") << "\n" << body;
    const auto result = run_batch(file, dir / "out", {}, dir / "log", 60);
    EXPECT_EQ(result.exit_code, 2) << body;
    EXPECT_NE(result.standard_error.find(path), std::string::npos) << result.standard_error;
    EXPECT_FALSE(batch::ResultStore::exists(dir / "out")) << "nothing may start for a bad file";
  }
}

// A store of two sweep points (controller.K_x = 3 and 7) with a Monte Carlo variable (plant.G) and
// rms.total in rad: report.md prints each statistic to 4 significant digits with the unit (for
// K_x = 3 the values 0.123456 and 0.234567: mean 0.1790115 -> 0.179, sample std 0.111111 / sqrt(2)
// = 0.0785668 -> 0.07857, min 0.1235, p5 = 0.123456 + 0.05 * 0.111111 -> 0.129, p95 -> 0.229, max
// 0.2346); report.csv keeps them exactly; the plots are one box plot per metric (both groups in
// it, no histogram pooling them) and a scatter of rms.total against plant.G, each linked from
// report.md. A report without plots (--no-plots) then has the same tables, links no plot and leaves
// none of the earlier report's.
TEST(Report, RoundsWithUnitsAndDrawsBoxesPerSweepPointAndMonteCarloScattersOrOnlyTheTables) {
  TempDir dir;
  {
    batch::ResultStore store(dir.path());
    store.set_meta("sweep_keys", "controller.K_x\n");
    store.set_meta("varied_keys", "controller.K_x\nplant.G\n");
    store.set_meta("metric_units", "rms.total\trad\nrms.x\trad\n");
    const std::vector<std::pair<std::string, double>> runs{
        {"3", 0.123456}, {"3", 0.234567}, {"7", 0.5}, {"7", 0.75}};
    std::vector<batch::StoredRun> rows;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      batch::StoredRun run;
      run.run_id = i;
      run.status = orchestrator::RunStatus::completed;
      run.varied = {{"controller.K_x", runs[i].first}, {"plant.G", std::to_string(1.0 + 0.1 * i)}};
      run.metrics = {{"rms.total", runs[i].second}, {"rms.x", runs[i].second}};
      rows.push_back(run);
    }
    store.insert_all(rows);
    batch::write_results_csv(rows, {"controller.K_x", "plant.G"}, dir.path() / "results.csv");
  }
  EXPECT_EQ(batch::write_report(dir.path(), batch::ReportPlots::drawn), "");
  const std::string md = read_text(dir.path() / "report.md");
  EXPECT_NE(md.find("| rms.total | rad | 2 | 0.179 | 0.07857 | 0.1235 | 0.129 | 0.179 | 0.229 | "
                    "0.2346 |"),
            std::string::npos)
      << md;
  const std::string csv = read_text(dir.path() / "report.csv");
  EXPECT_NE(csv.find("\"3\",rms.total,rad,2,0.17901"), std::string::npos) << csv;
  for (const char* plot : {"box_rms.total.png", "box_rms.x.png", "scatter_plant.G.png"}) {
    EXPECT_NE(md.find(std::string("(plots/") + plot + ")"), std::string::npos) << plot << "\n"
                                                                               << md;
    const PngImage image = read_png(dir.path() / "plots" / plot);
    EXPECT_TRUE(image.valid) << plot;
    EXPECT_GT(image.colours, 3) << plot;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "plots" / "hist_rms.total.png"));

  EXPECT_EQ(batch::write_report(dir.path(), batch::ReportPlots::skipped), "");
  const std::string tables_only = read_text(dir.path() / "report.md");
  EXPECT_EQ(tables_only.find("(plots/"), std::string::npos) << tables_only;
  EXPECT_EQ(tables_only, md.substr(0, md.find("\n## Plots\n")));
  EXPECT_EQ(read_text(dir.path() / "report.csv"), csv);
  EXPECT_FALSE(fs::exists(dir.path() / "plots"));
}

// A Monte Carlo draw the key's validator rejects (a dropout probability of 1 or more) exits 2
// before anything runs, naming the first such run's index, the key and the value drawn; which run
// that is follows from the documented draws (batch_spec.hpp), computed here from the file.
TEST(Batch, AnOutOfRangeDrawNamesTheRunAndTheKey) {
  TempDir dir;
  const std::string body =
      "base: " + scenario_path("linear_siso") +
      "\nmonte_carlo: { samples: 40, vary: { sensors.x.dropout_p: { uniform: [0.5, 1.5] } } }\n";
  const fs::path file = dir / "draws.yaml";
  std::ofstream(file) << body;
  const auto spec = batch::parse_batch(body, dir.path());
  std::uint64_t first = 0;
  while (std::stod(spec.point(first).varied.at(0).second) < 1.0) ++first;
  const auto result = run_batch(file, dir / "out", {}, dir / "log", 60);
  EXPECT_EQ(result.exit_code, 2) << result.standard_error;
  const std::string expected =
      "sensors.x.dropout_p: run " + std::to_string(first) +
      ", where sensors.x.dropout_p = " + spec.point(first).varied.at(0).second + ": ";
  EXPECT_NE(result.standard_error.find(expected), std::string::npos)
      << expected << "\nnot in: " << result.standard_error;
  EXPECT_FALSE(batch::ResultStore::exists(dir / "out"));
}

}  // namespace
}  // namespace indisim::test
