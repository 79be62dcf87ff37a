#include "plant/evtol/evtol_model.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plant/body_disturbances.hpp"
#include "plant/plant_registry.hpp"
#include "vehicles/atmosphere.hpp"

namespace indisim::plant::evtol {
namespace {

using vehicles::evtol::kDegree;
using vehicles::evtol::kSectionCount;
using vehicles::evtol::kSectionNames;
using vehicles::evtol::polynomial_value;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;

constexpr double kRadToDeg = 1.0 / kDegree;

// Order of the truth signals, as vehicles::evtol::truth_signals() lists them.
// clang-format off
enum TruthIndex : int {
  kTruthP = 0, kTruthQ, kTruthR, kTruthPhi, kTruthTheta, kTruthPsi, kTruthV, kTruthAlpha,
  kTruthBeta, kTruthAx, kTruthAy, kTruthAz, kTruthX, kTruthY, kTruthZ, kTruthVx, kTruthVy,
  kTruthVz, kTruthH, kTruthUBody, kTruthVBody, kTruthWBody, kTruthGamma, kTruthThrust,
  kTruthTilt = kTruthThrust + kSectionCount, kTruthSaturated = kTruthTilt + kSectionCount,
  kTruthSize
};
// clang-format on

/// Body -> NED rotation of the z-y-x Euler angles.
Eigen::Matrix3d body_to_earth(double phi, double theta, double psi) {
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double ct = std::cos(theta), st = std::sin(theta);
  const double cp = std::cos(psi), sp = std::sin(psi);
  Eigen::Matrix3d rotation;
  rotation << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
      ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,          //
      -st, sf * ct, cf * ct;
  return rotation;
}

/// One second-order actuator of section 2.5 and Table 4 with a continuous right-hand side (an
/// explicit Runge-Kutta method then never slides along a switching surface): the state is the
/// position x and the rate demand v of w^2 / (s^2 + 2 zeta w s + w^2) driven by the command clipped
/// to [low, high]; the position moves at v clipped to the rate limit. Returns whether the actuator
/// is saturated: command outside [low, high], rate demand beyond the rate limit, or position
/// outside the range (where the delivered position is clipped, see delivered()).
bool actuator_rates(double command, double position, double rate, double low, double high,
                    const vehicles::evtol::SecondOrderActuator& actuator, double& position_dot,
                    double& rate_dot) {
  const double w = actuator.natural_frequency;
  const double target = std::clamp(command, low, high);
  rate_dot = w * w * (target - position) - 2.0 * actuator.damping_ratio * w * rate;
  position_dot = std::clamp(rate, -actuator.rate_limit, actuator.rate_limit);
  return command < low || command > high || std::abs(rate) > actuator.rate_limit ||
         position < low || position > high;
}

/// The position an actuator delivers: its state clipped to the range (a critically damped actuator
/// started with a rate towards a limit can pass it by a little).
double delivered(double position, double low, double high) {
  return std::clamp(position, low, high);
}

}  // namespace

struct EvtolModel::Evaluation {
  StateVector xdot;
  EvtolLoads loads;
  Eigen::Matrix3d body_to_earth;
  Eigen::Vector3d specific_force;  // m/s^2, body
  double airspeed = 0;             // m/s
  double alpha = 0;                // rad
  double beta = 0;                 // rad
  int saturated = 0;
};

EvtolModel::EvtolModel(const EvtolParams& params, const Disturbances* disturbances)
    : params_(params),
      disturbances_(disturbances),
      hover_areas_(vehicles::evtol::hover_drag_areas(params.geometry)),
      actuator_layout_(vehicles::evtol::actuator_signals()),
      truth_layout_(vehicles::evtol::truth_signals()) {
  // Hover trim: every tilt at 90 deg, so each section pushes T_i straight up at r_i with EDF
  // torque -C_Q td_i T_i about z. Total thrust = weight, and no roll, pitch or yaw moment:
  // [1; -y_i; x_i; -C_Q td_i] T = [m g; 0; 0; 0] (minimum-norm solution if the rows are dependent).
  Eigen::Matrix4d balance;
  for (int i = 0; i < kSectionCount; ++i) {
    const auto& section = params_.sections[i];
    balance.col(i) << 1.0, -section.position.y(), section.position.x(),
        -params_.CQ * section.turn_direction;
  }
  const Eigen::Vector4d demand(params_.mass.mass * params_.gravity, 0, 0, 0);
  const Eigen::Vector4d thrust =
      balance.jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV).solve(demand);
  if ((balance * thrust - demand).norm() > 1e-9 * demand.norm()) {
    throw std::runtime_error("eVTOL hover trim: the sections cannot balance weight and moments");
  }
  trim_state_ = Eigen::VectorXd::Zero(kStateSize);
  trim_state_[kDown] = -params_.trim_altitude;
  trim_command_ = Eigen::VectorXd::Zero(kCommandSize);
  for (int i = 0; i < kSectionCount; ++i) {
    const auto& section = params_.sections[i];
    const double hover_tilt = 90 * kDegree;
    if (thrust[i] < 0 || thrust[i] > section.thrust_max) {
      throw std::runtime_error("eVTOL hover trim needs T_" + std::string(kSectionNames[i]) + " = " +
                               std::to_string(thrust[i]) + " N, outside [0, thrust_max_N]");
    }
    if (hover_tilt < section.tilt_min || hover_tilt > section.tilt_max) {
      throw std::runtime_error("eVTOL hover trim needs tilt_" + std::string(kSectionNames[i]) +
                               " = 90 deg, outside its tilt range");
    }
    trim_state_[kThrust + i] = thrust[i];
    trim_state_[kTilt + i] = hover_tilt;
    trim_command_[kCmdThrust + i] = thrust[i];
    trim_command_[kCmdTilt + i] = hover_tilt;
  }
}

