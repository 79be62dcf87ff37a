#include "controller/bebop2/lqr_relaxed_hover.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controller/bebop2/indi_ftc.hpp"
#include "controller/bebop2/internal_dynamics.hpp"

namespace indisim::controller::bebop2 {
namespace {

using vehicles::bebop2::kSpinSign;

std::array<int, 2> remaining_pair(const vehicles::bebop2::Bebop2Faults& faults) {
  // The intact opposite pair: 2 and 4 when 1 or 3 is lost, otherwise 1 and 3.
  const bool odd_pair_intact = !faults.lost(0) && !faults.lost(2);
  const bool even_pair_intact = !faults.lost(1) && !faults.lost(3);
  if (!odd_pair_intact && !even_pair_intact) {
    throw std::invalid_argument(
        "the relaxed-hover LQR flies on two opposing rotors, and the lost rotors leave no such "
        "pair");
  }
  return odd_pair_intact ? std::array<int, 2>{0, 2} : std::array<int, 2>{1, 3};
}

const config::Spec kPositiveTime{.unit = "s", .min = 0, .min_open = true};

}  // namespace

LqrRelaxedHoverParams load_lqr_relaxed_hover_params(const config::ParamReader& block) {
  LqrRelaxedHoverParams p;
  p.Q_attitude = block.real("Q",
                            "LQR cost on the reduced attitude h1, h2 (seed 001 section VIII, Table "
                            "III: Q), dimensionless",
                            p.Q_attitude, {.unit = "-", .min = 0, .min_open = true});
  p.Q_rate = block.real("Q_rate", "LQR cost on the body rates p and q, s^2", p.Q_rate,
                        {.unit = "s^2", .min = 0});
  p.R = block.real("R_N2", "LQR cost on each thrust command, N^-2", p.R,
                   {.unit = "N^-2", .min = 0, .min_open = true});
  p.actuator_time_constant_s =
      block.real("actuator_time_constant_s",
                 "time constant τ of the thrust model f' = (f_c − f)/τ in the LQR design, s",
                 p.actuator_time_constant_s, kPositiveTime);
  p.outer = load_position_loop_gains(block);
  p.k_zp = block.real("k_zp", "altitude gain k_zp (as the INDI's eq. (45)), 1/s^2", p.k_zp,
                      {.unit = "1/s^2", .min = 0});
  p.k_zd = block.real("k_zd", "vertical-speed gain k_zd (as the INDI's eq. (45)), 1/s", p.k_zd,
                      {.unit = "1/s", .min = 0});
  p.estimator = load_estimator_params(block.child("estimator"));
  return p;
}

ControllerDescriptor<LqrRelaxedHoverParams> lqr_relaxed_hover_descriptor() {
  return {
      .type = "lqr_relaxed_hover",
      .plant_model = "bebop2",
      .load = load_lqr_relaxed_hover_params,
      .validate =
          [](const LqrRelaxedHoverParams&, const ControllerContext& context) {
            const auto faults = onboard_model(context).faults;
            try {
              remaining_pair(faults);
            } catch (const std::invalid_argument& error) {
              throw KeyError("type", std::string(error.what()) + "; plant.faults.rotors_lost = " +
                                         lost_rotors_text(faults));
            }
          },
      .make = [](const LqrRelaxedHoverParams& params,
                 const ControllerContext& context) -> std::unique_ptr<Controller> {
        return std::make_unique<LqrRelaxedHoverController>(params, onboard_model(context), context);
      }};
}

RelaxedHoverLinearisation linearise_relaxed_hover(const LqrRelaxedHoverParams& params,
                                                  const vehicles::bebop2::Bebop2Params& onboard) {
  const auto pair = remaining_pair(onboard.faults);
  const auto& v = onboard.vehicle;
  const double s_l = pair[0] == 0 ? 1.0 : -1.0;      // eqs. (25)-(26)
  const double s_n = kSpinSign[pair[0]];             // handedness of the remaining rotors
  const RelaxedHover hover = relaxed_hover(v, s_n);  // eq. (60) and the couplings of eq. (27)
  RelaxedHoverLinearisation m;
  m.yaw_rate = hover.yaw_rate;
  m.rotor_speed = hover.rotor_speed;
  const double a = hover.a;
  const double c = hover.c;
  const double roll = s_l * v.arm_y() / v.inertia.x();
  const double pitch = v.arm_x() / v.inertia.y();
  const double lag = 1.0 / params.actuator_time_constant_s;
  m.A.setZero();
  m.A(0, 1) = a;
  m.A(0, 4) = roll;
  m.A(0, 5) = -roll;
  m.A(1, 0) = c;
  m.A(1, 4) = pitch;
  m.A(1, 5) = -pitch;
  m.A(2, 1) = 1.0;
  m.A(2, 3) = m.yaw_rate;
  m.A(3, 0) = -1.0;
  m.A(3, 2) = -m.yaw_rate;
  m.A(4, 4) = -lag;
  m.A(5, 5) = -lag;
  m.B.setZero();
  m.B(4, 0) = lag;
  m.B(5, 1) = lag;
  m.Q.setZero();
  m.Q.diagonal() << params.Q_rate, params.Q_rate, params.Q_attitude, params.Q_attitude, 0, 0;
  m.R = params.R * Eigen::Matrix2d::Identity();
  return m;
}

LqrRelaxedHoverController::LqrRelaxedHoverController(const LqrRelaxedHoverParams& params,
                                                     const vehicles::bebop2::Bebop2Params& onboard,
                                                     const ControllerContext& context)
    : params_(params),
      vehicle_(onboard.vehicle),
      model_(linearise_relaxed_hover(params, onboard)),
      riccati_(solve_continuous_riccati(model_.A, model_.B, model_.Q, model_.R)),
      gain_(riccati_.K),
      pair_(remaining_pair(onboard.faults)),
      command_index_(rotor_command_indices(context)),
      navigation_(params.estimator, context, onboard.vehicle.gravity),
      guidance_(params.outer, onboard.vehicle.gravity, context) {}

std::vector<DiagnosticOutput> LqrRelaxedHoverController::diagnostic_outputs() const {
  return {{"h1", ""}, {"h2", ""}};
}

void LqrRelaxedHoverController::diagnostics(std::span<double> values) const {
  values[0] = h1_;
  values[1] = h2_;
}

void LqrRelaxedHoverController::step(const ControllerInput& input, std::span<double> command) {
  const NavigationState& nav = navigation_.update(input);
  const auto& v = vehicle_;
  const Eigen::Vector3d h = guidance_.step(input, nav);
  const Eigen::Vector3d& reference = guidance_.reference();
  h1_ = h.x();
  h2_ = h.y();
  const double f_a = v.thrust_coefficient * nav.rotor_speeds[pair_[0]] * nav.rotor_speeds[pair_[0]];
  const double f_b = v.thrust_coefficient * nav.rotor_speeds[pair_[1]] * nav.rotor_speeds[pair_[1]];
  const double mean = 0.5 * (f_a + f_b);
  Eigen::Matrix<double, 6, 1> x;
  x << nav.rates.x(), nav.rates.y(), h.x(), h.y(), f_a - mean, f_b - mean;
  const double nu =
      -params_.k_zp * (nav.position.z() - reference.z()) - params_.k_zd * nav.velocity.z();
  // Past 84 deg of tilt the collective would grow without bound; the envelope ends the run there.
  const double R33 = std::max(nav.attitude(2, 2), 0.1);
  const double collective = v.mass * (v.gravity - nu) / R33;
  const Eigen::Vector2d thrust = Eigen::Vector2d::Constant(0.5 * collective) - gain_ * x;
  const auto& motor = v.motor;
  for (int i = 0; i < 4; ++i) command[command_index_[i]] = 0.0;
  for (int j = 0; j < 2; ++j) {
    const double omega = std::sqrt(std::max(thrust[j], 0.0) / v.thrust_coefficient);
    command[command_index_[pair_[j]]] = std::clamp(omega, motor.omega_min, motor.omega_max);
  }
}

}  // namespace indisim::controller::bebop2
