// The seed 000 INDI attitude controller of the Cessna Citation (sections IV and V.C, Fig. 5,
// Table 1): controller types `indi` and `indi_plus`, one class with two sets of defaults.
//
// Inputs (measurement frame, by name): p q r (rad/s), phi theta (rad), V (m/s), ny (g),
//   delta_a delta_e delta_r (rad, the measured surface positions); Z (m, NED) when
//   use_measured_altitude is set. References: phi, theta (rad); the sideslip reference is 0 by
//   definition (coordinated flight, section IV.B). applied_command: the surface commands that
//   reached the actuators on [t_k-1, t_k) (the u_c,k-1 of the hedge, eq. (28)).
// Output: delta_a delta_e delta_r commands (rad), held on [t_k, t_k+1). Other actuators of the
//   frame (e.g. thrust, held by the plant's airspeed loop) pass applied_command on.
// Per control instant t_k, in data-flow order:
//   1. the eq. (29) filter (if enabled), identical on the rates and on the surface measurements.
//      The filtered pair feeds only the increment of eq. (19) (omega_dot_0 and u_0) and the ASDF,
//      where differentiation amplifies the noise (section V.C); the tracking errors of the linear
//      controller use the measured rates, so the filter's lag (about 2 zeta / wn = 30 ms) stays
//      out of those loops (on a rotation model it otherwise diverges at 100 ms equal delays);
//   2. delay synchronisation of the two (section V.C): the lag configured (sync.mode fixed), the
//      latest ASDF estimate (sync.mode asdf, eqs. (30)-(31)), or none;
//   3. G from eq. (18) at the measured V (floored at min_airspeed) and rho(altitude_m) or
//      rho(-Z_meas), scaled by G_hat_scale per axis;
//   4. outer loop: r_c from eq. (23) with the measured n_y times outer.n_y_sign;
//      nu_phi,theta = outer.K_P (ref - angle); p_c, q_c from eq. (22);
//   5. inner loop: with PCH (pch.enabled), nu = nu_rm + LC(omega_rm - omega), the reference model
//      and hedge of eqs. (25)-(28); without, nu = LC(omega_c - omega); LC = PI with inner.K_P and
//      inner.K_I;
//   6. eq. (19): u_c = u_0 + G^-1 (nu - omega_dot_0), u_0 and omega_dot_0 the synchronised
//      feedback (controller/indi/incremental_command.hpp);
//   7. the ASDF update with this instant's u_c, nu and the unsynchronised feedback.
// At k = 0: x(t_-1) = x(t_0), u(t_-1) = u(t_0) (zero angular-acceleration estimate, filters at
//   rest on the first samples, omega_rm,0 = the measured rates).
// Diagnostic output (controller.hpp): rate_lag (samples, i.e. control periods) = the lag the
//   synchroniser applied at this step, positive when the actuator feedback is delayed (the rates
//   lag it): the configured one (sync.mode fixed), the ASDF estimate of the previous step (asdf;
//   seed 000 Fig. 9 plots its final value against the true mismatch), or 0 (none).
// Rate: controller.period_s (ControllerContext::period). States: filters, histories, integrators,
//   omega_rm, ASDF sums. step() does not allocate.
// Stale measurements are used as delivered (the latest sample held), as a flight computer would.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>

#include "common/config.hpp"
#include "controller/citation/asdf_delay_identifier.hpp"
#include "controller/citation/control_effectiveness.hpp"
#include "controller/citation/feedback_synchroniser.hpp"
#include "controller/citation/hedged_reference_model.hpp"
#include "controller/citation/pid_block.hpp"
#include "controller/controller.hpp"
#include "controller/controller_registry.hpp"
#include "controller/second_order_low_pass.hpp"
#include "vehicles/citation/citation_params.hpp"

