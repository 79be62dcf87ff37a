#include "controller/riccati.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <stdexcept>

namespace indisim::controller {
namespace {

Eigen::MatrixXd residual_of(const Eigen::MatrixXd& A, const Eigen::MatrixXd& S,
                            const Eigen::MatrixXd& Q, const Eigen::MatrixXd& P) {
  return A.transpose() * P + P * A - P * S * P + Q;
}

/// X with A_c' X + X A_c + C = 0 (Kronecker form: (I (x) A_c' + A_c' (x) I) vec(X) = -vec(C)).
Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& A_c, const Eigen::MatrixXd& C) {
  const Eigen::Index n = A_c.rows();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd kronecker(n * n, n * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      kronecker.block(i * n, j * n, n, n) = identity(i, j) * A_c.transpose() + A_c(j, i) * identity;
    }
  }
  const Eigen::VectorXd vec_c = Eigen::Map<const Eigen::VectorXd>(C.data(), n * n);
  const Eigen::VectorXd vec_x = kronecker.fullPivLu().solve(-vec_c);
  const Eigen::MatrixXd X = Eigen::Map<const Eigen::MatrixXd>(vec_x.data(), n, n);
  return 0.5 * (X + X.transpose());
}

}  // namespace

RiccatiSolution solve_continuous_riccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const Eigen::Index n = A.rows();
  const Eigen::Index m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m ||
      R.cols() != m) {
    throw std::invalid_argument("Riccati equation: matrix dimensions disagree");
  }
  const Eigen::LLT<Eigen::MatrixXd> r_factor(R);
  if (r_factor.info() != Eigen::Success) {
    throw std::invalid_argument("Riccati equation: R must be positive definite");
  }
  const Eigen::MatrixXd R_inv_Bt = r_factor.solve(B.transpose());
  const Eigen::MatrixXd S = B * R_inv_Bt;

  Eigen::MatrixXd hamiltonian(2 * n, 2 * n);
  hamiltonian << A, -S, -Q, -A.transpose();
  const Eigen::ComplexEigenSolver<Eigen::MatrixXd> eigen(hamiltonian);
  if (eigen.info() != Eigen::Success) {
    throw std::invalid_argument("Riccati equation: eigenvalues of the Hamiltonian failed");
  }
  Eigen::MatrixXcd stable(2 * n, n);
  Eigen::Index found = 0;
  for (Eigen::Index i = 0; i < 2 * n; ++i) {
    if (eigen.eigenvalues()[i].real() < 0) {
      if (found == n) break;
      stable.col(found++) = eigen.eigenvectors().col(i);
    }
  }
  if (found != n) {
    throw std::invalid_argument(
        "Riccati equation: the Hamiltonian has eigenvalues on the imaginary axis (no stabilising "
        "solution)");
  }
  const Eigen::MatrixXcd upper = stable.topRows(n);
  const Eigen::MatrixXcd lower = stable.bottomRows(n);
  Eigen::MatrixXd P = (lower * upper.fullPivLu().inverse()).real();
  P = 0.5 * (P + P.transpose());

  // Newton-Kleinman: P_{j+1} solves (A - S P_j)' P + P (A - S P_j) + Q + P_j S P_j = 0.
  double best = residual_of(A, S, Q, P).cwiseAbs().maxCoeff();
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Eigen::MatrixXd closed_loop = A - S * P;
    const Eigen::MatrixXd next = solve_lyapunov(closed_loop, Q + P * S * P);
    const double residual = residual_of(A, S, Q, next).cwiseAbs().maxCoeff();
    if (!(residual < best)) break;
    P = next;
    best = residual;
  }
  const Eigen::MatrixXd closed_loop = A - S * P;
  if ((closed_loop.eigenvalues().real().array() >= 0).any()) {
    throw std::invalid_argument("Riccati equation: no stabilising solution");
  }
  return {P, R_inv_Bt * P, best};
}

}  // namespace indisim::controller
