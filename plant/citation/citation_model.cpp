#include "plant/citation/citation_model.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "plant/body_disturbances.hpp"
#include "plant/plant_registry.hpp"

namespace indisim::plant::citation {

using vehicles::citation::CitationActuators;
using vehicles::citation::CitationAeroDerivatives;
using vehicles::citation::CitationEnvelope;
using vehicles::citation::CitationGeometry;
using vehicles::citation::CitationThrust;

namespace {

using StateVector = Eigen::Matrix<double, kStateSize, 1>;

// Order of the truth signals (docs/reference/scenarios.md "Signal names"), as
// vehicles::citation::truth_signals() lists them.
// clang-format off
enum TruthIndex : int {
  kTruthP = 0, kTruthQ, kTruthR, kTruthPhi, kTruthTheta, kTruthPsi, kTruthV, kTruthAlpha,
  kTruthBeta, kTruthAx, kTruthAy, kTruthAz, kTruthNy, kTruthX, kTruthY, kTruthZ, kTruthVx,
  kTruthVy, kTruthVz, kTruthDeltaA, kTruthDeltaE, kTruthDeltaR, kTruthThrust, kTruthH
};
// clang-format on

// Pulls |q| back to 1 at this rate (1/s); the term is zero on the exact solution, so it only
// removes the integrator's drift off the unit sphere.
constexpr double kQuaternionNormGain = 1.0;
// The stability-derivative model has no meaning near zero airspeed; this floor (m/s) only keeps the
// numbers finite so that the envelope check, not a NaN, ends such a run.
constexpr double kMinAirspeed = 1.0;

constexpr int kTrimMaxIterations = 50;
constexpr double kTrimTolerance = 1e-10;  // m/s^2 and rad/s^2, infinity norm of the residual

/// Rate of the angle of attack (rad/s) produced by the air-relative acceleration (m/s^2).
double alpha_rate(const Eigen::Vector3d& air_velocity, const Eigen::Vector3d& acceleration) {
  const double u = air_velocity.x();
  const double w = air_velocity.z();
  return (u * acceleration.z() - w * acceleration.x()) / (u * u + w * w);
}

/// Euler angles phi, theta, psi (rad, z-y-x sequence) of a unit quaternion body -> NED.
Eigen::Vector3d euler_angles(const Eigen::Quaterniond& q) {
  const double sin_theta = std::clamp(2.0 * (q.w() * q.y() - q.z() * q.x()), -1.0, 1.0);
  return {std::atan2(2.0 * (q.w() * q.x() + q.y() * q.z()),
                     1.0 - 2.0 * (q.x() * q.x() + q.y() * q.y())),
          std::asin(sin_theta),
          std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()),
                     1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()))};
}

Eigen::Quaterniond quaternion_from_euler(double phi, double theta, double psi) {
  return Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX());
}

/// First-order actuator with position and rate limits: the command is clipped to the travel, the
/// rate to the rate limit.
double surface_rate(double command, double position, double bandwidth,
                    const SurfaceLimits& limits) {
  const double target = std::clamp(command, limits.min, limits.max);
  return std::clamp(bandwidth * (target - position), -limits.rate_max, limits.rate_max);
}

}  // namespace

struct CitationModel::Evaluation {
  StateVector xdot;
  Eigen::Matrix3d body_to_earth;
  Eigen::Quaterniond unit_attitude;  // body -> NED
  Eigen::Vector3d specific_force;    // m/s^2, body
  Eigen::Vector3d earth_velocity;    // m/s, NED, ground-relative
  double airspeed = 0;               // m/s
  double alpha = 0;                  // rad
  double beta = 0;                   // rad
  Eigen::Vector3d surfaces;          // rad, the surface positions acting on the aerodynamics
};

