// Control allocation library (controller/allocation/): the active-set weighted least squares of
// seed 004 eq. (20) (Härkegård's algorithm) and the pseudo-inverse of eq. (12), checked against
// the optimality conditions of the bounded least-squares problem and against an independent
// solver written here (enumeration of every working set on small problems).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "controller/allocation/pseudo_inverse_allocator.hpp"
#include "controller/allocation/wls_allocator.hpp"
#include "tests/allocation_counter.hpp"

namespace indisim::controller::allocation {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct Problem {
  MatrixXd B;
  VectorXd v, u_min, u_max, u_initial;
  WlsParams params;
};

/// Scale of the gradient terms of J at u: what "zero" means for the multipliers.
double gradient_scale(const Problem& problem, const VectorXd& u) {
  const VectorXd Wv2 = problem.params.W_v.array().square();
  const VectorXd Wu2 = problem.params.W_u.array().square();
  const double virtual_term =
      problem.params.gamma * (problem.B.transpose() * Wv2.asDiagonal()).cwiseAbs().maxCoeff() *
      ((problem.B * u).cwiseAbs().maxCoeff() + problem.v.cwiseAbs().maxCoeff());
  const double control_term =
      Wu2.maxCoeff() * (u.cwiseAbs().maxCoeff() + problem.params.u_desired.cwiseAbs().maxCoeff());
  return std::max({virtual_term, control_term, 1e-300});
}

/// The largest violation of the Karush-Kuhn-Tucker conditions of eq. (20) at u, relative to
/// gradient_scale: the gradient vanishes on free variables, points outwards on active bounds,
/// and u lies within the bounds.
double kkt_violation(const Problem& problem, const VectorXd& u) {
  const VectorXd Wv2 = problem.params.W_v.array().square();
  const VectorXd Wu2 = problem.params.W_u.array().square();
  const VectorXd gradient = 2.0 * (Wu2.asDiagonal() * (u - problem.params.u_desired) +
                                   problem.params.gamma * problem.B.transpose() * Wv2.asDiagonal() *
                                       (problem.B * u - problem.v));
  const double scale = gradient_scale(problem, u);
  double worst = 0;
  for (int i = 0; i < u.size(); ++i) {
    const double width = problem.u_max[i] - problem.u_min[i];
    worst = std::max(worst, (problem.u_min[i] - u[i]) / width);
    worst = std::max(worst, (u[i] - problem.u_max[i]) / width);
    const bool at_min = u[i] == problem.u_min[i];
    const bool at_max = u[i] == problem.u_max[i];
    const double g = gradient[i] / scale;
    if (at_min && !at_max) {
      worst = std::max(worst, -g);  // may only push u below u_min
    } else if (at_max && !at_min) {
      worst = std::max(worst, g);
    } else if (!at_min && !at_max) {
      worst = std::max(worst, std::abs(g));
    }
  }
  return worst;
}

/// Independent reference: the strictly convex problem has one minimiser, and its set of active
/// bounds is one of the 3^m working sets. For each set the equality-constrained least squares
/// over the free variables (singular value decomposition of the stacked system [sqrt(gamma) W_v B;
/// W_u]: a different factorisation from the allocator's Householder QR) gives a candidate; the
/// feasible candidate of lowest cost is the optimum.
VectorXd enumerate_optimum(const Problem& problem) {
  const int m = static_cast<int>(problem.B.cols());
  const int k = static_cast<int>(problem.B.rows());
  MatrixXd A(k + m, m);
  A << std::sqrt(problem.params.gamma) * problem.params.W_v.asDiagonal() * problem.B,
      MatrixXd(problem.params.W_u.asDiagonal());
  VectorXd b(k + m);
  b << std::sqrt(problem.params.gamma) * problem.params.W_v.cwiseProduct(problem.v),
      problem.params.W_u.cwiseProduct(problem.params.u_desired);
  VectorXd best;
  double best_cost = std::numeric_limits<double>::infinity();
  int sets = 1;
  for (int i = 0; i < m; ++i) sets *= 3;
  for (int code = 0; code < sets; ++code) {
    VectorXd u = VectorXd::Zero(m);
    std::vector<int> free;
    int c = code;
    for (int i = 0; i < m; ++i, c /= 3) {
      if (c % 3 == 0) free.push_back(i);
      if (c % 3 == 1) u[i] = problem.u_min[i];
      if (c % 3 == 2) u[i] = problem.u_max[i];
    }
    if (!free.empty()) {
      const int n = static_cast<int>(free.size());
      MatrixXd A_free(k + m, n);
      for (int a = 0; a < n; ++a) A_free.col(a) = A.col(free[a]);
      const VectorXd solution =
          A_free.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b - A * u);
      bool feasible = true;
      for (int a = 0; a < n; ++a) {
        u[free[a]] = solution[a];
        feasible = feasible && solution[a] >= problem.u_min[free[a]] &&
                   solution[a] <= problem.u_max[free[a]];
      }
      if (!feasible) continue;
    }
    const double candidate_cost = (A * u - b).squaredNorm();
    if (candidate_cost < best_cost) {
      best_cost = candidate_cost;
      best = u;
    }
  }
  return best;
}

