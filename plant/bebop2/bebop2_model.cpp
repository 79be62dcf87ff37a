#include "plant/bebop2/bebop2_model.hpp"

#include "plant/plant_registry.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace indisim::plant::bebop2 {
namespace {

using vehicles::bebop2::Bebop2Aerodynamics;
using vehicles::bebop2::Bebop2Vehicle;
using vehicles::bebop2::kPitchSign;
using vehicles::bebop2::kRollSign;
using vehicles::bebop2::kSpinSign;

constexpr double kQuaternionNormGain = 1.0;  // 1/s

double clamp(double value, double low, double high) {
  return value < low ? low : (value > high ? high : value);
}

/// Body -> NED rotation of the (not necessarily unit) attitude quaternion of state x.
Eigen::Matrix3d rotation_of(const Eigen::Ref<const Eigen::VectorXd>& x) {
  return Eigen::Quaterniond(x[kQuatW], x[kQuatX], x[kQuatY], x[kQuatZ])
      .normalized()
      .toRotationMatrix();
}

/// Roll and pitch (z-y-x Euler angles) of a body -> NED rotation.
double roll_of(const Eigen::Matrix3d& R) {
  return std::atan2(R(2, 1), R(2, 2));
}
double pitch_of(const Eigen::Matrix3d& R) {
  return std::asin(clamp(-R(2, 0), -1.0, 1.0));
}

/// The heading of R, moved by whole turns to the integrated heading `unwrapped` (the two agree
/// within the integrator's error, far less than half a turn).
double continuous_heading(const Eigen::Matrix3d& R, double unwrapped) {
  const double wrapped = std::atan2(R(1, 0), R(0, 0));
  const double turns = std::round((unwrapped - wrapped) / (2.0 * std::numbers::pi));
  return wrapped + 2.0 * std::numbers::pi * turns;
}

}  // namespace

Bebop2Equilibrium relaxed_hover_equilibrium(const Bebop2Vehicle& v,
                                            const std::array<double, kRotorCount>& effectiveness) {
  // Linear in u_i = omega_i^2 (eq. (6) with p = q = 0, omega constant): rows thrust = m g, roll
  // moment 0, pitch moment 0, and, with four working rotors, yaw moment 0.
  Eigen::Matrix<double, 4, kRotorCount> rows;
  for (int i = 0; i < kRotorCount; ++i) {
    const double thrust = effectiveness[i] * v.thrust_coefficient;
    rows.col(i) << thrust, kRollSign[i] * v.arm_y() * thrust, kPitchSign[i] * v.arm_x() * thrust,
        -kSpinSign[i] * v.drag_thrust_ratio * thrust;
  }
  const Eigen::Vector4d target(v.mass * v.gravity, 0.0, 0.0, 0.0);
  int working = 0;
  for (const double e : effectiveness) working += e > 0 ? 1 : 0;
  Eigen::Vector4d u = Eigen::Vector4d::Zero();
  if (working == kRotorCount) {
    u = rows.fullPivLu().solve(target);
  } else {
    // Fewer rotors than four conditions: the yaw moment is left to the spin (relaxed hover);
    // thrust, roll and pitch must still balance exactly.
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kRotorCount> reduced(3, working);
    int column = 0;
    for (int i = 0; i < kRotorCount; ++i) {
      if (effectiveness[i] > 0) reduced.col(column++) = rows.col(i).head<3>();
    }
    const Eigen::VectorXd solution =
        reduced.completeOrthogonalDecomposition().solve(target.head<3>());
    column = 0;
    for (int i = 0; i < kRotorCount; ++i) {
      if (effectiveness[i] > 0) u[i] = solution[column++];
    }
  }
  const Eigen::Vector3d residual = rows.topRows<3>() * u - target.head<3>();
  if (residual.norm() > 1e-9 * target.norm()) {
    throw std::invalid_argument(
        "the working rotors cannot hold the thrust axis vertical in hover (lost rotors adjacent?)");
  }
  Bebop2Equilibrium out;
  // Round-off can leave the rotor opposite a lost one (zero thrust, seed 001 section VII) at
  // -1e-18; anything more negative has no equilibrium.
  for (int i = 0; i < kRotorCount; ++i) {
    if (u[i] < -1e-9 * target[0] / v.thrust_coefficient) {
      throw std::invalid_argument("no hover equilibrium with non-negative rotor thrusts");
    }
    out.omega[i] = std::sqrt(std::max(u[i], 0.0));
    if (out.omega[i] > v.motor.omega_max) {
      throw std::invalid_argument("hover needs rotor " + std::to_string(i + 1) + " at " +
                                  std::to_string(out.omega[i]) + " rad/s, beyond omega_max");
    }
  }
  // Yaw: the drag torques' sum balanced by gamma r + k_r r|r| (eq. (27) third row at rest, eq.
  // (60) without M_a).
  const double drive = rows.row(3).dot(u);
  const double k = v.aero.enabled ? v.aero.rotational_damping[2] : 0.0;
  if (std::fabs(drive) > 1e-12) {
    if (v.yaw_damping <= 0 && k <= 0) {
      throw std::invalid_argument("the rotors' drag torques are unbalanced and nothing damps yaw");
    }
    out.yaw_rate = k > 0 ? std::copysign((-v.yaw_damping + std::sqrt(v.yaw_damping * v.yaw_damping +
                                                                     4 * k * std::fabs(drive))) /
                                             (2 * k),
                                         drive)
                         : drive / v.yaw_damping;
  }
  return out;
}

