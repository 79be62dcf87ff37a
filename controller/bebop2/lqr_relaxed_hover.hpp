// The LQR baseline of seed 001 section VIII (controller type `lqr_relaxed_hover`): the
// relaxed-hover controller of Mueller & D'Andrea (2014, seed 001 ref. [11]) for two opposing rotors
// lost, with seed 001's settings: a first-order actuator model of 30 ms, input cost 1 N^-2,
// reduced-attitude cost Q (default 20), rate cost 0, and the same outer loop as the INDI controller
// (Table II gains, position_loop.hpp). It flies on the intact opposite pair
// (linearise_relaxed_hover); on a vehicle without a fault it keeps rotors 2 and 4 at rest and flies
// the two-rotor hover on purpose, as Mueller & D'Andrea did.
//
// Linearisation at the relaxed hover (eq. (47): h1 = h2 = p = q = 0, h3 = -1, r = r_bar, both
// rotors at omega_bar, eq. (60) from the on-board model), state x = [p, q, h1, h2, f_a - f_m, f_b -
// f_m] (f the rotor thrusts kappa omega^2 of the remaining rotors a < b, f_m their mean), input the
// thrust commands:
//   p' = a q + s_l (b sin(beta) / Ix)(f_a - f_b),  a = A_x r_bar - 2 a_x omega_bar s_n  (eq. (27))
//   q' = c p + (b cos(beta) / Iy)(f_a - f_b),      c = A_y r_bar + 2 a_y omega_bar s_n
//   h1' = r_bar h2 + q,  h2' = -r_bar h1 - p        (eq. (8), lambda = 0)
//   f_i' = (f_c,i - f_i) / tau                      (tau = actuator_time_constant_s)
// The gain K = R^-1 B' P comes from the Riccati equation (controller/riccati.hpp), solved when the
// controller is configured. The collective thrust holds the altitude with the PD of eq. (45)'s
// first row (the same k_zp, k_zd as the INDI): f_a + f_b = m (g - nu_1) / R33; each rotor's
// command is f_c,i = (f_a + f_b)/2 - K_i x, omega_c,i = sqrt(f_c,i / kappa) within the motor's
// limits.
#pragma once

#include <Eigen/Core>
#include <array>

#include "common/config.hpp"
#include "controller/bebop2/navigation.hpp"
#include "controller/bebop2/position_loop.hpp"
#include "controller/controller.hpp"
#include "controller/controller_registry.hpp"
#include "controller/riccati.hpp"
#include "vehicles/bebop2/bebop2_params.hpp"

namespace indisim::controller::bebop2 {

struct LqrRelaxedHoverParams {
  double Q_attitude = 20.0;  // -, cost on h1 and h2 (seed 001 section VIII, Table III: Q)
  double Q_rate = 0.0;       // s^2, cost on p and q
  double R = 1.0;            // N^-2, cost on each thrust command
  double actuator_time_constant_s = 0.03;  // s
  PositionLoopGains outer;
  double k_zp = 15.0;  // 1/s^2
  double k_zd = 10.0;  // 1/s
  EstimatorParams estimator;
};

/// Keys of `controller`: Q (-, reduced-attitude cost, default 20), Q_rate (s^2, default 0), R_N2
/// (N^-2, default 1), actuator_time_constant_s (s, default 0.03), k_p, k_i, k_d, k_zp, k_zd,
/// estimator.* (as indi_ftc).
LqrRelaxedHoverParams load_lqr_relaxed_hover_params(const config::ParamReader& controller_block);

/// The linear model above (A 6x6, B 6x2), Q and R, for the remaining rotors of `onboard`'s fault.
struct RelaxedHoverLinearisation {
  Eigen::Matrix<double, 6, 6> A;
  Eigen::Matrix<double, 6, 2> B;
  Eigen::Matrix<double, 6, 6> Q;
  Eigen::Matrix2d R;
  double yaw_rate = 0;     // rad/s, r_bar of eq. (60)
  double rotor_speed = 0;  // rad/s, omega_bar of eq. (60)
};
/// For the intact opposite pair the controller flies on: rotors 2 and 4 when 1 or 3 is lost
/// (plant.faults), otherwise 1 and 3 (without a fault it keeps the other two at rest, the two-rotor
/// hover flown on purpose). Throws std::invalid_argument when no opposite pair is intact.
RelaxedHoverLinearisation linearise_relaxed_hover(const LqrRelaxedHoverParams& params,
                                                  const vehicles::bebop2::Bebop2Params& onboard);

class LqrRelaxedHoverController final : public Controller {
 public:
  LqrRelaxedHoverController(const LqrRelaxedHoverParams& params,
                            const vehicles::bebop2::Bebop2Params& onboard,
                            const ControllerContext& context);
  void step(const ControllerInput& input, std::span<double> command) override;
  std::vector<DiagnosticOutput> diagnostic_outputs() const override;
  void diagnostics(std::span<double> values) const override;

  const RiccatiSolution& riccati() const { return riccati_; }
  const RelaxedHoverLinearisation& linearisation() const { return model_; }

 private:
  LqrRelaxedHoverParams params_;
  vehicles::bebop2::Bebop2Vehicle vehicle_;
  RelaxedHoverLinearisation model_;
  RiccatiSolution riccati_;
  Eigen::Matrix<double, 2, 6> gain_;
  std::array<int, 2> pair_{0, 2};
  std::array<std::size_t, 4> command_index_{};
  Navigation navigation_;
  ReducedAttitudeGuidance guidance_;
  double h1_ = 0, h2_ = 0;
};

/// Registration of `lqr_relaxed_hover` (plant bebop2); validate asks for two opposing rotors lost.
ControllerDescriptor<LqrRelaxedHoverParams> lqr_relaxed_hover_descriptor();

}  // namespace indisim::controller::bebop2
