// Unit tests of the seed 000 controller blocks against the paper's equations: the eq. (29) Tustin
// filter, PCH (eqs. (25)-(28)), the NDI outer loop (eqs. (21)-(23)), the ASDF (eqs. (30)-(31)), the
// delay synchronisation and the PID block.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "controller/citation/asdf_delay_identifier.hpp"
#include "controller/citation/attitude_outer_loop.hpp"
#include "controller/citation/feedback_synchroniser.hpp"
#include "controller/citation/hedged_reference_model.hpp"
#include "controller/citation/pid_block.hpp"
#include "controller/second_order_low_pass.hpp"

namespace indisim::controller::citation {
namespace {

constexpr double kPeriod = 0.01;       // s, 100 Hz (seed 000 section V.B)
constexpr double kNaturalFreq = 40.0;  // rad/s (seed 000 section V.C)
constexpr double kDamping = 0.6;       // (seed 000 section V.C)

std::complex<double> analogue_response(double omega) {
  const std::complex<double> s(0.0, omega);
  return kNaturalFreq * kNaturalFreq /
         (s * s + 2.0 * kDamping * kNaturalFreq * s + kNaturalFreq * kNaturalFreq);
}

// The filter's coefficients are eq. (29) under s = (2/T)(z-1)/(z+1): on the unit circle H(z) equals
// the analogue H at the warped frequency (2/T) tan(wT/2), to rounding.
TEST(SecondOrderLowPass, CoefficientsAreTustinTransformOfEq29) {
  const SecondOrderLowPass filter(kNaturalFreq, kDamping, kPeriod);
  for (const double omega : {0.5, 5.0, 20.0, 40.0, 100.0, 250.0}) {
    const std::complex<double> z_inv = std::exp(std::complex<double>(0.0, -omega * kPeriod));
    const std::complex<double> discrete =
        (filter.b0() + filter.b1() * z_inv + filter.b2() * z_inv * z_inv) /
        (1.0 + filter.a1() * z_inv + filter.a2() * z_inv * z_inv);
    const std::complex<double> warped =
        analogue_response(2.0 / kPeriod * std::tan(omega * kPeriod / 2.0));
    EXPECT_NEAR(std::abs(discrete - warped), 0.0, 1e-12) << "omega " << omega;
  }
}

// Filtering a sinusoid gives, after the transient, the amplitude and phase of H(e^{jwT}); at w = wn
// the gain is about 1/(2 zeta) (the continuous value; Tustin warps 40 rad/s only to 40.5 at 100
// Hz).
TEST(SecondOrderLowPass, SinusoidAmplitudeAndPhaseMatchFrequencyResponse) {
  for (const double omega : {2.0, 40.0, 120.0}) {
    SecondOrderLowPass filter(kNaturalFreq, kDamping, kPeriod);
    const int settle = 2000;
    const int samples = 20000;
    std::complex<double> correlation_in = 0, correlation_out = 0;
    for (int k = 0; k < settle + samples; ++k) {
      const double input = std::sin(omega * k * kPeriod);
      const double output = filter.update(Eigen::Vector3d::Constant(input))(1);
      if (k >= settle) {
        const std::complex<double> phasor =
            std::exp(std::complex<double>(0.0, -omega * k * kPeriod));
        correlation_in += input * phasor;
        correlation_out += output * phasor;
      }
    }
    const std::complex<double> measured = correlation_out / correlation_in;
    const std::complex<double> expected =
        analogue_response(2.0 / kPeriod * std::tan(omega * kPeriod / 2.0));
    EXPECT_NEAR(std::abs(measured), std::abs(expected), 2e-3) << "omega " << omega;
    EXPECT_NEAR(std::arg(measured), std::arg(expected), 2e-3) << "omega " << omega;
  }
  const std::complex<double> at_natural = analogue_response(kNaturalFreq);
  EXPECT_NEAR(std::abs(at_natural), 1.0 / (2.0 * kDamping), 1e-12);
}

// A constant input is passed unchanged from the first sample on (DC gain 1, started at rest on
// u_0), so a trimmed aircraft sees no start-up transient.
TEST(SecondOrderLowPass, StartsAtRestOnFirstSample) {
  SecondOrderLowPass filter(kNaturalFreq, kDamping, kPeriod);
  const Eigen::Vector3d trim{0.01, -0.041, 0.002};
  for (int k = 0; k < 50; ++k) {
    EXPECT_NEAR((filter.update(trim) - trim).norm(), 0.0, 1e-15) << "k " << k;
  }
}

// Without hedge the reference model is the first-order system of eq. (25)-(26): a rate-command step
// of 0.1 rad/s is followed as 0.1 (1 - (1 - K T)^k) (forward Euler), within Euler's error of
// 0.1 (1 - e^-Kt).
TEST(HedgedReferenceModel, WithoutHedgeFollowsFirstOrderReferenceModel) {
  const Eigen::Vector3d gain{7, 6, 7};  // Table 1, K_P_rm
  HedgedReferenceModel model(gain, Eigen::Vector3d::Zero(), kPeriod);
  model.start(Eigen::Vector3d::Zero());
  const Eigen::Vector3d step = Eigen::Vector3d::Constant(0.1);
  for (int k = 0; k <= 100; ++k) {
    const Eigen::Vector3d derivative = model.update(step, Eigen::Vector3d::Zero());
    for (int axis = 0; axis < 3; ++axis) {
      const double euler = 0.1 * (1.0 - std::pow(1.0 - gain(axis) * kPeriod, k));
      EXPECT_NEAR(model.rates()(axis), euler, 1e-14);
      // Forward Euler's error on e^-Kt peaks near t = 1/K at about K T / (2 e) of the step.
      const double euler_error_bound = 1.2 * 0.1 * gain(axis) * kPeriod / (2.0 * std::numbers::e);
      EXPECT_NEAR(model.rates()(axis), 0.1 * (1.0 - std::exp(-gain(axis) * k * kPeriod)),
                  euler_error_bound);
      EXPECT_NEAR(derivative(axis), gain(axis) * (0.1 - model.rates()(axis)), 1e-14);  // eq. (25)
    }
  }
}

// When the actuators deliver nothing of the command (saturated), the hedge equals the reference
// model's own pseudo-control and eq. (26) stops the reference model: omega_rm stays where it was.
TEST(HedgedReferenceModel, HedgeEqualToPseudoControlFreezesReferenceModel) {
  HedgedReferenceModel model({7, 6, 7}, {1.4, 1.2, 1.4}, kPeriod);
  const Eigen::Vector3d start{0.02, -0.01, 0.0};
  model.start(start);
  Eigen::Vector3d previous_derivative = Eigen::Vector3d::Zero();
  for (int k = 0; k < 200; ++k) {
    previous_derivative = model.update(Eigen::Vector3d::Constant(0.2), previous_derivative);
    EXPECT_NEAR((model.rates() - start).norm(), 0.0, 1e-15);
  }
  EXPECT_GT(previous_derivative.minCoeff(),
            1.0);  // the integral keeps pushing: no anti-windup here
}

// Eq. (28) is eq. (27) simplified: the hedge is the angular acceleration the command would have
// given minus the one the actual deflection gives, for any G and any measured angular acceleration.
TEST(HedgedReferenceModel, HedgeIsEq27Difference) {
  Eigen::Matrix3d G;
  G << -18.3, 0, 3.1, 0, -10.3, 0, -0.6, 0, -3.5;
  const Eigen::Vector3d acceleration{0.3, -0.2, 0.05};
  const Eigen::Vector3d previous{0.01, -0.04, 0.0};
  const Eigen::Vector3d command{0.05, -0.06, 0.01};
  const Eigen::Vector3d achieved{0.03, -0.05, 0.004};
  const Eigen::Vector3d expected_with_command = acceleration + G * (command - previous);
  const Eigen::Vector3d expected_with_achieved = acceleration + G * (achieved - previous);
  EXPECT_NEAR((pseudo_control_hedge(G, command, achieved) -
               (expected_with_command - expected_with_achieved))
                  .norm(),
              0.0, 1e-15);
}

// Eq. (22) inverts the kinematics of eq. (21): the p_c, q_c it returns, with the given r_c, produce
// exactly the commanded Euler-angle rates nu_phi, nu_theta.
TEST(AttitudeOuterLoop, NdiRateCommandInvertsEulerKinematics) {
  for (const double phi : {0.0, 0.5, -1.2}) {
    for (const double theta : {0.0, 0.3, -0.7}) {
      const Eigen::Vector2d nu{0.12, -0.07};
      const double r = 0.05;
      const Eigen::Vector2d pq = ndi_rate_command(phi, theta, nu, r);
      const double phi_dot = pq(0) + std::sin(phi) * std::tan(theta) * pq(1) +
                             std::cos(phi) * std::tan(theta) * r;  // eq. (21)
      const double theta_dot = std::cos(phi) * pq(1) - std::sin(phi) * r;
      EXPECT_NEAR(phi_dot, nu(0), 1e-14) << phi << " " << theta;
      EXPECT_NEAR(theta_dot, nu(1), 1e-14) << phi << " " << theta;
    }
  }
}

// In a steady coordinated level turn (n_y = 0) the body yaw rate is psi_dot cos(phi) with
// psi_dot = g tan(phi) / V; eq. (23) gives exactly that.
TEST(AttitudeOuterLoop, SideslipLoopGivesCoordinatedTurnYawRate) {
  const double g = 9.80665, V = 100.0, phi = 0.3;
  const double turn_rate = g * std::tan(phi) / V;
  EXPECT_NEAR(coordinated_yaw_rate(0.0, phi, 0.0, V, g), turn_rate * std::cos(phi), 1e-15);
  // A lateral specific force adds g n_y / V (eq. (23)): -0.1 g at wings level asks r = -0.1 g / V.
  EXPECT_NEAR(coordinated_yaw_rate(-0.1, 0.0, 0.0, V, g), -0.1 * g / V, 1e-15);
}

// A synthetic command with sharp changes and its response delayed by 7 samples plus noise of
// variance sigma^2: the ASDF of eq. (31) is minimal at lag 7, where it equals the noise variance
// (within 10 %).
TEST(LatencyEstimator, FindsDelayOfNoisyDelayedSignal) {
  const int true_delay = 7;
  const double sigma = 0.02;
  std::mt19937_64 generator(3211);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<double> command(4000);
  for (std::size_t k = 0; k < command.size(); ++k) {
    const double t = static_cast<double>(k) * kPeriod;
    command[k] = std::sin(1.3 * t) + (std::fmod(t, 3.0) < 1.0 ? 0.5 : -0.5);  // steps every 1-2 s
  }
  LatencyEstimator estimator(30);
  for (std::size_t k = 0; k < command.size(); ++k) {
    const double delayed = k >= true_delay ? command[k - true_delay] : command[0];
    estimator.update(command[k], delayed + noise(generator));
  }
  EXPECT_EQ(estimator.latency(), true_delay);
  EXPECT_NEAR(estimator.average_square_difference(true_delay), sigma * sigma, 0.1 * sigma * sigma);
}

// Without excitation every lag fits equally: the estimate stays 0 (no spurious synchronisation).
TEST(LatencyEstimator, ConstantSignalsGiveZeroLatency) {
  LatencyEstimator estimator(10);
  for (int k = 0; k < 100; ++k) estimator.update(0.3, 0.3);
  EXPECT_EQ(estimator.latency(), 0);
}

// Section VI.B: actuator feedback 4 samples behind the surface command and rate feedback 9 samples
// behind the virtual control give a rate lag of 9 - 4 = 5 samples; swapped, -5.
TEST(DelayMismatchIdentifier, MismatchIsRateLatencyMinusActuatorLatency) {
  for (const auto& [actuator_delay, rate_delay] : {std::pair{4, 9}, std::pair{9, 4}}) {
    DelayMismatchIdentifier identifier(30, kPeriod);
    std::vector<Eigen::Vector3d> command, virtual_control;
    for (int k = 0; k < 3000; ++k) {
      const double t = k * kPeriod;
      // 3211-like square waves: sharp steps, different on each axis.
      command.push_back(
          {std::fmod(t, 7.0) < 3.0 ? 0.05 : -0.05, std::fmod(t, 5.0) < 2.0 ? 0.03 : 0.0, 0.0});
      virtual_control.push_back(
          {std::fmod(t, 6.0) < 1.0 ? 0.4 : -0.1, std::fmod(t, 4.0) < 1.0 ? -0.3 : 0.2, 0.0});
      const auto delayed = [&](const std::vector<Eigen::Vector3d>& signal, int delay) {
        return signal[static_cast<std::size_t>(std::max(k - delay, 0))];
      };
      identifier.update(command.back(), delayed(command, actuator_delay), virtual_control.back(),
                        delayed(virtual_control, rate_delay));
    }
    EXPECT_EQ(identifier.rate_lag_samples(), rate_delay - actuator_delay);
  }
}

// A positive rate lag delays the actuator feedback by that many samples and leaves the rate
// derivative undelayed; a negative one delays the rates; before enough samples exist the first
// sample is repeated.
TEST(FeedbackSynchroniser, DelaysTheEarlierSignalByTheLag) {
  FeedbackSynchroniser synchroniser(10, kPeriod);
  const auto rates_at = [](int k) { return Eigen::Vector3d::Constant(0.01 * k * k); };
  const auto surfaces_at = [](int k) { return Eigen::Vector3d::Constant(0.001 * k); };
  synchroniser.push(rates_at(0), surfaces_at(0));
  EXPECT_EQ(synchroniser.angular_acceleration().norm(), 0.0);  // x(t_-1) = x(t_0)
  for (int k = 1; k <= 20; ++k) synchroniser.push(rates_at(k), surfaces_at(k));

  synchroniser.set_rate_lag_samples(3);
  EXPECT_NEAR(synchroniser.actuator()(0), surfaces_at(17)(0), 1e-15);
  EXPECT_NEAR(synchroniser.angular_acceleration()(0), (rates_at(20) - rates_at(19))(0) / kPeriod,
              1e-12);
  synchroniser.set_rate_lag_samples(-2);
  EXPECT_NEAR(synchroniser.actuator()(0), surfaces_at(20)(0), 1e-15);
  EXPECT_NEAR(synchroniser.angular_acceleration()(0), (rates_at(18) - rates_at(17))(0) / kPeriod,
              1e-12);
  synchroniser.set_rate_lag_samples(50);  // clamped to the history kept
  EXPECT_EQ(synchroniser.rate_lag_samples(), 10);
}

// The PID block sums K_P e, K_I times the backward-Euler integral and K_D times the backward
// difference: on the ramp e = 0.5 t its output at t_k is K_P 0.5 t_k + K_I 0.5 T^2 k (k+1)/2 + K_D
// 0.5.
TEST(PidBlock, RampErrorGivesProportionalIntegralAndDerivativeTerms) {
  const PidGains gains{{2, 2, 2}, {3, 3, 3}, {0.4, 0.4, 0.4}};
  PidBlock block(gains, kPeriod);
  for (int k = 0; k <= 50; ++k) {
    const double t = k * kPeriod;
    const Eigen::Vector3d output = block.update(Eigen::Vector3d::Constant(0.5 * t));
    const double integral = 0.5 * kPeriod * kPeriod * k * (k + 1) / 2.0;
    const double derivative = k == 0 ? 0.0 : 0.5;  // no derivative kick at k = 0
    EXPECT_NEAR(output(0), 2 * 0.5 * t + 3 * integral + 0.4 * derivative, 1e-12) << "k " << k;
  }
}

}  // namespace
}  // namespace indisim::controller::citation