Bebop2Model::Bebop2Model(const Bebop2Params& params, const Disturbances* disturbances)
    : params_(params), disturbances_(disturbances) {
  for (int i = 0; i < kRotorCount; ++i) {
    rotor_x_[i] = kPitchSign[i] * params_.vehicle.arm_x();
    rotor_y_[i] = -kRollSign[i] * params_.vehicle.arm_y();
  }
  initial_ = relaxed_hover_equilibrium(params_.vehicle, effectiveness(0.0));
  if (params_.vehicle.aero.enabled &&
      params_.vehicle.aero.model == Bebop2Aerodynamics::Model::sun_de_visser) {
    initial_ = refine_equilibrium(initial_);
  }
}

std::array<double, kRotorCount> Bebop2Model::effectiveness(double t_s) const {
  std::array<double, kRotorCount> e = {1.0, 1.0, 1.0, 1.0};
  if (t_s < params_.faults.t_s) return e;
  for (int i = 0; i < kRotorCount; ++i) {
    e[i] = params_.faults.lost(i) ? 0.0 : params_.faults.effectiveness[i];
  }
  return e;
}

Bebop2Equilibrium Bebop2Model::refine_equilibrium(const Bebop2Equilibrium& start) const {
  // Gauss-Newton on the working rotors' speeds (and the yaw rate when fewer than four work) for
  // zero body acceleration at rest in still air: force z = -m g, no moment.
  const auto e = effectiveness(0.0);
  std::vector<int> unknowns;
  for (int i = 0; i < kRotorCount; ++i) {
    if (e[i] > 0) unknowns.push_back(i);
  }
  const bool spins = unknowns.size() < kRotorCount;
  const int n = static_cast<int>(unknowns.size()) + (spins ? 1 : 0);
  Eigen::VectorXd z(n);
  for (int j = 0; j < static_cast<int>(unknowns.size()); ++j) z[j] = start.omega[unknowns[j]];
  if (spins) z[n - 1] = start.yaw_rate;
  const auto residual = [&](const Eigen::VectorXd& guess) {
    Eigen::VectorXd x = initial_state();
    for (int i = 0; i < kRotorCount; ++i) x[kOmega1 + i] = 0.0;
    for (int j = 0; j < static_cast<int>(unknowns.size()); ++j) {
      x[kOmega1 + unknowns[j]] = guess[j];
    }
    x[kR] = spins ? guess[n - 1] : 0.0;
    const Loads load = loads_with(0.0, x, Eigen::Vector4d::Zero(), nullptr);
    Eigen::Vector4d out;
    out << load.force.z() + params_.vehicle.mass * params_.vehicle.gravity, load.moment;
    return out;
  };
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Vector4d g = residual(z);
    if (g.norm() < 1e-11) break;
    Eigen::MatrixXd jacobian(4, n);
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd shifted = z;
      const double step = 1e-6 * std::max(1.0, std::fabs(z[j]));
      shifted[j] += step;
      jacobian.col(j) = (residual(shifted) - g) / step;
    }
    z -= jacobian.completeOrthogonalDecomposition().solve(g);
  }
  if (residual(z).norm() > 1e-8) {
    throw std::invalid_argument("no hover equilibrium of the identified aerodynamic model");
  }
  Bebop2Equilibrium out;
  for (int j = 0; j < static_cast<int>(unknowns.size()); ++j) out.omega[unknowns[j]] = z[j];
  out.yaw_rate = spins ? z[n - 1] : 0.0;
  return out;
}