void EvtolModel::section_loads(int section, double thrust, double tilt, Eigen::Vector3d& force,
                               Eigen::Vector3d& moment) const {
  const auto& s = params_.sections[section];
  // Eq. (7): the thrust along the fan axis, tilted by d about body y; eq. (8): the EDF torque
  // along the same axis with the turn direction, plus the lever arm.
  const Eigen::Vector3d axis(std::cos(tilt), 0.0, -std::sin(tilt));
  force = thrust * axis;
  moment = params_.CQ * thrust * s.turn_direction * axis + s.position.cross(force);
}

void EvtolModel::evaluate(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                          const Eigen::Ref<const Eigen::VectorXd>& command, bool with_disturbances,
                          Evaluation& out) const {
  const double mass = params_.mass.mass;
  const Eigen::Vector3d velocity = x.segment<3>(kU);
  const Eigen::Vector3d omega = x.segment<3>(kP);
  const double phi = x[kPhi], theta = x[kTheta];
  out.body_to_earth = body_to_earth(phi, theta, x[kPsi]);
  const double altitude = -x[kDown];

  const BodyDisturbances disturbance =
      body_disturbances(with_disturbances ? disturbances_ : nullptr, t_s, out.body_to_earth);

  // Aerodynamics see the velocity and rates relative to the air mass.
  const Eigen::Vector3d air_velocity = disturbance.air_velocity(velocity);
  const Eigen::Vector3d air_rates = omega - disturbance.gust_rates;
  const double airspeed = air_velocity.norm();
  out.airspeed = airspeed;
  out.alpha = std::atan2(air_velocity.z(), air_velocity.x());
  out.beta = airspeed > 0 ? std::asin(std::clamp(air_velocity.y() / airspeed, -1.0, 1.0)) : 0.0;
  const vehicles::AtmosphereState air = vehicles::isa_state(altitude);
  const double density = air.density_kg_m3;

  // Eq. (5): the blend on the body x velocity.
  const auto& blend = params_.blend;
  const double u_air = air_velocity.x();
  const double k = std::clamp((blend.u_end - u_air) / (blend.u_end - blend.u_start), 0.0, 1.0);
  EvtolLoads& loads = out.loads;
  loads.blend = k;

  // Eq. (4): resistance around hover.
  const Eigen::Vector3d hover_force =
      -0.5 * density *
      Eigen::Vector3d(
          air_velocity.x() * std::abs(air_velocity.x()) * hover_areas_.x() * params_.hover.Cd_x,
          air_velocity.y() * std::abs(air_velocity.y()) * hover_areas_.y() * params_.hover.Cd_y,
          air_velocity.z() * std::abs(air_velocity.z()) * hover_areas_.z() * params_.hover.Cd_z);
  loads.aero_force = k * hover_force;
  loads.aero_moment.setZero();
  if (k < 1.0) {
    // Eqs. (1)-(2) with the Fig. 3 fits: alpha, beta and the rates in degrees (u > u_start > 0,
    // so V > 0 here).
    const auto& aero = params_.forward;
    const auto& geometry = params_.geometry;
    const double alpha_deg = out.alpha * kRadToDeg;
    const double beta_deg = out.beta * kRadToDeg;
    const double p_deg = air_rates.x() * kRadToDeg;
    const double q_deg = air_rates.y() * kRadToDeg;
    const double r_deg = air_rates.z() * kRadToDeg;
    const double mach = airspeed / air.speed_of_sound_m_s;
    const double lateral_scale = geometry.span / (2.0 * airspeed);        // s
    const double longitudinal_scale = geometry.chord / (2.0 * airspeed);  // s
    const double CD = aero.CD0 + aero.CD_M * mach + aero.CD_alpha2 * alpha_deg * alpha_deg +
                      aero.CD_M2 * mach * mach;
    const double CY = polynomial_value(aero.CY_beta, alpha_deg) * beta_deg +
                      polynomial_value(aero.CY_p, alpha_deg) * p_deg * lateral_scale;
    const double CL = polynomial_value(aero.CL, alpha_deg) +
                      polynomial_value(aero.CL_q, alpha_deg) * q_deg * longitudinal_scale;
    const double Cl = polynomial_value(aero.Cl_beta, alpha_deg) * beta_deg +
                      (polynomial_value(aero.Cl_p, alpha_deg) * p_deg +
                       polynomial_value(aero.Cl_r, alpha_deg) * r_deg) *
                          lateral_scale;
    const double Cm = polynomial_value(aero.Cm, alpha_deg) +
                      polynomial_value(aero.Cm_q, alpha_deg) * q_deg * longitudinal_scale;
    const double Cn = polynomial_value(aero.Cn_beta, alpha_deg) * beta_deg +
                      (polynomial_value(aero.Cn_p, alpha_deg) * p_deg +
                       polynomial_value(aero.Cn_r, alpha_deg) * r_deg) *
                          lateral_scale;
    const double pressure_area = 0.5 * density * airspeed * airspeed * geometry.wing_area;
    const Eigen::Vector3d forward_force(-pressure_area * CD, pressure_area * CY,
                                        -pressure_area * CL);
    const Eigen::Vector3d forward_moment(pressure_area * Cl * geometry.span,
                                         pressure_area * Cm * geometry.chord,
                                         pressure_area * Cn * geometry.span);
    loads.aero_force += (1.0 - k) * forward_force;
    loads.aero_moment = (1.0 - k) * forward_moment;
  }

  // Eq. (9): the four sections, and the actuator dynamics.
  StateVector& xdot = out.xdot;
  loads.propulsion_force.setZero();
  loads.propulsion_moment.setZero();
  out.saturated = 0;
  for (int i = 0; i < kSectionCount; ++i) {
    const auto& section = params_.sections[i];
    Eigen::Vector3d force, moment;
    section_loads(i, delivered(x[kThrust + i], 0.0, section.thrust_max),
                  delivered(x[kTilt + i], section.tilt_min, section.tilt_max), force, moment);
    loads.propulsion_force += force;
    loads.propulsion_moment += moment;
    out.saturated += actuator_rates(command[kCmdThrust + i], x[kThrust + i], x[kThrustRate + i],
                                    0.0, section.thrust_max, params_.thrust_actuator,
                                    xdot[kThrust + i], xdot[kThrustRate + i]);
    out.saturated += actuator_rates(command[kCmdTilt + i], x[kTilt + i], x[kTiltRate + i],
                                    section.tilt_min, section.tilt_max, params_.tilt_actuator,
                                    xdot[kTilt + i], xdot[kTiltRate + i]);
  }

  // Eqs. (10)-(11).
  const double g = params_.gravity;
  const Eigen::Vector3d gravity_body(-g * std::sin(theta), g * std::sin(phi) * std::cos(theta),
                                     g * std::cos(phi) * std::cos(theta));
  out.specific_force = (loads.aero_force + loads.propulsion_force + disturbance.force) / mass;
  xdot.segment<3>(kU) = out.specific_force + gravity_body - omega.cross(velocity);
  const Eigen::Vector3d inertia(params_.mass.Ixx, params_.mass.Iyy, params_.mass.Izz);
  const Eigen::Vector3d moment = loads.aero_moment + loads.propulsion_moment + disturbance.moment;
  xdot.segment<3>(kP) = (moment - omega.cross(inertia.cwiseProduct(omega))).cwiseQuotient(inertia);
  const double p = omega.x(), q = omega.y(), r = omega.z();
  const double lateral_rate = q * std::sin(phi) + r * std::cos(phi);
  xdot[kPhi] = p + lateral_rate * std::tan(theta);
  xdot[kTheta] = q * std::cos(phi) - r * std::sin(phi);
  xdot[kPsi] = lateral_rate / std::cos(theta);
  xdot.segment<3>(kNorth) = out.body_to_earth * velocity;
}

