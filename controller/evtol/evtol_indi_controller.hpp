// The seed 004 eVTOL controller (Suiçmez & Kutay, "Full envelope nonlinear flight controller design
// for a novel electric VTOL (eVTOL) air taxi", section 3): sensor-based INDI on x = [p q r w u]
// with control allocation, controller type `indi_ca`.
//
// Inputs (measurement frame, by name): p q r (rad/s, gyro), Ax Ay Az (m/s^2, accelerometer),
//   phi theta psi (rad), u_body v_body w_body (m/s, body, ground-relative), h (m), Vx Vy Vz (m/s,
//   NED), V (m/s, airspeed), and with `actuator_feedback: measured` T_fl T_fr T_wl T_wr (N) and
//   tilt_fl tilt_fr tilt_wl tilt_wr (rad), the actuator states. References (each optional; the
//   pilot's commands of eq. (19)): h, u_body, v_body, w_body (the manual vertical speed), theta,
//   phi, psi, alpha, gamma. Without a reference h, u_body and psi hold their values at the first
//   step; the others are 0. applied_command: the U that reached the actuators on [t_k-1, t_k)
//   (drives the actuator model).
// Output: U = T_fl T_fr T_wl T_wr (N), tilt_fl tilt_fr tilt_wl tilt_wr (rad), held on [t_k, t_k+1).
// Per control instant t_k, in data-flow order:
//   1. x_dot_0 (eqs. (14)-(16)): angular accelerations by the backward difference of the gyro
//   rates,
//      u_dot = Ax - g sin(theta) + r v - q w and w_dot = Az + g cos(phi) cos(theta) + q u - p v
//      from the accelerometer (eq. (10) solved for the velocity derivatives); with v_dot for the
//      hover navigation, all through H_f (w_n = 80 rad/s, zeta = 1, section 3.2.2);
//   2. the command generator (command_generator.hpp, section 3.2.3 and eq. (19));
//   3. eq. (18): x_dot_req from the PD laws with Table 5's gains; the Euler-angle rates come from
//   the
//      measured body rates by the kinematic relations, w_dot and u_dot from x_dot_0;
//   4. eq. (16): Delta v = g^-1 (x_dot_req - x_dot_0), g = diag(1/Ix, 1/Iy, 1/Iz, 1/m, 1/m) of
//      eq. (13), and Delta U_INDI = T_v^+ Delta v (eq. (12) pseudo-inverse);
//   5. eq. (17): U_INDI = U_INDI,0 + Delta U with U_INDI,0 = H_f(U_INDI of U_act), the same
//      filter as in step 1 (section 3.2: "the filter applied to estimate the state derivatives is
//      also applied to the INDI control input"). U_act, "the control input considering the actuator
//      dynamics" (the paper's nomenclature; eq. (21) bounds the increment around T_x,act,
//      T_z,act), is by default (`actuator_feedback: model`) the state of the controller's linear
//      model of Table 4's actuators driven by the commands sent (actuator_model.hpp): the paper
//      measures no actuator, and a command beyond a limit then leaves a lasting gap between the
//      modelled and the real actuator, the "large and permanent discrepancy between the commanded
//      and physically achieved" inputs of section 3 that the allocation is there to prevent.
//      `actuator_feedback: measured` takes the measured actuator states instead (classic sensor-
//      based INDI, which sees saturation itself);
//   6. control allocation (section 3.3), `allocation: wls`: when U_INDI,0 + Delta U_INDI leaves
//      the actuator range (Table 4), Delta U is replaced by the solution of eq. (20) (W_v, W_u,
//      Delta U_des = 0, gamma, at most max_iterations) within the increment bounds of eq. (21)
//      around U_INDI,0, started from Delta U_INDI (clipped into them); `allocation:
//      pseudo_inverse` ("CA off") keeps Delta U_INDI whatever the limits;
//   7. U from U_INDI: T = |(Tx, Tz)|, tilt = atan2(Tz, Tx). Nothing clips U: a command outside the
//      range is clipped by the actuators (as in section 4.4).
// At k = 0: x(t_-1) = x(t_0) (zero angular-acceleration estimate), filters at rest on the first
//   samples, the actuator model at rest on the initial command.
// On-board knowledge (section 3.2: mass, inertia, lever arms; Table 4 limits for the allocation):
//   read from ControllerContext::plant_block with load_evtol_params.
// Diagnostic outputs (controller.hpp), dimensionless: ca_active (1 when eq. (20) was solved this
//   step), ca_iterations (its active-set iterations, 0 when not solved), ca_optimal (0 only when
//   the solve stopped at the cap), limits_exceeded (1 when the command U leaves the actuator
//   range), and over the run so far: ca_active_steps, ca_max_iterations, ca_suboptimal_steps.
// Rate: controller.period_s. States: filters, previous rates, the command generator, the actuator
//   model. step() does not allocate.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <optional>

#include "common/config.hpp"
#include "controller/allocation/pseudo_inverse_allocator.hpp"
#include "controller/allocation/wls_allocator.hpp"
#include "controller/controller.hpp"
#include "controller/controller_registry.hpp"
#include "controller/evtol/actuator_model.hpp"
#include "controller/evtol/command_generator.hpp"
#include "controller/evtol/filter_bank.hpp"
#include "controller/evtol/thrust_vector.hpp"
#include "controller/second_order_low_pass.hpp"
#include "vehicles/evtol/evtol_params.hpp"

