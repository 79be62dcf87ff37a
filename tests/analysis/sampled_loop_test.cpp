// Exact sampled-data closed loops (seed 000 section III): discretisation, the INDI loop's matrix,
// its characteristic polynomial and Jury's test.
#include "orchestrator/analysis/sampled_loop.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <tuple>
#include <vector>

#include "orchestrator/analysis/delay_margin.hpp"

namespace indisim::analysis {
namespace {

// Relative tolerance for quantities computed two ways in double precision (expm vs closed form).
constexpr double kTight = 1e-11;

IndiLoopParams siso_loop(ActuatorModel actuator, bool actuator_delay, bool derivative_delay) {
  IndiLoopParams p;
  p.F(0, 0) = 2.0;
  p.G(0, 0) = 1.5;
  p.G_hat(0, 0) = 1.2;
  p.actuator = actuator;
  p.K_u(0) = 13.0;
  p.K_x(0) = 7.0;
  p.period_s = 0.02;
  p.actuator_unit_delay = actuator_delay;
  p.derivative_unit_delay = derivative_delay;
  return p;
}

// The ZOH of x' = F x + G u, u' = K_u (u_c - u) equals the closed-form solution for a held u_c.
TEST(ZohDiscretisation, MatchesClosedFormOfPlantWithFirstOrderActuator) {
  const double F = 2.0, G = 1.5, K_u = 13.0, T = 0.02;
  Eigen::MatrixXd A(2, 2);
  A << F, G, 0.0, -K_u;
  Eigen::MatrixXd B(2, 1);
  B << 0.0, K_u;
  const ZohDiscretisation zoh = discretise_zoh(A, B, T);
  const double a = std::exp(F * T);
  const double b = std::exp(-K_u * T);
  // From x = 0, u = 1, u_c = 0: u = e^{-K_u t}, x(T) = G (e^{F T} - e^{-K_u T}) / (F + K_u).
  EXPECT_NEAR(zoh.Phi(0, 0), a, kTight * a);
  EXPECT_NEAR(zoh.Phi(0, 1), G * (a - b) / (F + K_u), kTight);
  EXPECT_NEAR(zoh.Phi(1, 1), b, kTight);
  EXPECT_NEAR(zoh.Phi(1, 0), 0.0, kTight);
  // From rest with u_c = 1: u = 1 - e^{-K_u t}, x = G ((a - 1)/F - (a - b)/(F + K_u)).
  EXPECT_NEAR(zoh.Gamma(0, 0), G * ((a - 1.0) / F - (a - b) / (F + K_u)), kTight);
  EXPECT_NEAR(zoh.Gamma(1, 0), 1.0 - b, kTight);
}

// A stateless P controller u = -k x on the integrator x' = u gives x_{k+1} = (1 - k T) x_k.
TEST(SampledClosedLoop, ProportionalControlOfIntegratorHasPoleOneMinusKT) {
  const double k = 30.0, T = 0.1;
  const ContinuousLti plant{Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Ones(1, 1),
                            Eigen::MatrixXd::Ones(1, 1)};
  const DiscreteLti controller{Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 1), Eigen::MatrixXd(1, 0),
                               Eigen::MatrixXd::Constant(1, 1, -k)};
  const Eigen::MatrixXd loop = sampled_closed_loop(plant, controller, T);
  ASSERT_EQ(loop.rows(), 1);
  EXPECT_NEAR(loop(0, 0), 1.0 - k * T, kTight);
  EXPECT_NEAR(spectral_radius(loop), 2.0, kTight);  // |1 - 3|: unstable, k T > 2
}

// With an ideal actuator and both unit delays off, the loop matrix over [x_k, x_k-1, u_c(k-1)] is
// the one written by hand from eq. (11): u_c(k) = u_c(k-1) - w (K_x x_k + (x_k - x_k-1)/T),
// x_k+1 = a x_k + g u_c(k), with a = e^{F T}, g = G (a - 1)/F.
TEST(IndiLoop, IdealActuatorMatrixEqualsHandBuiltMatrix) {
  const IndiLoopParams p = siso_loop(ActuatorModel::ideal, false, false);
  const double T = p.period_s, K = p.K_x(0), w = 1.0 / 1.2;
  const double a = std::exp(2.0 * T), g = 1.5 * (a - 1.0) / 2.0;
  Eigen::MatrixXd expected(3, 3);
  expected << a - g * w * (K + 1.0 / T), g * w / T, g,  //
      1.0, 0.0, 0.0,                                    //
      -w * (K + 1.0 / T), w / T, 1.0;
  const Eigen::MatrixXd loop = sampled_closed_loop(indi_plant(p), indi_controller(p), T);
  ASSERT_EQ(loop.rows(), 3);
  EXPECT_LT((loop - expected).cwiseAbs().maxCoeff(), kTight * expected.cwiseAbs().maxCoeff());
  EXPECT_NEAR(indi_spectral_radius(p), expected.eigenvalues().cwiseAbs().maxCoeff(), kTight);
}

// With a first-order actuator and both unit delays, over [x_k, u_k, x_k-1, x_k-2, u_k-1]:
// u_c(k) = u_k-1 - w (K_x x_k + (x_k-1 - x_k-2)/T), [x; u]_k+1 = Phi [x; u]_k + Gamma u_c(k),
// with the closed-form Phi, Gamma of the first test.
TEST(IndiLoop, FirstOrderActuatorWithBothDelaysEqualsHandBuiltMatrix) {
  const IndiLoopParams p = siso_loop(ActuatorModel::first_order, true, true);
  const double F = 2.0, G = 1.5, K_u = 13.0, T = p.period_s, K = p.K_x(0), w = 1.0 / 1.2;
  const double a = std::exp(F * T), b = std::exp(-K_u * T);
  const double phi12 = G * (a - b) / (F + K_u);
  const double g1 = G * ((a - 1.0) / F - (a - b) / (F + K_u)), g2 = 1.0 - b;
  // u_c as a row over the state: [-w K, 0, -w/T, +w/T, 1].
  Eigen::RowVectorXd command(5);
  command << -w * K, 0.0, -w / T, w / T, 1.0;
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(5, 5);
  expected.row(0) = g1 * command;
  expected(0, 0) += a;
  expected(0, 1) += phi12;
  expected.row(1) = g2 * command;
  expected(1, 1) += b;
  expected(2, 0) = 1.0;  // x_k becomes x_k-1
  expected(3, 2) = 1.0;  // x_k-1 becomes x_k-2
  expected(4, 1) = 1.0;  // u_k becomes u_k-1
  const Eigen::MatrixXd loop = sampled_closed_loop(indi_plant(p), indi_controller(p), T);
  ASSERT_EQ(loop.rows(), 5);
  EXPECT_LT((loop - expected).cwiseAbs().maxCoeff(), 1e-10);
}

// One control period T of the plant x' = dx(x, u), u' = du(x, u) by classical RK4 in 400 substeps
// (accurate to ~1e-12 relative for these loops).
template <typename Derivatives>
void rk4_period(const Derivatives& f, double T, double& x, double& u) {
  constexpr int kSubsteps = 400;
  const double h = T / kSubsteps;
  for (int s = 0; s < kSubsteps; ++s) {
    double k1x, k1u, k2x, k2u, k3x, k3u, k4x, k4u;
    f(x, u, k1x, k1u);
    f(x + 0.5 * h * k1x, u + 0.5 * h * k1u, k2x, k2u);
    f(x + 0.5 * h * k2x, u + 0.5 * h * k2u, k3x, k3u);
    f(x + h * k3x, u + h * k3u, k4x, k4u);
    x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    u += h / 6.0 * (k1u + 2.0 * k2u + 2.0 * k3u + k4u);
  }
}

// Integrates the plant with RK4 between control instants and applies the control law exactly as the
// co-simulation does (docs/reference/outputs.md "trace.csv"; x(t_-1) = x(t_0), u(t_-1) = u(t_0));
// the state sequence equals powers of the analysis matrix applied to the same initial state, for
// all eight variants.
TEST(IndiLoop, MatrixReproducesTimeDomainSimulationOfTheControlLaw) {
  for (ActuatorModel actuator : {ActuatorModel::first_order, ActuatorModel::ideal}) {
    for (bool actuator_delay : {false, true}) {
      for (bool derivative_delay : {false, true}) {
        const IndiLoopParams p = siso_loop(actuator, actuator_delay, derivative_delay);
        const bool ideal = actuator == ActuatorModel::ideal;
        const double T = p.period_s, w = 1.0 / 1.2;
        // Simulation state.
        double x = 1.0, u = 0.25;  // u: actuator position (ideal: the command held last)
        double x_1 = x, x_2 = x, u_1 = u;
        // Analysis state [x; (u); x_1; (x_2); u-line], same initial values.
        const Eigen::MatrixXd M = sampled_closed_loop(indi_plant(p), indi_controller(p), T);
        Eigen::VectorXd xi(M.rows());
        {
          int i = 0;
          xi(i++) = x;
          if (!ideal) xi(i++) = u;
          xi(i++) = x;
          if (derivative_delay) xi(i++) = x;
          if (ideal) xi(i++) = u;
          if (actuator_delay) xi(i++) = u;
          ASSERT_EQ(i, M.rows());
        }
        for (int k = 0; k < 25; ++k) {
          const double u_meas = actuator_delay ? u_1 : u;
          const double xdot = derivative_delay ? (x_1 - x_2) / T : (x - x_1) / T;
          const double u_c = u_meas + w * (p.K_x(0) * (0.0 - x) - xdot);
          x_2 = x_1;
          x_1 = x;
          u_1 = u;
          const auto f = [&](double xs, double us, double& dx, double& du) {
            const double applied = ideal ? u_c : us;
            dx = p.F(0, 0) * xs + p.G(0, 0) * applied;
            du = ideal ? 0.0 : p.K_u(0) * (u_c - us);
          };
          rk4_period(f, T, x, u);
          if (ideal) u = u_c;
          xi = M * xi;
          // RK4 with 400 substeps is accurate to ~1e-12 relative to the size of x.
          EXPECT_NEAR(xi(0), x, 1e-9 * std::max(1.0, std::abs(x)))
              << "step " << k << " ideal " << ideal << " delays " << actuator_delay
              << derivative_delay;
        }
      }
    }
  }
}

// One extra sample of feedback delay on both signals is the "both unit delays" variant of Fig. 3:
// the same loop, so the same spectral radius, for both actuator models and a spread of T and K_u.
TEST(IndiLoop, FeedbackDelayOfOneSampleEqualsBothUnitDelays) {
  for (ActuatorModel actuator : {ActuatorModel::first_order, ActuatorModel::ideal}) {
    for (double T : {0.005, 0.02, 0.08}) {
      for (double K_u : {3.0, 13.0, 60.0}) {
        IndiLoopParams both = siso_loop(actuator, true, true);
        both.period_s = T;
        both.K_u(0) = K_u;
        IndiLoopParams delayed = siso_loop(actuator, false, false);
        delayed.period_s = T;
        delayed.K_u(0) = K_u;
        delayed.feedback_delay_samples = 1;
        EXPECT_NEAR(indi_spectral_radius(delayed), indi_spectral_radius(both), kTight)
            << T << " " << K_u;
      }
    }
  }
}

// The generalised law (feedback N samples older, backward-difference or exact derivative F x + G u)
// stepped in the time domain with RK4 between control instants gives the same state sequence as
// powers of the analysis matrix from the same initial state (all delay-line entries equal).
TEST(IndiLoop, OlderFeedbackAndExactDerivativeReproduceTimeDomainSimulation) {
  for (int N : {0, 3}) {
    for (bool exact : {false, true}) {
      IndiLoopParams p = siso_loop(ActuatorModel::first_order, false, false);
      p.feedback_delay_samples = N;
      p.exact_derivative = exact;
      const double T = p.period_s, w = 1.0 / 1.2, F = p.F(0, 0), G = p.G(0, 0);
      double x = 1.0, u = 0.25;
      std::vector<double> xs(N + 2, x), us(N + 1, u);  // xs[j] = x(t_k-j), us[j] = u(t_k-j)
      const Eigen::MatrixXd M = sampled_closed_loop(indi_plant(p), indi_controller(p), T);
      // [x; u; x line; u line], every entry at its initial value.
      Eigen::VectorXd xi(M.rows());
      const int x_line = N + (exact ? 0 : 1);
      for (int i = 0; i < xi.size(); ++i) xi(i) = (i == 0 || (i >= 2 && i < 2 + x_line)) ? x : u;
      for (int k = 0; k < 25; ++k) {
        xs[0] = x;
        us[0] = u;
        const double xdot = exact ? F * xs[N] + G * us[N] : (xs[N] - xs[N + 1]) / T;
        const double u_c = us[N] + w * (p.K_x(0) * (0.0 - x) - xdot);
        const auto f = [&](double xv, double uv, double& dx, double& du) {
          dx = F * xv + G * uv;
          du = p.K_u(0) * (u_c - uv);
        };
        rk4_period(f, T, x, u);
        for (int j = N + 1; j > 0; --j) xs[j] = xs[j - 1];
        for (int j = N; j > 0; --j) us[j] = us[j - 1];
        xi = M * xi;
        EXPECT_NEAR(xi(0), x, 1e-9 * std::max(1.0, std::abs(x)))
            << "step " << k << " N " << N << " exact " << exact;
      }
    }
  }
}

// A diagonal MIMO loop is two independent SISO loops: its spectral radius is the larger of theirs.
TEST(IndiLoop, DiagonalMimoLoopRadiusIsMaxOfItsSisoLoops) {
  IndiLoopParams mimo;
  mimo.F = Eigen::Vector2d(2.0, -1.0).asDiagonal();
  mimo.G = Eigen::Vector2d(1.0, 3.0).asDiagonal();
  mimo.G_hat = Eigen::Vector2d(1.5, 2.0).asDiagonal();
  mimo.K_u = Eigen::Vector2d(13.0, 20.0);
  mimo.K_x = Eigen::Vector2d(7.0, 4.0);
  mimo.G_hat_scale = Eigen::Vector2d::Ones();
  mimo.period_s = 0.05;
  double siso_max = 0.0;
  for (int i = 0; i < 2; ++i) {
    IndiLoopParams siso;
    siso.F(0, 0) = mimo.F(i, i);
    siso.G(0, 0) = mimo.G(i, i);
    siso.G_hat(0, 0) = mimo.G_hat(i, i);
    siso.K_u(0) = mimo.K_u(i);
    siso.K_x(0) = mimo.K_x(i);
    siso.period_s = mimo.period_s;
    siso_max = std::max(siso_max, indi_spectral_radius(siso));
  }
  EXPECT_NEAR(indi_spectral_radius(mimo), siso_max, kTight);
}

// Seed 003 section III.C and eq. (35), in the exact sampled loop: with F = 0 and the same actuator
// and outer-loop gain on every axis, a coupled mismatch G_hat G^-1 = M diag(lambda_1, lambda_2)
// M^-1 (non-diagonal G and G_hat) decouples into the SISO loops of lambda_1 and lambda_2, so the
// MIMO spectral radius is the larger of theirs; with tau_a = 0.08 s, K_x = 10, T = 10 ms the MIMO
// loop is unstable once the smaller eigenvalue is below the SISO boundary, whatever the other.
TEST(IndiLoop, CoupledMismatchDecouplesIntoTheLoopsOfItsEigenvalues) {
  const Eigen::Matrix2d G{{1.0, 0.4}, {-0.3, 2.0}};
  const Eigen::Matrix2d M{{1.0, 0.5}, {0.2, 1.0}};
  IndiLoopParams channel;
  channel.F(0, 0) = 0.0;
  channel.K_u(0) = 12.5;
  channel.K_x(0) = 10.0;
  channel.period_s = 0.01;
  const double boundary = sampled_lambda_boundary(channel, 0.01, 1.0);
  const std::vector<Eigen::Vector2d> cases{Eigen::Vector2d(0.05, 0.9), Eigen::Vector2d(0.08, 1.5),
                                           Eigen::Vector2d(0.3, 0.7)};
  for (const Eigen::Vector2d& lambdas : cases) {
    IndiLoopParams mimo;
    mimo.F = Eigen::Matrix2d::Zero();
    mimo.G = G;
    mimo.G_hat = M * lambdas.asDiagonal() * M.inverse() * G;  // G_hat G^-1 = M Lambda M^-1
    mimo.K_u = Eigen::Vector2d::Constant(12.5);
    mimo.K_x = Eigen::Vector2d::Constant(10.0);
    mimo.G_hat_scale = Eigen::Vector2d::Ones();
    mimo.period_s = 0.01;
    double siso_max = 0.0;
    for (int i = 0; i < 2; ++i) {
      IndiLoopParams siso = channel;
      siso.G_hat_scale(0) = lambdas(i);
      siso_max = std::max(siso_max, indi_spectral_radius(siso));
    }
    EXPECT_NEAR(indi_spectral_radius(mimo), siso_max, 1e-9) << lambdas.transpose();
    EXPECT_EQ(indi_spectral_radius(mimo) < 1.0, lambdas.minCoeff() > boundary)
        << lambdas.transpose();
  }
}

// Seed 003 eq. (17) holds exactly in the sampled loop without actuator dynamics: a constant virtual
// control nu drives the backward-difference derivative (x_k - x_k-1) / T of x' = beta x + G u under
// u_k = u_k-1 + (lambda G)^-1 (nu - (x_k - x_k-1) / T) to nu / (1 - T lambda beta), the DC gain of
// H(s) of eq. (16), for unstable plants (beta > 0) inside Proposition 1's margin.
TEST(IndiLoop, StepResponseOfTheDerivativeSettlesAtEq17) {
  for (const auto& [lambda, beta, T] :
       {std::tuple{1.0, 2.0, 0.01}, std::tuple{0.7, 5.0, 0.02}, std::tuple{1.5, 10.0, 0.01}}) {
    const double G = 1.3, a = std::exp(beta * T), g = G * (a - 1) / beta;  // exact ZOH
    double x = 0.0, x_previous = 0.0, u = 0.0, derivative = 0.0;
    const double nu = 0.2;
    for (int k = 0; k < 5000; ++k) {
      derivative = (x - x_previous) / T;
      u += (nu - derivative) / (lambda * G);
      x_previous = x;
      x = a * x + g * u;
    }
    EXPECT_NEAR(derivative / nu, 1.0 / (1.0 - T * lambda * beta), 1e-9) << lambda << " " << beta;
  }
}

// The characteristic polynomial derived from the block diagram has the closed-loop eigenvalues as
// its roots (largest modulus equal to the spectral radius), and Jury's test gives the same verdict
// as the spectral radius, over a grid of periods, actuator gains, F, both actuator models and all
// four unit-delay variants. Cells within 1e-9 of the boundary are skipped (verdict
// ill-conditioned).
TEST(IndiLoop, JuryAndCharacteristicRootsAgreeWithSpectralRadiusOverGrid) {
  int stable = 0, unstable = 0;
  for (ActuatorModel actuator : {ActuatorModel::first_order, ActuatorModel::ideal}) {
    for (int variant = 0; variant < 4; ++variant) {
      for (double T : {0.005, 0.02, 0.05, 0.1, 0.2}) {
        for (double K_u : {2.0, 13.0, 40.0}) {
          for (double F : {-3.0, 0.0, 2.0, 8.0}) {
            IndiLoopParams p = siso_loop(actuator, variant & 1, variant & 2);
            p.period_s = T;
            p.K_u(0) = K_u;
            p.F(0, 0) = F;
            const double radius = indi_spectral_radius(p);
            const Eigen::VectorXd polynomial = indi_characteristic_polynomial(p);
            const double root_radius = polynomial_roots(polynomial).cwiseAbs().maxCoeff();
            EXPECT_NEAR(root_radius, radius, 1e-6 * std::max(1.0, radius))
                << "T " << T << " K_u " << K_u << " F " << F << " variant " << variant;
            if (std::abs(radius - 1.0) < 1e-9) continue;
            EXPECT_EQ(jury_stable(polynomial), radius < 1.0)
                << "T " << T << " K_u " << K_u << " F " << F << " variant " << variant;
            (radius < 1.0 ? stable : unstable) += 1;
          }
        }
      }
    }
  }
  // The grid must exercise both verdicts for the comparison to mean anything.
  EXPECT_GT(stable, 20);
  EXPECT_GT(unstable, 20);
}

// Jury's test on polynomials with known roots: (z - 0.9)(z + 0.5) is stable, (z - 1.1)(z - 0.2) and
// z^2 + 1.2 (roots +-1.095j) are not.
TEST(JuryTest, KnownRootsGiveKnownVerdicts) {
  EXPECT_TRUE(jury_stable(Eigen::Vector3d(1.0, -0.4, -0.45)));
  EXPECT_FALSE(jury_stable(Eigen::Vector3d(1.0, -1.3, 0.22)));
  EXPECT_FALSE(jury_stable(Eigen::Vector3d(1.0, 0.0, 1.2)));
  EXPECT_TRUE(jury_stable(Eigen::Vector4d(2.0, 0.0, 0.0, 0.0)));  // triple root at 0
}

// Seed 000 Fig. 2a: a smaller sampling time can control a less stable plant (higher F). The largest
// stable F (K_u = 13, K_x = 7) at T = 0.01 s exceeds the one at T = 0.05 s; and with the paper's
// constants (F = 2) the loop is stable for every T below 0.02 s.
TEST(IndiLoop, SmallerPeriodToleratesLargerPlantPoleAsSeed000Fig2a) {
  const auto largest_stable_F = [](double T) {
    IndiLoopParams p;
    p.period_s = T;
    double stable_F = 0.0;
    for (double F = 0.0; F <= 60.0; F += 0.05) {
      p.F(0, 0) = F;
      if (indi_spectral_radius(p) >= 1.0) break;
      stable_F = F;
    }
    return stable_F;
  };
  EXPECT_GT(largest_stable_F(0.01), largest_stable_F(0.05));
  IndiLoopParams p;
  for (double T = 0.001; T < 0.02; T += 0.001) {
    p.period_s = T;
    EXPECT_LT(indi_spectral_radius(p), 1.0) << "T " << T;
  }
}

// Ideal actuator, F = 0, no delays: the characteristic polynomial is
// z^2 + ((K T + 1)/lambda - 2) z + 1 - 1/lambda, whose Jury conditions give lambda > 0.5 + K T / 4
// (the z = -1 crossing). Bisection on the spectral radius finds that boundary.
TEST(IndiLoop, IdealActuatorSampledBoundaryIsHalfPlusKTOverFour) {
  for (double K : {1.0, 10.0, 30.0}) {
    for (double T : {0.002, 0.01, 0.02}) {
      IndiLoopParams p;
      p.actuator = ActuatorModel::ideal;
      p.F(0, 0) = 0.0;
      p.K_x(0) = K;
      p.period_s = T;
      double low = 0.3, high = 2.0;  // unstable at low, stable at high
      p.G_hat_scale(0) = low;
      ASSERT_GE(indi_spectral_radius(p), 1.0);
      p.G_hat_scale(0) = high;
      ASSERT_LT(indi_spectral_radius(p), 1.0);
      for (int i = 0; i < 60; ++i) {
        p.G_hat_scale(0) = 0.5 * (low + high);
        (indi_spectral_radius(p) < 1.0 ? high : low) = p.G_hat_scale(0);
      }
      EXPECT_NEAR(0.5 * (low + high), 0.5 + K * T / 4.0, 1e-9) << "K " << K << " T " << T;
    }
  }
}

// Loading: defaults are seed 000's constants (F = 2, K_u = 13, K_x = 7), and a bad value names its
// key.
TEST(IndiLoopParams, LoadsDefaultsAndRejectsBadValuesByKeyPath) {
  config::LoadContext context;
  YAML::Node empty(YAML::NodeType::Map);
  const IndiLoopParams defaults = load_indi_loop_params(config::ParamReader(empty, "", context));
  EXPECT_EQ(defaults.F(0, 0), 2.0);
  EXPECT_EQ(defaults.K_u(0), 13.0);
  EXPECT_EQ(defaults.K_x(0), 7.0);
  EXPECT_EQ(defaults.period_s, 0.01);

  const auto error_key = [](const char* yaml) -> std::string {
    config::LoadContext ctx;
    try {
      load_indi_loop_params(config::ParamReader(YAML::Load(yaml), "", ctx));
    } catch (const config::ConfigError& error) {
      return error.key_path();
    }
    return "no error";
  };
  EXPECT_EQ(error_key("{controller: {period_s: -0.01}}"), "controller.period_s");
  EXPECT_EQ(error_key("{plant: {actuator: {K_u: 0}}}"), "plant.actuator.K_u");
  EXPECT_EQ(error_key("{plant: {actuator: {model: fast}}}"), "plant.actuator.model");
  EXPECT_EQ(error_key("{controller: {G_hat_scale: 0}}"), "controller.G_hat_scale");
  EXPECT_EQ(error_key("{plant: {F: [[1, 2]]}}"), "plant.F");
}

}  // namespace
}  // namespace indisim::analysis