void EvtolModel::derivatives(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                             const Eigen::Ref<const Eigen::VectorXd>& command,
                             Eigen::Ref<Eigen::VectorXd> xdot) const {
  Evaluation evaluation;
  evaluate(t_s, x, command, true, evaluation);
  xdot = evaluation.xdot;
}

void EvtolModel::outputs(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                         const Eigen::Ref<const Eigen::VectorXd>& command,
                         Eigen::Ref<Eigen::VectorXd> y) const {
  Evaluation evaluation;
  evaluate(t_s, x, command, true, evaluation);
  const Eigen::Vector3d ground_velocity = evaluation.body_to_earth * x.segment<3>(kU);
  y[kTruthP] = x[kP];
  y[kTruthQ] = x[kQ];
  y[kTruthR] = x[kR];
  y[kTruthPhi] = x[kPhi];
  y[kTruthTheta] = x[kTheta];
  y[kTruthPsi] = x[kPsi];
  y[kTruthV] = evaluation.airspeed;
  y[kTruthAlpha] = evaluation.alpha;
  y[kTruthBeta] = evaluation.beta;
  y.segment<3>(kTruthAx) = evaluation.specific_force;
  y.segment<3>(kTruthX) = x.segment<3>(kNorth);
  y.segment<3>(kTruthVx) = ground_velocity;
  y[kTruthH] = -x[kDown];
  y.segment<3>(kTruthUBody) = x.segment<3>(kU);
  y[kTruthGamma] = std::atan2(-ground_velocity.z(), ground_velocity.head<2>().norm());
  for (int i = 0; i < kSectionCount; ++i) {
    const auto& section = params_.sections[i];
    y[kTruthThrust + i] = delivered(x[kThrust + i], 0.0, section.thrust_max);
    y[kTruthTilt + i] = delivered(x[kTilt + i], section.tilt_min, section.tilt_max);
  }
  y[kTruthSaturated] = evaluation.saturated;
}

