// Weighted-least-squares control allocation by the active-set method of Härkegård ("Efficient
// active set algorithms for solving constrained least squares problems in aircraft control
// allocation", CDC 2002; seed 004 ref. [45] and eq. (20); Suiçmez & Kutay, "Full envelope
// nonlinear flight controller design for a novel electric VTOL (eVTOL) air taxi"):
//
//   minimise  J(u) = ||W_u (u - u_d)||^2 + gamma ||W_v (B u - v)||^2   subject to u_min <= u <=
//   u_max
//
// with diagonal weights W_v (k, > 0), W_u (m, > 0) and gamma > 0. Written as the bounded linear
// least-squares problem min ||A u - b||, A = [sqrt(gamma) W_v B; W_u], b = [sqrt(gamma) W_v v;
// W_u u_d]. Because W_u > 0, A has full column rank and the minimiser is unique.
//
// Algorithm (one iteration = one least-squares solve):
//   start from u = u_initial clipped into the bounds, with the working set W_i = -1 where u_i sits
//   on u_min, +1 on u_max, 0 (free) elsewhere;
//   repeat at most max_iterations times:
//     p = argmin ||A_free p_free - (b - A u)|| over the free variables (Householder QR), p = 0 on
//       the others;
//     if u + p is within the bounds: u += p; lambda = W .* (A^T (b - A u)); if every lambda_i >=
//       -tolerance, u is optimal: return; otherwise free the constraint with the most negative
//       lambda;
//     else: step to the first bound hit, u += alpha p with the largest feasible alpha in [0, 1),
//       and fix that variable on its bound.
//   The result reports the iterations done, whether the optimum was reached (false only at the
//   cap) and whether a bound is in the working set. The loop returns at the optimum with the count
//   of solves done (the Paparazzi version of this algorithm runs on after the optimum and reports
//   max_iterations + 1; that is not reproduced here).
// The multiplier tolerance is kMultiplierTolerance relative to the magnitude of the gradient terms
// (|A| |b| + |A|^2 |u|), so that rounding noise in lambda never frees a constraint.
// Storage has fixed capacity (control_allocator.hpp): allocate() does not touch the heap.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>

#include "controller/allocation/control_allocator.hpp"

namespace indisim::controller::allocation {

struct WlsParams {
  Eigen::VectorXd W_v;        // k, > 0: weight of each virtual control (diagonal of W_v)
  Eigen::VectorXd W_u;        // m, > 0: weight of each actuator (diagonal of W_u)
  Eigen::VectorXd u_desired;  // m: u_d (empty: zero)
  double gamma = 1e-4;        // > 0: weight of the virtual-control error against the control term
  int max_iterations = 50;    // >= 1
};

class WlsAllocator final : public ControlAllocator {
 public:
  static constexpr double kMultiplierTolerance = 1e-12;

  /// Throws std::invalid_argument naming the parameter (W_v, W_u, u_desired, gamma,
  /// max_iterations) that has the wrong size or value, or when B is outside the capacities.
  WlsAllocator(const WlsParams& params, const Eigen::Ref<const Eigen::MatrixXd>& effectiveness);

  AllocationResult allocate(const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& u_min,
                            const Eigen::Ref<const Eigen::VectorXd>& u_max,
                            const Eigen::Ref<const Eigen::VectorXd>& u_initial,
                            Eigen::Ref<Eigen::VectorXd> u) override;

  const WlsParams& params() const { return params_; }
  /// The cost J(u) of the header for the desired virtual control v.
  double cost(const Eigen::Ref<const Eigen::VectorXd>& v,
              const Eigen::Ref<const Eigen::VectorXd>& u) const;

 private:
  static constexpr int kMaxRows = kMaxVirtualControls + kMaxActuators;
  using StackedMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRows, kMaxActuators>;
  using StackedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRows, 1>;
  using ActuatorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxActuators, 1>;
  using ActuatorIndices = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, kMaxActuators, 1>;

  void effectiveness_changed() override;

  WlsParams params_;
  StackedMatrix stacked_;         // A
  double stacked_magnitude_ = 0;  // max |A_ij|
  // Working storage of allocate(), sized once.
  StackedVector target_;    // b
  StackedVector residual_;  // b - A u
  StackedMatrix free_columns_;
  Eigen::HouseholderQR<StackedMatrix> qr_;
  ActuatorVector step_;
  ActuatorVector free_step_;
  ActuatorVector multipliers_;
  ActuatorIndices working_set_;
  ActuatorIndices free_;
};

}  // namespace indisim::controller::allocation