Eigen::VectorXd Bebop2Model::initial_state() const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kStateSize);
  x.segment<3>(kX) = params_.initial.position;
  const Eigen::Quaterniond attitude(
      Eigen::AngleAxisd(params_.initial.yaw, Eigen::Vector3d::UnitZ()));
  x[kQuatW] = attitude.w();
  x[kQuatX] = attitude.x();
  x[kQuatY] = attitude.y();
  x[kQuatZ] = attitude.z();
  x[kR] = initial_.yaw_rate;
  for (int i = 0; i < kRotorCount; ++i) x[kOmega1 + i] = initial_.omega[i];
  x[kHeading] = params_.initial.yaw;
  return x;
}

std::vector<ActuatorRange> Bebop2Model::actuator_ranges() const {
  const auto& motor = params_.vehicle.motor;
  return std::vector<ActuatorRange>(kRotorCount, ActuatorRange{motor.omega_min, motor.omega_max});
}

Eigen::VectorXd Bebop2Model::initial_command() const {
  return Eigen::Map<const Eigen::Vector4d>(initial_.omega.data());
}

Eigen::Vector4d Bebop2Model::rotor_accelerations(
    const Eigen::Ref<const Eigen::VectorXd>& x,
    const Eigen::Ref<const Eigen::VectorXd>& command) const {
  const auto& motor = params_.vehicle.motor;
  Eigen::Vector4d omega_dot;
  for (int i = 0; i < kRotorCount; ++i) {
    const double target = clamp(command[i], motor.omega_min, motor.omega_max);
    omega_dot[i] = clamp((target - x[kOmega1 + i]) / motor.time_constant_s, -motor.acceleration_max,
                         motor.acceleration_max);
  }
  return omega_dot;
}

Bebop2Model::Loads Bebop2Model::loads(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                                      const Eigen::Vector4d& omega_dot) const {
  return loads_with(t_s, x, omega_dot, disturbances_);
}

