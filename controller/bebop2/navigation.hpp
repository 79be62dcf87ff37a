// What the Bebop 2 controllers know of the vehicle's state at each control instant: either the
// measurement frame as the sensor emulator delivers it (`estimator: measured`, the motion-capture
// flights of seed 001 sections VII and VIII.A-B, where OptiTrack aided the on-board EKF), or the
// on-board estimate of section VIII.C (`estimator: complementary`): attitude from a complementary
// filter of the gyroscopes, accelerometers and a heading measurement (controller/
// complementary_filter.hpp), position and velocity from a second-order observer that integrates
// the accelerometers rotated to earth axes and is corrected by the (slow) position measurement:
//   P_hat' = V_hat + l1 (P_meas - P_hat),  V_hat' = R_hat f + g e_z + l2 (P_meas - P_hat),
//   l1 = 2 w_o, l2 = w_o^2 (both observer poles at -w_o). Position and heading corrections are
//   applied when a new sample arrives (its value changed), weighted by the time since the
//   previous one: a held sample of a moving vehicle is stale and would bias the estimate.
// Inputs (measured signals): X Y Z, Vx Vy Vz, phi theta psi, p q r, omega1..omega4, Ax Ay Az.
// With the estimator only X Y Z, psi (as the magnetometer heading), p q r, Ax Ay Az and the rotor
// speeds are used; the first step initialises the estimate from the measured state (alignment on
// the ground before take-off).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "common/config.hpp"
#include "controller/complementary_filter.hpp"
#include "controller/controller.hpp"
#include "vehicles/bebop2/bebop2_params.hpp"

namespace indisim::controller::bebop2 {

enum class EstimatorKind { measured, complementary };

struct EstimatorParams {
  EstimatorKind kind = EstimatorKind::measured;
  ComplementaryFilterGains attitude;
  double position_bandwidth = 2.0;  // rad/s, w_o
};

/// Keys of the `estimator` block: type (measured|complementary), accelerometer_gain_1_s,
/// heading_gain_1_s, position_bandwidth_rad_s.
EstimatorParams load_estimator_params(const config::ParamReader& estimator_block);

/// The controllers' on-board model: the scenario's plant block read with the vehicle's loader.
/// Throws KeyError("type", ...) without a plant block.
vehicles::bebop2::Bebop2Params onboard_model(const ControllerContext& context);

struct NavigationState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();        // m, earth NED
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();        // m/s, earth NED
  Eigen::Matrix3d attitude = Eigen::Matrix3d::Identity();    // body -> NED
  double heading = 0;                                        // rad, psi
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();           // rad/s, body
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  // m/s^2, body
  Eigen::Vector4d rotor_speeds = Eigen::Vector4d::Zero();    // rad/s
};

class Navigation {
 public:
  /// Throws std::invalid_argument naming a signal the measurement frame lacks.
  Navigation(const EstimatorParams& params, const ControllerContext& context, double gravity_m_s2);

  const NavigationState& update(const ControllerInput& input);
  const NavigationState& state() const { return state_; }

 private:
  enum Signal : std::size_t {
    kX,
    kY,
    kZ,
    kVx,
    kVy,
    kVz,
    kPhi,
    kTheta,
    kPsi,
    kP,
    kQ,
    kR,
    kOmega1,
    kOmega2,
    kOmega3,
    kOmega4,
    kAx,
    kAy,
    kAz,
    kSignalCount
  };

  EstimatorParams params_;
  double gravity_;
  double period_s_;
  std::array<std::size_t, kSignalCount> index_{};
  ComplementaryFilter filter_;
  NavigationState state_;
  bool first_ = true;
  Eigen::Vector3d last_position_sample_ = Eigen::Vector3d::Zero();
  double last_heading_sample_ = 0;
  Nanoseconds last_position_time_ = 0;
  Nanoseconds last_heading_time_ = 0;
};

}  // namespace indisim::controller::bebop2
