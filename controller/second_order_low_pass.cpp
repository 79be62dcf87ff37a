#include "controller/second_order_low_pass.hpp"

#include <stdexcept>

namespace indisim::controller {

LowPassParams load_low_pass_params(const config::ParamReader& filter_block,
                                   const LowPassParams& defaults) {
  LowPassParams params;
  params.enabled = filter_block.flag("enabled",
                                     "filters the feedback with the second-order low-pass H(s) = "
                                     "ω_n²/(s² + 2ζω_n s + ω_n²) (seed 000 eq. (29))",
                                     defaults.enabled);
  params.natural_frequency = filter_block.real(
      "natural_frequency_rad_s", "natural frequency ω_n of the low-pass filter, rad/s",
      defaults.natural_frequency, {.unit = "rad/s", .min = 0, .min_open = true});
  params.damping_ratio =
      filter_block.real("damping_ratio", "damping ratio ζ of the low-pass filter, dimensionless",
                        defaults.damping_ratio, {.min = 0, .min_open = true});
  return params;
}

SecondOrderLowPass::SecondOrderLowPass(double natural_frequency, double damping_ratio,
                                       double period_s) {
  if (!(natural_frequency > 0) || !(damping_ratio > 0) || !(period_s > 0)) {
    throw std::invalid_argument("SecondOrderLowPass: wn, zeta and T must be positive");
  }
  // Eq. (29) with s = K (z - 1)/(z + 1), K = 2/T, multiplied out over (z + 1)^2 and normalised by
  // a0.
  const double K = 2.0 / period_s;
  const double wn2 = natural_frequency * natural_frequency;
  const double damping_term = 2.0 * damping_ratio * natural_frequency * K;
  const double a0 = K * K + damping_term + wn2;
  b0_ = wn2 / a0;
  b1_ = 2.0 * wn2 / a0;
  b2_ = wn2 / a0;
  a1_ = (2.0 * wn2 - 2.0 * K * K) / a0;
  a2_ = (K * K - damping_term + wn2) / a0;
}

Eigen::Vector3d SecondOrderLowPass::update(const Eigen::Vector3d& input) {
  if (!initialised_) {
    // Steady state of the direct form II transposed at constant input u (DC gain 1, y = u).
    state2_ = (b2_ - a2_) * input;
    state1_ = (b1_ - a1_) * input + state2_;
    initialised_ = true;
  }
  const Eigen::Vector3d output = b0_ * input + state1_;
  state1_ = b1_ * input - a1_ * output + state2_;
  state2_ = b2_ * input - a2_ * output;
  return output;
}

}  // namespace indisim::controller
