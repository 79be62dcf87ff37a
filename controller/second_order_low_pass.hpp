// Discrete second-order low-pass filter of seed 000 eq. (29), by Tustin's transformation
// (section V.C).
//
//   H(s) = wn^2 / (s^2 + 2 zeta wn s + wn^2),   s = (2/T) (z - 1) / (z + 1)   (no prewarping)
//
// Input: u_k, three channels (rad/s for the angular rates, rad for the surface positions).
// Output: y_k, same units; DC gain 1; H(e^{jwT}) equals the continuous H(j w_a) at
//   w_a = (2/T) tan(w T / 2) (Tustin's frequency warping).
// State: the two delay elements per channel (direct form II transposed).
// Rate: one update per control period T.
// Parameters: wn (rad/s, > 0), zeta (> 0), T (s, > 0).
// Initial condition: the first input is taken as applied forever (steady state), so the filter
//   starts at rest on the trimmed values (x(t_-1) = x(t_0)).
// Seed 000 uses one identical filter on the rates and on the actuator measurements so that the
// increments of INDI line up: the same class, constructed with the same parameters, serves both.
// Seed 004 (section 3.2.2) does the same at wn 80 rad/s, zeta 1; the defaults here are seed 000's.
#pragma once

#include <Eigen/Core>

#include "common/config.hpp"

namespace indisim::controller {

struct LowPassParams {
  bool enabled = true;
  double natural_frequency = 40.0;  // rad/s, wn (seed 000 section V.C)
  double damping_ratio = 0.6;       // zeta (seed 000 section V.C)
};

/// Reads `natural_frequency_rad_s` and `damping_ratio` (and `enabled`) from a `filter` block.
LowPassParams load_low_pass_params(const config::ParamReader& filter_block,
                                   const LowPassParams& defaults);

class SecondOrderLowPass {
 public:
  SecondOrderLowPass(double natural_frequency, double damping_ratio, double period_s);

  /// Filters one sample and returns y_k. The first call initialises the state to steady state at
  /// u_0.
  Eigen::Vector3d update(const Eigen::Vector3d& input);

  /// Numerator b0..b2 and denominator a1, a2 of H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2
  /// z^-2).
  double b0() const { return b0_; }
  double b1() const { return b1_; }
  double b2() const { return b2_; }
  double a1() const { return a1_; }
  double a2() const { return a2_; }

 private:
  double b0_ = 0, b1_ = 0, b2_ = 0, a1_ = 0, a2_ = 0;
  Eigen::Vector3d state1_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d state2_ = Eigen::Vector3d::Zero();
  bool initialised_ = false;
};

}  // namespace indisim::controller
