#include "plant/disturbances.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

namespace indisim::plant {
namespace {

using std::numbers::pi;

// Intensity of the white noise driving the forming filters: π, the one-sided unit spectrum in rad/s
// that the √(1/π) in MIL-F-8785C's gains assumes. With it var(u_g) = σ_u²
// exactly.
constexpr double kNoiseIntensity = pi;

TimeProfile load_profile(const config::ParamReader& block, const char* axis, const char* unit) {
  TimeProfile profile;
  if (!block.has(axis)) return profile;
  const YAML::Node list = block.node()[axis];
  if (!list.IsSequence()) {
    block.fail(axis, "expected a list of {shape, t_start_s, t_end_s, amplitude}");
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const config::ParamReader item(list[i], block.key_path(axis) + "[" + std::to_string(i) + "]",
                                   block.context());
    // The unread-key check does not look inside lists, so this list's items are checked here.
    for (const auto& key : item.keys()) {
      if (key != "shape" && key != "t_start_s" && key != "t_end_s" && key != "amplitude") {
        item.fail(key, "unknown key");
      }
    }
    TimeProfile::Piece piece;
    const std::string shape =
        item.text("shape",
                  "shape of this piece: step (from t_start_s on), pulse (t_start_s to t_end_s) or "
                  "ramp (0 to amplitude over t_start_s to t_end_s)",
                  "step", {"step", "pulse", "ramp"});
    piece.shape = shape == "step"    ? TimeProfile::Shape::step
                  : shape == "pulse" ? TimeProfile::Shape::pulse
                                     : TimeProfile::Shape::ramp;
    piece.t_start_s =
        item.real("t_start_s", "start time of this piece, s", 0.0, {.unit = "s", .min = 0});
    if (piece.shape == TimeProfile::Shape::step) {
      if (item.has("t_end_s")) item.fail("t_end_s", "a step has no end (use a pulse)");
    } else {
      piece.t_end_s = item.required_real("t_end_s", "end time of this piece (pulse, ramp), s",
                                         {.unit = "s", .min = piece.t_start_s, .min_open = true});
    }
    piece.amplitude = item.required_real(
        "amplitude", "amplitude of this piece, " + std::string(unit), {.unit = unit});
    profile.pieces.push_back(piece);
  }
  block.accept_subtree(axis);
  return profile;
}

std::array<TimeProfile, 3> load_profiles(const config::ParamReader& block, const char* unit) {
  return {load_profile(block, "x", unit), load_profile(block, "y", unit),
          load_profile(block, "z", unit)};
}

// A factor F with F·Fᵀ = covariance, for a symmetric positive semi-definite covariance (robust
// where Cholesky would fail on round-off-level negative eigenvalues).
Eigen::Matrix3d covariance_factor(const Eigen::Matrix3d& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(
      0.5 * (covariance + covariance.transpose()));
  return solver.eigenvectors() * solver.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

// The second-order velocity gust H = σ√(L/(πV))·(1 + √3τs)/(1 + τs)², τ = L/V, in controllable form
// (z1' = z2, z2' = −λ²z1 − 2λz2 + ξ, gust = c·(z1 + √3τ·z2), λ = 1/τ, c = σ√(L/(πV))/τ²), followed
// by the rotational gust sign·(s/V)/(1 + T s) of it (state 3), discretised exactly over `step_s`.
struct CoupledModel {
  Eigen::Matrix3d a;
  Eigen::Vector3d b;
  Eigen::RowVector3d velocity_output;
};

CoupledModel coupled_model(double sigma, double length, double airspeed, double rotational_tau,
                           double sign) {
  const double tau = length / airspeed;
  const double lambda = 1.0 / tau;
  const double gain = sigma * std::sqrt(length / (pi * airspeed)) / (tau * tau);
  const double root3_tau = std::sqrt(3.0) * tau;
  CoupledModel model;
  model.velocity_output << gain, gain * root3_tau, 0.0;
  // d(gust)/dt = gain·(z2 + √3τ·z2'), with z2' = −λ²z1 − 2λz2 + ξ.
  const Eigen::RowVector3d gust_rate(-gain * root3_tau * lambda * lambda,
                                     gain * (1.0 - 2.0 * root3_tau * lambda), 0.0);
  const double gust_rate_noise = gain * root3_tau;
  const double rate_gain = sign / (airspeed * rotational_tau);
  model.a << 0.0, 1.0, 0.0,                  //
      -lambda * lambda, -2.0 * lambda, 0.0,  //
      0.0, 0.0, -1.0 / rotational_tau;
  model.a.row(2) += rate_gain * gust_rate;
  model.b << 0.0, 1.0, rate_gain * gust_rate_noise;
  return model;
}

}  // namespace

double TimeProfile::value(double t_s) const {
  double sum = 0;
  for (const auto& piece : pieces) {
    switch (piece.shape) {
      case Shape::step:
        if (t_s >= piece.t_start_s) sum += piece.amplitude;
        break;
      case Shape::pulse:
        if (t_s >= piece.t_start_s && t_s < piece.t_end_s) sum += piece.amplitude;
        break;
      case Shape::ramp:
        if (t_s >= piece.t_end_s) {
          sum += piece.amplitude;
        } else if (t_s > piece.t_start_s) {
          sum += piece.amplitude * (t_s - piece.t_start_s) / (piece.t_end_s - piece.t_start_s);
        }
        break;
    }
  }
  return sum;
}

DisturbanceParams load_disturbance_params(const config::ParamReader& block) {
  DisturbanceParams params;
  params.wind_earth =
      block.vector("wind_earth_m_s", "constant wind [north, east, down] in the earth frame, m/s",
                   params.wind_earth, 3, {.unit = "m/s"});
  params.wind_profile = load_profiles(block.child("wind_profile_m_s"), "m/s");

  const config::ParamReader turbulence = block.child("turbulence");
  DrydenParams& dryden = params.turbulence;
  dryden.enabled =
      turbulence.flag("enabled", "adds Dryden turbulence (MIL-F-8785C forming filters) to the wind",
                      dryden.enabled);
  const Eigen::Vector3d sigma =
      turbulence.vector("sigma_m_s", "turbulence intensities [σ_u, σ_v, σ_w], m/s",
                        Eigen::Vector3d(dryden.sigma_u, dryden.sigma_v, dryden.sigma_w), 3,
                        {.unit = "m/s", .min = 0});
  const Eigen::Vector3d length =
      turbulence.vector("length_m", "turbulence scale lengths [L_u, L_v, L_w], m",
                        Eigen::Vector3d(dryden.length_u, dryden.length_v, dryden.length_w), 3,
                        {.unit = "m", .min = 0, .min_open = true});
  dryden.sigma_u = sigma(0);
  dryden.sigma_v = sigma(1);
  dryden.sigma_w = sigma(2);
  dryden.length_u = length(0);
  dryden.length_v = length(1);
  dryden.length_w = length(2);
  dryden.airspeed =
      turbulence.real("airspeed_m_s", "airspeed V of the forming filters' time scales L/V, m/s",
                      dryden.airspeed, {.unit = "m/s", .min = 0, .min_open = true});
  dryden.span = turbulence.real("span_m", "wing span b of the rotational turbulence filters, m",
                                dryden.span, {.unit = "m", .min = 0, .min_open = true});
  dryden.sample_time = turbulence.sample_time("the turbulence", dryden.sample_time);

  params.force_body = load_profiles(block.child("force_body_N"), "N");
  params.moment_body = load_profiles(block.child("moment_body_Nm"), "N m");
  return params;
}

Disturbances::Disturbances(const DisturbanceParams& params, std::uint64_t run_seed)
    : params_(params),
      streams_{RandomStream(run_seed, "plant.turbulence.u"),
               RandomStream(run_seed, "plant.turbulence.v"),
               RandomStream(run_seed, "plant.turbulence.w"),
               RandomStream(run_seed, "plant.turbulence.p")} {
  const DrydenParams& dryden = params_.turbulence;
  if (!dryden.enabled) return;
  const double step_s = ns_to_seconds(dryden.sample_time);
  const double airspeed = dryden.airspeed;

  const auto first_order = [step_s](double sigma, double tau) {
    const double decay = std::exp(-step_s / tau);
    return FirstOrderFilter{decay, sigma * std::sqrt(1.0 - decay * decay), sigma};
  };
  u_filter_ = first_order(dryden.sigma_u, dryden.length_u / airspeed);
  // H_p = k/(1 + T_p s) driven with intensity π has variance k²·π/(2T_p).
  const double tau_p = 4.0 * dryden.span / (pi * airspeed);
  const double gain_p = dryden.sigma_w * std::sqrt(0.8 / airspeed) *
                        std::pow(pi / (4.0 * dryden.span), 1.0 / 6.0) / std::cbrt(dryden.length_w);
  p_filter_ = first_order(gain_p * std::sqrt(kNoiseIntensity / (2.0 * tau_p)), tau_p);

  const auto coupled = [step_s](const CoupledModel& model) {
    // Van Loan (1978): exp([−A, B·Q·Bᵀ; 0, Aᵀ]·T) = [·, G12; 0, G22], Φ = G22ᵀ, Q_d = Φ·G12.
    const Eigen::Matrix3d input = kNoiseIntensity * model.b * model.b.transpose();
    Eigen::Matrix<double, 6, 6> van_loan = Eigen::Matrix<double, 6, 6>::Zero();
    van_loan.topLeftCorner<3, 3>() = -model.a;
    van_loan.topRightCorner<3, 3>() = input;
    van_loan.bottomRightCorner<3, 3>() = model.a.transpose();
    const Eigen::Matrix<double, 6, 6> exponential = (van_loan * step_s).exp();
    CoupledFilter filter;
    filter.transition = exponential.bottomRightCorner<3, 3>().transpose();
    filter.step_factor = covariance_factor(filter.transition * exponential.topRightCorner<3, 3>());
    // Stationary covariance P: A·P + P·Aᵀ + B·Q·Bᵀ = 0, solved as (I⊗A + A⊗I)·vec(P) =
    // −vec(B·Q·Bᵀ).
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
    Eigen::Matrix<double, 9, 9> lyapunov;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        lyapunov.block<3, 3>(3 * i, 3 * j) = identity(i, j) * model.a + model.a(i, j) * identity;
      }
    }
    const Eigen::Matrix<double, 9, 1> stationary =
        lyapunov.fullPivLu().solve(-Eigen::Map<const Eigen::Matrix<double, 9, 1>>(input.data()));
    filter.stationary_factor =
        covariance_factor(Eigen::Map<const Eigen::Matrix3d>(stationary.data()));
    filter.velocity_output = model.velocity_output;
    return filter;
  };
  lateral_filter_ = coupled(coupled_model(dryden.sigma_v, dryden.length_v, airspeed,
                                          3.0 * dryden.span / (pi * airspeed), +1.0));
  vertical_filter_ = coupled(coupled_model(dryden.sigma_w, dryden.length_w, airspeed,
                                           4.0 * dryden.span / (pi * airspeed), -1.0));
  grid_.push_back(advance_filters(0));
}