CitationModel::CitationModel(const CitationParams& params, const Disturbances* disturbances)
    : params_(params),
      disturbances_(disturbances),
      active_disturbances_(disturbances != nullptr && disturbances->any() ? disturbances : nullptr),
      inertia_(inertia_matrix(params.mass)),
      inverse_inertia_(inertia_.inverse()),
      actuator_layout_(vehicles::citation::actuator_signals()),
      truth_layout_(vehicles::citation::truth_signals()) {
  trim_ = trim_level_flight(params_.trim.airspeed, params_.trim.altitude);
  std::ostringstream problem;
  if (!trim_.converged) {
    problem << "did not converge in " << trim_.iterations << " iterations (residual "
            << trim_.residual_accelerations.lpNorm<Eigen::Infinity>() << ")";
  } else if (trim_.delta_e < params_.actuators.delta_e.min ||
             trim_.delta_e > params_.actuators.delta_e.max) {
    problem << "needs delta_e = " << trim_.delta_e << " rad, outside the elevator travel";
  } else if (trim_.thrust < params_.thrust.min || trim_.thrust > params_.thrust.max) {
    problem << "needs thrust = " << trim_.thrust << " N, outside [thrust.min_N, thrust.max_N]";
  } else if (trim_.alpha < params_.envelope.alpha_min || trim_.alpha > params_.envelope.alpha_max) {
    problem << "needs alpha = " << trim_.alpha << " rad, outside the envelope";
  }
  if (!problem.str().empty()) {
    throw std::runtime_error("Citation trim at V = " + std::to_string(params_.trim.airspeed) +
                             " m/s, h = " + std::to_string(params_.trim.altitude) + " m " +
                             problem.str());
  }
}

