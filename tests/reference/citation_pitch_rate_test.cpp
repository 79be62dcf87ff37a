// Seed 003 section V on the Citation (config/scenarios/citation_pitch_rate.yaml, in-process runs):
// the Fig. 7 and Fig. 8 statements judged against the exact sampled-data boundary of the loop
// (`indisim analyze margin`, docs/studies/stability.md), and Fig. 8d's ordering of rms q.
//
// Criterion (unstable): the run crashed, or the elevator command still chatters 4 to 6 s after the
// first doublet has ended: max |second difference of delta_e_cmd| over t in [10, 12) s at least
// 0.01 rad. An unstable loop sits there in its saturated limit cycle (commands swinging between
// the +-30 deg travel limits, about 1 rad per step); a stable one has decayed by then (rho <= 0.99
// per step for the cases below: 400 steps leave < 0.02 of the 1.5 rad edge transient) to what the
// slow rigid-body motion moves the command, about 1e-7 rad per step squared.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tests/integration/indisim_process.hpp"

namespace indisim::test {
namespace {

constexpr double kChatterThreshold = 0.01;  // rad, see the header

struct PitchRun {
  bool crashed = false;
  double chatter = 0;  // rad, max |second difference of delta_e_cmd| over [10, 12) s
  double rms_q = 0;    // rad/s, summary.json rms.q
  bool unstable() const { return crashed || chatter >= kChatterThreshold; }
};

/// One in-process run of the pitch-rate scenario with `assignments`, 16 s (two doublets). The
/// wall-clock failure detection (no number depends on it) is widened to 30 s, as these runs share
/// the cores with builds; a run that still fails (exit 1) or dies by a signal says nothing about
/// the loop and is repeated, at most twice.
PitchRun fly(std::vector<std::string> assignments) {
  assignments.insert(assignments.end(),
                     {"duration_s=16", "timeouts.heartbeat_s=30", "timeouts.step_s=30"});
  std::vector<std::string> extra{"--mode", "inprocess"};
  for (const auto& assignment : assignments) {
    extra.push_back("--set");
    extra.push_back(assignment);
  }
  TempDir dir;
  Completed done;
  for (int attempt = 0; attempt < 3; ++attempt) {
    done = run_scenario(scenario_path("citation_pitch_rate"), dir / "run", extra);
    if (done.exit_code == 0 || (done.exit_code != 1 && done.exit_code < 128)) break;
  }
  if (done.exit_code != 0) throw std::runtime_error("indisim run failed: " + done.standard_error);
  const std::string summary = read_text(dir / "run" / "summary.json");
  PitchRun run;
  run.crashed = json_raw_field(summary, "crashed") == "true";
  const std::size_t rms_at = summary.find("\"rms\": { \"q\": ");
  run.rms_q = std::stod(summary.substr(rms_at + 14));
  const Trace trace = read_trace(dir / "run" / "trace.csv");
  const std::size_t t = trace.column("t");
  const std::size_t command = trace.column("delta_e_cmd_rad");
  for (std::size_t k = 2; k < trace.rows.size(); ++k) {
    if (trace.rows[k][t] < 10.0 || trace.rows[k][t] >= 12.0) continue;
    const double second_difference =
        trace.rows[k][command] - 2 * trace.rows[k - 1][command] + trace.rows[k - 2][command];
    run.chatter = std::max(run.chatter, std::abs(second_difference));
  }
  return run;
}

std::vector<std::string> ideal_actuators(double K_p, double lambda) {
  return {"plant.actuators.model=ideal", "controller.K_p=" + std::to_string(K_p),
          "controller.G_hat_scale=" + std::to_string(lambda)};
}

// Fig. 7 without actuator dynamics, K_p = 1: the exact sampled boundary is 0.5 + K_p T / 4 =
// 0.5025; lambda = 0.49 (0.0125 below) diverges into the saturated limit cycle, lambda = 0.515
// (0.0125 above) converges.
TEST(SeedThreeFig7, IdealActuatorsDivergeBelowTheSampledBoundaryConvergeAbove) {
  const PitchRun below = fly(ideal_actuators(1, 0.49));
  const PitchRun above = fly(ideal_actuators(1, 0.515));
  EXPECT_TRUE(below.unstable()) << "chatter " << below.chatter;
  EXPECT_FALSE(above.unstable()) << "chatter " << above.chatter;
}

// With K_p = 10 the boundary moves to 0.525: the paper's stable lambda = 0.51 now diverges and
// 0.54 converges (the shift K_p T / 4 that the continuous-delay Proposition 2 does not have).
TEST(SeedThreeFig7, LargerGainShiftsTheBoundaryByKpTOverFour) {
  const PitchRun below = fly(ideal_actuators(10, 0.51));
  const PitchRun above = fly(ideal_actuators(10, 0.54));
  EXPECT_TRUE(below.unstable()) << "chatter " << below.chatter;
  EXPECT_FALSE(above.unstable()) << "chatter " << above.chatter;
}

// Fig. 8 with tau_a = 0.08 s and K_p = 10: the exact sampled boundary is 0.0636, the
// continuous-delay lambda_c* 0.0743. lambda = 0.058 (9 % below the sampled one) oscillates;
// lambda = 0.07, above the sampled boundary but below lambda_c*, converges: the co-simulation
// follows the sampled-data analysis.
TEST(SeedThreeFig8, FirstOrderActuatorsFollowTheSampledBoundaryNotLambdaCStar) {
  const PitchRun below = fly({"controller.G_hat_scale=0.058"});
  const PitchRun between = fly({"controller.G_hat_scale=0.07"});
  EXPECT_TRUE(below.unstable()) << "chatter " << below.chatter;
  EXPECT_FALSE(between.unstable()) << "chatter " << between.chatter;
}

// Fig. 8d: an underestimated effectiveness (lambda = 0.4) tracks the doublets better than the true
// one (1), which tracks better than an overestimate (2), in rms q (seed 003 section IV.C).
TEST(SeedThreeFig8, UnderestimatedEffectivenessTracksBest) {
  const PitchRun under = fly({"controller.G_hat_scale=0.4"});
  const PitchRun exact = fly({"controller.G_hat_scale=1"});
  const PitchRun over = fly({"controller.G_hat_scale=2"});
  EXPECT_LT(under.rms_q, exact.rms_q);
  EXPECT_LT(exact.rms_q, over.rms_q);
}

}  // namespace
}  // namespace indisim::test