Bebop2Model::Loads Bebop2Model::loads_with(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                                           const Eigen::Vector4d& omega_dot,
                                           const Disturbances* disturbances) const {
  const Bebop2Vehicle& v = params_.vehicle;
  const auto& aero = v.aero;
  const Eigen::Matrix3d R = rotation_of(x);
  const Eigen::Vector3d rates = x.segment<3>(kP);
  Eigen::Vector3d wind = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> gust = Eigen::Matrix<double, 6, 1>::Zero();
  if (disturbances != nullptr) {
    wind = disturbances->wind_earth(t_s);
    gust = disturbances->gust_body(t_s);
  }
  const Eigen::Vector3d air_velocity = R.transpose() * (x.segment<3>(kVx) - wind) - gust.head<3>();
  const Eigen::Vector3d air_rates = rates - gust.tail<3>();
  const auto e = effectiveness(t_s);
  const bool identified = aero.enabled && aero.model == Bebop2Aerodynamics::Model::sun_de_visser;
  const double disc = std::numbers::pi * aero.rotor_radius * aero.rotor_radius;

  Loads out{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  double momentum = 0;       // H / I_p: sum of s_i omega_i over the rotors still fitted
  double momentum_rate = 0;  // H' / I_p
  for (int i = 0; i < kRotorCount; ++i) {
    const double omega = x[kOmega1 + i];
    const double s = kSpinSign[i];
    // The rotor's air-relative velocity: the centre of mass's in the simple model (see the
    // header), the hub's own in the identified model.
    const Eigen::Vector3d local =
        identified
            ? Eigen::Vector3d(air_velocity +
                              air_rates.cross(Eigen::Vector3d(rotor_x_[i], rotor_y_[i], 0.0)))
            : air_velocity;
    double thrust = 0;
    double torque = 0;
    if (identified) {
      const auto [ct, cq] = rotor_coefficients(local, omega);
      const double dynamic_head = v.air_density * omega * omega * aero.rotor_radius *
                                  aero.rotor_radius * disc;  // rho (omega R)^2 pi R^2
      thrust = e[i] * ct * dynamic_head;
      torque = e[i] * s * cq * dynamic_head * aero.rotor_radius;
    } else {
      thrust = e[i] * v.thrust_coefficient * omega * std::fabs(omega);  // eq. (5)
      torque = -s * v.drag_thrust_ratio * thrust;                       // eq. (6), sigma row
    }
    double in_plane_x = 0;
    double in_plane_y = 0;
    if (aero.enabled) {
      const double u = local.x(), w = local.y();
      in_plane_x = e[i] * omega * (aero.k4 * u + s * aero.k5 * w);
      in_plane_y = e[i] * omega * (-s * aero.k5 * u + aero.k4 * w);
      out.moment.x() += e[i] * omega * (s * aero.k7 * u - aero.k6 * w);
      out.moment.y() += e[i] * omega * (aero.k6 * u + s * aero.k7 * w);
    }
    out.force += Eigen::Vector3d(in_plane_x, in_plane_y, -thrust);
    // d_i x [X_i, Y_i, -T_i] with d_i = [x_i, y_i, 0] (eq. (6) rows 1-2), and the rotor torque.
    out.moment += Eigen::Vector3d(-rotor_y_[i] * thrust, rotor_x_[i] * thrust,
                                  rotor_x_[i] * in_plane_y - rotor_y_[i] * in_plane_x + torque);
    if (!(t_s >= params_.faults.t_s && params_.faults.lost(i))) {
      momentum += s * omega;
      momentum_rate += s * omega_dot[i];
    }
  }
  // Gyroscopic moment -Omega x (H e_z) and rotor acceleration reaction -H' e_z (eq. (6)).
  out.moment += v.rotor_inertia *
                Eigen::Vector3d(-rates.y() * momentum, rates.x() * momentum, -momentum_rate);
  if (aero.enabled) {
    const double speed = air_velocity.norm();
    const double half_rho_s = 0.5 * v.air_density * 4.0 * v.arm_x() * v.arm_y();
    const double u = air_velocity.x(), w = air_velocity.y();
    // [|u/V|, (u/V)^2] U sign(u/V) k2 with U = rho S V^2 / 2, without dividing by V.
    out.force.x() += half_rho_s * (aero.k2[0] * u * speed + aero.k2[1] * u * std::fabs(u));
    out.force.y() += half_rho_s * (aero.k3[0] * w * speed + aero.k3[1] * w * std::fabs(w));
    if (identified && speed > 0) {
      out.force += airframe_extra_force(air_velocity, half_rho_s);
      out.moment += airframe_moment(air_velocity, half_rho_s);
    }
  }
  if (!identified) {
    out.moment.z() -= v.yaw_damping * air_rates.z();  // eq. (6)
    if (aero.enabled) {
      for (int axis = 0; axis < 3; ++axis) {
        out.moment[axis] -=
            aero.rotational_damping[axis] * air_rates[axis] * std::fabs(air_rates[axis]);
      }
    }
  }
  if (disturbances != nullptr) {
    out.force += disturbances->force_body(t_s);
    out.moment += disturbances->moment_body(t_s);
  }
  return out;
}

std::pair<double, double> Bebop2Model::rotor_coefficients(const Eigen::Vector3d& local,
                                                          double omega) const {
  const auto& aero = params_.vehicle.aero;
  // Advance ratio and incidence of the identified model; the advance ratio is capped at 0.6
  // (its wind-tunnel range) and taken as 0 for a stopped rotor, the incidence as 0 without
  // in-plane flow.
  const double speed = local.norm();
  const double mu = omega > 1.0 ? std::min(speed / (omega * aero.rotor_radius), 0.6) : 0.0;
  const double horizontal = std::hypot(local.x(), local.y());
  const double a = horizontal > 0 ? std::atan(local.z() / horizontal) : 0.0;
  const double m2 = mu * mu, m3 = m2 * mu;
  const std::array<double, 16> regressors = {1.0,
                                             mu,
                                             m2,
                                             m3,
                                             m2 * m2,
                                             m2 * m3,
                                             mu * a,
                                             m2 * a,
                                             m3 * a,
                                             m2 * m2 * a,
                                             mu * a * a,
                                             m2 * a * a,
                                             m3 * a * a,
                                             mu * a * a * a,
                                             m2 * a * a * a,
                                             mu * a * a * a * a};
  double ct = 0, cq = 0;
  for (std::size_t j = 0; j < regressors.size(); ++j) {
    ct += aero.thrust_polynomial[j] * regressors[j];
    cq += aero.torque_polynomial[j] * regressors[j];
  }
  return {ct, cq};
}

Eigen::Vector3d Bebop2Model::airframe_extra_force(const Eigen::Vector3d& air_velocity,
                                                  double half_rho_s) const {
  const auto& k1 = params_.vehicle.aero.k1;
  const double speed = air_velocity.norm();
  const double w = air_velocity.z() / speed;
  const double U = half_rho_s * speed * speed;
  // T0 = -[|w|, w^2] U sign(w) k1 along -z_B.
  return {0.0, 0.0, U * (k1[0] * w + k1[1] * w * std::fabs(w))};
}

Eigen::Vector3d Bebop2Model::airframe_moment(const Eigen::Vector3d& air_velocity,
                                             double half_rho_s) const {
  const auto& aero = params_.vehicle.aero;
  const double speed = air_velocity.norm();
  const double u = air_velocity.x() / speed, v = air_velocity.y() / speed,
               w = air_velocity.z() / speed;
  const double U = half_rho_s * speed * speed;
  // Regressors [x1, x1^2, x1 x2, x1^3, x1 x2^2, x1^2 x2] times U and a sign, per axis.
  const auto cubic = [](const std::array<double, 6>& k, double x1, double x2) {
    return k[0] * x1 + k[1] * x1 * x1 + k[2] * x1 * x2 + k[3] * x1 * x1 * x1 + k[4] * x1 * x2 * x2 +
           k[5] * x1 * x1 * x2;
  };
  const auto sign = [](double value) { return value > 0 ? 1.0 : (value < 0 ? -1.0 : 0.0); };
  return {U * sign(v) * cubic(aero.k8, std::fabs(v), w),
          U * sign(u) * cubic(aero.k9, std::fabs(u), w),
          U * sign(v) * sign(u) * cubic(aero.k10, std::fabs(v), std::fabs(u))};
}

void Bebop2Model::derivatives(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                              const Eigen::Ref<const Eigen::VectorXd>& command,
                              Eigen::Ref<Eigen::VectorXd> xdot) const {
  const Bebop2Vehicle& v = params_.vehicle;
  const Eigen::Vector4d omega_dot = rotor_accelerations(x, command);
  const Loads load = loads(t_s, x, omega_dot);
  const Eigen::Matrix3d R = rotation_of(x);

  xdot.segment<3>(kX) = x.segment<3>(kVx);                                            // eq. (1)
  xdot.segment<3>(kVx) = Eigen::Vector3d(0, 0, v.gravity) + R * load.force / v.mass;  // eq. (2)

  const double p = x[kP], q = x[kQ], r = x[kR];
  const double qw = x[kQuatW], qx = x[kQuatX], qy = x[kQuatY], qz = x[kQuatZ];
  const double norm_correction =
      kQuaternionNormGain * (1.0 - (qw * qw + qx * qx + qy * qy + qz * qz));
  xdot[kQuatW] = 0.5 * (-qx * p - qy * q - qz * r) + norm_correction * qw;  // eq. (3)
  xdot[kQuatX] = 0.5 * (qw * p + qy * r - qz * q) + norm_correction * qx;
  xdot[kQuatY] = 0.5 * (qw * q + qz * p - qx * r) + norm_correction * qy;
  xdot[kQuatZ] = 0.5 * (qw * r + qx * q - qy * p) + norm_correction * qz;

  // Eq. (4) with I = diag(Ix, Iy, Iz).
  const Eigen::Vector3d rates(p, q, r);
  const Eigen::Vector3d momentum = v.inertia.cwiseProduct(rates);
  xdot.segment<3>(kP) = (load.moment - rates.cross(momentum)).cwiseQuotient(v.inertia);

  xdot.segment<4>(kOmega1) = omega_dot;
  const double phi = roll_of(R);
  xdot[kHeading] = (q * std::sin(phi) + r * std::cos(phi)) / std::cos(pitch_of(R));
}

void Bebop2Model::outputs(double t_s, const Eigen::Ref<const Eigen::VectorXd>& x,
                          const Eigen::Ref<const Eigen::VectorXd>& command,
                          Eigen::Ref<Eigen::VectorXd> y) const {
  const Eigen::Matrix3d R = rotation_of(x);
  const Loads load = loads(t_s, x, rotor_accelerations(x, command));
  y.segment<6>(0) = x.segment<6>(kX);
  y[6] = roll_of(R);
  y[7] = pitch_of(R);
  y[8] = continuous_heading(R, x[kHeading]);
  y.segment<3>(9) = x.segment<3>(kP);
  y.segment<4>(12) = x.segment<4>(kOmega1);
  y.segment<3>(16) = load.force / params_.vehicle.mass;
  y[19] = disturbances_ != nullptr ? disturbances_->wind_earth(t_s).norm() : 0.0;
}

std::optional<std::string> Bebop2Model::envelope_violation(
    const Eigen::Ref<const Eigen::VectorXd>& y) const {
  const auto wind_note = [&y] {
    return y[19] > 0 ? " (wind " + config::format_double(y[19]) + " m/s)" : std::string();
  };
  if (y[2] > 0 && y[5] > 0)
    return "hit the ground at " + config::format_double(y[5]) + " m/s" + wind_note();
  const double tilt = std::acos(clamp(std::cos(y[6]) * std::cos(y[7]), -1.0, 1.0));
  if (tilt > params_.envelope.max_tilt) {
    return "tilt " + config::format_double(tilt / vehicles::bebop2::kDegree) + " deg beyond " +
           config::format_double(params_.envelope.max_tilt / vehicles::bebop2::kDegree) + " deg" +
           wind_note();
  }
  const double distance = (y.segment<3>(0) - params_.initial.position).norm();
  if (distance > params_.envelope.max_distance) {
    return "flew " + config::format_double(distance) + " m from its start, beyond " +
           config::format_double(params_.envelope.max_distance) + " m" + wind_note();
  }
  return std::nullopt;
}

RegisteredModel model() {
  // The rotor commands jump every period, so the one-step method (as for the Citation).
  return ModelDescriptor<Bebop2Params>{
      .name = "bebop2",
      .load = vehicles::bebop2::load_bebop2_params,
      .make = [](const Bebop2Params& params,
                 const Disturbances* disturbances) -> std::unique_ptr<PlantModel> {
        return std::make_unique<Bebop2Model>(params, disturbances);
      },
      .integrator_defaults =
          IntegratorParams{IntegrationMethod::dormand_prince, 1e-8, 1e-10, 0, 100000}};
}

}  // namespace indisim::plant::bebop2
