// Disturbance inputs of the plant: wind in the earth frame (constant plus a time profile), Dryden
// turbulence (MIL-F-8785C forming filters; JSBSim's FGWinds.cpp implements the same) and injected
// body forces and moments as time functions.
//
// Inputs:  the run seed (turbulence streams "plant.turbulence.<axis>", axis u, v, w, p), the
//          parameters below.
// Outputs: pure functions of simulated time t (s):
//            wind_earth(t)  m/s, earth NED: the constant wind plus the wind profile at t;
//            gust_body(t)   turbulence [u_g v_g w_g] m/s and [p_g q_g r_g] rad/s, body FRD:
//                           the motion of the air, so the air-relative velocity is
//                           v_body − [u_g v_g w_g] and the air-relative rates are
//                           [p q r] − [p_g q_g r_g];
//            force_body(t)  N, body FRD; moment_body(t) N m, body FRD.
// States:  the forming-filter states, advanced on a fixed grid t_n = n·T of
//          `turbulence.sample_time_s`, independent of the integrator's internal steps; between
//          grid points the gust is interpolated linearly, so the plant sees the same continuous
//          function of time whatever its solver does.
// Rates:   prepare_until(t) must be called before the integrator evaluates any time up to t:
//          the plant calls prepare_until(t_k+1) once per control period, before integrating
//          [t_k, t_k+1] (however it splits that interval). A call advances the grid to t and
//          drops the grid before the previous call's t, so queries are valid in
//          [previous t, t] (outside, the nearest retained grid value is returned); a call with
//          a t not beyond the latest is a no-op. Memory stays bounded and, once the storage has
//          grown to one interval, prepare_until does not allocate.
//
// Dryden forming filters (MIL-F-8785C; V nominal true airspeed, b span, s Laplace):
//   H_u = σ_u·√(2L_u/(πV)) / (1 + (L_u/V)s)
//   H_v = σ_v·√(L_v/(πV))·(1 + √3(L_v/V)s) / (1 + (L_v/V)s)²,
//   H_w likewise with σ_w, L_w
//   H_p = σ_w·√(0.8/V)·(π/(4b))^(1/6) / (L_w^(1/3)·(1 + (4b/(πV))s))
//   H_q = −(s/V)/(1 + (4b/(πV))s)·H_w,   H_r = +(s/V)/(1 + (3b/(πV))s)·H_v
// The signs of H_q and H_r (the upper ones of MIL-F-8785C's ∓/±) follow from the
// frozen-field hypothesis and the convention above: air moving along the fuselage with
// ∂w_g/∂x > 0 acts like a nose-down rate, q_g = −∂w_g/∂x = −ẇ_g/V, and
// r_g = +∂v_g/∂x = +v̇_g/V.
// The filters are driven by white noise of intensity π (one-sided unit spectrum in rad/s),
// which makes the variance of u_g, v_g, w_g exactly σ². u_g and p_g (independent streams)
// are first-order filters, discretised exactly: x⁺ = a·x + σ√(1 − a²)·N(0,1),
// a = exp(−T/τ). v_g with r_g and w_g with q_g are three-state linear systems driven by one
// noise each, discretised exactly with the matrix exponential and the matching discrete noise
// covariance (Van Loan, 1978). Every filter starts in its stationary distribution (draw 0 of
// its stream), so the statistics do not depend on time.
//
// Parameters (keys under `plant.disturbances`):
//   wind_earth_m_s: [n, e, d]         m/s, constant wind, earth NED (default 0)
//   wind_profile_m_s: {x|y|z: [...]}  m/s, added to it: pieces as for force_body_N below on the
//                                     earth axes x north, y east, z down (ramps make a wind that
//                                     grows in time, sums of ramps any piecewise-linear schedule)
//   turbulence:
//     enabled: bool                    default false
//     sigma_m_s: σ or [σ_u, σ_v, σ_w]  m/s, ≥ 0, default 1
//     length_m: L or [L_u, L_v, L_w]   m, > 0, default 150
//     airspeed_m_s: V                  m/s, > 0, default 100 (nominal: filter coefficients)
//     span_m: b                        m, > 0, default 13.325 (Citation)
//     sample_time_s or sample_rate_hz  turbulence grid, > 0, default 0.001 s
//   force_body_N:   {x|y|z: [{shape: step|pulse|ramp, t_start_s, t_end_s, amplitude}, ...]}
//                   N, body FRD
//   moment_body_Nm: {x|y|z: [...]}    N m, body FRD
//     step:  amplitude for t ≥ t_start_s (no t_end_s);
//     pulse: amplitude for t_start_s ≤ t < t_end_s;
//     ramp:  0 before t_start_s, linear to amplitude at t_end_s, amplitude after;
//     t_start_s ≥ 0 (default 0), t_end_s > t_start_s (required for pulse and ramp),
//     amplitude required; the pieces of one axis add up.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "common/config.hpp"
#include "common/random.hpp"
#include "common/time.hpp"

