#include "controller/bebop2/indi_ftc.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace indisim::controller::bebop2 {
namespace {

using vehicles::bebop2::kPitchSign;
using vehicles::bebop2::kRollSign;
using vehicles::bebop2::kSpinSign;

const config::Spec kPositiveTime{.unit = "s", .min = 0, .min_open = true};

}  // namespace

std::string lost_rotors_text(const vehicles::bebop2::Bebop2Faults& faults) {
  std::string out = "[";
  for (std::size_t i = 0; i < faults.rotors_lost.size(); ++i) {
    out += (i ? ", " : "") + std::to_string(faults.rotors_lost[i] + 1);
  }
  return out + "]";
}

IndiFtcParams load_indi_ftc_params(const config::ParamReader& block) {
  IndiFtcParams p;
  const std::string mode =
      block.text("mode",
                 "flight mode: from the configured fault, or two_opposing (eqs. (25)-(45)), single "
                 "or nominal (must fit the fault)",
                 "from_fault", {"from_fault", "two_opposing", "single", "nominal"});
  if (mode == "two_opposing") p.mode = FlightMode::two_opposing;
  if (mode == "single") p.mode = FlightMode::single;
  if (mode == "nominal") p.mode = FlightMode::nominal;
  // |chi| of eq. (33): a magnitude up to half a turn (chi = s_l |chi| carries the sign; seed 001
  // Fig. 12 flies 180 deg).
  p.chi =
      vehicles::bebop2::kDegree *
      block.real(
          "chi_deg",
          "|χ|, the angle of the controlled output h1 cos χ + h2 sin χ (seed 001 eq. (33)), deg",
          p.chi / vehicles::bebop2::kDegree,
          {.unit = "deg", .min = 0, .max = 180, .min_open = true});
  p.outer = load_position_loop_gains(block);
  p.k_ap = block.real("k_ap", "reduced-attitude gain k_ap of eq. (45) (seed 001 Table II), 1/s^2",
                      p.k_ap, {.unit = "1/s^2", .min = 0});
  p.k_ad = block.real("k_ad", "reduced-attitude damping k_ad of eq. (45) (Table II), 1/s", p.k_ad,
                      {.unit = "1/s", .min = 0});
  p.k_zp = block.real("k_zp", "altitude gain k_zp of eq. (45) (Table II), 1/s^2", p.k_zp,
                      {.unit = "1/s^2", .min = 0});
  p.k_zd = block.real("k_zd", "vertical-speed gain k_zd of eq. (45) (Table II), 1/s", p.k_zd,
                      {.unit = "1/s", .min = 0});
  p.k_psi_p = block.real(
      "k_psi_p",
      "heading gain k_psi_p of eq. (76) (nominal mode): r_ref per rad of heading error, 1/s",
      p.k_psi_p, {.unit = "1/s", .min = 0});
  p.k_psi_d = block.real(
      "k_psi_d",
      "heading-rate gain k_psi_d of eq. (76): r_ref per rad/s of heading rate, dimensionless",
      p.k_psi_d, {.unit = "-", .min = 0});
  p.k_r = block.real("k_r", "yaw-rate gain k_r: ν_4 per rad/s of yaw-rate error (eq. (76)), 1/s",
                     p.k_r, {.unit = "1/s", .min = 0});
  p.filter_time_constant_s = block.real(
      "filter_time_constant_s",
      "time constant of the first-order low-pass on the INDI feedback (seed 001 eq. (22)), s",
      p.filter_time_constant_s, kPositiveTime);
  p.estimator = load_estimator_params(block.child("estimator"));
  return p;
}