void CitationModel::evaluate(double t_s, const StateVector& x, const Eigen::Vector3d& command,
                             bool with_disturbances, bool state_derivative, Evaluation& out) const {
  const CitationGeometry& geometry = params_.geometry;
  const CitationAeroDerivatives& aero = params_.aero;
  const double mass = params_.mass.mass;

  const Eigen::Vector3d velocity = x.segment<3>(kU);
  const Eigen::Vector3d omega = x.segment<3>(kP);
  const CitationActuators& actuators = params_.actuators;
  // An ideal actuator has no state of its own: the surface is the clipped command (the surface
  // states then stay at their initial values and have zero derivative).
  const Eigen::Vector3d surfaces =
      actuators.ideal
          ? Eigen::Vector3d(
                std::clamp(command[kCmdDeltaA], actuators.delta_a.min, actuators.delta_a.max),
                std::clamp(command[kCmdDeltaE], actuators.delta_e.min, actuators.delta_e.max),
                std::clamp(command[kCmdDeltaR], actuators.delta_r.min, actuators.delta_r.max))
          : Eigen::Vector3d(x.segment<3>(kDeltaA));
  out.surfaces = surfaces;
  const Eigen::Quaterniond attitude(x[kQuatW], x[kQuatX], x[kQuatY], x[kQuatZ]);
  const Eigen::Quaterniond unit_attitude = attitude.normalized();
  out.unit_attitude = unit_attitude;
  out.body_to_earth = unit_attitude.toRotationMatrix();
  const double altitude = -x[kDown];

  const BodyDisturbances disturbance =
      body_disturbances(with_disturbances ? active_disturbances_ : nullptr, t_s, out.body_to_earth);

  // Everything aerodynamic sees the velocity and rates relative to the air mass.
  const Eigen::Vector3d air_velocity = disturbance.air_velocity(velocity);
  const Eigen::Vector3d air_rates = omega - disturbance.gust_rates;
  const double airspeed = std::max(air_velocity.norm(), kMinAirspeed);
  const double alpha = std::atan2(air_velocity.z(), air_velocity.x());
  const double beta = std::asin(std::clamp(air_velocity.y() / airspeed, -1.0, 1.0));
  out.airspeed = airspeed;
  out.alpha = alpha;
  out.beta = beta;

  const double dynamic_pressure_area = 0.5 * vehicles::isa_density(altitude, params_.atmosphere) *
                                       airspeed * airspeed * geometry.wing_area;
  const double p_hat = air_rates.x() * geometry.span / (2.0 * airspeed);
  const double q_hat = air_rates.y() * geometry.chord / airspeed;
  const double r_hat = air_rates.z() * geometry.span / (2.0 * airspeed);
  const double alpha_dot_scale = geometry.chord / airspeed;  // s: alpha_dot c / V is dimensionless
  const double d_alpha = alpha - aero.alpha0;
  const double d_elevator = surfaces[1] - aero.delta_e0;
  const double aileron = surfaces[0];
  const double rudder = surfaces[2];

  // Coefficients without the alpha_dot terms (DASMAT derivatives; form in citation_params.hpp).
  const double CL =
      aero.CL0 + aero.CL_alpha * d_alpha + aero.CL_q * q_hat + aero.CL_delta_e * d_elevator;
  const double CD = aero.CD0 + aero.CD_alpha * d_alpha + aero.CD_delta_e * d_elevator;
  const double Cm =
      aero.Cm0 + aero.Cm_alpha * d_alpha + aero.Cm_q * q_hat + aero.Cm_delta_e * d_elevator;
  const double CY = aero.CY_beta * beta + aero.CY_p * p_hat + aero.CY_r * r_hat +
                    aero.CY_delta_a * aileron + aero.CY_delta_r * rudder;
  const double Cl = aero.Cl_beta * beta + aero.Cl_p * p_hat + aero.Cl_r * r_hat +
                    aero.Cl_delta_a * aileron + aero.Cl_delta_r * rudder;
  const double Cn = aero.Cn_beta * beta + aero.Cn_p * p_hat + aero.Cn_r * r_hat +
                    aero.Cn_delta_a * aileron + aero.Cn_delta_r * rudder;

  // Lift along -z and drag along -x of the stability axes, rotated by alpha into body axes.
  const double cos_alpha = std::cos(alpha);
  const double sin_alpha = std::sin(alpha);
  const Eigen::Vector3d aero_force(dynamic_pressure_area * (-CD * cos_alpha + CL * sin_alpha),
                                   dynamic_pressure_area * CY,
                                   dynamic_pressure_area * (-CD * sin_alpha - CL * cos_alpha));
  const Eigen::Vector3d lift_force_per_alpha_dot = dynamic_pressure_area * aero.CL_alpha_dot *
                                                   alpha_dot_scale *
                                                   Eigen::Vector3d(sin_alpha, 0, -cos_alpha);
  const Eigen::Vector3d gravity_body =
      out.body_to_earth.transpose() * Eigen::Vector3d(0, 0, params_.atmosphere.g0);
  const Eigen::Vector3d thrust_force(x[kThrust], 0, 0);

  // m (v_dot + omega x v) = F. The lift depends on alpha_dot and alpha_dot on v_dot: both are
  // affine, so alpha_dot = alpha_dot_0 / (1 - d alpha_dot / d alpha_dot) exactly. The air-relative
  // acceleration adds omega x wind_body, the rate of the constant earth wind seen in the rotating
  // body axes.
  const Eigen::Vector3d specific_force_static =
      (aero_force + thrust_force + disturbance.force) / mass;
  const Eigen::Vector3d acceleration_static =
      specific_force_static + gravity_body - omega.cross(velocity);
  const Eigen::Vector3d acceleration_per_alpha_dot = lift_force_per_alpha_dot / mass;
  const double alpha_dot =
      alpha_rate(air_velocity, acceleration_static + omega.cross(disturbance.wind_body)) /
      (1.0 - alpha_rate(air_velocity, acceleration_per_alpha_dot));
  out.specific_force = specific_force_static + alpha_dot * acceleration_per_alpha_dot;
  out.earth_velocity = out.body_to_earth * velocity;
  // The truth needs no more: skipping the state derivative saves an eighth of each truth sample.
  if (!state_derivative) return;

  const Eigen::Vector3d aero_moment(dynamic_pressure_area * geometry.span * Cl,
                                    dynamic_pressure_area * geometry.chord *
                                        (Cm + aero.Cm_alpha_dot * alpha_dot * alpha_dot_scale),
                                    dynamic_pressure_area * geometry.span * Cn);
  const Eigen::Vector3d moment = aero_moment + disturbance.moment;

  StateVector& xdot = out.xdot;
  xdot.segment<3>(kNorth) = out.earth_velocity;
  xdot.segment<3>(kU) = acceleration_static + alpha_dot * acceleration_per_alpha_dot;
  // Seed 000 eq. (17): omega_dot = I^-1 (M - omega x I omega).
  xdot.segment<3>(kP) = inverse_inertia_ * (moment - omega.cross(inertia_ * omega));

  const double norm_correction = kQuaternionNormGain * (1.0 - attitude.squaredNorm());
  const double qw = x[kQuatW], qx = x[kQuatX], qy = x[kQuatY], qz = x[kQuatZ];
  const double p = omega.x(), q = omega.y(), r = omega.z();
  xdot[kQuatW] = 0.5 * (-qx * p - qy * q - qz * r) + norm_correction * qw;
  xdot[kQuatX] = 0.5 * (qw * p + qy * r - qz * q) + norm_correction * qx;
  xdot[kQuatY] = 0.5 * (qw * q + qz * p - qx * r) + norm_correction * qy;
  xdot[kQuatZ] = 0.5 * (qw * r + qx * q - qy * p) + norm_correction * qz;

  if (actuators.ideal) {
    xdot.segment<3>(kDeltaA).setZero();
  } else {
    xdot[kDeltaA] =
        surface_rate(command[kCmdDeltaA], surfaces[0], actuators.bandwidth, actuators.delta_a);
    xdot[kDeltaE] =
        surface_rate(command[kCmdDeltaE], surfaces[1], actuators.bandwidth, actuators.delta_e);
    xdot[kDeltaR] =
        surface_rate(command[kCmdDeltaR], surfaces[2], actuators.bandwidth, actuators.delta_r);
  }

  const CitationThrust& engine = params_.thrust;
  const double speed_error = params_.trim.airspeed - airspeed;
  const double demand = x[kSpeedIntegrator] + engine.speed_kp * speed_error;
  const double delivered_demand = std::clamp(demand, engine.min, engine.max);
  xdot[kThrust] = (delivered_demand - x[kThrust]) / engine.time_constant;
  // Back-calculation anti-windup (Astrom & Hagglund, "Advanced PID Control", section 3.5) with the
  // tracking time constant T_t = the engine lag: the right-hand side stays continuous. Freezing the
  // integrator while saturated (conditional integration) switches it discontinuously, and a
  // trajectory sliding along demand = limit then made CVODE's fixed-point iteration fail on every
  // step (1e6 right-hand-side calls per 10 ms period, seen with 100 ms of pitch-rate delay).
  xdot[kSpeedIntegrator] =
      engine.speed_ki * speed_error + (delivered_demand - demand) / engine.time_constant;
}