namespace indisim::plant {

/// A scalar time function: sum of steps, pulses and ramps.
struct TimeProfile {
  enum class Shape { step, pulse, ramp };
  struct Piece {
    Shape shape = Shape::step;
    double t_start_s = 0;  // s
    double t_end_s = 0;    // s, for pulse and ramp
    double amplitude = 0;  // unit of the quantity
  };
  std::vector<Piece> pieces;
  double value(double t_s) const;
};

struct DrydenParams {
  bool enabled = false;
  double sigma_u = 1.0;                 // m/s
  double sigma_v = 1.0;                 // m/s
  double sigma_w = 1.0;                 // m/s
  double length_u = 150;                // m
  double length_v = 150;                // m
  double length_w = 150;                // m
  double airspeed = 100;                // m/s, nominal true airspeed for the filter coefficients
  double span = 13.325;                 // m, wing span for the rotational gusts
  Nanoseconds sample_time = 1'000'000;  // ns, turbulence grid
};

struct DisturbanceParams {
  Eigen::Vector3d wind_earth = Eigen::Vector3d::Zero();  // m/s, earth NED
  std::array<TimeProfile, 3> wind_profile;               // m/s, earth NED, added to wind_earth
  DrydenParams turbulence;
  std::array<TimeProfile, 3> force_body;   // N, body FRD
  std::array<TimeProfile, 3> moment_body;  // N m, body FRD
};

/// Loads `plant.disturbances` (wind_earth_m_s, wind_profile_m_s.{x,y,z}, turbulence.*,
/// force_body_N.{x,y,z},
/// moment_body_Nm.{x,y,z}).
DisturbanceParams load_disturbance_params(const config::ParamReader& block);

class Disturbances {
 public:
  using Gust = Eigen::Matrix<double, 6, 1>;  // [u_g v_g w_g] m/s, [p_g q_g r_g] rad/s, body FRD

  Disturbances(const DisturbanceParams& params, std::uint64_t run_seed);

  void prepare_until(Nanoseconds t);
  Eigen::Vector3d wind_earth(double t_s) const;
  Eigen::Matrix<double, 6, 1> gust_body(double t_s) const;
  Eigen::Vector3d force_body(double t_s) const;
  Eigen::Vector3d moment_body(double t_s) const;
  bool any() const;

 private:
  /// x⁺ = decay·x + step_std·N(0,1); stationary standard deviation stationary_std.
  struct FirstOrderFilter {
    double decay = 0;
    double step_std = 0;
    double stationary_std = 0;
  };
  /// A second-order velocity gust (H_v or H_w, states z1, z2) and the rotational gust it drives
  /// (H_r or H_q, state 3): z⁺ = transition·z + step_factor·N(0, I₃), velocity = velocity_output·z,
  /// rotational gust = z(2); stationary covariance stationary_factor·stationary_factorᵀ.
  struct CoupledFilter {
    Eigen::Matrix3d transition = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d step_factor = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d stationary_factor = Eigen::Matrix3d::Zero();
    Eigen::RowVector3d velocity_output = Eigen::RowVector3d::Zero();
  };
  enum Stream { kStreamU, kStreamV, kStreamW, kStreamP, kStreamCount };

  /// Moves the filter states to grid point `index` (draws of that index) and returns the gust
  /// there.
  Gust advance_filters(std::uint64_t index);

  DisturbanceParams params_;
  RandomStream streams_[kStreamCount];
  FirstOrderFilter u_filter_;
  FirstOrderFilter p_filter_;
  CoupledFilter lateral_filter_;   // v_g, r_g
  CoupledFilter vertical_filter_;  // w_g, q_g
  double u_state_ = 0;
  double p_state_ = 0;
  Eigen::Vector3d lateral_state_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d vertical_state_ = Eigen::Vector3d::Zero();
  // The retained grid: gust at t_n for n = first_index_, first_index_ + 1, ...
  std::vector<Gust> grid_;
  std::uint64_t first_index_ = 0;
  Nanoseconds prepared_until_ = 0;  // t of the latest prepare_until call
};

}  // namespace indisim::plant
