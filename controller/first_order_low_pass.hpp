// First-order low-pass filter 1/(tau s + 1), discretised exactly for a piecewise-constant input
// held over the sample time T: y(k) = y(k-1) + (1 - exp(-T/tau)) (x(k) - y(k-1)). The first
// sample initialises the output (y(-1) = x(0)), so a filter started on a signal at rest starts at
// rest: no transient from zero.
#pragma once

#include <cmath>
#include <stdexcept>

namespace indisim::controller {

class FirstOrderLowPass {
 public:
  /// tau > 0 s, period T > 0 s.
  FirstOrderLowPass(double time_constant_s, double period_s)
      : gain_(1.0 - std::exp(-period_s / time_constant_s)) {
    if (!(time_constant_s > 0) || !(period_s > 0)) {
      throw std::invalid_argument("a low-pass filter needs a positive time constant and period");
    }
  }

  double step(double input) {
    output_ = started_ ? output_ + gain_ * (input - output_) : input;
    started_ = true;
    return output_;
  }
  double value() const { return output_; }
  /// 1 - exp(-T/tau): the weight of a new sample.
  double gain() const { return gain_; }

 private:
  double gain_;
  double output_ = 0;
  bool started_ = false;
};

}  // namespace indisim::controller