ControllerDescriptor<IndiFtcParams> indi_ftc_descriptor() {
  return {.type = "indi_ftc",
          .plant_model = "bebop2",
          .load = load_indi_ftc_params,
          .validate =
              [](const IndiFtcParams& params, const ControllerContext& context) {
                const auto faults = onboard_model(context).faults;
                const std::string fault = "plant.faults.rotors_lost = " + lost_rotors_text(faults);
                FlightMode mode = FlightMode::nominal;
                try {
                  mode = params.mode ? *params.mode : mode_for_fault(faults);
                } catch (const std::invalid_argument& error) {
                  throw KeyError("mode", std::string(error.what()) + "; " + fault);
                }
                if (mode == FlightMode::two_opposing && !faults.two_opposing()) {
                  throw KeyError("mode",
                                 "two_opposing needs two opposing rotors lost ([1, 3] or "
                                 "[2, 4]); " +
                                     fault);
                }
                if (mode == FlightMode::single && faults.rotors_lost.size() != 1) {
                  throw KeyError("mode", "single needs exactly one rotor lost; " + fault);
                }
              },
          .make = [](const IndiFtcParams& params,
                     const ControllerContext& context) -> std::unique_ptr<Controller> {
            return std::make_unique<IndiFtcController>(params, onboard_model(context), context);
          }};
}

std::array<std::size_t, kRotorCount> rotor_command_indices(const ControllerContext& context) {
  std::array<std::size_t, kRotorCount> out{};
  for (int i = 0; i < kRotorCount; ++i) {
    const std::string name = "omega" + std::to_string(i + 1);
    const auto found = context.actuators.find(name);
    if (!found) throw std::invalid_argument("needs the actuator '" + name + "'");
    out[i] = *found;
  }
  return out;
}

FlightMode mode_for_fault(const vehicles::bebop2::Bebop2Faults& faults) {
  if (faults.rotors_lost.empty()) return FlightMode::nominal;
  if (faults.rotors_lost.size() == 1) return FlightMode::single;
  if (faults.two_opposing()) return FlightMode::two_opposing;
  throw std::invalid_argument(
      "no flight mode for two adjacent rotors lost (seed 001 controls two opposing rotors lost, "
      "[1, 3] or [2, 4])");
}

const char* mode_name(FlightMode mode) {
  switch (mode) {
    case FlightMode::two_opposing:
      return "two_opposing";
    case FlightMode::single:
      return "single";
    case FlightMode::nominal:
      return "nominal";
  }
  return "";
}

IndiFtcController::IndiFtcController(const IndiFtcParams& params,
                                     const vehicles::bebop2::Bebop2Params& onboard,
                                     const ControllerContext& context)
    : params_(params),
      vehicle_(onboard.vehicle),
      fault_time_s_(onboard.faults.t_s),
      fault_mode_(params.mode ? *params.mode : mode_for_fault(onboard.faults)),
      lost_(onboard.faults.rotors_lost),
      period_s_(ns_to_seconds(context.period)),
      psi_ref_(context.references.find("psi")),
      command_index_(rotor_command_indices(context)),
      navigation_(params.estimator, context, onboard.vehicle.gravity),
      guidance_(params.outer, onboard.vehicle.gravity, context),
      u_filter_{FirstOrderLowPass(params.filter_time_constant_s, period_s_),
                FirstOrderLowPass(params.filter_time_constant_s, period_s_),
                FirstOrderLowPass(params.filter_time_constant_s, period_s_),
                FirstOrderLowPass(params.filter_time_constant_s, period_s_)},
      zdd_filter_(params.filter_time_constant_s, period_s_),
      r33_filter_(params.filter_time_constant_s, period_s_),
      h3_filter_(params.filter_time_constant_s, period_s_),
      output_rate_filter_{FirstOrderLowPass(params.filter_time_constant_s, period_s_),
                          FirstOrderLowPass(params.filter_time_constant_s, period_s_),
                          FirstOrderLowPass(params.filter_time_constant_s, period_s_)},
      output_rate_difference_{indi::BackwardDifference<double>(period_s_),
                              indi::BackwardDifference<double>(period_s_),
                              indi::BackwardDifference<double>(period_s_)} {
  if (fault_mode_ == FlightMode::two_opposing) {
    if (!onboard.faults.two_opposing()) {
      throw std::invalid_argument(
          "mode two_opposing needs plant.faults.rotors_lost to be two opposing rotors ([1, 3] or "
          "[2, 4])");
    }
    // Eqs. (25)-(26): rotors 1 and 3 remaining give s_l = 1, rotors 2 and 4 give s_l = -1.
    pair_ = onboard.faults.lost(0) ? std::array<int, 2>{1, 3} : std::array<int, 2>{0, 2};
    s_l_ = pair_[0] == 0 ? 1.0 : -1.0;
  } else if (fault_mode_ == FlightMode::single && lost_.size() != 1) {
    throw std::invalid_argument("mode single needs exactly one rotor in plant.faults.rotors_lost");
  }
  chi_ = s_l_ * params_.chi;  // eq. (33)
  const auto& v = vehicle_;
  G_p_ = v.thrust_coefficient * v.arm_y() / v.inertia.x();  // eq. (30) with the arm b
  G_q_ = v.thrust_coefficient * v.arm_x() / v.inertia.y();
  G_r_ = v.drag_thrust_ratio * v.thrust_coefficient / v.inertia.z();
}

