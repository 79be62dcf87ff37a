// Seed 000 sections V.B, V.C and VI on the Citation: the real-world phenomena that degrade INDI and
// the solutions of INDI+ (PI reference model against actuator-measurement bias, delay
// synchronisation against unsynchronised feedback delays, ASDF delay identification).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "tests/reference/citation_run.hpp"

namespace indisim::reference {
namespace {

constexpr double kTable2SurfaceBias = 4.5e-3;  // rad, seed 000 Table 2
constexpr double kPeriod = 0.01;               // s, the scenario's 100 Hz

// Holding the trim attitude (both 3211 amplitudes zero) with the Table 2 bias on the elevator
// measurement only, so that the pitch axis alone is disturbed.
std::vector<std::string> hold_with_elevator_bias(const std::string& controller_type) {
  return {"controller.type=" + controller_type, "reference.phi.amplitude=0",
          "reference.theta.amplitude=0",
          "sensors.delta_e.bias=" + std::to_string(kTable2SurfaceBias)};
}

double mean_from(const std::vector<double>& x, std::size_t first) {
  return std::accumulate(x.begin() + static_cast<long>(first), x.end(), 0.0) /
         static_cast<double>(x.size() - first);
}

// Pitch control effectiveness of eq. (18), G_q = 1/2 rho V^2 S c Cm_de / Iyy (rad/s^2 per rad), at
// the ISA density of altitude h (troposphere: T = T0 - L h, rho = rho0 (T / T0)^(g / (R L) - 1)).
double pitch_effectiveness(const CitationRun& run, double airspeed, double altitude) {
  const auto plant = run.scenario["plant"];
  const double temperature_ratio = 1 - 0.0065 * altitude / 288.15;
  const double density = 1.225 * std::pow(temperature_ratio, 9.80665 / (287.05287 * 0.0065) - 1);
  return 0.5 * density * airspeed * airspeed * plant["geometry"]["wing_area_m2"].as<double>() *
         plant["geometry"]["chord_m"].as<double>() * plant["aero"]["Cm_delta_e"].as<double>() /
         plant["mass"]["Iyy_kgm2"].as<double>();
}

// Section V.B/V.C, Fig. 6a: with a P linear controller (inner.K_I = 0) the biased actuator
// measurement u_0 + b enters eq. (19), so in equilibrium (q = 0, constant surfaces) INDI needs
// nu = -G_q b, i.e. K_P_in K_P_out (theta_ref - theta) = -G_q b: a steady pitch error of
// G_q b / (K_P_in K_P_out). Mean over the last 10 s, tolerance 15 % (the airspeed-hold and phugoid
// still move V and h, which G_q depends on, by a few percent).
TEST(CitationPhenomena, ActuatorBiasLeavesSteadyStateErrorInIndi) {
  auto assignments = hold_with_elevator_bias("indi");
  assignments.push_back("controller.inner.K_I=[0, 0, 0]");
  const auto run = run_citation(assignments);
  const std::size_t last_10_s = run.column("t").size() - 1000;
  const double error = mean_from(run.column("theta_rad"), last_10_s) -
                       mean_from(run.column("theta_ref_rad"), last_10_s);
  const double G_q = pitch_effectiveness(run, mean_from(run.column("V_m_s"), last_10_s),
                                         mean_from(run.column("h_m"), last_10_s));
  const double K_P_in = 6, K_P_out = 1.5;  // Table 1, pitch (the RM gains as LC gains, IV.D)
  const double expected = G_q * kTable2SurfaceBias / (K_P_in * K_P_out);
  EXPECT_NEAR(error, expected, 0.15 * std::abs(expected));
}

// Section V.C: INDI+'s PI reference model integrates the hedge nu_h = G (u_c - u_meas) = -G b, so
// in equilibrium omega_c = omega_rm = omega = 0 and the pitch attitude returns to the reference.
// Tolerance: a tenth of the P controller's steady error above (the RM integrator's time constant,
// K_P_rm / K_I_rm = 5 s, is spent six times over by t = 30 s).
TEST(CitationPhenomena, IndiPlusRemovesActuatorBiasSteadyStateError) {
  const auto run = run_citation(hold_with_elevator_bias("indi_plus"));
  const std::size_t last_10_s = run.column("t").size() - 1000;
  const double error = mean_from(run.column("theta_rad"), last_10_s) -
                       mean_from(run.column("theta_ref_rad"), last_10_s);
  const double G_q = pitch_effectiveness(run, mean_from(run.column("V_m_s"), last_10_s),
                                         mean_from(run.column("h_m"), last_10_s));
  const double p_controller_error = G_q * kTable2SurfaceBias / (6 * 1.5);
  EXPECT_LT(std::abs(error), 0.1 * std::abs(p_controller_error));
}

// Section V.B/V.C, Fig. 6d: with the Table 2 delays (rates 128 ms, surfaces 39.7 ms) the angular
// acceleration and the actuator position of eq. (19) belong to instants 88 ms apart and INDI
// oscillates on top of the maneuver; delaying the surface measurement by the mismatch (9 periods)
// removes it. Oscillation: rms of the body rates about their 0.31 s moving average; "removes" is
// taken as at least halving it.
TEST(CitationPhenomena, SynchronisationRemovesUnsynchronisedDelayOscillation) {
  auto unsynchronised = table2_feedback_delays();
  unsynchronised.push_back("controller.type=indi");
  auto synchronised = unsynchronised;
  synchronised.push_back("controller.sync.mode=fixed");
  synchronised.push_back("controller.sync.rate_lag_samples=9");
  const auto free_run = run_citation(unsynchronised);
  const auto synchronised_run = run_citation(synchronised);
  EXPECT_FALSE(free_run.crashed());
  EXPECT_GT(rate_oscillation(free_run), 2 * rate_oscillation(synchronised_run));
  EXPECT_LT(synchronised_run.rms_total(), free_run.rms_total());
}

// Section VI.C, Fig. 9: "the delay identification ends within a few control periods of the true
// mismatch". INDI+ identifies the mismatch by ASDF (sync.mode asdf, its default) and reports the
// final synchronisation lag in summary.json (controller.rate_lag_samples). With the Table 2 delays
// alone the true mismatch is (128 - 39.7) ms / 10 ms = 8.83 periods, and the lag, an integer, can
// be right to within a period. With all the PH-LAB phenomena (bias, noise, 19.2 ms rate sampling)
// the paper's Fig. 9 finds -10 to +30 ms, i.e. -1 to +3 periods, plus the same rounding.
TEST(CitationPhenomena, AsdfIdentificationEndsWithinFewPeriodsOfTrueMismatch) {
  const double true_mismatch = (0.128 - 0.0397) / kPeriod;
  auto delays_only = table2_feedback_delays();
  delays_only.push_back("controller.type=indi_plus");
  EXPECT_NEAR(run_citation(delays_only).diagnostic("rate_lag_samples"), true_mismatch, 1.0);
  const double error = run_citation({"controller.type=indi_plus", "sensors.profile=phlab"})
                           .diagnostic("rate_lag_samples") -
                       true_mismatch;
  EXPECT_GE(error, -1.0 - 1.0);
  EXPECT_LE(error, 3.0 + 1.0);
}

// Deployment changes no number, for the diagnostic outputs too: the identified lag (and the score)
// of INDI+ with the PH-LAB phenomena are the same with every component in its own process as in one
// process.
TEST(CitationPhenomena, IdentifiedLagIsTheSameInProcessesAndInprocessMode) {
  const std::vector<std::string> phlab{"controller.type=indi_plus", "sensors.profile=phlab"};
  const auto inprocess = run_citation(phlab, "inprocess");
  const auto processes = run_citation(phlab, "processes");
  EXPECT_EQ(processes.diagnostic("rate_lag_samples"), inprocess.diagnostic("rate_lag_samples"));
  EXPECT_EQ(processes.rms_total(), inprocess.rms_total());
}

}  // namespace
}  // namespace indisim::reference
