// A component whose library code throws inside a DDS callback fails the run it was stepping
// (FAILED, with the exception's message) instead of taking the process down: the node runs in
// this process with the test's own writers and reader, and a component that throws on every step.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "common/dds/component_node.hpp"
#include "common/dds/run_messages.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/ComponentStatusPubSubTypes.h"
#include "idl/TruthFramesPubSubTypes.h"

namespace indisim::dds {
namespace {

using namespace std::chrono_literals;

struct ThrowingRun : RunRecord {};

// Steps on actuator commands and throws what a library precondition throws.
class ThrowingComponent
    : public ComponentBase<ComponentNode<ThrowingComponent, ThrowingRun, ActuatorCommandsPubSubType,
                                         TruthFramesPubSubType>> {
 public:
  using ComponentBase::ComponentBase;
  static NodeNames names(const NodeOptions&) { return {"thrower", "thrower"}; }
  TransitionResult configure(const RunKey&, const RunFacts&, ThrowingRun&) {
    return TransitionResult::success();
  }
  void step(const RunKey&, ThrowingRun&, const ActuatorCommands&, const ActuatorCommand&) {
    throw std::invalid_argument("times must be strictly increasing");
  }
};
using ThrowingNode = ComponentNode<ThrowingComponent, ThrowingRun, ActuatorCommandsPubSubType,
                                   TruthFramesPubSubType>;

// The statuses the test's reader received, to wait on.
class StatusLog {
 public:
  void add(const ComponentStatus& status) {
    std::lock_guard lock(mutex_);
    statuses_.push_back(status);
    changed_.notify_all();
  }
  /// The first status in `state` (within 10 s), or nullopt.
  std::optional<ComponentStatus> wait_for(ComponentState state) {
    std::unique_lock lock(mutex_);
    std::optional<ComponentStatus> found;
    changed_.wait_for(lock, 10s, [&] {
      for (const auto& status : statuses_) {
        if (status.state() == state) found = status;
      }
      return found.has_value();
    });
    return found;
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<ComponentStatus> statuses_;
};

// In both delivery modes (inline between processes, the dispatcher's thread in one process) the
// exception becomes the run's FAILED status carrying its message, and the node keeps serving.
void expect_failed_not_aborted(Dispatcher::Mode mode) {
  const std::uint32_t session = draw_session_id();
  Participant participant({0, session, "component_node_test", true});
  Dispatcher dispatcher(mode);
  NodeOptions options;
  options.session = session;
  StatusLog log;
  Writer<RunControl> control(participant, participant.topic<RunControlPubSubType>(), "control");
  Writer<ActuatorCommands> commands(participant, participant.topic<ActuatorCommandsPubSubType>(),
                                    "step");
  Reader<ComponentStatus> statuses(participant, participant.topic<ComponentStatusPubSubType>(),
                                   "status", dispatcher,
                                   [&](const ComponentStatus& status) { log.add(status); });
  auto node = make_node<ThrowingNode>(participant, dispatcher, options);
  for (int i = 0; i < 500 && (control.matched_readers() < 1 || commands.matched_readers() < 1 ||
                              statuses.matched_writers() < 1);
       ++i) {
    std::this_thread::sleep_for(10ms);
  }
  RunFacts facts;
  facts.period = 10'000'000;
  facts.steps = 10;
  RunControl configure = configure_sample(RunKey{session, 0}, facts);
  control.write(configure);
  ASSERT_TRUE(log.wait_for(COMPONENT_CONFIGURING)) << "the run was not configured";
  ActuatorCommands sample;
  sample.session(session);
  sample.controller("controller");
  ActuatorCommand& entry = sample.entries().emplace_back();
  entry.run(0);
  entry.step(0);
  entry.values({0.1});
  commands.write(sample);
  const auto failed = log.wait_for(COMPONENT_FAILED);
  ASSERT_TRUE(failed) << "no FAILED status";
  EXPECT_NE(failed->reason().find("thrower"), std::string::npos) << failed->reason();
  EXPECT_NE(failed->reason().find("times must be strictly increasing"), std::string::npos)
      << failed->reason();
  EXPECT_EQ(node->state(), NodeState::serving);
  dispatcher.stop();
}

// Between processes the listener runs the step inline: the exception fails the run.
TEST(ComponentNodeExceptions, ThrowingStepInListenerFailsTheRunWithItsMessage) {
  expect_failed_not_aborted(Dispatcher::Mode::inline_in_listener);
}

// In one process the dispatcher's thread runs the step: the exception fails the run too.
TEST(ComponentNodeExceptions, ThrowingStepOnDispatcherThreadFailsTheRunWithItsMessage) {
  expect_failed_not_aborted(Dispatcher::Mode::dedicated_thread);
}

}  // namespace
}  // namespace indisim::dds