/// A random problem of k virtual controls and m actuators: B entries of magnitude 0.3..3, W_v
/// 1..1000 (seed 004 uses 50..1000), gamma 1e-6..1e-2 (seed 004: 1e-4), W_u 0.3..3; bounds that may
/// or may not contain zero, u_d inside or outside the bounds. `feasible`: v = B u* for some u*
/// inside the bounds; otherwise v is far outside the attainable set.
Problem random_problem(std::mt19937_64& rng, int k, int m, bool feasible) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> decade(-2.0, 2.0);
  Problem problem;
  problem.B =
      MatrixXd::NullaryExpr(k, m, [&] { return unit(rng) * std::pow(10.0, decade(rng) / 4); });
  problem.u_min.resize(m);
  problem.u_max.resize(m);
  for (int i = 0; i < m; ++i) {
    const double a = 3 * unit(rng), b = 3 * unit(rng);
    problem.u_min[i] = std::min(a, b);
    problem.u_max[i] = std::max(a, b) + 0.05;
  }
  VectorXd u_star(m);
  for (int i = 0; i < m; ++i) {
    const double s = 0.5 * (unit(rng) + 1.0);
    u_star[i] = problem.u_min[i] + s * (problem.u_max[i] - problem.u_min[i]);
  }
  problem.v = problem.B * u_star;
  if (!feasible) problem.v *= 5.0 + 20.0 * (unit(rng) + 1.0);
  problem.params.W_v =
      VectorXd::NullaryExpr(k, [&] { return std::pow(10.0, 1.5 + 0.75 * decade(rng)); });
  problem.params.W_u = VectorXd::NullaryExpr(m, [&] { return std::pow(10.0, decade(rng) / 4); });
  problem.params.u_desired = VectorXd::NullaryExpr(m, [&] { return 2 * unit(rng); });
  problem.params.gamma = std::pow(10.0, -4.0 + decade(rng));
  problem.params.max_iterations = 50;
  problem.u_initial = VectorXd::NullaryExpr(m, [&] { return 4 * unit(rng); });
  return problem;
}

// On 1000 seeded random problems (k = 1..4 virtual controls, m = k..6 actuators, half of them with
// an unattainable v), the active-set result satisfies the KKT conditions to 1e-9 (relative to the
// gradient terms), equals the enumerated optimum to 1e-9 (relative to the bound widths: both are
// the unique minimiser; the tolerance leaves rounding of conditioning up to ~1e6 well inside it)
// and reaches the optimum within the 50-iteration cap.
TEST(WlsAllocator, SolvesRandomBoundedProblemsLikeTheEnumeratedReference) {
  std::mt19937_64 rng(20240501);
  int max_iterations_seen = 0, saturated = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const int k = 1 + trial % 4;
    const int m = k + static_cast<int>(rng() % static_cast<unsigned>(7 - k));
    const Problem problem = random_problem(rng, k, m, trial % 2 == 0);
    WlsAllocator allocator(problem.params, problem.B);
    VectorXd u(m);
    const AllocationResult result =
        allocator.allocate(problem.v, problem.u_min, problem.u_max, problem.u_initial, u);
    const VectorXd reference = enumerate_optimum(problem);
    ASSERT_TRUE(result.optimal) << "trial " << trial;
    ASSERT_LE(result.iterations, problem.params.max_iterations);
    ASSERT_LT(kkt_violation(problem, u), 1e-9) << "trial " << trial;
    const VectorXd widths = problem.u_max - problem.u_min;
    ASSERT_LT(((u - reference).array() / widths.array()).abs().maxCoeff(), 1e-9)
        << "trial " << trial << "\nu   " << u.transpose() << "\nref " << reference.transpose();
    max_iterations_seen = std::max(max_iterations_seen, result.iterations);
    saturated += result.bounds_active ? 1 : 0;
  }
  // The sample exercises the active set: most infeasible problems end with bounds active.
  EXPECT_GT(saturated, 400);
  EXPECT_GT(max_iterations_seen, 2);
}

