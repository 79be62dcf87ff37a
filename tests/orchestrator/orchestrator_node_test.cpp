// The orchestrator node assembles trace rows from the frames it overhears; a frame that does not
// fit its run (here a truth frame with fewer values than its signal count says) is counted out of
// order and never reaches a row. The node runs in this process; the test plays the plant, the
// sensors and the controller with its own writers.
#include "orchestrator/node/orchestrator_node.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>

#include "common/config.hpp"
#include "orchestrator/component_builders.hpp"
#include "scenario/composition.hpp"

namespace indisim::orchestrator {
namespace {

using namespace std::chrono_literals;

std::filesystem::path temporary_file(const std::string& name) {
  std::random_device device;
  return std::filesystem::temp_directory_path() /
         ("indisim_orchestrator_node_test_" + std::to_string(device()) + "_" + name);
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class OrchestratorNodeRows : public ::testing::Test {
 protected:
  OrchestratorNodeRows()
      : session_(dds::draw_session_id()),
        participant_({0, session_, "orchestrator_node_test", true}),
        dispatcher_(dds::Dispatcher::Mode::dedicated_thread),
        node_(participant_, dispatcher_),
        statuses_(participant_, participant_.topic<ComponentStatusPubSubType>(), "status"),
        truths_(participant_, participant_.topic<TruthFramesPubSubType>(), "step"),
        measurements_(participant_, participant_.topic<MeasurementFramesPubSubType>(), "step"),
        commands_(participant_, participant_.topic<ActuatorCommandsPubSubType>(), "step"),
        grants_(participant_, participant_.topic<StepGrantPubSubType>(), "step", dispatcher_,
                [this](const StepGrant&) {
                  std::lock_guard lock(mutex_);
                  ++grants_seen_;
                  changed_.notify_all();
                }) {
    for (int i = 0; i < 500 && (truths_.matched_readers() < 1 || statuses_.matched_readers() < 1 ||
                                grants_.matched_writers() < 1);
         ++i) {
      std::this_thread::sleep_for(10ms);
    }
  }
  ~OrchestratorNodeRows() override {
    dispatcher_.stop();
    std::filesystem::remove(trace_file_);
  }

  std::shared_ptr<const scenario::Scenario> linear_scenario() {
    config::LoadContext context;
    const YAML::Node root = scenario::resolve_scenario_file(
        std::string(INDISIM_CONFIG_DIR) + "/scenarios/linear_siso.yaml", {}, context);
    return std::make_shared<scenario::Scenario>(load_scenario(root, context));
  }
  void report_ready(const std::string& component, std::uint32_t run = 0) {
    ComponentStatus status;
    status.session(session_);
    status.run(run);
    status.component_name(component);
    status.state(COMPONENT_READY);
    status.step(-1);
    statuses_.write(status);
  }
  void truth(std::int64_t step, std::uint32_t signal_count, std::vector<double> values) {
    TruthFrames sample;
    sample.session(session_);
    TruthFrame& frame = sample.entries().emplace_back();
    frame.run(0);
    frame.step(step);
    frame.signal_count(signal_count);
    frame.times_ns({step * 10'000'000});
    frame.values(std::move(values));
    truths_.write(sample);
  }
  // What the node's polls return once one returns an ended run (empty after 5 s without).
  std::vector<std::pair<dds::RunKey, RunResult>> poll_until_a_run_ends() {
    std::vector<std::pair<dds::RunKey, RunResult>> finished;
    for (int i = 0; i < 500 && finished.empty(); ++i) {
      finished = node_.poll();
      std::this_thread::sleep_for(10ms);
    }
    return finished;
  }
  bool wait_for_grant() {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, 10s, [&] { return grants_seen_ > 0; });
  }

  std::uint32_t session_;
  dds::Participant participant_;
  dds::Dispatcher dispatcher_;
  OrchestratorNode node_;
  dds::Writer<ComponentStatus> statuses_;
  dds::Writer<TruthFrames> truths_;
  dds::Writer<MeasurementFrames> measurements_;
  dds::Writer<ActuatorCommands> commands_;
  std::mutex mutex_;
  std::condition_variable changed_;
  int grants_seen_ = 0;
  dds::Reader<StepGrant> grants_;
  std::filesystem::path trace_file_ = temporary_file("trace.csv");
};

// The linear demo's truth has two signals (x, u). A truth frame for step 0 that holds one value is
// refused (out of order); the well-formed frame that follows makes row 0, with its x = 0.25 and
// u = 0.5.
TEST_F(OrchestratorNodeRows, TruthFrameWithTooFewValuesIsRefused) {
  const dds::RunKey key{session_, 0};
  node_.start(RunSpec{key, linear_scenario(), trace_file_, 0, "test-0"});
  for (const char* component : {"plant", "sensors", "controller:controller"}) {
    report_ready(component);
  }
  ASSERT_TRUE(wait_for_grant()) << "the run did not start";

  truth(0, 2, {1.0});
  truth(0, 2, {0.25, 0.5});
  MeasurementFrames measurement;
  measurement.session(session_);
  MeasurementFrame& frame = measurement.entries().emplace_back();
  frame.run(0);
  frame.step(0);
  frame.values({0.25, 0.5});
  frame.stale({0, 0});
  frame.sample_times_ns({0, 0});
  measurements_.write(measurement);
  ActuatorCommands command;
  command.session(session_);
  command.controller("controller");
  ActuatorCommand& entry = command.entries().emplace_back();
  entry.run(0);
  entry.step(0);
  entry.values({0.1});
  commands_.write(command);

  std::this_thread::sleep_for(300ms);
  node_.fail(key, "test over");
  const auto finished = poll_until_a_run_ends();
  ASSERT_EQ(finished.size(), 1u);
  const RunResult& result = finished.front().second;
  EXPECT_EQ(result.steps, 1);
  EXPECT_EQ(result.lockstep.at("orchestrator").out_of_order, 1);
  const std::string trace = read_text(trace_file_);
  const auto row = trace.find('\n') + 1;
  EXPECT_EQ(trace.substr(row, trace.find('\n', row) - row),
            "0.000000000,0.25,0.5,1,0.25,0.5,0,0,0.1,controller")
      << trace;
}

// A lane's node serves thousands of runs: the instances a run registered on the node's writers
// are unregistered once it ended, while another run on the same writers goes on. Kept, the last
// samples of every ended run stayed in the writers' histories and in every reader's (the batch
// process grew by about 140 kB a run and slowed down run after run). Here the run control and the
// summary are the run's two instances that reach Fast DDS (its grants go by local delivery in
// this process); the run that goes on keeps its own.
TEST_F(OrchestratorNodeRows, AnEndedRunsInstancesAreUnregisteredWhileAnotherRunGoesOn) {
  const dds::RunKey ended{session_, 0};
  const dds::RunKey going_on{session_, 1};
  for (const auto& key : {ended, going_on}) {
    node_.start(RunSpec{key, linear_scenario(), "", 0, "test-" + std::to_string(key.run)});
    for (const char* component : {"plant", "sensors", "controller:controller"}) {
      report_ready(component, key.run);
    }
  }
  ASSERT_TRUE(wait_for_grant()) << "no run started";

  node_.fail(ended, "test over");
  const auto finished = poll_until_a_run_ends();
  ASSERT_EQ(finished.size(), 1u);
  EXPECT_EQ(finished.front().first, ended);
  // Unregistered once everything written is acknowledged (dds::Writer::forget): at a later poll.
  for (int i = 0; i < 500 && node_.unregistered_instances() < 2; ++i) {
    node_.poll();
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(node_.unregistered_instances(), 2u);
  EXPECT_TRUE(node_.poll().empty()) << "the run that goes on ended";
  EXPECT_EQ(node_.unregistered_instances(), 2u);
}

}  // namespace
}  // namespace indisim::orchestrator
