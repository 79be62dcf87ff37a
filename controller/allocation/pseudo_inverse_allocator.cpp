#include "controller/allocation/pseudo_inverse_allocator.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <limits>

namespace indisim::controller::allocation {

PseudoInverseAllocator::PseudoInverseAllocator(
    const Eigen::Ref<const Eigen::MatrixXd>& effectiveness) {
  set_effectiveness(effectiveness);
}

void PseudoInverseAllocator::effectiveness_changed() {
  // The Moore-Penrose inverse from the singular value decomposition: it equals B^T (B B^T)^-1 of
  // eq. (12) when B has full row rank and stays defined when it has not (singular values below
  // the usual rank threshold count as zero).
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(effectiveness(),
                                              Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& singular = svd.singularValues();
  const double threshold = std::numeric_limits<double>::epsilon() *
                           static_cast<double>(std::max(virtual_size(), actuator_size())) *
                           (singular.size() > 0 ? singular[0] : 0.0);
  const Eigen::VectorXd inverse =
      singular.unaryExpr([threshold](double s) { return s > threshold ? 1.0 / s : 0.0; });
  pseudo_inverse_ = svd.matrixV() * inverse.asDiagonal() * svd.matrixU().transpose();
}

AllocationResult PseudoInverseAllocator::allocate(const Eigen::Ref<const Eigen::VectorXd>& v,
                                                  const Eigen::Ref<const Eigen::VectorXd>& u_min,
                                                  const Eigen::Ref<const Eigen::VectorXd>& u_max,
                                                  const Eigen::Ref<const Eigen::VectorXd>&,
                                                  Eigen::Ref<Eigen::VectorXd> u) {
  u.noalias() = pseudo_inverse_ * v;
  AllocationResult result;
  result.optimal = true;
  result.bounds_active = (u.array() < u_min.array()).any() || (u.array() > u_max.array()).any();
  return result;
}

}  // namespace indisim::controller::allocation
