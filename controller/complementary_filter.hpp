// Attitude estimation by the explicit complementary filter on SO(3) of Mahony, Hamel & Pflimlin
// (2008, "Nonlinear complementary filters on the special orthogonal group", eqs. (32) there): the
// gyroscope propagates the estimate, the accelerometer's direction (taken as the direction of
// -gravity, "up") and a heading measurement (a magnetometer's) pull it back:
//   R' = R (Omega_gyro + omega_mes) x,  omega_mes = k_a (v_a x v_a_hat) + k_h e_psi R' e_z,
//   v_a = f / |f| (measured specific force), v_a_hat = R' [0, 0, -1], e_psi = psi_meas - psi_hat
//   wrapped to (-pi, pi].
// The accelerometer sees gravity only when the vehicle does not accelerate: aerodynamic and
// centrifugal forces bias the estimate, as seed 001 section VIII.C observes in its wind tunnel.
// Discretisation: the quaternion is advanced by the exact rotation of a rate held over the control
// period T and renormalised. The heading comes slower than the gyroscopes (a magnetometer's
// 100 Hz against 512 Hz), and a held heading sample lags a vehicle spinning at 27 rad/s by a
// quarter radian before the next one: its correction is applied once per new sample, weighted by
// the time since the previous one (correct_heading), never to the held value. No gyro-bias state
// (the emulated gyroscopes have none unless configured).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace indisim::controller {

struct ComplementaryFilterGains {
  double accelerometer = 1.0;  // 1/s, k_a
  double heading = 0.5;        // 1/s, k_h
};

class ComplementaryFilter {
 public:
  ComplementaryFilter(const ComplementaryFilterGains& gains, double period_s);

  void initialise(const Eigen::Quaterniond& attitude) { attitude_ = attitude.normalized(); }
  /// One period: gyro rates (rad/s, body), specific force (m/s^2, body). A specific force below
  /// 1 m/s^2 (free fall) carries no direction and is not used.
  const Eigen::Quaterniond& step(const Eigen::Vector3d& gyro,
                                 const Eigen::Vector3d& specific_force);
  /// A new heading sample (rad), `interval_s` after the previous one: rotates the estimate about
  /// the vertical by k_h e_psi interval_s.
  void correct_heading(double heading_rad, double interval_s);
  const Eigen::Quaterniond& attitude() const { return attitude_; }

 private:
  ComplementaryFilterGains gains_;
  double period_s_;
  Eigen::Quaterniond attitude_ = Eigen::Quaterniond::Identity();  // body -> NED
};

}  // namespace indisim::controller
