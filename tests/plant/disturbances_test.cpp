// Tests of plant/disturbances.hpp: Dryden statistics against the MIL-F-8785C forming filters
// (transfer functions of MIL-F-8785C), purity in time, injected force and moment profiles,
// configuration errors, no allocation.
#include "plant/disturbances.hpp"
#include "tests/allocation_counter.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <vector>

namespace indisim::plant {
namespace {

using std::numbers::pi;
using Complex = std::complex<double>;

DisturbanceParams load(const std::string& yaml, config::LoadContext& context) {
  return load_disturbance_params(
      config::ParamReader(YAML::Load(yaml), "plant.disturbances", context));
}

DisturbanceParams load(const std::string& yaml) {
  config::LoadContext context;
  return load(yaml, context);
}

// ∫_0^∞ f(ω) dω by the substitution ω = scale·tan θ and composite Simpson on [0, π/2]; f must decay
// at least like 1/ω², which every forming filter's |H|² here does.
double integrate_to_infinity(const std::function<double(double)>& f, double scale) {
  constexpr int kIntervals = 200000;
  const double h = (pi / 2) / kIntervals;
  double sum = 0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double theta = i * h;
    double value = 0;
    if (i < kIntervals) {
      const double c = std::cos(theta);
      value = f(scale * std::tan(theta)) * scale / (c * c);
    } else {
      // The limit θ → π/2 of f(s·tanθ)·s/cos²θ for f ~ K/ω²: K/s; estimated from a large ω.
      const double omega = scale * 1e8;
      value = f(omega) * omega * omega / scale;
    }
    sum += value * (i == 0 || i == kIntervals ? 1 : (i % 2 ? 4 : 2));
  }
  return sum * h / 3;
}

// The MIL-F-8785C forming filters, written directly as transfer functions of s = jω.
struct DrydenFilters {
  DrydenParams p;
  Complex h_u(double w) const {
    const Complex s(0, w);
    return p.sigma_u * std::sqrt(2 * p.length_u / (pi * p.airspeed)) /
           (1.0 + (p.length_u / p.airspeed) * s);
  }
  static Complex second_order(double sigma, double length, double airspeed, double w) {
    const Complex s(0, w);
    const double tau = length / airspeed;
    return sigma * std::sqrt(length / (pi * airspeed)) * (1.0 + std::sqrt(3.0) * tau * s) /
           ((1.0 + tau * s) * (1.0 + tau * s));
  }
  Complex h_v(double w) const { return second_order(p.sigma_v, p.length_v, p.airspeed, w); }
  Complex h_w(double w) const { return second_order(p.sigma_w, p.length_w, p.airspeed, w); }
  Complex h_p(double w) const {
    const Complex s(0, w);
    return p.sigma_w * std::sqrt(0.8 / p.airspeed) * std::pow(pi / (4 * p.span), 1.0 / 6.0) /
           (std::cbrt(p.length_w) * (1.0 + (4 * p.span / (pi * p.airspeed)) * s));
  }
  // Upper signs of MIL-F-8785C: q_g = −∂w_g/∂x, r_g = +∂v_g/∂x (see plant/disturbances.hpp).
  Complex h_q(double w) const {
    const Complex s(0, w);
    return -(s / p.airspeed) / (1.0 + (4 * p.span / (pi * p.airspeed)) * s) * h_w(w);
  }
  Complex h_r(double w) const {
    const Complex s(0, w);
    return (s / p.airspeed) / (1.0 + (3 * p.span / (pi * p.airspeed)) * s) * h_v(w);
  }
};

// Running moments of one series: variance, autocorrelation at given lags, correlation with another.
class SeriesStatistics {
 public:
  explicit SeriesStatistics(std::vector<std::size_t> lags)
      : lags_(std::move(lags)), lagged_sums_(lags_.size(), 0.0) {
    std::size_t longest = 0;
    for (auto lag : lags_) longest = std::max(longest, lag);
    past_.assign(longest + 1, 0.0);
  }
  void add(double x) {
    past_[count_ % past_.size()] = x;
    for (std::size_t i = 0; i < lags_.size(); ++i) {
      if (count_ >= lags_[i]) lagged_sums_[i] += x * past_[(count_ - lags_[i]) % past_.size()];
    }
    sum_ += x;
    sum_squares_ += x * x;
    ++count_;
  }
  double mean() const { return sum_ / static_cast<double>(count_); }
  double variance() const { return sum_squares_ / static_cast<double>(count_) - mean() * mean(); }
  /// Normalised autocorrelation at lags_[i].
  double autocorrelation(std::size_t i) const {
    const double pairs = static_cast<double>(count_ - lags_[i]);
    return (lagged_sums_[i] / pairs - mean() * mean()) / variance();
  }

