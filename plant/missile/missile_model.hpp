// Longitudinal missile of seed 002 (Acquatella, van Ekeren & Chu, "PI(D) tuning for flight control
// systems via INDI"), section 4, eq. (31); airframe of Kim, Kim & Song (2004), the Reichert missile
// geometry (config/vehicles/missile.yaml).
//
// Inputs:  command delta_e (rad): the fin deflection command u_c, held between switching instants.
//          Disturbances (optional): the body z force (N) and the pitch moment (N m) are added to
//          eq. (31); the vertical gust w_g (m/s, body) makes the aerodynamic angle of attack
//          α − atan(w_g/V_T). Constant wind has no effect (eq. (31) is air-relative at constant
//          V_T), nor has the rotational gust q_g (eq. (31) has no pitch-damping term).
// States:  [alpha, q, theta, delta_e] (index enum MissileState):
//            alpha    rad    angle of attack of the inertial velocity (equal to the aerodynamic one
//                            without gusts), eq. (31a)
//            q        rad/s  pitch rate, eq. (31b)
//            theta    rad    pitch attitude, θ' = q (not part of eq. (31); recorded for the trace)
//            delta_e  rad    fin deflection, first-order actuator of eq. (5):
//                            δ' = (K_a·u_c − δ)/τ_a (seed 002: K_a = 1, τ_a = 0.01 s)
// Outputs: truth signals alpha (rad, relative to the air), q (rad/s), theta (rad), delta_e (rad),
//          Az (m/s², specific force along body z, positive down: q̄S/m·(C_z + b_z·δ) plus the
//          injected force), V (m/s, true airspeed V_T = M·a(h)), Mach (-).
// Envelope: eq. (31) is valid for |α| ≤ 10 deg; beyond it the run ends as crashed.
// Parameters: MissileParams (vehicles/missile/missile_params.hpp), read from the `plant` block.
// Gravity is not in eq. (31): the model is the short-period pitch-plane dynamics at constant speed.
#pragma once

#include "plant/disturbances.hpp"
#include "plant/plant_model.hpp"
#include "vehicles/missile/missile_params.hpp"

namespace indisim::plant::missile {

using vehicles::missile::FlightCondition;
using vehicles::missile::MissileParams;

/// Index of each entry of the missile state vector.
enum MissileState : int { kAlpha = 0, kPitchRate = 1, kPitchAttitude = 2, kFinDeflection = 3 };
inline constexpr int kMissileStateSize = 4;

/// The steady state at angle of attack α with the fin at rest: C_m + b_m·δ = 0 (q' = 0) and
/// q = −C1·(C_z + b_z·δ) (α' = 0), the command holding δ is δ/K_a.
struct MissileEquilibrium {
  Eigen::Vector4d state;  // MissileState order, theta = 0
  double command_rad = 0;
};
MissileEquilibrium missile_equilibrium(const MissileParams& params, double alpha_rad);

class MissileModel final : public PlantModel {
 public:
  /// `disturbances` may be null; when given it must outlive the model.
  MissileModel(const MissileParams& params, const Disturbances* disturbances);

  const SignalLayout& actuators() const override { return actuators_; }
  const SignalLayout& truth_signals() const override { return truth_; }
  int state_size() const override { return kMissileStateSize; }
  Eigen::VectorXd initial_state() const override;
  Eigen::VectorXd initial_command() const override;
  void derivatives(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& command,
                   Eigen::Ref<Eigen::VectorXd> xdot) const override;
  void outputs(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
               const Eigen::Ref<const Eigen::VectorXd>& command,
               Eigen::Ref<Eigen::VectorXd> y) const override;
  std::optional<std::string> envelope_violation(
      const Eigen::Ref<const Eigen::VectorXd>& y) const override;

  const FlightCondition& condition() const { return condition_; }

 private:
  /// The aerodynamic angle of attack and the injected body z force and pitch moment at t.
  struct Loads {
    double alpha_air_rad;
    double force_z_N;
    double moment_y_Nm;
  };
  Loads loads(double t_s, double alpha_rad) const;

  MissileParams params_;
  FlightCondition condition_;
  MissileEquilibrium initial_;
  const Disturbances* disturbances_;
  SignalLayout actuators_;
  SignalLayout truth_;
};

}  // namespace indisim::plant::missile
