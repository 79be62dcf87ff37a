// INDI fault-tolerant control of the Bebop 2 (controller type `indi_ftc`), seed 001 (Sun, Wang, Chu
// & de Visser, "Incremental nonlinear fault-tolerant control of a quadrotor with complete loss of
// two opposing rotors"), Fig. 4: the PID position loop of eqs. (23)-(24) (position_loop.hpp) and
// an INDI inner loop on altitude and reduced attitude, in one of three modes:
//   two_opposing (two opposing rotors lost, eqs. (25)-(45)): outputs y = [Z, h1 cos chi + h2 sin
//     chi], inputs u = [omega_a^2, omega_b^2] of the two remaining rotors a < b (eqs. (25)-(26)),
//     chi = s_l |chi| (eq. (33));
//   single (one rotor lost, eqs. (62)-(74)): y = [Z, h1 - n_x, h2 - n_y] with n = [0, 0, -1], the
//     three remaining rotors;
//   nominal (eqs. (75)-(76)): y = [Z, h1, h2, r] with the yaw-rate reference of a yaw PD loop, four
//     rotors.
// The mode comes from the configured fault (plant.faults, the fault detection is taken as
// perfect): before plant.faults.t_s the controller flies the nominal mode, from then on the
// fault's mode. `controller.mode` may name it explicitly; it must fit the fault.
//
// Inputs (measured, via Navigation): position, velocity, attitude, body rates, specific force,
//   rotor speeds; references X Y Z (m), psi (rad, nominal mode only; 0 when absent).
// Output: the rotor speed commands omega1..omega4 (rad/s), sqrt of u clamped to
//   [omega_min^2, omega_max^2]; lost rotors are commanded 0.
// States: the position loop's integrals, the low-pass filters of eq. (22) (one time constant for
//   every filtered signal, so the increments line up: the rotor speeds squared u_f, the vertical
//   acceleration Zdd_f, R33_f, h3_f and the output rates y_dot_f whose backward differences are
//   the filtered second derivatives y_dd_f).
// Per step, with T the control period:
//   h = R' n_d (eq. (7)); the output rates from eq. (8) with lambda = R' n_d_dot = 0 (Assumption 2:
//   n_d is treated as constant between steps; a position step would otherwise enter as an impulse);
//   Zdd = (R f)_z + g from the accelerometers (eq. (41), with the full projection, not only the
//   a_z R33 term, because at speed the in-plane aerodynamic forces tilt the specific force);
//   nu from eq. (45) (and (72)): nu_1 = -k_zp (Z - Z_ref) - k_zd V_z, nu_i = -k_ap y_i - k_ad
//   y_dot_i, nu_4 = k_r (r_ref - r) with r_ref = -k_psi_p e_psi - k_psi_d psi_dot (eq. (76));
//   u = B_hat^-1 (nu - y_dd_f) + u_f (eq. (22)), B_hat from eqs. (36)-(39) and (74) with the
//   on-board model (Table I parameters, from the plant block):
//     B1 = -kappa R33_f / m, B2 = s_l h3_f (G_p sin chi - G_q cos chi) (eq. (37)),
//     G_p = kappa b sin(beta) / Ix, G_q = kappa b cos(beta) / Iy (eq. (30), whose printed G_p and
//     G_q lack the arm b that eq. (37)'s second form has), G_r = sigma kappa / Iz;
//   in single and nominal modes the rows of h1'' and h2'' per rotor i are -h3_f G_q,i and h3_f
//   G_p,i (eq. (8) differentiated, G_r neglected there as eq. (37) neglects it), the row of r' is
//   -s_i G_r.
// Diagnostics: eta1 (-, eq. (48), two_opposing mode; NaN otherwise), y2 (-, the mode's second
//   output: h1 cos chi + h2 sin chi, or h1).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "controller/bebop2/navigation.hpp"
#include "controller/bebop2/position_loop.hpp"
#include "controller/controller.hpp"
#include "controller/controller_registry.hpp"
#include "controller/first_order_low_pass.hpp"
#include "controller/indi/backward_difference.hpp"
#include "vehicles/bebop2/bebop2_params.hpp"

