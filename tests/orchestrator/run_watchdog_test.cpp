// The run watchdog names who fell silent: one component by name, several (a network cut between
// hosts silences all of them at once) as contact lost with each of them, never the first alone.
#include "orchestrator/run_watchdog.hpp"

#include <gtest/gtest.h>

#include "common/component_names.hpp"

namespace indisim::orchestrator {
namespace {

using Clock = RunWatchdog::Clock;

ComponentStatus status_of(const std::string& name) {
  ComponentStatus status;
  status.component_name(name);
  status.state(COMPONENT_READY);
  return status;
}

const std::string kController = controller_component(kMainController);

// Heard at t0 and, for `still_heard`, again 2.9 s later (a heartbeat 0.1 s ago); asked 3 s after
// t0 (heartbeat_s 2.5 s).
std::string reason_when_silent(const std::vector<std::string>& still_heard) {
  const scenario::Timeouts timeouts;  // heartbeat_s 2.5 s, step_s 3 s
  const auto t0 = Clock::now();
  RunWatchdog watchdog(timeouts, t0);
  for (const std::string& name :
       {std::string(kPlantComponent), std::string(kSensorsComponent), kController}) {
    watchdog.heard(status_of(name), t0);
  }
  for (const auto& name : still_heard)
    watchdog.heard(status_of(name), t0 + std::chrono::milliseconds(2900));
  watchdog.progressed(t0 + std::chrono::milliseconds(2900));
  return watchdog.stalled(t0 + std::chrono::seconds(3), kController, "plant", 10).value_or("");
}

// One silent component is named alone.
TEST(RunWatchdog, OneSilentComponentIsNamed) {
  const std::string reason = reason_when_silent({std::string(kPlantComponent), kController});
  EXPECT_EQ(reason.find(kSensorsComponent), 0u) << reason;
  EXPECT_NE(reason.find("stopped answering"), std::string::npos) << reason;
}

// Three silent components: the reason says contact with all three was lost and names each.
TEST(RunWatchdog, SeveralSilentComponentsAreAllNamed) {
  const std::string reason = reason_when_silent({});
  EXPECT_NE(reason.find("contact lost with 3 components"), std::string::npos) << reason;
  for (const std::string& name :
       {std::string(kPlantComponent), std::string(kSensorsComponent), kController}) {
    EXPECT_NE(reason.find(name), std::string::npos) << name << " not in: " << reason;
  }
}

// A cut silences every component at once, but their heartbeats' phases differ: the plant's last
// came 2.6 s before the question, past the 2.5 s timeout, the sensors' and the controller's 0.2 s
// later. Both have missed two heartbeats (0.5 s) and are named with it; a component heard 0.1 s
// ago is not.
TEST(RunWatchdog, ComponentsCutAtOnceAreNamedTogetherWhateverTheirHeartbeatPhase) {
  const scenario::Timeouts timeouts;  // heartbeat_s 2.5 s
  const auto t0 = Clock::now();
  for (const bool controller_still_heard : {false, true}) {
    RunWatchdog watchdog(timeouts, t0);
    watchdog.heard(status_of(std::string(kPlantComponent)), t0);
    watchdog.heard(status_of(std::string(kSensorsComponent)), t0 + std::chrono::milliseconds(200));
    watchdog.heard(status_of(kController),
                   t0 + std::chrono::milliseconds(controller_still_heard ? 2500 : 200));
    watchdog.progressed(t0);
    const std::string reason =
        watchdog.stalled(t0 + std::chrono::milliseconds(2600), kController, "plant", 10)
            .value_or("");
    if (controller_still_heard) {
      EXPECT_NE(reason.find("contact lost with 2 components: plant, sensors"), std::string::npos)
          << reason;
    } else {
      EXPECT_NE(
          reason.find("contact lost with 3 components: controller:controller, plant, sensors"),
          std::string::npos)
          << reason;
    }
  }
}

}  // namespace
}  // namespace indisim::orchestrator