 private:
  std::vector<std::size_t> lags_;
  std::vector<double> lagged_sums_;
  std::vector<double> past_;
  std::size_t count_ = 0;
  double sum_ = 0;
  double sum_squares_ = 0;
};

constexpr const char* kDrydenYaml = R"(
turbulence:
  enabled: true
  sigma_m_s: [1.0, 1.5, 2.0]
  length_m: [150, 100, 200]
  airspeed_m_s: 100
  span_m: 13.325
  sample_time_s: 0.01
)";

// Over 10^4·L/V of the longest scale, each gust component has the variance of its forming filter
// within 5 % (u, v, w: σ²; p, q, r: ∫|H|²dω by quadrature), and u, v, w have the analytic
// normalised autocorrelation within 0.05 at τ = L/V and 2L/V (H_u: e^(−Vτ/L); H_v, H_w: (1 −
// Vτ/(2L))·e^(−Vτ/L)); q_g and w_g (r_g and v_g) have the cross-correlation of the transfer
// functions, which fixes the signs.
TEST(DrydenTurbulence, VarianceAndAutocorrelationMatchFormingFilters) {
  const DisturbanceParams params = load(kDrydenYaml);
  const DrydenParams& dryden = params.turbulence;
  Disturbances disturbances(params, 42);

  const double step_s = ns_to_seconds(dryden.sample_time);
  const double lengths[3] = {dryden.length_u, dryden.length_v, dryden.length_w};
  const double sigmas[3] = {dryden.sigma_u, dryden.sigma_v, dryden.sigma_w};
  std::vector<SeriesStatistics> statistics;
  for (int axis = 0; axis < 6; ++axis) {
    if (axis >= 3) {  // rotational gusts: variance only
      statistics.emplace_back(std::vector<std::size_t>{});
      continue;
    }
    const auto lag =
        static_cast<std::size_t>(std::llround(lengths[axis] / dryden.airspeed / step_s));
    statistics.emplace_back(std::vector<std::size_t>{lag, 2 * lag});
  }
  double sum_qw = 0, sum_rv = 0;

  const double duration_s = 1e4 * 200.0 / dryden.airspeed;
  const auto steps = static_cast<std::int64_t>(duration_s / step_s);
  constexpr std::int64_t kStepsPerPrepare = 100;  // a 1 s "control period"
  for (std::int64_t n = 0; n < steps; ++n) {
    if (n % kStepsPerPrepare == 0) {
      disturbances.prepare_until((n + kStepsPerPrepare) * dryden.sample_time);
    }
    const Disturbances::Gust gust = disturbances.gust_body(static_cast<double>(n) * step_s);
    for (int axis = 0; axis < 6; ++axis) statistics[axis].add(gust(axis));
    sum_qw += gust(4) * gust(2);
    sum_rv += gust(5) * gust(1);
  }

  const DrydenFilters filters{dryden};
  const double scale = dryden.airspeed / 150.0;
  const std::function<Complex(double)> transfer[6] = {
      [&](double w) { return filters.h_u(w); }, [&](double w) { return filters.h_v(w); },
      [&](double w) { return filters.h_w(w); }, [&](double w) { return filters.h_p(w); },
      [&](double w) { return filters.h_q(w); }, [&](double w) { return filters.h_r(w); }};
  double expected_variance[6];
  for (int axis = 0; axis < 6; ++axis) {
    expected_variance[axis] =
        integrate_to_infinity([&](double w) { return std::norm(transfer[axis](w)); }, scale);
  }
  // The quadrature reproduces the known variances σ² of the velocity gusts.
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(expected_variance[axis], sigmas[axis] * sigmas[axis], 1e-6 * sigmas[axis]);
  }
  for (int axis = 0; axis < 6; ++axis) {
    EXPECT_NEAR(statistics[axis].variance() / expected_variance[axis], 1.0, 0.05)
        << "axis " << axis;
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i < 2; ++i) {
      const double x = (i + 1.0);  // V·τ/L
      const double expected = axis == 0 ? std::exp(-x) : (1 - x / 2) * std::exp(-x);
      EXPECT_NEAR(statistics[axis].autocorrelation(i), expected, 0.05)
          << "axis " << axis << " lag " << x << " L/V";
    }
  }
  const auto cross_correlation = [&](int a, int b) {
    const double covariance = integrate_to_infinity(
        [&](double w) { return (transfer[a](w) * std::conj(transfer[b](w))).real(); }, scale);
    return covariance / std::sqrt(expected_variance[a] * expected_variance[b]);
  };
  const double count = static_cast<double>(steps);
  const double measured_qw =
      sum_qw / count / std::sqrt(statistics[4].variance() * statistics[2].variance());
  const double measured_rv =
      sum_rv / count / std::sqrt(statistics[5].variance() * statistics[1].variance());
  EXPECT_LT(cross_correlation(4, 2), -0.1);  // the test is only meaningful for a clear correlation
  EXPECT_GT(cross_correlation(5, 1), 0.1);
  EXPECT_NEAR(measured_qw, cross_correlation(4, 2), 0.05);
  EXPECT_NEAR(measured_rv, cross_correlation(5, 1), 0.05);
}

