// The disturbances (disturbances.hpp) as a rigid-body model uses them at one instant: wind and
// turbulence as the air's velocity and rates in body axes, and the injected force and moment.
#pragma once

#include <Eigen/Core>

#include "plant/disturbances.hpp"

namespace indisim::plant {

struct BodyDisturbances {
  Eigen::Vector3d wind_body = Eigen::Vector3d::Zero();      // m/s, the constant earth wind, body
  Eigen::Vector3d gust_velocity = Eigen::Vector3d::Zero();  // m/s, turbulence [u_g v_g w_g]
  Eigen::Vector3d gust_rates = Eigen::Vector3d::Zero();     // rad/s, turbulence [p_g q_g r_g]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();          // N, injected, body
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();         // N m, injected, body

  /// The air-relative velocity (m/s) of a body moving at `velocity` (body axes).
  Eigen::Vector3d air_velocity(const Eigen::Vector3d& velocity) const {
    return velocity - wind_body - gust_velocity;
  }
};

/// The disturbances at t (s) for a body with attitude `body_to_earth`; all zero when `disturbances`
/// is null. Does not allocate.
inline BodyDisturbances body_disturbances(const Disturbances* disturbances, double t_s,
                                          const Eigen::Matrix3d& body_to_earth) {
  BodyDisturbances out;
  if (disturbances == nullptr) return out;
  out.wind_body = body_to_earth.transpose() * disturbances->wind_earth(t_s);
  const Eigen::Matrix<double, 6, 1> gust = disturbances->gust_body(t_s);
  out.gust_velocity = gust.head<3>();
  out.gust_rates = gust.tail<3>();
  out.force = disturbances->force_body(t_s);
  out.moment = disturbances->moment_body(t_s);
  return out;
}

}  // namespace indisim::plant
