// Google Benchmark of one allocation (controller/allocation/) on the problem of seed 004 section
// 3.3: T_v,INDI of eq. (12) with Table 3's lever arms (5 x 8), W_v = diag(1000, 1000, 100, 50, 50),
// W_u = I, gamma = 1e-4, at most 50 iterations, the increment bounds of eq. (21) around the hover
// trim. Unsaturated: a small moment increment that stays inside the bounds (one least-squares
// solve). Saturated: a roll and climb demand beyond them, started as the controller starts it,
// from the pseudo-inverse increment clipped into the bounds, and from zero (the counter
// "iterations"). The pseudo-inverse (eq. (12), "CA off") for comparison. ns per solve.
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "controller/allocation/pseudo_inverse_allocator.hpp"
#include "controller/allocation/wls_allocator.hpp"

namespace {

using namespace indisim::controller::allocation;

Eigen::MatrixXd effectiveness() {
  Eigen::MatrixXd T(5, 8);
  T << 0, 0, 0, 0, 0.8, -0.8, 2.05, -2.05,  //
      0, 0, 0, 0, 2.1, 2.1, -0.85, -0.85,   //
      0.8, -0.8, 2.05, -2.05, 0, 0, 0, 0,   //
      0, 0, 0, 0, -1, -1, -1, -1,           //
      1, 1, 1, 1, 0, 0, 0, 0;
  return T;
}

struct Problem {
  Eigen::Matrix<double, 8, 1> lower, upper, initial, u;
  Eigen::Matrix<double, 5, 1> v;
};

// Eq. (21) bounds at hover trim: front Tz 706 N of 1200, wing Tz 1745 N of 2700, Tx 0.
Problem hover_problem(const Eigen::Matrix<double, 5, 1>& v) {
  Problem p;
  const double tz[4] = {706.4, 706.4, 1745.3, 1745.3};
  const double t_max[4] = {1200, 1200, 2700, 2700};
  const double sin_min[4] = {-0.5, -0.5, 0, 0};
  for (int i = 0; i < 4; ++i) {
    p.lower[i] = -0.5 * tz[i];
    p.upper[i] = std::sqrt(t_max[i] * t_max[i] - tz[i] * tz[i]);
    p.lower[4 + i] = sin_min[i] * tz[i] - tz[i];
    p.upper[4 + i] = t_max[i] - tz[i];
  }
  p.v = v;
  PseudoInverseAllocator pinv(effectiveness());
  pinv.allocate(p.v, p.lower, p.upper, p.initial, p.initial);
  return p;
}

void solve(benchmark::State& state, const Eigen::Matrix<double, 5, 1>& v, bool from_zero = false) {
  WlsParams params{(Eigen::VectorXd(5) << 1000, 1000, 100, 50, 50).finished(),
                   Eigen::VectorXd::Ones(8), Eigen::VectorXd::Zero(8), 1e-4, 50};
  WlsAllocator allocator(params, effectiveness());
  Problem p = hover_problem(v);
  if (from_zero) p.initial.setZero();
  AllocationResult result;
  for (auto _ : state) {
    result = allocator.allocate(p.v, p.lower, p.upper, p.initial, p.u);
    benchmark::DoNotOptimize(p.u.data());
  }
  state.counters["iterations"] = result.iterations;
  state.counters["bounds_active"] = result.bounds_active;
}

void BM_WlsUnsaturated(benchmark::State& state) {
  solve(state, (Eigen::Matrix<double, 5, 1>() << 50, 30, 20, -100, 50).finished());
}
void BM_WlsSaturated(benchmark::State& state) {
  // -2400 N m of roll with 4000 N more vertical force: beyond the wing-right and front limits.
  solve(state, (Eigen::Matrix<double, 5, 1>() << -2400, 0, 0, -4000, 0).finished());
}
// The same started from zero instead of the clipped pseudo-inverse increment: the active set is
// built up one bound per iteration.
void BM_WlsSaturatedFromZero(benchmark::State& state) {
  solve(state, (Eigen::Matrix<double, 5, 1>() << -2400, 0, 0, -4000, 0).finished(), true);
}
void BM_PseudoInverse(benchmark::State& state) {
  PseudoInverseAllocator allocator(effectiveness());
  Problem p = hover_problem((Eigen::Matrix<double, 5, 1>() << -2400, 0, 0, -4000, 0).finished());
  for (auto _ : state) {
    allocator.allocate(p.v, p.lower, p.upper, p.initial, p.u);
    benchmark::DoNotOptimize(p.u.data());
  }
}

BENCHMARK(BM_WlsUnsaturated);
BENCHMARK(BM_WlsSaturated);
BENCHMARK(BM_WlsSaturatedFromZero);
BENCHMARK(BM_PseudoInverse);

}  // namespace

BENCHMARK_MAIN();
