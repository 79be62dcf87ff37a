// The plant node steps the runs of a session as one wave (DESIGN.md, many runs per message): it
// produces the next truth frame of every run of a session at once, in one truth_frames sample, as
// soon as each run that may advance has its command, so R runs per lane cost one sample per hop.
// The node runs in this process with the test's own writers and reader (no other component).
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

#include "common/config.hpp"
#include "orchestrator/scenario.hpp"
#include "plant/node/plant_node.hpp"

namespace indisim::plant {
namespace {

using namespace std::chrono_literals;

class TruthLog {
 public:
  void add(const TruthFrames& sample) {
    std::lock_guard lock(mutex_);
    samples_.push_back(sample);
    changed_.notify_all();
  }
  /// The samples once there are `count` (or those there are after 5 s).
  std::vector<TruthFrames> wait_for(std::size_t count) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, 5s, [&] { return samples_.size() >= count; });
    return samples_;
  }
  /// The samples once they hold `count` frames in all (or those there are after 5 s).
  std::vector<TruthFrames> wait_for_frames(std::size_t count) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, 5s, [&] {
      std::size_t frames = 0;
      for (const auto& sample : samples_) frames += sample.entries().size();
      return frames >= count;
    });
    return samples_;
  }
  /// The samples after `quiet` in which none may arrive.
  std::vector<TruthFrames> after(std::chrono::milliseconds quiet) {
    std::this_thread::sleep_for(quiet);
    std::lock_guard lock(mutex_);
    return samples_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<TruthFrames> samples_;
};

std::vector<std::pair<std::uint32_t, std::int64_t>> runs_and_steps(const TruthFrames& sample) {
  std::vector<std::pair<std::uint32_t, std::int64_t>> out;
  for (const auto& frame : sample.entries()) out.emplace_back(frame.run(), frame.step());
  return out;
}

dds::NodeOptions options_for(std::uint32_t session) {
  dds::NodeOptions options;
  options.session = session;
  return options;
}

class PlantNodeWave : public ::testing::Test {
 protected:
  PlantNodeWave()
      : session_(dds::draw_session_id()),
        participant_({0, session_, "plant_node_test", true}),
        dispatcher_(dds::Dispatcher::Mode::dedicated_thread),
        plant_(participant_, dispatcher_, options_for(session_)),
        control_(participant_, participant_.topic<RunControlPubSubType>(), "control"),
        grants_(participant_, participant_.topic<StepGrantPubSubType>(), "step"),
        commands_(participant_, participant_.topic<ActuatorCommandsPubSubType>(), "step"),
        truth_(participant_, participant_.topic<TruthFramesPubSubType>(), "step", dispatcher_,
               [this](const TruthFrames& sample) { log_.add(sample); }) {
    config::LoadContext context;
    const auto root = orchestrator::resolve_scenario_file(
        std::string(INDISIM_CONFIG_DIR) + "/scenarios/linear_siso.yaml", {}, context);
    scenario_text_ = orchestrator::emit_yaml(root);
    for (int i = 0; i < 500 && (grants_.matched_readers() < 1 || commands_.matched_readers() < 1 ||
                                truth_.matched_writers() < 1 || control_.matched_readers() < 1);
         ++i) {
      std::this_thread::sleep_for(10ms);
    }
  }

  void control(std::uint32_t run, RunCommand command) {
    RunControl sample;
    sample.session(session_);
    sample.run(run);
    sample.command(command);
    sample.seed(1);
    sample.scenario_yaml(scenario_text_);
    control_.write(sample);
  }
  void grant(std::uint32_t run, std::int64_t step) {
    StepGrant sample;
    sample.session(session_);
    sample.run(run);
    sample.step(step);
    grants_.write(sample);
  }
  // One command (the linear plant has one actuator) per (run, step), in one sample.
  void command(const std::vector<std::pair<std::uint32_t, std::int64_t>>& runs_steps) {
    ActuatorCommands sample;
    sample.session(session_);
    sample.controller("controller");
    for (const auto& [run, step] : runs_steps) {
      ActuatorCommand& entry = sample.entries().emplace_back();
      entry.run(run);
      entry.step(step);
      entry.values({0.1});
    }
    commands_.write(sample);
  }

  std::uint32_t session_;
  dds::Participant participant_;
  dds::Dispatcher dispatcher_;
  PlantNode plant_;
  dds::Writer<RunControl> control_;
  dds::Writer<StepGrant> grants_;
  dds::Writer<ActuatorCommands> commands_;
  TruthLog log_;
  dds::Reader<TruthFrames> truth_;
  std::string scenario_text_;
};

using Steps = std::vector<std::pair<std::uint32_t, std::int64_t>>;

// Three runs granted 10 steps each send their initial truth (frame 0, which needs no command); the
// next frames wait until all three commands of step 0 are there, even when two come early, and then
// leave in one sample. A run that ends no longer holds the others back: with the commands of step 1
// for runs 0 and 1 only, their frames 2 leave together once run 2 is ended.
TEST_F(PlantNodeWave, RunsOfASessionAdvanceTogetherInOneSample) {
  for (std::uint32_t run = 0; run < 3; ++run) control(run, RUN_CONFIGURE);
  std::this_thread::sleep_for(200ms);  // configured (parsing the scenario) before the grants
  for (std::uint32_t run = 0; run < 3; ++run) grant(run, 10);
  auto samples = log_.wait_for_frames(3);
  std::set<std::uint32_t> initial;
  for (const auto& sample : samples) {
    for (const auto& [run, step] : runs_and_steps(sample)) {
      EXPECT_EQ(step, 0);
      initial.insert(run);
    }
  }
  ASSERT_EQ(initial, (std::set<std::uint32_t>{0, 1, 2})) << "one initial frame per run";
  const std::size_t before = samples.size();

  command({{0, 0}, {1, 0}});
  EXPECT_EQ(log_.after(300ms).size(), before) << "runs 0 and 1 must wait for run 2";
  command({{2, 0}});
  samples = log_.wait_for(before + 1);
  ASSERT_EQ(samples.size(), before + 1);
  EXPECT_EQ(runs_and_steps(samples.back()), (Steps{{0, 1}, {1, 1}, {2, 1}}));

  command({{0, 1}, {1, 1}});
  EXPECT_EQ(log_.after(300ms).size(), before + 1) << "runs 0 and 1 must wait for run 2";
  control(2, RUN_END);
  samples = log_.wait_for(before + 2);
  ASSERT_EQ(samples.size(), before + 2);
  EXPECT_EQ(runs_and_steps(samples.back()), (Steps{{0, 2}, {1, 2}}));
}

}  // namespace
}  // namespace indisim::plant
