// Seed 001 (Sun, Wang, Chu & de Visser) on the Bebop 2 co-simulated without DDS
// (tests/reference/closed_loop.hpp, the same plant, sensors and controllers as `indisim run`):
// the |chi| outcomes of Figs. 7-8, the internal dynamics' growth rate against Proposition 1, the
// chi change of Fig. 12, the trajectory in wind of Fig. 13 and the loss of control in a growing
// wind of section VIII.B.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "closed_loop.hpp"
#include "controller/bebop2/internal_dynamics.hpp"

namespace indisim::test {
namespace {

double max_abs_after(const ClosedLoopRun& run, const std::vector<double>& series, double t0) {
  double out = 0;
  for (std::size_t i = 0; i < series.size(); ++i) {
    if (run.times_s[i] >= t0) out = std::max(out, std::fabs(series[i]));
  }
  return out;
}

// The growth rate (1/s) of the envelope of `series` between t0 and t1: a least-squares line through
// the logarithm of its peak magnitude per window of `window_s`.
double envelope_rate(const ClosedLoopRun& run, const std::vector<double>& series, double t0,
                     double t1, double window_s) {
  std::vector<double> times, logs;
  for (double start = t0; start + window_s <= t1; start += window_s) {
    double peak = 0;
    for (std::size_t i = 0; i < series.size(); ++i) {
      if (run.times_s[i] >= start && run.times_s[i] < start + window_s) {
        peak = std::max(peak, std::fabs(series[i]));
      }
    }
    times.push_back(start + 0.5 * window_s);
    logs.push_back(std::log(peak));
  }
  const double n = static_cast<double>(times.size());
  const double mean_t = std::accumulate(times.begin(), times.end(), 0.0) / n;
  const double mean_l = std::accumulate(logs.begin(), logs.end(), 0.0) / n;
  double num = 0, den = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    num += (times[i] - mean_t) * (logs[i] - mean_l);
    den += (times[i] - mean_t) * (times[i] - mean_t);
  }
  return num / den;
}

std::string chi(double deg) {
  return "controller.chi_deg=" + std::to_string(deg);
}

// Fig. 8: the X step of 3 m with |chi| = 105 deg succeeds (no crash, within 0.25 m of X = 3 m at
// 10 s, eta1 back under 0.02 after 7 s); 70 deg, where r_B < 1, ends on the ground; 140 deg, where
// A1 is unstable, lets eta1 diverge (ten times its 105 deg value after 7 s).
TEST(Bebop2Fig8, Chi105SucceedsChi70CrashesChi140Diverges) {
  const auto good = run_closed_loop("bebop_two_rotor_loss", {chi(105)});
  EXPECT_FALSE(good.crashed) << good.crash_reason;
  EXPECT_NEAR(good.column("X").back(), 3.0, 0.25);
  const double eta_good = max_abs_after(good, good.diagnostic("eta1"), 7.0);
  EXPECT_LT(eta_good, 0.02);

  const auto small = run_closed_loop("bebop_two_rotor_loss", {chi(70)});
  EXPECT_TRUE(small.crashed);
  EXPECT_NE(small.crash_reason.find("ground"), std::string::npos) << small.crash_reason;

  const auto large = run_closed_loop("bebop_two_rotor_loss", {chi(140)});
  EXPECT_GT(max_abs_after(large, large.diagnostic("eta1"), 7.0), 10 * eta_good);
}

// Proposition 1 on the model it was derived for (aero.model simple, Table I), hovering after a
// 10 ms roll moment pulse: with |chi| = 140 deg eta1's envelope grows, with 105 deg it decays.
// Proposition 1 assumes y2 held at zero; with near-ideal motors and filters (time constants 2 ms)
// the measured growth at 140 deg is Re(lambda(A1)) = +1.78 1/s within 25 %; the real motor (1/30 s)
// and filter (0.02 s) lags slow it (to about 0.7 1/s), but it stays a divergence. (At 105 deg the
// decay is bounded by y2's own slow pole, -1.84 1/s for k_ap = 50, k_ad = 30, not by A1's -3.44.)
TEST(Bebop2InternalDynamics, Eta1GrowsAtTheRateOfA1) {
  const vehicles::bebop2::Bebop2Vehicle v;
  const auto rate = [](double deg, bool ideal) {
    std::vector<std::string> sets = {
        chi(deg), "plant.aero.model=simple", "duration_s=4", "reference.X.value=0",
        "plant.disturbances.moment_body_Nm.x=[{shape: pulse, t_start_s: 0.5, t_end_s: 0.51, "
        "amplitude: 0.0001}]"};
    if (ideal) {
      sets.insert(sets.end(),
                  {"plant.motor.time_constant_s=0.002", "plant.motor.acceleration_max_rad_s2=1e7",
                   "controller.filter_time_constant_s=0.002"});
    }
    const auto run = run_closed_loop("bebop_two_rotor_loss", sets);
    EXPECT_FALSE(run.crashed) << run.crash_reason;
    return envelope_rate(run, run.diagnostic("eta1"), 0.75, 4.0, 0.25);
  };
  const auto model =
      controller::bebop2::internal_dynamics(v, 1.0, -1.0, 140 * vehicles::bebop2::kDegree);
  const double predicted = model.A1.eigenvalues().real().maxCoeff();
  EXPECT_NEAR(rate(140, true), predicted, 0.25 * predicted);
  EXPECT_GT(rate(140, false), 0.0);
  EXPECT_LT(rate(105, true), 0.0);
  EXPECT_LT(rate(105, false), 0.0);
}

// Fig. 12: in hover with |chi| = 90 deg eta1 stays small (under 0.02); from the change to 180 deg
// at t = 5 s it diverges (beyond 0.2 within 3 s).
TEST(Bebop2Fig12, ChiChangeTo180MakesEta1Diverge) {
  const auto run = run_closed_loop("bebop_chi_change", {"duration_s=8"});
  const auto eta1 = run.diagnostic("eta1");
  double before = 0, after = 0;
  for (std::size_t i = 0; i < eta1.size(); ++i) {
    (run.times_s[i] < 5.0 ? before : after) =
        std::max(run.times_s[i] < 5.0 ? before : after, std::fabs(eta1[i]));
  }
  EXPECT_LT(before, 0.02);
  EXPECT_GT(after, 0.2);
}

// Fig. 13: INDI flies the set points A to G in 5 m/s of wind without crashing and ends within 0.3 m
// of G. The seed's LQR crashed between D and E; ours completes the task too, with larger tracking
// errors than INDI (rms.total of X, Y, Z).
TEST(Bebop2Fig13, IndiCompletesTheTrajectoryInWind) {
  const auto indi = run_closed_loop("bebop_trajectory_wind");
  EXPECT_FALSE(indi.crashed) << indi.crash_reason;
  EXPECT_NEAR(indi.column("X").back(), 0.0, 0.3);
  EXPECT_NEAR(indi.column("Y").back(), 0.0, 0.3);
  EXPECT_NEAR(indi.column("Z").back(), -1.5, 0.3);
  const auto lqr = run_closed_loop("bebop_trajectory_wind", {"controller.type=lqr_relaxed_hover"});
  EXPECT_FALSE(lqr.crashed) << lqr.crash_reason;
  const auto total = [](const ClosedLoopRun& run) {
    return run.rms("X") + run.rms("Y") + run.rms("Z");
  };
  EXPECT_LT(total(indi), total(lqr));
}

// Section VIII.B: in a wind growing by 0.1 m/s per second INDI loses control by running out of
// rotor speed, as the seed found ("the motor capacity is a major limiting factor"): in the last
// 10 s before the crash a rotor command is at a limit more than half of the time, at 5 m/s less
// than 5 % of it.
TEST(Bebop2MaxSpeed, IndiLosesControlAtTheRotorLimits) {
  const auto run = run_closed_loop("bebop_max_speed");
  ASSERT_TRUE(run.crashed);
  const auto w1 = run.command("omega1");
  const auto w3 = run.command("omega3");
  const auto wind = run.column("V_wind");
  const double t_end = run.times_s.back();
  int late = 0, late_limited = 0, calm = 0, calm_limited = 0;
  for (std::size_t i = 0; i < w1.size(); ++i) {
    const bool limited = std::max(w1[i], w3[i]) >= 1200.0 || std::min(w1[i], w3[i]) <= 0.0;
    if (run.times_s[i] > t_end - 10) {
      ++late;
      late_limited += limited;
    }
    if (wind[i] > 4.5 && wind[i] < 5.5) {
      ++calm;
      calm_limited += limited;
    }
  }
  EXPECT_GT(late_limited, late / 2);
  EXPECT_LT(calm_limited, calm / 20);
}

}  // namespace
}  // namespace indisim::test