FlightMode IndiFtcController::mode_at(double t_s) const {
  return t_s < fault_time_s_ ? FlightMode::nominal : fault_mode_;
}

std::vector<DiagnosticOutput> IndiFtcController::diagnostic_outputs() const {
  return {{"eta1", ""}, {"y2", ""}};
}

void IndiFtcController::diagnostics(std::span<double> values) const {
  values[0] = eta1_;
  values[1] = y2_;
}

void IndiFtcController::step(const ControllerInput& input, std::span<double> command) {
  const NavigationState& nav = navigation_.update(input);
  const FlightMode mode = mode_at(ns_to_seconds(input.t));
  const auto& v = vehicle_;
  const Eigen::Vector3d h = guidance_.step(input, nav);
  const Eigen::Vector3d& reference = guidance_.reference();
  const double p = nav.rates.x(), q = nav.rates.y(), r = nav.rates.z();

  // Eq. (22): the same filter on the rotor inputs and on everything the increments compare.
  Eigen::Vector4d u_f;
  for (int i = 0; i < kRotorCount; ++i) {
    u_f[i] = u_filter_[i].step(nav.rotor_speeds[i] * nav.rotor_speeds[i]);
  }
  const double R33 = nav.attitude(2, 2);
  const double zdd_f =
      zdd_filter_.step((nav.attitude * nav.specific_force).z() + v.gravity);  // eq. (41)
  const double R33_f = r33_filter_.step(R33);
  const double h3_f = h3_filter_.step(h.z());

  // Output rates from eq. (8) with lambda = 0 and their filtered backward differences.
  std::array<double, 3> rate{};
  double y2 = 0, y3 = 0;
  if (mode == FlightMode::two_opposing) {
    const double c = std::cos(chi_), s = std::sin(chi_);
    y2 = h.x() * c + h.y() * s;                                            // eq. (32)
    rate[0] = c * (-h.z() * q + h.y() * r) + s * (h.z() * p - h.x() * r);  // eq. (42)
    eta1_ = -h.x() * s + h.y() * c;                                        // eq. (48)
  } else {
    y2 = h.x();  // eq. (63) with n = [0, 0, -1]
    y3 = h.y();  // eq. (64)
    rate[0] = -h.z() * q + h.y() * r;
    rate[1] = h.z() * p - h.x() * r;
    rate[2] = r;
    eta1_ = std::nan("");
  }
  y2_ = y2;
  // A new mode has other outputs: their filters start afresh, and the first sample is pushed
  // twice, x(t_-1) = x(t_0), so there is no difference across the switch (as at step 0).
  const bool new_mode = previous_mode_ != mode;
  if (new_mode) {
    for (auto& filter : output_rate_filter_) {
      filter = FirstOrderLowPass(params_.filter_time_constant_s, period_s_);
    }
  }
  std::array<double, 3> rate_dd{};
  for (std::size_t i = 0; i < 3; ++i) {
    const double filtered = output_rate_filter_[i].step(rate[i]);
    if (new_mode) output_rate_difference_[i].push(filtered);
    rate_dd[i] = output_rate_difference_[i].update(filtered);  // the filtered y_dd
  }
  previous_mode_ = mode;

  // Pseudo-inputs, eqs. (45), (72), (76).
  Eigen::Vector4d nu;
  nu[0] = -params_.k_zp * (nav.position.z() - reference.z()) - params_.k_zd * nav.velocity.z();
  nu[1] = -params_.k_ap * y2 - params_.k_ad * rate[0];
  nu[2] = -params_.k_ap * y3 - params_.k_ad * rate[1];
  const double psi_ref = psi_ref_ ? input.reference[*psi_ref_] : 0.0;
  const double heading_error = std::remainder(nav.heading - psi_ref, 2.0 * std::numbers::pi);
  // psi' = (q sin(phi) + r cos(phi)) / cos(theta), with R32 = cos(theta) sin(phi), R33 = cos(theta)
  // cos(phi).
  const double R32 = nav.attitude(2, 1);
  const double heading_rate = (q * R32 + r * R33) / (R32 * R32 + R33 * R33);
  const double r_ref = -params_.k_psi_p * heading_error - params_.k_psi_d * heading_rate;
  nu[3] = params_.k_r * (r_ref - r);
  const Eigen::Vector4d ydd(zdd_f, rate_dd[0], rate_dd[1], rate_dd[2]);

  Eigen::Vector4d u = Eigen::Vector4d::Zero();
  const double B1 = -v.thrust_coefficient * R33_f / v.mass;  // eq. (36)
  if (mode == FlightMode::two_opposing) {
    // Eq. (37) and the inverse of eq. (39): [B1 B1; B2 -B2].
    const double B2 = s_l_ * h3_f * (G_p_ * std::sin(chi_) - G_q_ * std::cos(chi_));
    const double sum = (nu[0] - ydd[0]) / B1;
    const double difference = (nu[1] - ydd[1]) / B2;
    u[pair_[0]] = u_f[pair_[0]] + 0.5 * (sum + difference);
    u[pair_[1]] = u_f[pair_[1]] + 0.5 * (sum - difference);
    B1_ = B1;
    B2_ = B2;
  } else {
    // Eq. (74) per rotor (and the yaw row of the nominal mode), over the working rotors.
    Eigen::Matrix4d B = Eigen::Matrix4d::Zero();
    for (int i = 0; i < kRotorCount; ++i) {
      B.col(i) << B1, -h3_f * kPitchSign[i] * G_q_, h3_f * kRollSign[i] * G_p_,
          -kSpinSign[i] * G_r_;
    }
    const Eigen::Vector4d delta = nu - ydd;
    if (mode == FlightMode::single) {
      Eigen::Matrix3d B3;
      std::array<int, 3> working{};
      int column = 0;
      for (int i = 0; i < kRotorCount; ++i) {
        if (i != lost_.front()) working[column++] = i;
      }
      for (int j = 0; j < 3; ++j) B3.col(j) = B.col(working[j]).head<3>();
      const Eigen::Vector3d increment = B3.partialPivLu().solve(delta.head<3>());
      for (int j = 0; j < 3; ++j) u[working[j]] = u_f[working[j]] + increment[j];
    } else {
      u = u_f + B.partialPivLu().solve(delta);
    }
  }

  const auto& motor = v.motor;
  for (int i = 0; i < kRotorCount; ++i) {
    const bool lost =
        mode != FlightMode::nominal && std::find(lost_.begin(), lost_.end(), i) != lost_.end();
    const double bounded =
        std::clamp(u[i], motor.omega_min * motor.omega_min, motor.omega_max * motor.omega_max);
    command[command_index_[i]] = lost ? 0.0 : std::sqrt(bounded);
  }
}

}  // namespace indisim::controller::bebop2
