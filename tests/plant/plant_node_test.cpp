// The plant node steps the runs of a session as one wave (docs/ARCHITECTURE.md, "Many runs per
// message"): it
// produces the next truth frame of every run of a session at once, in one truth_frames sample, as
// soon as each run that may advance has its command, so R runs per lane cost one sample per hop.
// The node runs in this process with the test's own writers and reader (no other component).
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "common/config.hpp"
#include "common/dds/run_messages.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/ComponentStatusPubSubTypes.h"
#include "idl/StepGrantPubSubTypes.h"
#include "idl/TruthFramesPubSubTypes.h"
#include "orchestrator/component_builders.hpp"
#include "plant/node/plant_node.hpp"
#include "scenario/composition.hpp"

namespace indisim::plant {
namespace {

using namespace std::chrono_literals;

// The samples a test reader received, to wait on.
template <class Sample>
class SampleLog {
 public:
  void add(const Sample& sample) {
    std::lock_guard lock(mutex_);
    samples_.push_back(sample);
    changed_.notify_all();
  }
  /// The samples once `done(samples)` holds (or those there are after 10 s).
  template <class Done>
  std::vector<Sample> wait_until(Done done) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, 10s, [&] { return done(samples_); });
    return samples_;
  }
  std::vector<Sample> wait_for(std::size_t count) {
    return wait_until([&](const auto& samples) { return samples.size() >= count; });
  }
  /// The samples after `quiet` in which none may arrive.
  std::vector<Sample> after(std::chrono::milliseconds quiet) {
    std::this_thread::sleep_for(quiet);
    std::lock_guard lock(mutex_);
    return samples_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Sample> samples_;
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
        plant_(make_plant_node(participant_, dispatcher_, options_for(session_))),
        control_(participant_, participant_.topic<RunControlPubSubType>(), "control"),
        grants_(participant_, participant_.topic<StepGrantPubSubType>(), "step"),
        commands_(participant_, participant_.topic<ActuatorCommandsPubSubType>(), "step"),
        truth_(participant_, participant_.topic<TruthFramesPubSubType>(), "step", dispatcher_,
               [this](const TruthFrames& sample) { log_.add(sample); }),
        statuses_(participant_, participant_.topic<ComponentStatusPubSubType>(), "status",
                  dispatcher_, [this](const ComponentStatus& sample) { status_log_.add(sample); }) {
    config::LoadContext context;
    const auto root = scenario::resolve_scenario_file(
        std::string(INDISIM_CONFIG_DIR) + "/scenarios/linear_siso.yaml", {}, context);
    facts_ = orchestrator::load_scenario(root, context).facts;
    for (int i = 0; i < 500 && (grants_.matched_readers() < 1 || commands_.matched_readers() < 1 ||
                                truth_.matched_writers() < 1 || control_.matched_readers() < 1);
         ++i) {
      std::this_thread::sleep_for(10ms);
    }
  }

  void control(std::uint32_t run, RunCommand command) {
    RunControl sample = dds::configure_sample(dds::RunKey{session_, run}, facts_);
    sample.command(command);
    control_.write(sample);
  }
  void grant(std::uint32_t run, std::int64_t step) {
    StepGrant sample;
    sample.session(session_);
    sample.run(run);
    sample.step(step);
    // The commands come from this participant: the plant takes the controller's from it only.
    sample.controllers(dds::to_samples(dds::ControllerWriters{{"controller", participant_.id()}}));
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
  std::unique_ptr<dds::Node> plant_;
  dds::Writer<RunControl> control_;
  dds::Writer<StepGrant> grants_;
  dds::Writer<ActuatorCommands> commands_;
  SampleLog<TruthFrames> log_;
  dds::Reader<TruthFrames> truth_;
  SampleLog<ComponentStatus> status_log_;
  dds::Reader<ComponentStatus> statuses_;
  RunFacts facts_;
};

using Steps = std::vector<std::pair<std::uint32_t, std::int64_t>>;

// Run 0 alone sends its initial truth (frame 0 needs no command). Runs 1 and 2, granted while run 0
// waits for its command, join its wave: their frames 0 leave with run 0's frame 1, in one sample,
// once that command is there. From then on the three runs' frames wait until all three commands are
// there, even when two come early, and leave in one sample. A run that ends no longer holds the
// others back: with the commands of runs 0 and 1 only, their frames leave together once run 2 is
// ended.
TEST_F(PlantNodeWave, RunsOfASessionAdvanceTogetherInOneSample) {
  for (std::uint32_t run = 0; run < 3; ++run) control(run, RUN_CONFIGURE);
  // A grant for a run the plant has not configured yet is ignored (the orchestrator grants only
  // after READY): wait for the three runs' status.
  status_log_.wait_until([](const std::vector<ComponentStatus>& statuses) {
    std::set<std::uint32_t> configured;
    for (const auto& status : statuses) configured.insert(status.run());
    return configured.size() == 3;
  });
  grant(0, 10);
  auto samples = log_.wait_for(1);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(runs_and_steps(samples.back()), (Steps{{0, 0}}));

  grant(1, 10);
  grant(2, 10);
  EXPECT_EQ(log_.after(300ms).size(), 1u) << "runs 1 and 2 must wait for run 0's wave";
  command({{0, 0}});
  samples = log_.wait_for(2);
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(runs_and_steps(samples.back()), (Steps{{0, 1}, {1, 0}, {2, 0}}));

  command({{0, 1}, {1, 0}});
  EXPECT_EQ(log_.after(300ms).size(), 2u) << "runs 0 and 1 must wait for run 2";
  command({{2, 0}});
  samples = log_.wait_for(3);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_EQ(runs_and_steps(samples.back()), (Steps{{0, 2}, {1, 1}, {2, 1}}));

  command({{0, 2}, {1, 1}});
  EXPECT_EQ(log_.after(300ms).size(), 3u) << "runs 0 and 1 must wait for run 2";
  control(2, RUN_END);
  samples = log_.wait_for(4);
  ASSERT_EQ(samples.size(), 4u);
  EXPECT_EQ(runs_and_steps(samples.back()), (Steps{{0, 3}, {1, 2}}));
}

}  // namespace
}  // namespace indisim::plant
