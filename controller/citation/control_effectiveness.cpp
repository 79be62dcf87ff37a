#include "controller/citation/control_effectiveness.hpp"

#include <Eigen/LU>
#include <stdexcept>

namespace indisim::controller::citation {

ControlEffectiveness::ControlEffectiveness(const vehicles::citation::CitationParams& model,
                                           const Eigen::Vector3d& axis_scale) {
  const auto& aero = model.aero;
  const double b = model.geometry.span;
  const double c = model.geometry.chord;
  Eigen::Matrix3d
      moment_derivatives;  // eq. (18), moment per (dynamic pressure x wing area) per rad
  moment_derivatives << b * aero.Cl_delta_a, 0, b * aero.Cl_delta_r,  //
      0, c * aero.Cm_delta_e, 0,                                      //
      b * aero.Cn_delta_a, 0, b * aero.Cn_delta_r;
  const Eigen::Matrix3d inverse_inertia = vehicles::citation::inertia_matrix(model.mass).inverse();
  effectiveness_per_rho_V2_ = axis_scale.asDiagonal() * inverse_inertia *
                              (0.5 * model.geometry.wing_area) * moment_derivatives;
}

ScaleRamp load_scale_ramp(const config::ParamReader& controller_block) {
  const config::ParamReader block = controller_block.child("G_hat_scale_ramp");
  ScaleRamp ramp;
  const config::Spec factor{.min = 0, .min_open = true};
  ramp.from =
      block.real("from", "factor on G_hat_scale until start_s (seed 003's λ), dimensionless",
                 ramp.from, factor);
  ramp.to = block.real("to", "factor on G_hat_scale from end_s on, dimensionless", ramp.to, factor);
  ramp.start = block.duration("start_s", "time the factor starts to change from 'from', s",
                              ramp.start, {.unit = "s", .min = 0});
  ramp.end = block.duration(
      "end_s", "time the factor reaches 'to' (linear in between; equal to start_s: a step), s",
      ramp.start, {.unit = "s", .min = 0});
  if (ramp.end < ramp.start) block.fail("end_s", "must not be before start_s");
  return ramp;
}

vehicles::citation::CitationParams load_onboard_model(const ControllerContext& context,
                                                      const std::string& controller_type) {
  if (context.plant_block == nullptr) {
    throw std::invalid_argument("Citation " + controller_type +
                                " controller needs the plant block for its on-board model");
  }
  // The vehicle's loader records its keys here, not in the run's LoadContext: the plant node
  // validates the plant block itself; this is only the controller's own reading of the model.
  config::LoadContext model_reading;
  return vehicles::citation::load_citation_params(
      config::ParamReader(*context.plant_block, "plant", model_reading));
}

}  // namespace indisim::controller::citation
