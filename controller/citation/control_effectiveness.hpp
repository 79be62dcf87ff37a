// The on-board control-effectiveness model of seed 000 eq. (18), the controller's own knowledge of
// the Citation (inertia, geometry and control derivatives, from the scenario's plant block).
//
//   G = diag(s) I^-1 (1/2 rho V^2 S) [b Cl_da, 0, b Cl_dr; 0, c Cm_de, 0; b Cn_da, 0, b Cn_dr]
//
// Inputs: air density rho (kg/m^3) and airspeed V (m/s), the measured values at the instant.
// Output: G (rad/s^2 per rad), rows p q r, columns delta_a delta_e delta_r.
// Parameters: the CitationParams (I from inertia_matrix(), S, b, c, the control derivatives) and
//   the mismatch scale s per axis (controller.G_hat_scale; seed 000's gamma is 1/s).
// The constant part diag(s) I^-1 S M / 2 is computed once; at() costs one scalar product.
//
// Also here, for every Citation controller that reads the on-board model: the slow mismatch ramp
// controller.G_hat_scale_ramp (seed 003 Fig. 8a-c, lambda rising through its bound during a run)
// and the controller's reading of the on-board model from the scenario's plant block.
#pragma once

#include <Eigen/Core>

#include "common/config.hpp"
#include "common/time.hpp"
#include "controller/controller.hpp"
#include "vehicles/citation/citation_params.hpp"

namespace indisim::controller::citation {

/// controller.G_hat_scale_ramp {from, to, start_s, end_s}: a factor on G_hat_scale that is `from`
/// until start_s, changes linearly to `to` at end_s and stays `to` afterwards (a step at start_s
/// when end_s = start_s). With G_hat_scale = 1 the factor is seed 003's lambda itself (lambda =
/// G_hat G^-1, section III.B: G_hat = lambda G). Default: the constant 1 (no ramp).
struct ScaleRamp {
  double from = 1;        // -, factor until start
  double to = 1;          // -, factor from end on
  Nanoseconds start = 0;  // ns
  Nanoseconds end = 0;    // ns, >= start

  double factor(Nanoseconds t) const {
    if (t >= end) return to;
    if (t <= start) return from;
    return from + (to - from) * (static_cast<double>(t - start) / static_cast<double>(end - start));
  }
};

/// Reads controller.G_hat_scale_ramp (absent: the constant 1). from, to > 0; end_s >= start_s >= 0.
ScaleRamp load_scale_ramp(const config::ParamReader& controller_block);

/// The controller's own copy of the Citation model, read from ControllerContext::plant_block (the
/// plant node validates that block itself; the keys read here go to a private LoadContext). Throws
/// std::invalid_argument when the context has no plant block.
vehicles::citation::CitationParams load_onboard_model(const ControllerContext& context,
                                                      const std::string& controller_type);

class ControlEffectiveness {
 public:
  ControlEffectiveness(const vehicles::citation::CitationParams& model,
                       const Eigen::Vector3d& axis_scale);

  Eigen::Matrix3d at(double density, double airspeed) const {
    return (density * airspeed * airspeed) * effectiveness_per_rho_V2_;
  }

 private:
  Eigen::Matrix3d effectiveness_per_rho_V2_;  // G / (rho V^2)
};

}  // namespace indisim::controller::citation
