// Pseudo-inverse control allocation (seed 004 eq. (12): T^-1 = T^T (T T^T)^-1; Suiçmez & Kutay,
// "Full envelope nonlinear flight controller design for a novel electric VTOL (eVTOL) air taxi"):
// u = B^+ v, the minimum-norm u with B u = v when B has full row rank (the Moore-Penrose inverse
// otherwise). The bounds are not enforced: this is seed 004's "CA off", whose commands may leave
// the actuator range (section 4.4). AllocationResult: iterations 0, optimal true, bounds_active
// when u leaves [u_min, u_max]; u_initial is not used.
#pragma once

#include "controller/allocation/control_allocator.hpp"

namespace indisim::controller::allocation {

class PseudoInverseAllocator final : public ControlAllocator {
 public:
  /// B: k x m within the capacities of control_allocator.hpp (std::invalid_argument otherwise).
  explicit PseudoInverseAllocator(const Eigen::Ref<const Eigen::MatrixXd>& effectiveness);

  AllocationResult allocate(const Eigen::Ref<const Eigen::VectorXd>& v,
                            const Eigen::Ref<const Eigen::VectorXd>& u_min,
                            const Eigen::Ref<const Eigen::VectorXd>& u_max,
                            const Eigen::Ref<const Eigen::VectorXd>& u_initial,
                            Eigen::Ref<Eigen::VectorXd> u) override;

  /// B^+ (m x k).
  const Eigen::MatrixXd& pseudo_inverse() const { return pseudo_inverse_; }

 private:
  void effectiveness_changed() override;
  Eigen::MatrixXd pseudo_inverse_;
};

}  // namespace indisim::controller::allocation