// The same on problems of seed 004's size (5 virtual controls, 8 actuators: 3^8 working sets per
// reference solve, so 100 problems).
TEST(WlsAllocator, SolvesSeed004SizedProblemsLikeTheEnumeratedReference) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    const Problem problem = random_problem(rng, 5, 8, trial % 2 == 0);
    WlsAllocator allocator(problem.params, problem.B);
    VectorXd u(8);
    const AllocationResult result =
        allocator.allocate(problem.v, problem.u_min, problem.u_max, problem.u_initial, u);
    ASSERT_TRUE(result.optimal);
    ASSERT_LT(kkt_violation(problem, u), 1e-9) << "trial " << trial;
    const VectorXd widths = problem.u_max - problem.u_min;
    ASSERT_LT(((u - enumerate_optimum(problem)).array() / widths.array()).abs().maxCoeff(), 1e-9)
        << "trial " << trial;
  }
}

// When the unconstrained minimiser lies inside the bounds, the result is the weighted
// (regularised) pseudo-inverse u = (gamma B^T Wv^2 B + Wu^2)^-1 (gamma B^T Wv^2 v + Wu^2 u_d),
// found in one iteration with no bound active. The expectation is evaluated as A^+ b of the
// stacked system (the same expression, by SVD, without squaring the condition number);
// tolerance 1e-12 relative (a 5 x 8 problem in double).
TEST(WlsAllocator, WithinLimitsEqualsTheWeightedPseudoInverse) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    Problem problem = random_problem(rng, 5, 8, true);
    problem.u_min.setConstant(-1e9);
    problem.u_max.setConstant(1e9);
    WlsAllocator allocator(problem.params, problem.B);
    VectorXd u(8);
    const AllocationResult result =
        allocator.allocate(problem.v, problem.u_min, problem.u_max, problem.u_initial, u);
    MatrixXd A(13, 8);
    A << std::sqrt(problem.params.gamma) * problem.params.W_v.asDiagonal() * problem.B,
        MatrixXd(problem.params.W_u.asDiagonal());
    VectorXd b(13);
    b << std::sqrt(problem.params.gamma) * problem.params.W_v.cwiseProduct(problem.v),
        problem.params.W_u.cwiseProduct(problem.params.u_desired);
    const VectorXd expected = A.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(b);
    EXPECT_EQ(result.iterations, 1);
    EXPECT_TRUE(result.optimal);
    EXPECT_FALSE(result.bounds_active);
    EXPECT_LT((u - expected).norm(), 1e-12 * (1.0 + expected.norm())) << "trial " << trial;
  }
}

// As gamma grows the virtual-control error dominates, and within limits the result tends to the
// Wu-weighted minimum-norm pseudo-inverse Wu^-2 B^T (B Wu^-2 B^T)^-1 v (u_d = 0): the distance is
// O(1/gamma), so gamma = 1e8 on O(1) data gives agreement to 1e-6.
TEST(WlsAllocator, LargeGammaTendsToTheMinimumNormPseudoInverse) {
  MatrixXd B(2, 4);
  B << 1, -1, 0.5, 0, 0.2, 1, 1, -1;
  WlsParams params{VectorXd::Ones(2), VectorXd::Constant(4, 1.0), VectorXd::Zero(4), 1e8, 50};
  params.W_u << 1, 2, 1, 0.5;
  WlsAllocator allocator(params, B);
  const Eigen::Vector2d v(0.3, -0.4);
  VectorXd u(4);
  allocator.allocate(v, VectorXd::Constant(4, -10), VectorXd::Constant(4, 10), VectorXd::Zero(4),
                     u);
  const MatrixXd Wu_inv2 = params.W_u.array().square().inverse().matrix().asDiagonal();
  const VectorXd expected = Wu_inv2 * B.transpose() * (B * Wu_inv2 * B.transpose()).inverse() * v;
  EXPECT_LT((u - expected).norm(), 1e-6);
}