namespace indisim::controller::citation {

enum class SyncMode { none, fixed, asdf };

/// Defaults: the `indi` type (Table 1, section IV.D): no PCH, no filter, no synchronisation; the
/// inner LC is PI with the reference-model gains (the controller without PCH uses the RM gains as
/// LC gains).
struct IndiAttitudeParams {
  Eigen::Vector3d G_hat_scale = Eigen::Vector3d::Ones();  // per axis p q r
  double altitude = 6000;               // m, density altitude of eq. (18) (seed 000: 6000 m)
  bool use_measured_altitude = false;   // rho from the measured altitude -Z instead
  double min_airspeed = 30;             // m/s, floor on the measured V in eq. (18) (G ~ V^2)
  Eigen::Vector2d outer_K_P{1.5, 1.5};  // 1/s, phi theta (Table 1, K_P_out)
  // Sign with which the measured n_y (body-y specific force / g) enters eq. (23): +1 as eqs.
  // (23)-(24) print it, the yaw rate that holds beta (beta_dot = 0); -1 the n_y of the opposite
  // sign that Table 1's negative PID n_y gains imply under the error convention ref - measured of
  // the other channels, with which eq. (23) drives n_y, and so beta, to zero (coordinated flight).
  double ny_sign = 1;
  PidGains inner{{7, 6, 7}, {1.4, 1.2, 1.4}, {0, 0, 0}};  // LC on p q r: 1/s, 1/s^2 (K_D unused)
  bool pch_enabled = false;
  Eigen::Vector3d pch_K_P{7, 6, 7};        // 1/s, reference model (Table 1, K_P_rm)
  Eigen::Vector3d pch_K_I{1.4, 1.2, 1.4};  // 1/s^2, reference model (Table 1, K_I_rm)
  LowPassParams filter{.enabled = false};
  SyncMode sync_mode = SyncMode::none;
  int rate_lag_samples = 0;  // periods the rates lag the actuator feedback (sync.mode fixed)
  int max_lag_samples = 30;  // periods, the largest lag synchronised or searched by ASDF
};

/// `indi_plus` defaults (INDI+, section V.C): PCH with a PI reference model (K_P_rm, K_I_rm), P
/// linear controller (Table 1, K_P_in = 20), the eq. (29) filter, synchronisation by ASDF.
IndiAttitudeParams indi_plus_defaults();

/// Reads every key of an INDI controller block (units and ranges in the .cpp) over the given
/// defaults.
IndiAttitudeParams load_indi_attitude_params(const config::ParamReader& controller_block,
                                             const IndiAttitudeParams& defaults);

class IndiAttitudeController final : public Controller {
 public:
  /// Resolves every signal; throws std::invalid_argument naming a missing one or a bad period.
  IndiAttitudeController(const IndiAttitudeParams& params,
                         const vehicles::citation::CitationParams& onboard_model,
                         const ControllerContext& context);

  void step(const ControllerInput& input, std::span<double> command) override;
  std::vector<DiagnosticOutput> diagnostic_outputs() const override;
  void diagnostics(std::span<double> values) const override;

  /// Lag currently applied by the synchroniser (periods; positive: actuator feedback delayed).
  int applied_rate_lag_samples() const { return synchroniser_.rate_lag_samples(); }

 private:
  struct MeasuredIndices {
    std::size_t p, q, r, phi, theta, V, ny, delta_a, delta_e, delta_r;
    std::optional<std::size_t> Z;
  };

  IndiAttitudeParams params_;
  double period_s_;
  double gravity_;
  vehicles::IsaConstants atmosphere_;
  double configured_density_;
  MeasuredIndices measured_;
  std::size_t phi_reference_, theta_reference_;
  std::size_t delta_a_command_, delta_e_command_, delta_r_command_;
  ControlEffectiveness effectiveness_;
  SecondOrderLowPass rate_filter_;
  SecondOrderLowPass surface_filter_;
  FeedbackSynchroniser synchroniser_;
  DelayMismatchIdentifier identifier_;
  HedgedReferenceModel reference_model_;
  PidBlock linear_controller_;
};

/// Type `indi` on plant.model citation: the IndiAttitudeParams defaults.
ControllerDescriptor<IndiAttitudeParams> indi_descriptor();
/// Type `indi_plus`: the indi_plus_defaults().
ControllerDescriptor<IndiAttitudeParams> indi_plus_descriptor();

}  // namespace indisim::controller::citation
