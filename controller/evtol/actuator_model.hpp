// The controller's own model of the eVTOL actuators (seed 004 section 2.5, Table 4): per input of
// U a linear second-order system w^2 / (s^2 + 2 zeta w s + w^2), without position or rate limits,
// driven by the commands the controller sent. Its state is the U_act an INDI without actuator
// measurements continues from (evtol_indi_controller.hpp, `actuator_feedback: model`).
// Discretisation: exact for the command held over the period (zero-order hold), x+ = Phi x +
// Gamma u with Phi = exp(A T), Gamma = A^-1 (Phi - I) B per channel, A = [0 1; -w^2 -2 zeta w].
// step() does not allocate.
#pragma once

#include <Eigen/Core>

#include "vehicles/evtol/evtol_params.hpp"

namespace indisim::controller::evtol {

class ActuatorModel {
 public:
  using Vector = Eigen::Matrix<double, 8, 1>;

  ActuatorModel(const vehicles::evtol::EvtolParams& vehicle, double period_s);

  /// Sets the state at rest on `position` (U order).
  void reset(const Vector& position);
  /// Advances one control period with `command` held, and returns the positions at its end.
  const Vector& step(const Vector& command);
  const Vector& position() const { return position_; }

 private:
  // Per channel the rows of Phi and Gamma: position+ = pp x + pr v + pu u, rate+ = rp x + rr v + ru
  // u.
  Vector pp_, pr_, pu_, rp_, rr_, ru_;
  Vector position_ = Vector::Zero();
  Vector rate_ = Vector::Zero();
};

}  // namespace indisim::controller::evtol
