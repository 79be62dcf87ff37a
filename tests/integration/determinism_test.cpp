// Determinism (docs/reference/README.md "Conventions"): the same build, scenario and seed give
// byte-identical trace.csv in processes mode, in inprocess mode, twice in a row, and when one
// component is slowed
// (--test-slow), so no wall clock or thread timing reaches a number. With the phlab sensor profile
// (noise, bias, delays, sample times) this also proves the noise streams do not depend on the
// deployment.
#include <gtest/gtest.h>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

struct Variant {
  std::string name;
  std::vector<std::string> arguments;
};

// Runs every variant of one scenario and returns the trace bytes of each; every run must complete.
std::vector<std::string> traces_of(const TempDir& dir, const std::string& scenario,
                                   const std::vector<std::string>& common,
                                   const std::vector<Variant>& variants) {
  std::vector<std::string> traces;
  for (const auto& variant : variants) {
    std::vector<std::string> arguments = common;
    arguments.insert(arguments.end(), variant.arguments.begin(), variant.arguments.end());
    const auto out = dir / variant.name;
    const auto run = run_scenario(scenario, out, arguments);
    EXPECT_EQ(run.exit_code, 0) << variant.name << ": " << run.standard_output
                                << run.standard_error;
    traces.push_back(read_text(out / "trace.csv"));
  }
  return traces;
}

const std::vector<Variant> kDeployments{
    {"processes", {"--mode", "processes"}},
    {"processes_again", {"--mode", "processes"}},
    {"inprocess", {"--mode", "inprocess"}},
    {"inprocess_again", {"--mode", "inprocess"}},
    {"slow_plant", {"--mode", "processes", "--test-slow", "plant:2000"}},
    {"slow_sensors", {"--mode", "processes", "--test-slow", "sensors:2000"}},
    {"slow_controller", {"--mode", "inprocess", "--test-slow", "controller:2000"}},
};

// The seed 000 linear system gives the same bytes in every deployment and with any component
// slowed.
TEST(Determinism, LinearSisoTraceIsByteIdenticalAcrossModesRepeatsAndSlowComponents) {
  TempDir dir;
  const auto traces =
      traces_of(dir, scenario_path("linear_siso"), {"--set", "duration_s=2"}, kDeployments);
  ASSERT_EQ(traces.size(), kDeployments.size());
  // 200 rows plus the header: the comparison is over a whole run, not an empty file.
  ASSERT_EQ(std::count(traces[0].begin(), traces[0].end(), '\n'), 201);
  for (std::size_t i = 1; i < traces.size(); ++i) {
    EXPECT_TRUE(traces[i] == traces[0])
        << kDeployments[i].name << " differs from " << kDeployments[0].name;
  }
}

// With the phlab profile (noise, bias, delays, 0.0192 s sampling) the noise streams are drawn from
// the run seed alone: every deployment gives the same bytes, and another seed gives other
// measurements.
TEST(Determinism, CitationPhlabNoiseIsDeploymentIndependentAndFollowsTheSeed) {
  TempDir dir;
  const std::vector<std::string> common{"--set", "duration_s=2", "--set", "sensors.profile=phlab"};
  const std::vector<Variant> variants{
      {"processes", {"--mode", "processes", "--seed", "11"}},
      {"inprocess", {"--mode", "inprocess", "--seed", "11"}},
      {"processes_again", {"--mode", "processes", "--seed", "11"}},
      {"slow_sensors", {"--mode", "processes", "--seed", "11", "--test-slow", "sensors:2000"}},
      {"slow_plant", {"--mode", "inprocess", "--seed", "11", "--test-slow", "plant:2000"}},
      {"other_seed", {"--mode", "processes", "--seed", "12"}},
  };
  const auto traces = traces_of(dir, scenario_path("citation_3211"), common, variants);
  ASSERT_EQ(traces.size(), variants.size());
  ASSERT_EQ(std::count(traces[0].begin(), traces[0].end(), '\n'), 201);
  for (std::size_t i = 1; i + 1 < traces.size(); ++i) {
    EXPECT_TRUE(traces[i] == traces[0]) << variants[i].name << " differs from " << variants[0].name;
  }
  // The other seed changes the noisy measurements (q_meas has noise variance 4e-7 rad²/s² in phlab)
  // on essentially every sample, while the truth at t = 0 (trim) is the same.
  const Trace first = read_trace(dir / "processes" / "trace.csv");
  const Trace other = read_trace(dir / "other_seed" / "trace.csv");
  ASSERT_EQ(first.rows.size(), other.rows.size());
  const std::size_t q_meas = first.column("q_meas_rad_s");
  const std::size_t theta = first.column("theta_rad");
  EXPECT_EQ(first.rows[0][theta], other.rows[0][theta]);
  std::size_t differing = 0;
  for (std::size_t k = 0; k < first.rows.size(); ++k)
    differing += first.rows[k][q_meas] != other.rows[k][q_meas];
  // q is sampled every 0.0192 s and delayed 0.128 s: after the first delay, every new sample
  // differs.
  EXPECT_GT(differing, first.rows.size() / 2);
}

}  // namespace
}  // namespace indisim::test
