// The isolation check of summary.json "lockstep" (docs/reference/outputs.md): samples of another
// invocation or of a run nobody serves that reach a component are counted as `foreign` and never
// used. This test is such an intruder: a participant of its own in the run's partition writes one
// frame of each step topic under another session id, and one truth frame of the run's own session
// for a run index that does not exist.
#include <gtest/gtest.h>

#include "common/dds/node_support.hpp"
#include "common/dds/participant.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/MeasurementFramesPubSubTypes.h"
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

// A program that is not a controller of the run writes actuator_commands with the run's own
// session, run and the controller's name, for a step the plant does not expect: the plant refuses
// to take it and the run ends failed ("unexpected writer on actuator_commands", exit 1) instead of
// completing with numbers the intruder changed.
TEST(Isolation, ForgedCommandWithTheRunsKeyFailsTheRun) {
  TempDir dir;
  fs::create_directories(dir / "forged");
  IndisimProcess run({"run", scenario_path("linear_siso"), "--out", (dir / "forged").string(),
                      "--mode", "processes", "--set", "duration_s=5", "--pace", "1"},
                     dir / "forged");
  const std::string run_id = wait_for_run_id(dir / "forged" / "stdout.txt", 20);
  const auto key = dds::parse_run_id(run_id);
  ASSERT_TRUE(key.has_value()) << run_id;
  {
    dds::Participant intruder({0, key->session, "intruder"});
    dds::Writer<ActuatorCommands> commands(intruder, intruder.topic<ActuatorCommandsPubSubType>(),
                                           "step");
    for (int i = 0; i < 1000 && commands.matched_readers() < 2; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_GE(commands.matched_readers(), 2);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ASSERT_TRUE(run.running());
    ActuatorCommands forged;
    forged.session(key->session);
    forged.controller("controller");
    ActuatorCommand& entry = forged.entries().emplace_back();
    entry.run(key->run);
    entry.step(5);  // long consumed: the run is paced to real time and 0.5 s in
    entry.t_sample_ns(50'000'000);
    entry.values({5.0});
    commands.write(forged);
    EXPECT_EQ(commands.get()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)),
              ReturnCode_t::RETCODE_OK);
  }
  EXPECT_EQ(run.wait(60), 1) << run.standard_output() << run.standard_error();
  const std::string summary = read_text(dir / "forged" / "summary.json");
  EXPECT_EQ(json_string_field(summary, "status"), "failed") << summary;
  EXPECT_NE(json_string_field(summary, "reason").find("unexpected writer on actuator_commands"),
            std::string::npos)
      << summary;
}

}  // namespace
}  // namespace indisim::test