Eigen::VectorXd CitationModel::initial_state() const {
  Eigen::VectorXd state = trim_.state;
  // Trimmed relative to the air: a constant wind adds to the ground velocity, the aerodynamics stay
  // trimmed. Trimmed in still air (trim.in_wind false): the ground velocity is the still-air trim's
  // and the wind acts from t = 0 on.
  if (disturbances_ != nullptr && params_.trim.in_wind) {
    const Eigen::Quaterniond attitude(state[kQuatW], state[kQuatX], state[kQuatY], state[kQuatZ]);
    state.segment<3>(kU) +=
        attitude.toRotationMatrix().transpose() * disturbances_->wind_earth(0.0);
  }
  return state;
}

std::vector<ActuatorRange> CitationModel::actuator_ranges() const {
  // Actuator order: delta_a, delta_e, delta_r (vehicles::citation::actuator_signals()).
  const auto& a = params_.actuators;
  return {{a.delta_a.min, a.delta_a.max},
          {a.delta_e.min, a.delta_e.max},
          {a.delta_r.min, a.delta_r.max}};
}

Eigen::VectorXd CitationModel::initial_command() const {
  return trim_.command;
}

void CitationModel::derivatives(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                                const Eigen::Ref<const Eigen::VectorXd>& command,
                                Eigen::Ref<Eigen::VectorXd> xdot) const {
  Evaluation evaluation;
  evaluate(t_s, x, command, true, true, evaluation);
  xdot = evaluation.xdot;
}

void CitationModel::outputs(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                            const Eigen::Ref<const Eigen::VectorXd>& command,
                            Eigen::Ref<Eigen::VectorXd> y) const {
  Evaluation evaluation;
  evaluate(t_s, x, command, true, false, evaluation);
  y.segment<3>(kTruthP) = x.segment<3>(kP);
  // Only the truth needs the Euler angles (three inverse trigonometric functions): the derivatives
  // use the quaternion.
  y.segment<3>(kTruthPhi) = euler_angles(evaluation.unit_attitude);
  y[kTruthV] = evaluation.airspeed;
  y[kTruthAlpha] = evaluation.alpha;
  y[kTruthBeta] = evaluation.beta;
  y.segment<3>(kTruthAx) = evaluation.specific_force;
  y[kTruthNy] = evaluation.specific_force.y() / params_.atmosphere.g0;
  y.segment<3>(kTruthX) = x.segment<3>(kNorth);
  y.segment<3>(kTruthVx) = evaluation.earth_velocity;
  y.segment<3>(kTruthDeltaA) = evaluation.surfaces;
  y[kTruthThrust] = x[kThrust];
  y[kTruthH] = -x[kDown];
}