namespace indisim::controller::evtol {

/// Table 5, attitude and velocity loops of eq. (18) (the outer-loop gains are in
/// CommandGeneratorParams).
struct EvtolIndiGains {
  double K_phi = 3, K_phi_dot = 5;      // 1/s^2, 1/s
  double K_theta = 3, K_theta_dot = 5;  // 1/s^2, 1/s
  double K_psi = 1.5, K_psi_dot = 3;    // 1/s^2, 1/s
  double K_w = 1.5, K_w_dot = 0.5;      // 1/s, -
  double K_u = 1.5, K_u_dot = 0.5;      // 1/s, -
};

enum class AllocationMethod { wls, pseudo_inverse };
enum class ActuatorFeedback { measured, model };

struct EvtolIndiParams {
  EvtolIndiGains gains;
  LowPassParams filter{.enabled = true, .natural_frequency = 80, .damping_ratio = 1};
  AllocationMethod allocation = AllocationMethod::wls;
  ActuatorFeedback actuator_feedback = ActuatorFeedback::model;
  /// Section 3.3: W_v = diag(1000, 1000, 100, 50, 50) on [L M N Fz Fx], W_u = I, Delta U_des = 0,
  /// gamma = 1e-4, at most 50 iterations.
  allocation::WlsParams wls{(Eigen::VectorXd(5) << 1000, 1000, 100, 50, 50).finished(),
                            Eigen::VectorXd::Ones(8), Eigen::VectorXd::Zero(8), 1e-4, 50};
  CommandGeneratorParams commands = default_command_generator_params();

  /// The command generator's defaults: Table 5's outer-loop gains and the limits of section 3.2.3,
  /// with the command filters described in evtol_indi_controller.cpp.
  static CommandGeneratorParams default_command_generator_params();
};

/// Reads every key of an `indi_ca` controller block (keys, units and ranges in the .cpp); throws
/// config::ConfigError naming the key path.
EvtolIndiParams load_evtol_indi_params(const config::ParamReader& controller_block);

/// The controller's diagnostic values, in diagnostic_outputs() order.
struct AllocationDiagnostics {
  bool active = false;
  int iterations = 0;
  bool optimal = true;
  bool limits_exceeded = false;
  long active_steps = 0;
  int max_iterations = 0;
  long suboptimal_steps = 0;
};

class EvtolIndiController final : public Controller {
 public:
  /// Resolves every signal; throws std::invalid_argument naming a missing one.
  EvtolIndiController(const EvtolIndiParams& params, const vehicles::evtol::EvtolParams& vehicle,
                      const ControllerContext& context);

  void step(const ControllerInput& input, std::span<double> command) override;
  std::vector<DiagnosticOutput> diagnostic_outputs() const override;
  void diagnostics(std::span<double> values) const override;

  const AllocationDiagnostics& allocation_diagnostics() const { return diagnostics_; }
  /// The last step's intermediate values (for tests): x_dot_0, x_dot_req, Delta v, U_INDI,0 and
  /// the increment Delta U applied.
  const VirtualInput& state_derivative_estimate() const { return x_dot_0_; }
  const VirtualInput& required_derivative() const { return x_dot_required_; }
  const VirtualInput& virtual_increment() const { return virtual_increment_; }
  const IndiInput& filtered_previous_input() const { return previous_input_filtered_; }
  const IndiInput& input_increment() const { return input_increment_; }

 private:
  struct MeasuredIndices {
    std::size_t p, q, r, phi, theta, psi, Ax, Ay, Az, u, v, w, h, Vx, Vy, Vz, V;
    std::array<std::size_t, 8> actuators;  // U_act in U order
  };
  struct ReferenceIndices {
    std::optional<std::size_t> h, u, v, w, theta, phi, psi, alpha, gamma;
  };

  EvtolIndiParams params_;
  vehicles::evtol::EvtolParams vehicle_;
  double period_s_;
  MeasuredIndices measured_;
  ReferenceIndices references_;
  std::array<std::size_t, 8> command_index_;  // U order -> actuator layout
  VirtualInput inverse_g_;                    // diag of g^-1: Ix, Iy, Iz, m, m
  allocation::PseudoInverseAllocator pseudo_inverse_;
  allocation::WlsAllocator wls_;
  FilterBank<6> derivative_filter_;  // p_dot q_dot r_dot w_dot u_dot v_dot
  FilterBank<8> input_filter_;       // U_INDI
  CommandGenerator command_generator_;
  ActuatorModel actuator_model_;
  bool started_ = false;
  Eigen::Vector3d previous_rates_ = Eigen::Vector3d::Zero();
  double initial_h_ = 0, initial_u_ = 0, initial_psi_ = 0;
  VirtualInput x_dot_0_ = VirtualInput::Zero();
  VirtualInput x_dot_required_ = VirtualInput::Zero();
  VirtualInput virtual_increment_ = VirtualInput::Zero();
  IndiInput previous_input_filtered_ = IndiInput::Zero();
  IndiInput input_increment_ = IndiInput::Zero();
  AllocationDiagnostics diagnostics_;
};

/// The on-board model: the scenario's plant block read with the eVTOL loader, in a private load
/// context (the plant node validates that block itself). Throws KeyError on `type` without one.
vehicles::evtol::EvtolParams load_onboard_model(const ControllerContext& context);

/// Type `indi_ca` on plant.model evtol.
ControllerDescriptor<EvtolIndiParams> indi_ca_descriptor();

}  // namespace indisim::controller::evtol