// Every filter starts in its stationary distribution: across 4000 seeds the gust at t = 0 has the
// variance σ² of u_g, v_g, w_g within the 99.9 % bound 3.29·σ²·√(2/(N−1)) of a Gaussian sample
// variance.
TEST(DrydenTurbulence, StartsInStationaryDistribution) {
  const DisturbanceParams params =
      load("turbulence: {enabled: true, sigma_m_s: [1.0, 1.5, 2.0], length_m: [150, 100, 200]}");
  constexpr int kSeeds = 4000;
  double sum_squares[3] = {0, 0, 0};
  for (int seed = 0; seed < kSeeds; ++seed) {
    const Disturbances::Gust gust = Disturbances(params, seed).gust_body(0.0);
    for (int axis = 0; axis < 3; ++axis) sum_squares[axis] += gust(axis) * gust(axis);
  }
  const double sigmas[3] = {1.0, 1.5, 2.0};
  for (int axis = 0; axis < 3; ++axis) {
    const double variance = sigmas[axis] * sigmas[axis];
    EXPECT_NEAR(sum_squares[axis] / kSeeds, variance,
                3.29 * variance * std::sqrt(2.0 / (kSeeds - 1)))
        << "axis " << axis;
  }
}

// The gust is a pure function of time: advanced one control period at a time (with no-op calls
// inside the period, as interval splits may make) it is bit-identical to the gust advanced over the
// whole run at once, and between grid points it is the linear interpolation of the grid values.
TEST(DrydenTurbulence, GustIsPureFunctionOfTimeWhateverThePreparationSteps) {
  const DisturbanceParams params = load("turbulence: {enabled: true, sample_time_s: 0.001}");
  const Nanoseconds period = 10'000'000;
  const Nanoseconds duration = 2'000'000'000;
  Disturbances stepped(params, 7);
  Disturbances whole_run(params, 7);
  whole_run.prepare_until(duration);
  for (Nanoseconds t_k = 0; t_k < duration; t_k += period) {
    stepped.prepare_until(t_k + period);
    stepped.prepare_until(t_k + period / 3);  // not beyond the latest: no effect
    for (int i = 0; i <= 10; ++i) {
      const double t_s = ns_to_seconds(t_k) + i * 0.00097;
      ASSERT_EQ(stepped.gust_body(t_s), whole_run.gust_body(t_s)) << "t = " << t_s;
    }
    const double t_grid = ns_to_seconds(t_k) + 0.003;
    const Disturbances::Gust midpoint =
        0.5 * (stepped.gust_body(t_grid) + stepped.gust_body(t_grid + 0.001));
    EXPECT_LT((stepped.gust_body(t_grid + 0.0005) - midpoint).norm(), 1e-12);
  }
}

