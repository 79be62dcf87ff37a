// INDI pitch-rate control of the Cessna Citation, seed 003 section V (eq. (51) on the pitch axis
// with nu = K_p (q_d - q)): controller type `pitch_rate_indi` (the loop of seed 003 Figs. 7 and 8).
//
// Inputs (measurement frame, by name): q (rad/s), V (m/s), delta_e (rad, measured elevator
//   position). Reference: q (rad/s). applied_command: what reached the actuators on [t_k-1, t_k).
// Output: delta_e command (rad), held on [t_k, t_k+1). Every other actuator of the frame (delta_a,
//   delta_r: the trim deflections from step 0 on, as seed 003 controls pitch only; the symmetric
//   trim keeps the lateral motion at rest without a damper) passes applied_command on.
// Per control instant t_k (seed 003 eqs. (9) and (51), the sampled form of eq. (7); the increment
// and the backward difference are the shared ones of controller/indi/), with the feedback
// N = feedback_delay_samples periods old (default 0, the latest samples):
//   q_dot_0 = (q(t_k-N) - q(t_k-N-1)) / T             backward difference, the omega_dot(t - tau)
//   u_0     = delta_e(t_k-N), the measured elevator   the delta(t - tau) of eq. (51)
//   nu      = K_p (q_ref(t_k) - q(t_k))               seed 003 section V, no feedforward
//   G_hat   = lambda(t_k) G_hat_scale_q M_q_delta_e(rho, V)  the q row of seed 000 eq. (18) at the
//             measured V (floored at min_airspeed) and rho(altitude_m); the inertia tensor couples
//             p and r only, so that row has the elevator entry alone
//   delta_e_c = u_0 + (nu - q_dot_0) / G_hat          eq. (51)
// with lambda(t) the G_hat_scale_ramp factor (control_effectiveness.hpp). Seed 003 defines the
// mismatch as lambda = G_hat G^-1 (section III.B), so the controller's estimate is lambda times the
// true effectiveness: G_hat_scale_q x ramp is seed 003's lambda_2 (the paper scales the chord c in
// G_hat, which scales exactly this entry).
// N = 0 is the loop sampled at T with the delay tau of eq. (51) being the sampling itself; N > 0
// with a small T evaluates eq. (51) literally, its delay tau = N T held by delay lines (seed 003
// section V: a 10 kHz simulation, tau = 10 ms: T = 0.1 ms, N = 100; docs/analysis.md section 5).
// At its first step (k = 0, or the step it joins at) the lines hold the first samples:
//   q(t_-j) = q(t_0), delta_e(t_-j) = delta_e(t_0), zero acceleration.
// Rate: controller.period_s. States: the last N + 2 pitch rates and N + 1 elevator positions.
// step() does not allocate.
// Parameters (controller block): K_p (1/s, default 10, seed 003 section V), G_hat_scale (scalar or
//   p q r, default 1; only q is used), G_hat_scale_ramp, altitude_m (6000), min_airspeed_m_s (30),
//   feedback_delay_samples (periods, default 0).
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "common/config.hpp"
#include "controller/citation/control_effectiveness.hpp"
#include "controller/controller.hpp"
#include "controller/controller_registry.hpp"
#include "controller/indi/backward_difference.hpp"
#include "controller/indi/sample_history.hpp"
#include "vehicles/citation/citation_params.hpp"

namespace indisim::controller::citation {

struct PitchRateIndiParams {
  double K_p = 10;                                        // 1/s, seed 003 section V (K_p = 10 I)
  Eigen::Vector3d G_hat_scale = Eigen::Vector3d::Ones();  // per axis p q r
  ScaleRamp G_hat_scale_ramp;                             // constant 1 unless configured
  double altitude = 6000;                                 // m, density altitude of eq. (18)
  double min_airspeed = 30;                               // m/s, floor on the measured V
  int feedback_delay_samples = 0;  // periods by which u_0 and q_dot_0 lag the latest samples
};

/// Reads every key of a pitch_rate_indi controller block (units and ranges in the .cpp).
PitchRateIndiParams load_pitch_rate_indi_params(const config::ParamReader& controller_block);

class PitchRateIndi final : public Controller {
 public:
  /// Resolves every signal; throws std::invalid_argument naming a missing one or a bad period.
  PitchRateIndi(const PitchRateIndiParams& params,
                const vehicles::citation::CitationParams& onboard_model,
                const ControllerContext& context);

  void step(const ControllerInput& input, std::span<double> command) override;

  /// Seed 003's lambda_2 at t: G_hat_scale_q times the ramp factor.
  double mismatch(Nanoseconds t) const;

 private:
  PitchRateIndiParams params_;
  double period_s_;
  double density_;  // kg/m^3 at params.altitude
  ControlEffectiveness effectiveness_;
  std::size_t q_measured_, V_measured_, delta_e_measured_;
  std::size_t q_reference_;
  std::size_t delta_e_command_;
  indi::BackwardDifference<double> pitch_acceleration_;  // q_dot_0 (rad/s^2), N periods old
  indi::SampleHistory<double> elevators_;                // delta_e(t_k) .. delta_e(t_k-N), rad
};

/// Type `pitch_rate_indi` on plant.model citation (the on-board model from the plant block).
ControllerDescriptor<PitchRateIndiParams> pitch_rate_indi_descriptor();

}  // namespace indisim::controller::citation