std::optional<std::string> CitationModel::envelope_violation(
    const Eigen::Ref<const Eigen::VectorXd>& y) const {
  const CitationEnvelope& envelope = params_.envelope;
  auto outside = [](const char* name, double value, double low, double high, const char* unit) {
    std::ostringstream reason;
    reason << name << " = " << value << " " << unit << " outside [" << low << ", " << high << "] "
           << unit;
    return reason.str();
  };
  if (y[kTruthAlpha] < envelope.alpha_min || y[kTruthAlpha] > envelope.alpha_max) {
    return outside("alpha", y[kTruthAlpha], envelope.alpha_min, envelope.alpha_max, "rad");
  }
  if (y[kTruthV] < envelope.V_min || y[kTruthV] > envelope.V_max) {
    return outside("V", y[kTruthV], envelope.V_min, envelope.V_max, "m/s");
  }
  if (y[kTruthH] < envelope.h_min) {
    std::ostringstream reason;
    reason << "h = " << y[kTruthH] << " m below h_min = " << envelope.h_min << " m";
    return reason.str();
  }
  if (std::abs(y[kTruthPhi]) > envelope.phi_max) {
    return outside("phi", y[kTruthPhi], -envelope.phi_max, envelope.phi_max, "rad");
  }
  if (std::abs(y[kTruthTheta]) > envelope.theta_max) {
    return outside("theta", y[kTruthTheta], -envelope.theta_max, envelope.theta_max, "rad");
  }
  return std::nullopt;
}

StateVector CitationModel::level_flight_state(double alpha, double delta_e, double thrust,
                                              double airspeed, double altitude) const {
  StateVector x = StateVector::Zero();
  x[kDown] = -altitude;
  x[kU] = airspeed * std::cos(alpha);
  x[kW] = airspeed * std::sin(alpha);
  // Level flight: flight-path angle zero, so theta = alpha.
  const Eigen::Quaterniond attitude = quaternion_from_euler(0.0, alpha, 0.0);
  x[kQuatW] = attitude.w();
  x[kQuatX] = attitude.x();
  x[kQuatY] = attitude.y();
  x[kQuatZ] = attitude.z();
  x[kDeltaE] = delta_e;
  x[kThrust] = thrust;
  x[kSpeedIntegrator] = thrust;
  return x;
}

TrimResult CitationModel::trim_level_flight(double airspeed_m_s, double altitude_m) const {
  // Unknowns z = [alpha, delta_e, thrust / thrust_scale]; residuals [u_dot, w_dot, q_dot]. The
  // thrust is scaled so that all three unknowns have comparable magnitude in the Jacobian.
  constexpr double thrust_scale = 1000.0;  // N
  const double dynamic_pressure_area = 0.5 * vehicles::isa_density(altitude_m, params_.atmosphere) *
                                       airspeed_m_s * airspeed_m_s * params_.geometry.wing_area;
  Eigen::Vector3d z(params_.aero.alpha0, params_.aero.delta_e0,
                    dynamic_pressure_area * params_.aero.CD0 / thrust_scale);
  Evaluation evaluation;
  auto residual = [&](const Eigen::Vector3d& unknowns) {
    const StateVector x = level_flight_state(unknowns[0], unknowns[1], unknowns[2] * thrust_scale,
                                             airspeed_m_s, altitude_m);
    evaluate(0.0, x, Eigen::Vector3d(0.0, unknowns[1], 0.0), false, true, evaluation);
    return Eigen::Vector3d(evaluation.xdot[kU], evaluation.xdot[kW], evaluation.xdot[kQ]);
  };

  TrimResult result;
  Eigen::Vector3d r = residual(z);
  while (r.lpNorm<Eigen::Infinity>() > kTrimTolerance && result.iterations < kTrimMaxIterations) {
    constexpr double step = 1e-7;
    Eigen::Matrix3d jacobian;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d forward = z;
      Eigen::Vector3d backward = z;
      forward[j] += step;
      backward[j] -= step;
      jacobian.col(j) = (residual(forward) - residual(backward)) / (2.0 * step);
    }
    z -= jacobian.partialPivLu().solve(r);
    r = residual(z);
    ++result.iterations;
  }

  result.alpha = z[0];
  result.delta_e = z[1];
  result.thrust = z[2] * thrust_scale;
  result.state =
      level_flight_state(result.alpha, result.delta_e, result.thrust, airspeed_m_s, altitude_m);
  result.command = Eigen::Vector3d(0.0, result.delta_e, 0.0);
  evaluate(0.0, result.state, result.command, false, true, evaluation);
  result.residual_accelerations << evaluation.xdot.segment<3>(kU), evaluation.xdot.segment<3>(kP);
  result.converged = result.residual_accelerations.lpNorm<Eigen::Infinity>() <= kTrimTolerance;
  return result;
}

