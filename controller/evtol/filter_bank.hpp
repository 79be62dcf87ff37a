// The INDI noise filter H_f of seed 004 section 3.2.2 (second order, w_n = 80 rad/s, zeta = 1, by
// Tustin's transformation) on N channels: ceil(N/3) instances of the three-channel
// SecondOrderLowPass, so that the filter on the state derivatives and the filter on U_INDI are the
// same filter (section 3.2, "the same filter is also applied to the INDI control input to satisfy
// the data synchronisation"). With `enabled` false the bank passes its input through.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "controller/second_order_low_pass.hpp"

namespace indisim::controller::evtol {

template <int N>
class FilterBank {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  FilterBank(const LowPassParams& params, double period_s) : enabled_(params.enabled) {
    for (int i = 0; i < (N + 2) / 3; ++i)
      filters_.emplace_back(params.natural_frequency, params.damping_ratio, period_s);
  }

  /// Filters one sample (the first call starts the filter at rest on it). Does not allocate.
  Vector update(const Vector& input) {
    if (!enabled_) return input;
    Vector output;
    for (int chunk = 0; chunk < (N + 2) / 3; ++chunk) {
      Eigen::Vector3d part = Eigen::Vector3d::Zero();
      for (int j = 0; j < 3 && 3 * chunk + j < N; ++j) part[j] = input[3 * chunk + j];
      const Eigen::Vector3d filtered = filters_[chunk].update(part);
      for (int j = 0; j < 3 && 3 * chunk + j < N; ++j) output[3 * chunk + j] = filtered[j];
    }
    return output;
  }

 private:
  bool enabled_;
  std::vector<SecondOrderLowPass> filters_;
};

}  // namespace indisim::controller::evtol
