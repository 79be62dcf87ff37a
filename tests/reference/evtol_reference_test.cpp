// Seed 004 (Suiçmez & Kutay, "Full envelope nonlinear flight controller design for a novel electric
// VTOL (eVTOL) air taxi") reproduced by in-process runs of config/scenarios/evtol_*.yaml: the
// control allocation's part in section 4.4 and the take-off and transition of section 4.1, with and
// without the allocation. Numbers from the paper: section 4.4, about 25 deg of roll without the
// allocation and 7 to 8 deg with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "citation_run.hpp"

namespace indisim::reference {
namespace {

constexpr double kDegree = M_PI / 180;

double max_abs_phi(const ScenarioRun& run) {
  return run.summary["max_abs"]["phi"].as<double>();
}

// Section 4.4: with the severe roll moment during the strong climb command, the allocation keeps
// the largest roll angle below half of what the INDI alone reaches (the paper: 7-8 against about
// 25 deg), both runs complete, and the summary reports the allocator's work: active during the
// climb, within the 50-iteration cap, always at the optimum.
TEST(EvtolReference, AllocationAtLeastHalvesTheRollExcursionOfSection44) {
  const ScenarioRun on = run_reference_scenario("evtol_roll_disturbance", {});
  const ScenarioRun off =
      run_reference_scenario("evtol_roll_disturbance", {"controller.allocation=pseudo_inverse"});
  EXPECT_FALSE(on.crashed());
  EXPECT_LE(2 * max_abs_phi(on), max_abs_phi(off))
      << "CA on " << max_abs_phi(on) / kDegree << " deg, CA off " << max_abs_phi(off) / kDegree;
  EXPECT_GT(on.diagnostic("ca_active_steps"), 0);
  EXPECT_LE(on.diagnostic("ca_max_iterations"), 50);
  EXPECT_EQ(on.diagnostic("ca_suboptimal_steps"), 0);
  EXPECT_EQ(off.diagnostic("ca_active_steps"), 0);
}

/// Mean of `column` over [t0, t1).
double mean_between(const ScenarioRun& run, const std::string& column, double t0, double t1) {
  const auto& t = run.column("t");
  const auto& values = run.column(column);
  double sum = 0;
  int count = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] >= t0 && t[i] < t1) {
      sum += values[i];
      ++count;
    }
  }
  return sum / count;
}

// Section 4.1 with the allocation: the vertical take-off and the transition reach the cruise
// without a crash: at 42-48 s (after the 4 deg command has settled: its filter approaches within
// 0.1 deg by 42 s) the airspeed averages 78 m/s within 1 m/s and the angle of attack 4 deg within
// 1 deg (the noisy cruise, with the wing tilts on their 0 deg limit, keeps the mean within a few
// tenths in every seed flown in docs/studies/seed004.md).
TEST(EvtolReference, TakeOffAndTransitionReachTheCruise) {
  const ScenarioRun run = run_reference_scenario("evtol_takeoff_transition", {});
  ASSERT_FALSE(run.crashed()) << run.summary["crash_reason"].as<std::string>();
  EXPECT_NEAR(mean_between(run, "V_m_s", 42, 48), 78, 1);
  EXPECT_NEAR(mean_between(run, "alpha_rad", 42, 48), 4 * kDegree, 1 * kDegree);
}

// Section 4.1 without the allocation ("the INDI controller violates the actuator limits
// significantly when the combined pitch angle and body velocity commands are applied after 40 s
// ... can not satisfy stable flight"): the same scenario with the pseudo-inverse loses control
// after the 4 deg command of 35-40 s, before its end.
TEST(EvtolReference, TakeOffAndTransitionLoseControlWithoutTheAllocation) {
  const ScenarioRun run =
      run_reference_scenario("evtol_takeoff_transition", {"controller.allocation=pseudo_inverse"});
  EXPECT_TRUE(run.crashed());
  EXPECT_GT(run.column("t").back(), 35.0);
}

}  // namespace
}  // namespace indisim::reference
