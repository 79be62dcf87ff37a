// Bad configuration (docs/reference/scenarios.md "Precedence and `--set`"): each kind of error is
// rejected with exit 2 before anything starts (no summary, no trace, no component process), with a
// message naming the key path; a scenario key the selected controller type does not use is only a
// warning. Also `indisim keys` lists every key with its current value.
#include <gtest/gtest.h>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

// Runs a configuration that must be refused: exit 2, the key path (and the reason's words) in
// stderr, and no output beyond what precedes validation (no summary.json, no trace.csv).
void expect_rejected(const std::string& scenario, const std::vector<std::string>& sets,
                     const std::vector<std::string>& message_parts) {
  TempDir dir;
  std::vector<std::string> arguments{"--mode", "processes"};
  for (const auto& set : sets) {
    arguments.push_back("--set");
    arguments.push_back(set);
  }
  const auto run = run_scenario(scenario, dir / "run", arguments, 30);
  EXPECT_EQ(run.exit_code, 2) << run.standard_output << run.standard_error;
  for (const auto& part : message_parts) {
    EXPECT_NE(run.standard_error.find(part), std::string::npos)
        << "'" << part << "' not in: " << run.standard_error;
  }
  EXPECT_FALSE(fs::exists(dir / "run" / "summary.json")) << "a run was started";
  EXPECT_FALSE(fs::exists(dir / "run" / "trace.csv")) << "a run was started";
}

// Writes a scenario file composed on linear_siso (absolute include) plus `extra` YAML lines.
std::string scenario_on_linear(const TempDir& dir, const std::string& extra) {
  const auto file = dir / "scenario.yaml";
  std::ofstream(file) << "include: [" << scenario_path("linear_siso") << "]\n" << extra;
  return file.string();
}

// A key that exists nowhere is an error naming its path.
TEST(BadConfig, UnknownKeyIsRejectedWithItsPath) {
  expect_rejected(scenario_path("linear_siso"), {"plant.actuator.bogus=1"},
                  {"plant.actuator.bogus", "unknown"});
}

// A misspelt name looked up in a list gets the valid name it resembles and the list: a key of its
// block, a sensor profile, a controller type, a plant model and a signal.
TEST(BadConfig, MisspeltNamesGetADidYouMeanSuggestionAndTheValidNames) {
  expect_rejected(scenario_path("linear_siso"), {"controller.K_xx=1"},
                  {"controller.K_xx", "unknown key; did you mean 'K_x'?", "Valid: ", "period_s"});
  expect_rejected(scenario_path("linear_siso"), {"sensors.profile=phlba"},
                  {"sensors.profile", "did you mean 'phlab'?", "ideal, mems_imu"});
  expect_rejected(scenario_path("linear_siso"), {"controller.type=indii"},
                  {"controller.type", "'indii' is not a valid value; did you mean 'indi'?"});
  expect_rejected(scenario_path("citation_3211"), {"plant.model=citaton"},
                  {"plant.model", "did you mean 'citation'?", "linear, citation, missile"});
  expect_rejected(scenario_path("linear_siso"), {"sensors.xx.delay_s=0.1"},
                  {"sensors.xx", "unknown signal", "did you mean 'x'?"});
  // Nothing near: no question, only the list.
  expect_rejected(scenario_path("linear_siso"), {"controller.type=zzzzzz"},
                  {"controller.type", "; valid: indi"});
}

// A text where a matrix of numbers is expected is a type error naming the key.
TEST(BadConfig, WrongTypeIsRejectedWithItsPath) {
  expect_rejected(scenario_path("linear_siso"), {"plant.F=abc"}, {"plant.F", "number"});
}

// K_u below its 0.1 1/s lower bound is out of range.
TEST(BadConfig, ValueOutOfRangeIsRejectedWithItsPath) {
  expect_rejected(scenario_path("linear_siso"), {"plant.actuator.K_u=0.01"},
                  {"plant.actuator.K_u", "outside"});
}

// A scenario file that does not exist is refused before anything starts.
TEST(BadConfig, MissingScenarioFileIsRejected) {
  expect_rejected(scenario_path("no_such_scenario"), {}, {"no_such_scenario"});
}

// An include that does not exist names the include key and the file.
TEST(BadConfig, MissingIncludeIsRejectedWithItsPath) {
  TempDir dir;
  const auto file = dir / "scenario.yaml";
  std::ofstream(file) << "include: [no_such_part.yaml]\nduration_s: 1\n";
  expect_rejected(file.string(), {}, {"include", "no_such_part.yaml"});
}