namespace indisim::controller::bebop2 {

using vehicles::bebop2::kRotorCount;

enum class FlightMode { two_opposing, single, nominal };

/// The mode a fault calls for (two opposing rotors lost, one lost, none); throws
/// std::invalid_argument for two adjacent rotors, for which no mode exists.
FlightMode mode_for_fault(const vehicles::bebop2::Bebop2Faults& faults);
/// "two_opposing" | "single" | "nominal".
const char* mode_name(FlightMode mode);
/// "[2, 4]": the lost rotors as the plant block numbers them.
std::string lost_rotors_text(const vehicles::bebop2::Bebop2Faults& faults);
/// Positions of omega1..omega4 in context.actuators (throws std::invalid_argument when absent).
std::array<std::size_t, kRotorCount> rotor_command_indices(const ControllerContext& context);

struct IndiFtcParams {
  std::optional<FlightMode> mode;                  // absent: mode_for_fault(plant.faults)
  double chi = 105.0 * vehicles::bebop2::kDegree;  // rad, |chi|, in (0, pi)
  PositionLoopGains outer;
  double k_ap = 50.0;  // 1/s^2, Table II
  double k_ad = 30.0;  // 1/s
  double k_zp = 15.0;  // 1/s^2
  double k_zd = 10.0;  // 1/s
  // Yaw loop of the nominal mode (eq. (76)); seed 001 gives no values: those of the authors'
  // public code (SihaoSun/INDI_Quadrotor_FTC controlParams.m, YRC_Kp_psi and YRC_Kp_r).
  double k_psi_p = 5.0;                  // 1/s, r_ref per rad of heading error
  double k_psi_d = 0.0;                  // -, r_ref per rad/s of heading rate
  double k_r = 5.0;                      // 1/s, nu_4 per rad/s of yaw-rate error
  double filter_time_constant_s = 0.02;  // s, eq. (22) low-pass (public code: t_indi)
  EstimatorParams estimator;
};

/// Keys of `controller` (or `controllers.<NAME>`): mode (from_fault|two_opposing|single|nominal),
/// chi_deg (|chi|, (0, 180] deg), k_p, k_i, k_d (position_loop.hpp), k_ap (1/s^2), k_ad (1/s),
/// k_zp (1/s^2), k_zd (1/s), k_psi_p (1/s), k_psi_d (-), k_r (1/s), filter_time_constant_s (s),
/// estimator.* (navigation.hpp).
IndiFtcParams load_indi_ftc_params(const config::ParamReader& controller_block);

class IndiFtcController final : public Controller {
 public:
  /// `onboard` is the controller's model of the vehicle and its fault (the plant block read with
  /// the vehicle loader). Throws std::invalid_argument when the mode does not fit the fault or a
  /// signal is missing.
  IndiFtcController(const IndiFtcParams& params, const vehicles::bebop2::Bebop2Params& onboard,
                    const ControllerContext& context);

  void step(const ControllerInput& input, std::span<double> command) override;
  std::vector<DiagnosticOutput> diagnostic_outputs() const override;
  void diagnostics(std::span<double> values) const override;

  FlightMode fault_mode() const { return fault_mode_; }
  /// The mode flown at time t (s): nominal before the fault, the fault's mode from then on.
  FlightMode mode_at(double t_s) const;
  /// The estimated effectiveness of the latest two_opposing step (eq. (39)).
  double B1() const { return B1_; }
  double B2() const { return B2_; }

 private:
  IndiFtcParams params_;
  vehicles::bebop2::Bebop2Vehicle vehicle_;
  double fault_time_s_;
  FlightMode fault_mode_;
  std::vector<int> lost_;
  std::array<int, 2> pair_{0, 2};  // two_opposing: remaining rotors a < b
  double s_l_ = 1.0;               // eq. (25)-(26)
  double chi_ = 0;                 // rad, s_l |chi|
  double G_p_ = 0, G_q_ = 0, G_r_ = 0;
  double period_s_;
  std::optional<std::size_t> psi_ref_;
  std::array<std::size_t, kRotorCount> command_index_{};
  Navigation navigation_;
  ReducedAttitudeGuidance guidance_;
  std::array<FirstOrderLowPass, kRotorCount> u_filter_;
  FirstOrderLowPass zdd_filter_;
  FirstOrderLowPass r33_filter_;
  FirstOrderLowPass h3_filter_;
  std::array<FirstOrderLowPass, 3> output_rate_filter_;  // y_dot_2, y_dot_3, r
  std::array<indi::BackwardDifference<double>, 3> output_rate_difference_;
  std::optional<FlightMode> previous_mode_;  // of the latest step; none before the first
  double eta1_ = 0;
  double y2_ = 0;
  double B1_ = 0, B2_ = 0;
};

/// Registration of `indi_ftc` (plant bebop2); validate checks the mode against plant.faults.
ControllerDescriptor<IndiFtcParams> indi_ftc_descriptor();

}  // namespace indisim::controller::bebop2