// Returning at the optimum: a problem whose optimum needs several constraints made active stops
// at exactly the iteration that proved optimality; with the cap below that count it stops at the
// cap and reports that the optimum was not reached.
TEST(WlsAllocator, StopsAtTheOptimumOrAtTheIterationCap) {
  MatrixXd B(2, 4);
  B << 1, 1, 1, 1, 1, -1, 2, -2;
  WlsParams params{VectorXd::Constant(2, 10.0), VectorXd::Ones(4), VectorXd::Zero(4), 1.0, 50};
  const VectorXd u_min = VectorXd::Zero(4), u_max = VectorXd::Ones(4);
  const Eigen::Vector2d v(10.0, 3.0);  // beyond what four unit actuators give
  VectorXd u(4);
  const AllocationResult full =
      WlsAllocator(params, B).allocate(v, u_min, u_max, VectorXd::Constant(4, 0.5), u);
  ASSERT_TRUE(full.optimal);
  ASSERT_GT(full.iterations, 2);
  for (int cap = 1; cap < full.iterations; ++cap) {
    params.max_iterations = cap;
    const AllocationResult capped =
        WlsAllocator(params, B).allocate(v, u_min, u_max, VectorXd::Constant(4, 0.5), u);
    EXPECT_EQ(capped.iterations, cap);
    EXPECT_FALSE(capped.optimal);
    EXPECT_TRUE((u.array() >= u_min.array()).all() && (u.array() <= u_max.array()).all())
        << "every iterate is feasible";
  }
  params.max_iterations = full.iterations;
  EXPECT_TRUE(
      WlsAllocator(params, B).allocate(v, u_min, u_max, VectorXd::Constant(4, 0.5), u).optimal);
}

// The solve step makes no heap allocation (the stepping loop does not allocate), on
// saturated and unsaturated problems of seed 004's size.
TEST(WlsAllocator, AllocateDoesNotTouchTheHeap) {
  std::mt19937_64 rng(11);
  const Problem problem = random_problem(rng, 5, 8, false);
  WlsAllocator allocator(problem.params, problem.B);
  PseudoInverseAllocator pseudo_inverse(problem.B);
  Eigen::Matrix<double, 8, 1> u;
  const Eigen::Matrix<double, 5, 1> v_far = problem.v;
  const Eigen::Matrix<double, 5, 1> v_near = 1e-3 * problem.v;
  const Eigen::Matrix<double, 8, 1> u_min = problem.u_min, u_max = problem.u_max,
                                    u_initial = problem.u_initial;
  g_allocations = 0;
  g_count_allocations = true;
  const AllocationResult saturated = allocator.allocate(v_far, u_min, u_max, u_initial, u);
  allocator.allocate(v_near, u_min, u_max, u_initial, u);
  pseudo_inverse.allocate(v_far, u_min, u_max, u_initial, u);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(saturated.bounds_active);
}

