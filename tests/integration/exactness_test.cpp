// Exactness: the seed 000 linear plant x' = F x + G u with actuator u' = K_u (u_c − u)
// (or an ideal actuator u = u_c) under a command held on [t_k, t_k+1) has a closed-form solution:
// the augmented state z = [x; u; u_c] (ideal: [x; u_c]) obeys z' = A z, so z(t_k+1) = exp(A T)
// z(t_k). Row k's u_cmd is the command held on [t_k, t_k+1) (docs/reference/outputs.md). Two
// checks, both within 1e-7·max(1, |x|):
//  - every control period of the whole run: exp(A T) applied to row k's truth and command gives row
//  k+1;
//  - the whole trajectory from x(0) = u(0) = 0, propagated with the recorded commands, over the
//  first
//    `global_horizon_s`. Beyond that horizon an open-loop unstable F amplifies the integrator's
//    admitted local error (rtol 1e-10) by e^{F t}, so the global comparison says nothing more about
//    the plant.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

struct LinearCase {
  Eigen::MatrixXd F, G;
  Eigen::VectorXd K_u;  // empty: ideal actuator
  double period_s = 0.01;
};

struct Columns {
  std::vector<std::size_t> x, u, u_cmd;
};

Columns columns_of(const Trace& trace, Eigen::Index n, Eigen::Index m) {
  Columns c;
  for (Eigen::Index i = 0; i < n; ++i)
    c.x.push_back(trace.column(n == 1 ? "x" : "x" + std::to_string(i + 1)));
  for (Eigen::Index j = 0; j < m; ++j) {
    const std::string name = m == 1 ? "u" : "u" + std::to_string(j + 1);
    c.u.push_back(trace.column(name));
    c.u_cmd.push_back(trace.column(name + "_cmd"));
  }
  return c;
}

// Checks `trace` against the exact ZOH solution (both checks above); returns the largest |x| seen
// so the caller can show the comparison is not between zeros.
double check_against_exact_solution(const Trace& trace, const LinearCase& plant,
                                    double global_horizon_s) {
  const Eigen::Index n = plant.F.rows(), m = plant.G.cols();
  const bool ideal = plant.K_u.size() == 0;
  const Columns c = columns_of(trace, n, m);
  // z = [x; u; u_c] (first order) or [x; u_c] (ideal); u_c is constant over the period.
  const Eigen::Index size = ideal ? n + m : n + 2 * m;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size, size);
  A.topLeftCorner(n, n) = plant.F;
  A.block(0, n, n, m) = plant.G;
  if (!ideal) {
    A.block(n, n, m, m) = -plant.K_u.asDiagonal().toDenseMatrix();
    A.block(n, n + m, m, m) = plant.K_u.asDiagonal().toDenseMatrix();
  }
  const Eigen::MatrixXd transition = (A * plant.period_s).exp();
  // The ideal actuator's position is the command being held: the next row reports that one.
  auto step = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                  const Eigen::VectorXd& command, Eigen::VectorXd& x_next,
                  Eigen::VectorXd& u_next) {
    Eigen::VectorXd z(size);
    if (ideal) {
      z << x, command;
    } else {
      z << x, u, command;
    }
    const Eigen::VectorXd next = transition * z;
    x_next = next.head(n);
    u_next = ideal ? command : Eigen::VectorXd(next.segment(n, m));
  };
  auto read = [&](std::size_t k, const std::vector<std::size_t>& columns) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(columns.size()));
    for (std::size_t i = 0; i < columns.size(); ++i)
      v[static_cast<Eigen::Index>(i)] = trace.rows[k][columns[i]];
    return v;
  };
  auto expect_close = [&](const Eigen::VectorXd& actual, const Eigen::VectorXd& exact,
                          const char* name, std::size_t k, const char* check) {
    for (Eigen::Index i = 0; i < exact.size(); ++i) {
      EXPECT_NEAR(actual[i], exact[i], 1e-7 * std::max(1.0, std::abs(exact[i])))
          << check << ": " << name << i + 1 << " at row " << k << " t " << trace.times[k];
    }
  };

  Eigen::VectorXd x_global = Eigen::VectorXd::Zero(n), u_global = Eigen::VectorXd::Zero(m);
  double largest = 0;
  for (std::size_t k = 0; k < trace.rows.size(); ++k) {
    const Eigen::VectorXd x = read(k, c.x), u = read(k, c.u), command = read(k, c.u_cmd);
    largest = std::max(largest, x.cwiseAbs().maxCoeff());
    const bool in_horizon = std::strtod(trace.times[k].c_str(), nullptr) <= global_horizon_s;
    if (in_horizon) {
      expect_close(x, x_global, "x", k, "from t = 0");
      if (!ideal) expect_close(u, u_global, "u", k, "from t = 0");
      step(x_global, u_global, command, x_global, u_global);
    }
    if (k + 1 < trace.rows.size()) {
      Eigen::VectorXd x_next, u_next;
      step(x, u, command, x_next, u_next);
      expect_close(read(k + 1, c.x), x_next, "x", k + 1, "one period");
      expect_close(read(k + 1, c.u), u_next, "u", k + 1, "one period");
    }
  }
  return largest;
}

