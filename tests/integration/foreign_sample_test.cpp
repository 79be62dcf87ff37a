// The isolation check of summary.json "lockstep" (docs/reference/outputs.md): samples of another
// invocation or of a run nobody serves that reach a component are counted as `foreign` and never
// used; and samples under the run's own key from a participant that is not one of the run's
// components fail the run ("unexpected writer on <topic>"). These tests are such intruders: a
// participant of their own in the run's partition.
#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <optional>

#include "common/dds/node_support.hpp"
#include "common/dds/participant.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/ComponentStatusPubSubTypes.h"
#include "idl/MeasurementFramesPubSubTypes.h"
#include "idl/StepGrantPubSubTypes.h"
#include "idl/TruthFramesPubSubTypes.h"
#include "indisim_process.hpp"

namespace indisim::test {
namespace {

// The run id `indisim run` prints first ("run <id> started: ..."), once it is in `stdout_file`.
std::string wait_for_run_id(const fs::path& stdout_file, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string text = read_text(stdout_file);
    if (text.rfind("run ", 0) == 0 && text.find(' ', 4) != std::string::npos) {
      return text.substr(4, text.find(' ', 4) - 4);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "";
}

TruthFrames truth_sample(std::uint32_t session, std::uint32_t run) {
  TruthFrames sample;
  sample.session(session);
  TruthFrame& frame = sample.entries().emplace_back();
  frame.run(run);
  frame.step(5);
  frame.t_sample_ns(50'000'000);
  frame.signal_count(2);
  frame.times_ns({40'000'000, 50'000'000});
  frame.values({0.1, 0.2, 0.3, 0.4});
  frame.applied_command({0.5});
  return sample;
}

// In processes mode, a run of the linear demo paced to real time takes 5 s. While it goes on, the
// intruder's truth, measurement and command frames of another session reach the sensors, the
// controller and the plant (one each) and the orchestrator (all three), and its truth frame of run
// 7 of the run's own session reaches the sensors and the orchestrator once more. Each is counted
// exactly once and none changes the trace.
TEST(Isolation, FramesOfAnotherSessionOrRunAreCountedAsForeign) {
  TempDir dir;
  ASSERT_EQ(run_scenario(scenario_path("linear_siso"), dir / "alone",
                         {"--mode", "processes", "--set", "duration_s=5"})
                .exit_code,
            0);
  fs::create_directories(dir / "intruded");
  IndisimProcess run({"run", scenario_path("linear_siso"), "--out", (dir / "intruded").string(),
                      "--mode", "processes", "--set", "duration_s=5", "--pace", "1"},
                     dir / "intruded");
  const std::string run_id = wait_for_run_id(dir / "intruded" / "stdout.txt", 20);
  const auto key = dds::parse_run_id(run_id);
  ASSERT_TRUE(key.has_value()) << run_id;
  {
    dds::Participant intruder({0, key->session, "intruder"});
    dds::Writer<TruthFrames> truths(intruder, intruder.topic<TruthFramesPubSubType>(), "step");
    dds::Writer<MeasurementFrames> measurements(
        intruder, intruder.topic<MeasurementFramesPubSubType>(), "step");
    dds::Writer<ActuatorCommands> commands(intruder, intruder.topic<ActuatorCommandsPubSubType>(),
                                           "step");
    // Each topic's readers: the component it feeds and the orchestrator.
    for (int i = 0;
         i < 1000 && (truths.matched_readers() < 2 || measurements.matched_readers() < 2 ||
                      commands.matched_readers() < 2);
         ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GE(truths.matched_readers(), 2);
    ASSERT_GE(measurements.matched_readers(), 2);
    ASSERT_GE(commands.matched_readers(), 2);
    // A sample written right after a match can be lost (Fast DDS #2641, #3009); by then the run is
    // configured everywhere and far from its end.
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_TRUE(run.running());
    const std::uint32_t other_session = key->session ^ 0x5a5a5a5au;
    TruthFrames truth = truth_sample(other_session, key->run);
    truths.write(truth);
    TruthFrames unserved = truth_sample(key->session, 7);
    truths.write(unserved);
    MeasurementFrames measurement;
    measurement.session(other_session);
    MeasurementFrame& frame = measurement.entries().emplace_back();
    frame.run(key->run);
    frame.step(5);
    frame.t_sample_ns(50'000'000);
    frame.values({0.1, 0.2});
    frame.stale({0, 0});
    frame.sample_times_ns({50'000'000, 50'000'000});
    frame.applied_command({0.5});
    measurements.write(measurement);
    ActuatorCommands command;
    command.session(other_session);
    command.controller("controller");
    ActuatorCommand& entry = command.entries().emplace_back();
    entry.run(key->run);
    entry.step(5);
    entry.t_sample_ns(50'000'000);
    entry.values({0.5});
    commands.write(command);
    // Delivered before the intruder's participant goes.
    for (auto* writer : {truths.get(), measurements.get(), commands.get()}) {
      EXPECT_EQ(writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)),
                ReturnCode_t::RETCODE_OK);
    }
  }
  ASSERT_EQ(run.wait(60), 0) << run.standard_output() << run.standard_error();
  const std::string summary = read_text(dir / "intruded" / "summary.json");
  const auto counters = lockstep_counters(summary);
  ASSERT_EQ(counters.size(), 4u) << summary;
  EXPECT_EQ(counters.at("plant").foreign, 1) << summary;
  EXPECT_EQ(counters.at("sensors").foreign, 2) << summary;
  EXPECT_EQ(counters.at("controller:controller").foreign, 1) << summary;
  EXPECT_EQ(counters.at("orchestrator").foreign, 4) << summary;
  for (const auto& [component, counter] : counters) {
    EXPECT_EQ(counter.out_of_order, 0) << component;
  }
  EXPECT_TRUE(read_text(dir / "intruded" / "trace.csv") == read_text(dir / "alone" / "trace.csv"));
}

// An intruder: a participant of its own in the partition of run `key`, with a writer of
// `Sample` on the step profile, once that writer has matched `readers` readers and a sample
// written to them can no longer be lost to the match (Fast DDS #2641, #3009).
template <class PubSubType>
struct Intruder {
  Intruder(const dds::RunKey& key, const std::string& profile, int readers)
      : participant({0, key.session, "intruder"}),
        writer(participant, participant.topic<PubSubType>(), profile) {
    for (int i = 0; i < 1000 && writer.matched_readers() < readers; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    matched = writer.matched_readers() >= readers;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  /// Writes `sample` and waits until every reader has it.
  void write(typename PubSubType::type& sample) {
    writer.write(sample);
    EXPECT_EQ(writer.get()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)),
              ReturnCode_t::RETCODE_OK);
  }
  dds::Participant participant;
  dds::Writer<typename PubSubType::type> writer;
  bool matched = false;
};

// `indisim run` of the linear demo in processes mode into `dir`, with `extra` options; its run key
// once it printed it.
struct WatchedRun {
  WatchedRun(const fs::path& dir, std::vector<std::string> extra)
      : process(arguments(dir, std::move(extra)), dir),
        key(dds::parse_run_id(wait_for_run_id(dir / "stdout.txt", 20))) {}
  static std::vector<std::string> arguments(const fs::path& dir, std::vector<std::string> extra) {
    fs::create_directories(dir);
    std::vector<std::string> all{
        "run", scenario_path("linear_siso"), "--out", dir.string(), "--mode", "processes"};
    all.insert(all.end(), extra.begin(), extra.end());
    return all;
  }
  IndisimProcess process;
  std::optional<dds::RunKey> key;
};

ActuatorCommands forged_command(const dds::RunKey& key, std::int64_t step) {
  ActuatorCommands forged;
  forged.session(key.session);
  forged.controller("controller");
  ActuatorCommand& entry = forged.entries().emplace_back();
  entry.run(key.run);
  entry.step(step);
  entry.t_sample_ns(step * 10'000'000);
  entry.values({5.0});
  return forged;
}

// The run failed because of a writer that is not one of its components, on `topic`.
void expect_failed_by_unexpected_writer(WatchedRun& run, const fs::path& dir,
                                        const std::string& topic) {
  EXPECT_EQ(run.process.wait(60), 1)
      << run.process.standard_output() << run.process.standard_error();
  const std::string summary = read_text(dir / "summary.json");
  EXPECT_EQ(json_string_field(summary, "status"), "failed") << summary;
  EXPECT_NE(json_string_field(summary, "reason").find("unexpected writer on " + topic),
            std::string::npos)
      << summary;
}

// A paced run of the linear demo (5 s) into which an intruder writes `forge(key)` on the topic of
// `PubSubType` once its writer matched `readers` readers: the run must fail for the intruder's
// writer on `topic`. Returns the summary.
template <class PubSubType, class Forge>
std::string forge_into_paced_run(const char* profile, int readers, const std::string& topic,
                                 Forge forge) {
  TempDir dir;
  WatchedRun run(dir / "forged", {"--set", "duration_s=5", "--pace", "1"});
  EXPECT_TRUE(run.key.has_value());
  if (!run.key) return "";
  Intruder<PubSubType> intruder(*run.key, profile, readers);
  EXPECT_TRUE(intruder.matched);
  EXPECT_TRUE(run.process.running());
  auto forged = forge(*run.key);
  intruder.write(forged);
  expect_failed_by_unexpected_writer(run, dir / "forged", topic);
  return read_text(dir / "forged" / "summary.json");
}

// A program that is not a controller of the run writes actuator_commands with the run's own
// session, run and the controller's name, for a step long consumed: the run ends failed
// ("unexpected writer on actuator_commands", exit 1) instead of completing with numbers the
// intruder changed.
TEST(Isolation, ForgedCommandAfterTheGenuineOneFailsTheRun) {
  // Step 5 is long consumed: the run is paced to real time and 0.5 s (50 steps) in.
  forge_into_paced_run<ActuatorCommandsPubSubType>(
      "step", 2, "actuator_commands",
      [](const dds::RunKey& key) { return forged_command(key, 5); });
}

// The forged command arrives first: the controller takes 200 ms per step (--test-slow), and the
// intruder answers truth frame k at once with a command for step k, the one the plant waits for.
// The plant knows the controller's participant from its grants, so it refuses the forged command
// instead of taking it and then the genuine one as a duplicate: the run fails for the intruder's
// writer, and no truth frame ever carries the forged value as the command applied.
TEST(Isolation, ForgedCommandBeforeTheGenuineOneFailsTheRunAndIsNeverApplied) {
  TempDir dir;
  WatchedRun run(dir / "forged", {"--set", "duration_s=5", "--test-slow", "controller:200000"});
  ASSERT_TRUE(run.key.has_value());
  const dds::RunKey key = *run.key;
  Intruder<ActuatorCommandsPubSubType> intruder(key, "step", 2);
  ASSERT_TRUE(intruder.matched);
  std::mutex mutex;
  std::int64_t forged_step = -1;
  bool applied = false;
  dds::Dispatcher dispatcher(dds::Dispatcher::Mode::inline_in_listener);
  dds::Reader<TruthFrames> truths(
      intruder.participant, intruder.participant.topic<TruthFramesPubSubType>(), "step", dispatcher,
      [&](const TruthFrames& sample) {
        std::lock_guard lock(mutex);
        for (const auto& frame : sample.entries()) {
          if (sample.session() != key.session || frame.run() != key.run) continue;
          if (forged_step >= 0 && frame.step() > forged_step &&
              std::find(frame.applied_command().begin(), frame.applied_command().end(), 5.0) !=
                  frame.applied_command().end()) {
            applied = true;
          }
          if (forged_step < 0 && frame.step() >= 1) {
            forged_step = frame.step();
            ActuatorCommands forged = forged_command(key, forged_step);
            intruder.writer.write(forged);
          }
        }
      });
  expect_failed_by_unexpected_writer(run, dir / "forged", "actuator_commands");
  std::lock_guard lock(mutex);
  EXPECT_GE(forged_step, 1) << "no truth frame reached the intruder";
  EXPECT_FALSE(applied) << "the plant applied the forged command of step " << forged_step;
}

// A program that is not one of the run's components reports the plant FAILED under the run's key:
// it is not believed. The run fails for the unexpected writer, and the forger's text is nowhere in
// the reason.
TEST(Isolation, ForgedStatusIsNotBelieved) {
  const std::string summary = forge_into_paced_run<ComponentStatusPubSubType>(
      "status", 1, "component_status", [](const dds::RunKey& key) {
        ComponentStatus forged;
        forged.session(key.session);
        forged.run(key.run);
        forged.component_name("plant");
        forged.state(COMPONENT_FAILED);
        forged.step(5);
        forged.reason("plant: forged failure");
        return forged;
      });
  EXPECT_EQ(json_string_field(summary, "reason").find("forged failure"), std::string::npos)
      << summary;
}

// A grant for the run from a participant that is not the run's orchestrator (it would let the
// plant run ahead, or carry a controller of the forger's) fails the run at the plant.
TEST(Isolation, ForgedGrantFailsTheRun) {
  forge_into_paced_run<StepGrantPubSubType>("step", 1, "step_grant", [](const dds::RunKey& key) {
    StepGrant forged;
    forged.session(key.session);
    forged.run(key.run);
    forged.step(500);
    return forged;
  });
}

}  // namespace
}  // namespace indisim::test
