// The continuous-time algebraic Riccati equation of the linear quadratic regulator:
//   A'P + PA - P B R^-1 B' P + Q = 0,  K = R^-1 B' P,  u = -K x minimises the integral of
//   x'Qx + u'Ru over x' = Ax + Bu.
// Solved from the stable invariant subspace of the Hamiltonian [A, -B R^-1 B'; -Q, -A']
// (eigenvectors with Re(lambda) < 0: P = U2 U1^-1), then refined by Newton-Kleinman iterations
// (each a Lyapunov equation, solved in Kronecker form) until the residual stops shrinking. For the
// small systems of the controllers (n of a few states) this reaches round-off.
#pragma once

#include <Eigen/Core>

namespace indisim::controller {

struct RiccatiSolution {
  Eigen::MatrixXd P;    // stabilising solution, symmetric
  Eigen::MatrixXd K;    // R^-1 B' P
  double residual = 0;  // max |A'P + PA - P B R^-1 B' P + Q|
};

/// Throws std::invalid_argument when the dimensions disagree, R is not positive definite, or no
/// stabilising solution exists ((A, B) not stabilisable or (A, Q) with unobservable modes on the
/// imaginary axis).
RiccatiSolution solve_continuous_riccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                         const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

}  // namespace indisim::controller