RigidBodyLinearisation CitationModel::linearise(const TrimResult& operating_point) const {
  using RigidBodyVector = Eigen::Matrix<double, 9, 1>;
  const Eigen::Vector3d trim_euler = euler_angles(
      Eigen::Quaterniond(operating_point.state[kQuatW], operating_point.state[kQuatX],
                         operating_point.state[kQuatY], operating_point.state[kQuatZ]));
  RigidBodyVector z0;
  z0 << operating_point.state.segment<3>(kU), operating_point.state.segment<3>(kP), trim_euler;
  const Eigen::Vector3d delta0 = operating_point.state.segment<3>(kDeltaA);

  Evaluation evaluation;
  // z_dot of the rigid body: accelerations from the model, Euler-angle rates from the body rates.
  auto rigid_body_rates = [&](const RigidBodyVector& z, const Eigen::Vector3d& delta) {
    StateVector x = operating_point.state;
    x.segment<3>(kU) = z.segment<3>(0);
    x.segment<3>(kP) = z.segment<3>(3);
    const Eigen::Quaterniond attitude = quaternion_from_euler(z[6], z[7], z[8]);
    x[kQuatW] = attitude.w();
    x[kQuatX] = attitude.x();
    x[kQuatY] = attitude.y();
    x[kQuatZ] = attitude.z();
    x.segment<3>(kDeltaA) = delta;
    evaluate(0.0, x, delta, false, true, evaluation);
    const double phi = z[6], theta = z[7], q = z[4], r = z[5];
    const double lateral_rate = q * std::sin(phi) + r * std::cos(phi);
    RigidBodyVector z_dot;
    z_dot << evaluation.xdot.segment<3>(kU), evaluation.xdot.segment<3>(kP),
        z[3] + lateral_rate * std::tan(theta), q * std::cos(phi) - r * std::sin(phi),
        lateral_rate / std::cos(theta);
    return z_dot;
  };

  RigidBodyLinearisation linearisation;
  for (int j = 0; j < 9; ++j) {
    const double step = 1e-6 * std::max(1.0, std::abs(z0[j]));
    RigidBodyVector forward = z0;
    RigidBodyVector backward = z0;
    forward[j] += step;
    backward[j] -= step;
    linearisation.A.col(j) =
        (rigid_body_rates(forward, delta0) - rigid_body_rates(backward, delta0)) / (2 * step);
  }
  for (int j = 0; j < 3; ++j) {
    constexpr double step = 1e-6;
    Eigen::Vector3d forward = delta0;
    Eigen::Vector3d backward = delta0;
    forward[j] += step;
    backward[j] -= step;
    linearisation.B.col(j) =
        (rigid_body_rates(z0, forward) - rigid_body_rates(z0, backward)) / (2 * step);
  }
  return linearisation;
}

RegisteredModel model() {
  return ModelDescriptor<CitationParams>{
      .name = "citation",
      .load = vehicles::citation::load_citation_params,
      .make = [](const CitationParams& params,
                 const Disturbances* disturbances) -> std::unique_ptr<PlantModel> {
        return std::make_unique<CitationModel>(params, disturbances);
      },
      // The rigid-body plants are non-stiff. The Citation's command jumps every period, which
      // restarts Adams at order 1 each time (24.8 right-hand sides per 10 ms period);
      // Dormand-Prince keeps its step across the jump (10.5 per period, half the time;
      // bench/components_bench.cpp) and scores the 3211 scenario within 1e-8 of a 1e-12
      // reference, as Adams does.
      .integrator_defaults =
          IntegratorParams{IntegrationMethod::dormand_prince, 1e-8, 1e-10, 0, 100000}};
}

}  // namespace indisim::plant::citation