Disturbances::Gust Disturbances::advance_filters(std::uint64_t index) {
  const auto draw3 = [index](const RandomStream& stream) {
    return Eigen::Vector3d(stream.normal(3 * index), stream.normal(3 * index + 1),
                           stream.normal(3 * index + 2));
  };
  const double u_noise = streams_[kStreamU].normal(index);
  const double p_noise = streams_[kStreamP].normal(index);
  if (index == 0) {
    u_state_ = u_filter_.stationary_std * u_noise;
    p_state_ = p_filter_.stationary_std * p_noise;
    lateral_state_ = lateral_filter_.stationary_factor * draw3(streams_[kStreamV]);
    vertical_state_ = vertical_filter_.stationary_factor * draw3(streams_[kStreamW]);
  } else {
    u_state_ = u_filter_.decay * u_state_ + u_filter_.step_std * u_noise;
    p_state_ = p_filter_.decay * p_state_ + p_filter_.step_std * p_noise;
    lateral_state_ = lateral_filter_.transition * lateral_state_ +
                     lateral_filter_.step_factor * draw3(streams_[kStreamV]);
    vertical_state_ = vertical_filter_.transition * vertical_state_ +
                      vertical_filter_.step_factor * draw3(streams_[kStreamW]);
  }
  Gust gust;
  gust << u_state_, lateral_filter_.velocity_output * lateral_state_,
      vertical_filter_.velocity_output * vertical_state_, p_state_, vertical_state_(2),
      lateral_state_(2);
  return gust;
}