// In one process: the numbers are the same in every deployment (determinism_test), and this check
// is about the plant's integration.
Trace run_linear(const TempDir& dir, const std::vector<std::string>& sets) {
  std::vector<std::string> arguments{"--mode", "inprocess", "--set", "duration_s=10"};
  for (const auto& set : sets) {
    arguments.push_back("--set");
    arguments.push_back(set);
  }
  const auto run = run_scenario(scenario_path("linear_siso"), dir / "run", arguments);
  EXPECT_EQ(run.exit_code, 0) << run.standard_output << run.standard_error;
  return read_trace(dir / "run" / "trace.csv");
}

// Seed 000 section III (F = 2, G = 1, K_u = 13, K_x = 7, T = 0.01 s, unit step): every instant is
// exact.
TEST(Exactness, FirstOrderActuatorSisoMatchesTheMatrixExponentialAtEveryInstant) {
  TempDir dir;
  const Trace trace = run_linear(dir, {});
  ASSERT_EQ(trace.rows.size(), 1000u);
  LinearCase plant{Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::MatrixXd::Constant(1, 1, 1.0),
                   Eigen::VectorXd::Constant(1, 13.0)};
  // The step response rises to about the reference 1: the check covers a state of order one.
  EXPECT_GT(check_against_exact_solution(trace, plant, 1.5), 0.9);
}

// With the ideal actuator the plant sees the held command directly: x(t_k+1) = e^{FT} x + ∫e^{Fs}ds
// G u_c.
TEST(Exactness, IdealActuatorSisoMatchesTheMatrixExponentialAtEveryInstant) {
  TempDir dir;
  const Trace trace = run_linear(dir, {"plant.actuator.model=ideal"});
  ASSERT_EQ(trace.rows.size(), 1000u);
  LinearCase plant{Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::MatrixXd::Constant(1, 1, 1.0), {}};
  EXPECT_GT(check_against_exact_solution(trace, plant, 1.5), 0.9);
}

// A coupled 2x2 MIMO plant (oscillatory F, non-diagonal G, two actuator bandwidths) at a coarser
// period is exact too, so the MIMO wiring of states, actuators and commands carries no index error.
TEST(Exactness, CoupledTwoByTwoMimoMatchesTheMatrixExponentialAtEveryInstant) {
  TempDir dir;
  const Trace trace =
      run_linear(dir, {"plant.F=[[0,1],[-2,-3]]", "plant.G=[[1,0],[0.5,1]]",
                       "controller.G_hat=[[1,0],[0.5,1]]", "controller.K_x=[[7,0],[0,5]]",
                       "plant.actuator.K_u=[13,20]", "controller.period_s=0.02",
                       "reference.signal=x1", "score.signals=[x1]"});
  ASSERT_EQ(trace.rows.size(), 500u);
  Eigen::MatrixXd F(2, 2), G(2, 2);
  F << 0, 1, -2, -3;
  G << 1, 0, 0.5, 1;
  Eigen::VectorXd K_u(2);
  K_u << 13, 20;
  EXPECT_GT(check_against_exact_solution(trace, LinearCase{F, G, K_u, 0.02}, 1.5), 0.9);
}

}  // namespace
}  // namespace indisim::test