// The same seed gives the same turbulence and another seed a different one (streams
// "plant.turbulence.<axis>").
TEST(DrydenTurbulence, SeedDeterminesTurbulence) {
  const DisturbanceParams params = load("turbulence: {enabled: true}");
  Disturbances first(params, 1), again(params, 1), other(params, 2);
  for (Disturbances* d : {&first, &again, &other}) d->prepare_until(1'000'000'000);
  EXPECT_EQ(first.gust_body(0.5), again.gust_body(0.5));
  for (int axis = 0; axis < 6; ++axis)
    EXPECT_NE(first.gust_body(0.5)(axis), other.gust_body(0.5)(axis));
}

// Without turbulence the gust is zero; wind is the configured constant earth-frame vector (seed
// 000: 25 m/s split across the three axes).
TEST(Disturbances, ConstantWindAndNoTurbulenceByDefault) {
  const double component = 25.0 / std::sqrt(3.0);
  const DisturbanceParams params =
      load("wind_earth_m_s: [" + std::to_string(component) + ", " + std::to_string(component) +
           ", " + std::to_string(component) + "]");
  Disturbances disturbances(params, 1);
  disturbances.prepare_until(1'000'000'000);
  EXPECT_NEAR(disturbances.wind_earth(0.3).norm(), 25.0, 1e-5);
  EXPECT_EQ(disturbances.wind_earth(0.0), disturbances.wind_earth(100.0));
  EXPECT_TRUE(disturbances.gust_body(0.5).isZero(0.0));
  EXPECT_TRUE(disturbances.any());
  EXPECT_FALSE(Disturbances(load(""), 1).any());
}

// Steps, pulses and ramps follow their definitions and add up per axis (seed 004 section 4.4 style
// roll moment at hover).
TEST(Disturbances, InjectedForcesAndMomentsAreSumsOfStepsPulsesAndRamps) {
  const DisturbanceParams params = load(R"(
force_body_N:
  z: [{shape: step, t_start_s: 1.0, amplitude: -50}]
moment_body_Nm:
  x:
    - {shape: pulse, t_start_s: 2.0, t_end_s: 2.5, amplitude: 300}
    - {shape: ramp, t_start_s: 4.0, t_end_s: 6.0, amplitude: 100}
)");
  Disturbances disturbances(params, 1);
  EXPECT_EQ(disturbances.force_body(0.999), Eigen::Vector3d::Zero());
  EXPECT_EQ(disturbances.force_body(1.0), Eigen::Vector3d(0, 0, -50));
  EXPECT_EQ(disturbances.force_body(50.0), Eigen::Vector3d(0, 0, -50));
  EXPECT_EQ(disturbances.moment_body(1.999)(0), 0.0);
  EXPECT_EQ(disturbances.moment_body(2.0)(0), 300.0);
  EXPECT_EQ(disturbances.moment_body(2.4999)(0), 300.0);
  EXPECT_EQ(disturbances.moment_body(2.5)(0), 0.0);  // a pulse ends at t_end_s
  EXPECT_EQ(disturbances.moment_body(4.0)(0), 0.0);
  EXPECT_DOUBLE_EQ(disturbances.moment_body(5.5)(0), 75.0);  // 3/4 of the ramp
  EXPECT_EQ(disturbances.moment_body(6.0)(0), 100.0);
  EXPECT_EQ(disturbances.moment_body(60.0)(0), 100.0);
  EXPECT_EQ(disturbances.moment_body(5.0)(1), 0.0);
}

void expect_config_error(const std::string& yaml, const std::string& key_path) {
  try {
    config::LoadContext context;
    const config::ParamReader block(YAML::Load(yaml), "plant.disturbances", context);
    load_disturbance_params(block);
    context.check_unused(YAML::Load("plant: {disturbances: " + yaml + "}"));
    ADD_FAILURE() << "no error for " << yaml;
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(error.key_path(), key_path) << error.what();
  }
}

// Bad values throw ConfigError naming the key path.
TEST(Disturbances, BadInputNamesKeyPath) {
  const std::string prefix = "plant.disturbances.";
  expect_config_error("{turbulence: {sigma_m_s: -1}}", prefix + "turbulence.sigma_m_s");
  expect_config_error("{turbulence: {length_m: [150, 0, 150]}}", prefix + "turbulence.length_m");
  expect_config_error("{turbulence: {airspeed_m_s: 0}}", prefix + "turbulence.airspeed_m_s");
  expect_config_error("{turbulence: {sample_time_s: 0}}", prefix + "turbulence.sample_time_s");
  expect_config_error("{wind_earth_m_s: [1, 2]}", prefix + "wind_earth_m_s");
  expect_config_error("{force_body_N: {x: [{shape: pulse, t_start_s: 1, amplitude: 2}]}}",
                      prefix + "force_body_N.x[0].t_end_s");
  expect_config_error(
      "{force_body_N: {x: [{shape: ramp, t_start_s: 2, t_end_s: 1, amplitude: 2}]}}",
      prefix + "force_body_N.x[0].t_end_s");
  expect_config_error("{moment_body_Nm: {y: [{shape: sine, amplitude: 2}]}}",
                      prefix + "moment_body_Nm.y[0].shape");
  expect_config_error("{moment_body_Nm: {y: [{amplitude: 2}, {amplitud: 2}]}}",
                      prefix + "moment_body_Nm.y[1].amplitud");
  expect_config_error("{moment_body_Nm: {y: {shape: step}}}", prefix + "moment_body_Nm.y");
  expect_config_error("{force_body_N: {w: []}}", prefix + "force_body_N.w");
  expect_config_error("{turbulence: {enable: true}}", prefix + "turbulence.enable");
}

// In steady state preparing the next interval and evaluating the gust and forces do not allocate.
TEST(Disturbances, SteppingDoesNotAllocate) {
  Disturbances disturbances(load(R"(
turbulence: {enabled: true}
moment_body_Nm: {x: [{shape: pulse, t_start_s: 2.0, t_end_s: 2.5, amplitude: 300}]}
)"),
                            3);
  const Nanoseconds period = 10'000'000;
  for (Nanoseconds t = 0; t < 10 * period; t += period) disturbances.prepare_until(t + period);
  double sink = 0;
  g_count_allocations = true;
  for (Nanoseconds t = 10 * period; t < 1000 * period; t += period) {
    disturbances.prepare_until(t + period);
    sink += disturbances.gust_body(ns_to_seconds(t) + 0.0042).sum() +
            disturbances.moment_body(ns_to_seconds(t)).sum();
  }
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace indisim::plant