std::optional<std::string> EvtolModel::envelope_violation(
    const Eigen::Ref<const Eigen::VectorXd>& y) const {
  const auto& envelope = params_.envelope;
  auto outside = [](const char* name, double value, const char* limit, double bound) {
    return std::string(name) + " = " + std::to_string(value) + " beyond " + limit + " " +
           std::to_string(bound);
  };
  if (std::abs(y[kTruthPhi]) > envelope.phi_max)
    return outside("phi", y[kTruthPhi], "+-", envelope.phi_max);
  if (std::abs(y[kTruthTheta]) > envelope.theta_max)
    return outside("theta", y[kTruthTheta], "+-", envelope.theta_max);
  if (y[kTruthH] < envelope.h_min) return outside("h", y[kTruthH], "h_min", envelope.h_min);
  if (y[kTruthV] > envelope.V_max) return outside("V", y[kTruthV], "V_max", envelope.V_max);
  return std::nullopt;
}

EvtolLoads EvtolModel::loads(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  Evaluation evaluation;
  evaluate(0.0, x, trim_command_, false, evaluation);
  return evaluation.loads;
}

RegisteredModel model() {
  return ModelDescriptor<EvtolParams>{
      .name = "evtol",
      .load = vehicles::evtol::load_evtol_params,
      .make = [](const EvtolParams& params,
                 const Disturbances* disturbances) -> std::unique_ptr<PlantModel> {
        return std::make_unique<EvtolModel>(params, disturbances);
      },
      // The commands jump every period, as the Citation's do: Dormand-Prince keeps its step.
      .integrator_defaults =
          IntegratorParams{IntegrationMethod::dormand_prince, 1e-8, 1e-10, 0, 100000}};
}

}  // namespace indisim::plant::evtol
