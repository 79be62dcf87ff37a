#include "controller/allocation/wls_allocator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace indisim::controller::allocation {

WlsAllocator::WlsAllocator(const WlsParams& params,
                           const Eigen::Ref<const Eigen::MatrixXd>& effectiveness)
    : params_(params) {
  if (!(params_.gamma > 0) || !std::isfinite(params_.gamma)) {
    throw std::invalid_argument("gamma must be positive and finite");
  }
  if (params_.max_iterations < 1) {
    throw std::invalid_argument("max_iterations must be at least 1");
  }
  set_effectiveness(effectiveness);
}

void WlsAllocator::effectiveness_changed() {
  const int k = virtual_size();
  const int m = actuator_size();
  if (params_.W_v.size() != k) {
    throw std::invalid_argument("W_v needs " + std::to_string(k) + " entries (one per virtual " +
                                "control), got " + std::to_string(params_.W_v.size()));
  }
  if (params_.W_u.size() != m) {
    throw std::invalid_argument("W_u needs " + std::to_string(m) + " entries (one per actuator), " +
                                "got " + std::to_string(params_.W_u.size()));
  }
  if (!(params_.W_v.array() > 0).all() || !params_.W_v.allFinite()) {
    throw std::invalid_argument("W_v entries must be positive and finite");
  }
  if (!(params_.W_u.array() > 0).all() || !params_.W_u.allFinite()) {
    throw std::invalid_argument("W_u entries must be positive and finite");
  }
  if (params_.u_desired.size() == 0) params_.u_desired = Eigen::VectorXd::Zero(m);
  if (params_.u_desired.size() != m || !params_.u_desired.allFinite()) {
    throw std::invalid_argument("u_desired needs " + std::to_string(m) + " finite entries");
  }
  const double sqrt_gamma = std::sqrt(params_.gamma);
  stacked_.setZero(k + m, m);
  stacked_.topRows(k) = sqrt_gamma * params_.W_v.asDiagonal() * effectiveness();
  stacked_.bottomRows(m).diagonal() = params_.W_u;
  stacked_magnitude_ = stacked_.cwiseAbs().maxCoeff();
  target_.setZero(k + m);
  residual_.setZero(k + m);
  free_columns_.setZero(k + m, m);
  qr_ = Eigen::HouseholderQR<StackedMatrix>(k + m, m);
  step_.setZero(m);
  free_step_.setZero(m);
  multipliers_.setZero(m);
  working_set_.setZero(m);
  free_.setZero(m);
}

double WlsAllocator::cost(const Eigen::Ref<const Eigen::VectorXd>& v,
                          const Eigen::Ref<const Eigen::VectorXd>& u) const {
  const Eigen::VectorXd control_error = params_.W_u.asDiagonal() * (u - params_.u_desired);
  const Eigen::VectorXd virtual_error = params_.W_v.asDiagonal() * (effectiveness() * u - v);
  return control_error.squaredNorm() + params_.gamma * virtual_error.squaredNorm();
}

AllocationResult WlsAllocator::allocate(const Eigen::Ref<const Eigen::VectorXd>& v,
                                        const Eigen::Ref<const Eigen::VectorXd>& u_min,
                                        const Eigen::Ref<const Eigen::VectorXd>& u_max,
                                        const Eigen::Ref<const Eigen::VectorXd>& u_initial,
                                        Eigen::Ref<Eigen::VectorXd> u) {
  const int k = virtual_size();
  const int m = actuator_size();
  const double sqrt_gamma = std::sqrt(params_.gamma);
  target_.head(k) = sqrt_gamma * params_.W_v.cwiseProduct(v);
  target_.tail(m) = params_.W_u.cwiseProduct(params_.u_desired);

  // Feasible start and its working set.
  for (int i = 0; i < m; ++i) {
    u[i] = std::clamp(u_initial[i], u_min[i], u_max[i]);
    working_set_[i] = u[i] <= u_min[i] ? -1 : (u[i] >= u_max[i] ? 1 : 0);
  }
  residual_.noalias() = target_ - stacked_ * u;

  AllocationResult result;
  for (int iteration = 1; iteration <= params_.max_iterations; ++iteration) {
    result.iterations = iteration;
    int free_count = 0;
    for (int i = 0; i < m; ++i) {
      if (working_set_[i] == 0) {
        free_columns_.col(free_count) = stacked_.col(i);
        free_[free_count++] = i;
      }
    }
    step_.setZero();
    if (free_count > 0) {
      qr_.compute(free_columns_.leftCols(free_count));
      free_step_.head(free_count) = qr_.solve(residual_);
      for (int j = 0; j < free_count; ++j) step_[free_[j]] = free_step_[j];
    }

    bool feasible = true;
    for (int j = 0; j < free_count && feasible; ++j) {
      const int i = free_[j];
      const double candidate = u[i] + step_[i];
      feasible = candidate >= u_min[i] && candidate <= u_max[i];
    }

    if (feasible) {
      u += step_.head(m);
      residual_.noalias() = target_ - stacked_ * u;
      multipliers_.noalias() = stacked_.transpose() * residual_;
      const double tolerance =
          kMultiplierTolerance * stacked_magnitude_ *
          (target_.cwiseAbs().maxCoeff() + stacked_magnitude_ * u.cwiseAbs().maxCoeff());
      int most_negative = -1;
      double lowest = -tolerance;
      for (int i = 0; i < m; ++i) {
        const double lambda = working_set_[i] * multipliers_[i];
        if (working_set_[i] != 0 && lambda < lowest) {
          lowest = lambda;
          most_negative = i;
        }
      }
      if (most_negative < 0) {
        result.optimal = true;
        break;
      }
      working_set_[most_negative] = 0;
    } else {
      // The largest step along p that stays feasible, and the variable whose bound stops it. A
      // candidate outside its bounds exists, so some variable blocks (its distance is below 1 up to
      // rounding, hence the clamp to 1 below instead of an initial bound of 1).
      double fraction = std::numeric_limits<double>::infinity();
      int blocking = -1;
      for (int j = 0; j < free_count; ++j) {
        const int i = free_[j];
        if (step_[i] == 0) continue;
        const double distance = ((step_[i] < 0 ? u_min[i] : u_max[i]) - u[i]) / step_[i];
        if (distance < fraction) {
          fraction = distance;
          blocking = i;
        }
      }
      fraction = std::clamp(fraction, 0.0, 1.0);
      u += fraction * step_.head(m);
      if (blocking >= 0) {
        working_set_[blocking] = step_[blocking] > 0 ? 1 : -1;
        u[blocking] = step_[blocking] > 0 ? u_max[blocking] : u_min[blocking];
      }
      residual_.noalias() = target_ - stacked_ * u;
    }
  }
  result.bounds_active = (working_set_.head(m).array() != 0).any();
  return result;
}

}  // namespace indisim::controller::allocation
