// Control allocation behind one strategy interface (PX4 `ControlAllocation` style): from a desired
// virtual control v (forces, moments, or their increments) to actuator values u within bounds,
// through a control-effectiveness matrix B (v = B u). A pure library: no DDS, no vehicle
// knowledge; the caller chooses what u and v mean (seed 004 allocates thrust-vector increments,
// a quadrotor would allocate rotor thrusts).
//
// Inputs:  B (k x m, set at configuration), per call v (k), the bounds u_min <= u_max (m) and a
//          starting point u_initial (m).
// Output:  u (m) and an AllocationResult (iterations, whether the optimum of the strategy's
//          problem was reached, whether a bound is active or violated).
// Sizes:   1 <= k <= kMaxVirtualControls, 1 <= m <= kMaxActuators. The working storage has these
//          fixed capacities, so allocate() never touches the heap.
// Strategies: PseudoInverseAllocator (pseudo_inverse_allocator.hpp), WlsAllocator
//          (wls_allocator.hpp).
#pragma once

#include <Eigen/Core>

namespace indisim::controller::allocation {

inline constexpr int kMaxActuators = 16;
inline constexpr int kMaxVirtualControls = 8;

/// What one allocate() call did.
struct AllocationResult {
  /// Least-squares solves of an iterative method (the active-set iterations); 0 for a direct one.
  int iterations = 0;
  /// True when u is the optimum of the strategy's problem (an iterative method that stopped at its
  /// iteration cap reports false).
  bool optimal = false;
  /// True when the result touches a bound (a constraint is in the active set) or, for a strategy
  /// that ignores the bounds, lies outside them.
  bool bounds_active = false;
};

class ControlAllocator {
 public:
  virtual ~ControlAllocator() = default;

  int virtual_size() const { return static_cast<int>(effectiveness_.rows()); }
  int actuator_size() const { return static_cast<int>(effectiveness_.cols()); }
  const Eigen::MatrixXd& effectiveness() const { return effectiveness_; }

  /// Sets B (k x m). Throws std::invalid_argument when a size is outside the capacities or B is
  /// not finite. Configuration time only (may allocate).
  void set_effectiveness(const Eigen::Ref<const Eigen::MatrixXd>& effectiveness);

  /// Computes u for the desired virtual control `v` within [u_min, u_max], starting from
  /// `u_initial` where the method iterates. All vectors have the sizes of B. Does not allocate.
  virtual AllocationResult allocate(const Eigen::Ref<const Eigen::VectorXd>& v,
                                    const Eigen::Ref<const Eigen::VectorXd>& u_min,
                                    const Eigen::Ref<const Eigen::VectorXd>& u_max,
                                    const Eigen::Ref<const Eigen::VectorXd>& u_initial,
                                    Eigen::Ref<Eigen::VectorXd> u) = 0;

 protected:
  /// Called by set_effectiveness after B changed, to precompute what the strategy needs.
  virtual void effectiveness_changed() = 0;

 private:
  Eigen::MatrixXd effectiveness_;
};

}  // namespace indisim::controller::allocation