void Disturbances::prepare_until(Nanoseconds t) {
  if (!params_.turbulence.enabled || t <= prepared_until_) return;
  const Nanoseconds step = params_.turbulence.sample_time;
  // The integrator's current interval starts at the previous call's t: the grid before it is not
  // needed.
  const auto keep_from = static_cast<std::uint64_t>(floor_div(prepared_until_, step));
  if (keep_from > first_index_) {
    const std::uint64_t drop = std::min<std::uint64_t>(keep_from - first_index_, grid_.size() - 1);
    grid_.erase(grid_.begin(), grid_.begin() + static_cast<std::ptrdiff_t>(drop));
    first_index_ += drop;
  }
  const auto last_needed = static_cast<std::uint64_t>(ceil_div(t, step));
  while (first_index_ + grid_.size() <= last_needed) {
    grid_.push_back(advance_filters(first_index_ + grid_.size()));
  }
  prepared_until_ = t;
}

Eigen::Vector3d Disturbances::wind_earth(double t_s) const {
  return params_.wind_earth + Eigen::Vector3d(params_.wind_profile[0].value(t_s),
                                              params_.wind_profile[1].value(t_s),
                                              params_.wind_profile[2].value(t_s));
}

Eigen::Matrix<double, 6, 1> Disturbances::gust_body(double t_s) const {
  if (!params_.turbulence.enabled) return Gust::Zero();
  const double position = t_s / ns_to_seconds(params_.turbulence.sample_time);
  const double first = static_cast<double>(first_index_);
  const double last = static_cast<double>(first_index_ + grid_.size() - 1);
  if (position <= first) return grid_.front();
  if (position >= last) return grid_.back();
  const double floor_position = std::floor(position);
  const auto offset = static_cast<std::size_t>(floor_position - first);
  const double fraction = position - floor_position;
  return (1.0 - fraction) * grid_[offset] + fraction * grid_[offset + 1];
}

Eigen::Vector3d Disturbances::force_body(double t_s) const {
  return {params_.force_body[0].value(t_s), params_.force_body[1].value(t_s),
          params_.force_body[2].value(t_s)};
}

Eigen::Vector3d Disturbances::moment_body(double t_s) const {
  return {params_.moment_body[0].value(t_s), params_.moment_body[1].value(t_s),
          params_.moment_body[2].value(t_s)};
}

bool Disturbances::any() const {
  const auto has_pieces = [](const std::array<TimeProfile, 3>& profiles) {
    return std::any_of(profiles.begin(), profiles.end(),
                       [](const TimeProfile& profile) { return !profile.pieces.empty(); });
  };
  return !params_.wind_earth.isZero(0.0) || has_pieces(params_.wind_profile) ||
         params_.turbulence.enabled || has_pieces(params_.force_body) ||
         has_pieces(params_.moment_body);
}

}  // namespace indisim::plant