// Reuse by another vehicle: a hexarotor (6 rotor thrusts in [0, 10] N, virtual controls roll,
// pitch and yaw moment and total thrust) with rotor 1 failed (its upper bound 0). The pseudo-
// inverse keeps commanding the dead rotor; the WLS allocator with the moments weighted over the
// thrust puts the demand on the five others and meets it: B u = v to 1e-4 relative (gamma W_v^2 =
// 1e8 against W_u = 1 leaves an error of order 1e-8 times |u|^2 / |v|).
TEST(WlsAllocator, ServesAnotherOveractuatedVehicle) {
  MatrixXd B(4, 6);
  const double arm = 0.25, yaw = 0.016;
  for (int i = 0; i < 6; ++i) {
    const double angle = M_PI / 3 * i;
    B(0, i) = -arm * std::sin(angle);
    B(1, i) = arm * std::cos(angle);
    B(2, i) = (i % 2 == 0 ? 1 : -1) * yaw;
    B(3, i) = 1.0;
  }
  VectorXd u_min = VectorXd::Zero(6), u_max = VectorXd::Constant(6, 10.0);
  u_max[0] = 0.0;  // rotor 1 lost
  const Eigen::Vector4d v(0.2, -0.1, 0.01, 20.0);
  WlsParams params{Eigen::Vector4d(1000, 1000, 100, 10), VectorXd::Ones(6), VectorXd(), 100.0, 50};
  WlsAllocator wls(params, B);
  PseudoInverseAllocator pseudo_inverse(B);
  VectorXd u(6), u_pinv(6);
  const AllocationResult result = wls.allocate(v, u_min, u_max, VectorXd::Zero(6), u);
  const AllocationResult pinv_result =
      pseudo_inverse.allocate(v, u_min, u_max, VectorXd::Zero(6), u_pinv);
  EXPECT_TRUE(result.optimal);
  EXPECT_EQ(u[0], 0.0);
  EXPECT_LT((B * u - v).norm(), 1e-4 * v.norm());
  EXPECT_GT(u_pinv[0], 0.0) << "the pseudo-inverse ignores the failure";
  EXPECT_TRUE(pinv_result.bounds_active);
}

// Eq. (12): the pseudo-inverse equals T^T (T T^T)^-1 for a full-row-rank T and meets v exactly
// (1e-12 relative).
TEST(PseudoInverseAllocator, EqualsTheRightInverseOfEquation12) {
  std::mt19937_64 rng(5);
  const Problem problem = random_problem(rng, 5, 8, true);
  PseudoInverseAllocator allocator(problem.B);
  const MatrixXd expected = problem.B.transpose() * (problem.B * problem.B.transpose()).inverse();
  EXPECT_LT((allocator.pseudo_inverse() - expected).norm(), 1e-12 * expected.norm());
  VectorXd u(8);
  const AllocationResult result =
      allocator.allocate(problem.v, problem.u_min, problem.u_max, problem.u_initial, u);
  EXPECT_LT((problem.B * u - problem.v).norm(), 1e-12 * (1.0 + problem.v.norm()));
  EXPECT_EQ(result.iterations, 0);
  EXPECT_TRUE(result.optimal);
}

// Bad parameters are refused with a message naming the parameter: W_v of the wrong size or with a
// non-positive entry, gamma <= 0, max_iterations < 1, B beyond the capacities.
TEST(WlsAllocator, RejectsBadParametersNamingThem) {
  const MatrixXd B = MatrixXd::Identity(2, 3);
  auto message = [&](WlsParams params, const MatrixXd& effectiveness) -> std::string {
    try {
      WlsAllocator allocator(params, effectiveness);
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "";
  };
  const WlsParams good{VectorXd::Ones(2), VectorXd::Ones(3), VectorXd(), 1e-4, 50};
  EXPECT_EQ(message(good, B), "");
  WlsParams bad = good;
  bad.W_v = VectorXd::Ones(3);
  EXPECT_NE(message(bad, B).find("W_v"), std::string::npos);
  bad.W_v = Eigen::Vector2d(1, 0);
  EXPECT_NE(message(bad, B).find("W_v"), std::string::npos);
  bad = good;
  bad.W_u = Eigen::Vector3d(1, -1, 1);
  EXPECT_NE(message(bad, B).find("W_u"), std::string::npos);
  bad = good;
  bad.gamma = 0;
  EXPECT_NE(message(bad, B).find("gamma"), std::string::npos);
  bad = good;
  bad.max_iterations = 0;
  EXPECT_NE(message(bad, B).find("max_iterations"), std::string::npos);
  EXPECT_NE(message(good, MatrixXd::Identity(2, kMaxActuators + 1)).find("effectiveness"),
            std::string::npos);
}

}  // namespace
}  // namespace indisim::controller::allocation