// A sensor profile that does not exist, given with --set, names sensors.profile.
TEST(BadConfig, UnknownSensorProfileFromTheCommandLineIsRejected) {
  expect_rejected(scenario_path("linear_siso"), {"sensors.profile=no_such_profile"},
                  {"sensors.profile", "no_such_profile"});
}

// The same unknown profile written in a scenario file is rejected too.
TEST(BadConfig, UnknownSensorProfileInTheScenarioFileIsRejected) {
  TempDir dir;
  expect_rejected(scenario_on_linear(dir, "sensors:\n  profile: no_such_profile\n"), {},
                  {"sensors.profile", "no_such_profile"});
}

// A sensor block for a signal outside the vocabulary names that signal.
TEST(BadConfig, UnknownSignalNameInSensorsIsRejected) {
  expect_rejected(scenario_path("linear_siso"), {"sensors.zeta.delay_s=0.1"},
                  {"sensors.zeta", "signal"});
}

// A variance is never negative.
TEST(BadConfig, NegativeNoiseVarianceIsRejected) {
  expect_rejected(scenario_path("linear_siso"), {"sensors.x.noise_variance=-1e-6"},
                  {"sensors.x.noise_variance"});
}

// A transport delay is never negative.
TEST(BadConfig, NegativeDelayIsRejected) {
  expect_rejected(scenario_path("linear_siso"), {"sensors.u.delay_s=-0.01"}, {"sensors.u.delay_s"});
}

// A sample time must be a positive duration: zero and negative values are both refused.
TEST(BadConfig, NonPositiveSampleTimeIsRejected) {
  expect_rejected(scenario_path("linear_siso"), {"sensors.x.sample_time_s=0"},
                  {"sensors.x.sample_time_s"});
  expect_rejected(scenario_path("linear_siso"), {"sensors.x.sample_time_s=-0.02"},
                  {"sensors.x.sample_time_s"});
}

// A key of another controller type (the INDI filter) given with --set while the PID is selected is
// an error: the user asked for something that would silently do nothing.
TEST(BadConfig, CommandLineKeyUnusedBySelectedControllerTypeIsAnError) {
  expect_rejected(scenario_path("citation_3211"),
                  {"controller.type=pid", "controller.filter.enabled=true"},
                  {"controller.filter.enabled", "pid"});
}

// The same key written in a scenario file is only a warning: the run starts and completes (exit 0).
TEST(BadConfig, ScenarioKeyUnusedBySelectedControllerTypeIsOnlyAWarning) {
  TempDir dir;
  const auto file = dir / "scenario.yaml";
  std::ofstream(file) << "include: [" << scenario_path("citation_3211") << "]\nduration_s: 0.5\n"
                      << "controller:\n  type: pid\n  filter: {enabled: true}\n";
  const auto run = run_scenario(file.string(), dir / "run", {"--mode", "inprocess"});
  EXPECT_EQ(run.exit_code, 0) << run.standard_error;
  EXPECT_NE(run.standard_error.find("warning"), std::string::npos) << run.standard_error;
  EXPECT_NE(run.standard_error.find("controller.filter.enabled"), std::string::npos)
      << run.standard_error;
  EXPECT_EQ(json_string_field(read_text(dir / "run" / "summary.json"), "status"), "completed");
}

// `indisim keys` lists plant.F of the demo with its unit, the scenario's value 2 (seed 000 F = 2)
// and, last, its description.
TEST(Keys, ListsPlantFWithItsCurrentValueAndDescription) {
  TempDir dir;
  const auto run = run_indisim({"keys", scenario_path("linear_siso")}, dir.path(), 30);
  EXPECT_EQ(run.exit_code, 0) << run.standard_error;
  const std::regex line("(^|\\n)plant\\.F +matrix +1/s .* 2 +state matrix F [^\\n]*, 1/s(\\n|$)");
  EXPECT_TRUE(std::regex_search(run.standard_output, line)) << run.standard_output;
  // The current value follows --set: the same listing with plant.F=5 shows 5 in the value column,
  // before the description.
  const auto changed =
      run_indisim({"keys", scenario_path("linear_siso"), "--set", "plant.F=5"}, dir.path(), 30);
  const std::regex changed_line("(^|\\n)plant\\.F +matrix +1/s .* 2 +5 +state matrix F ");
  EXPECT_TRUE(std::regex_search(changed.standard_output, changed_line)) << changed.standard_output;
}

}  // namespace
}  // namespace indisim::test
