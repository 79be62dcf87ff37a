#include "plant/plant_runner.hpp"

#include <algorithm>

namespace indisim::plant {

PlantRunner::PlantRunner(std::unique_ptr<Disturbances> disturbances,
                         std::unique_ptr<PlantModel> model, const IntegratorParams& integrator,
                         std::vector<command_path::CommandChannelParams> command_path,
                         Nanoseconds period, Nanoseconds output_step)
    : disturbances_(std::move(disturbances)),
      model_(std::move(model)),
      integrator_(*model_, integrator),
      command_path_(
          std::move(command_path),
          std::span<const double>(model_->initial_command().data(),
                                  static_cast<std::size_t>(model_->initial_command().size()))),
      period_(period),
      intervals_per_period_(static_cast<int>(
          std::max<std::int64_t>(kMinGridIntervals, ceil_div(period, output_step)))),
      state_(model_->initial_state()),
      delivered_(model_->initial_command()),
      outputs_(static_cast<Eigen::Index>(model_->truth_signals().size())) {
  integrator_.reset(0, state_);
  integrator_.hold_command(std::span<const double>(delivered_.data(), delivered_.size()));
}

void PlantRunner::sample_outputs(Nanoseconds t, const Eigen::VectorXd& state, TruthSegment& out) {
  model_->outputs(ns_to_seconds(t), state, delivered_, outputs_);
  out.times.push_back(t);
  out.values.insert(out.values.end(), outputs_.data(), outputs_.data() + outputs_.size());
}

void PlantRunner::judge(const Eigen::VectorXd& y, TruthSegment& out) const {
  if (!y.allFinite()) {
    out.crashed = true;
    out.crash_reason = "non-finite truth";
    return;
  }
  if (auto violation = model_->envelope_violation(y)) {
    out.crashed = true;
    out.crash_reason = *violation;
  }
}

void PlantRunner::initial_segment(TruthSegment& out) {
  out.times.clear();
  out.values.clear();
  out.crashed = false;
  out.crash_reason.clear();
  if (disturbances_) disturbances_->prepare_until(0);
  sample_outputs(0, state_, out);
  judge(outputs_, out);
}

std::optional<std::string> PlantRunner::step(std::int64_t k, std::span<const double> command,
                                             TruthSegment& out) {
  out.times.clear();
  out.values.clear();
  out.crashed = false;
  out.crash_reason.clear();
  const Nanoseconds t_start = k * period_;
  const Nanoseconds t_end = t_start + period_;
  if (disturbances_) disturbances_->prepare_until(t_end);
  command_path_.push(t_start, command);

  auto grid_time = [&](int j) { return t_start + (period_ * j) / intervals_per_period_; };
  Nanoseconds t = t_start;
  int next_grid = 0;
  const auto hold = [&](Nanoseconds at) {
    command_path_.delivered(at, std::span<double>(delivered_.data(), delivered_.size()));
    integrator_.hold_command(std::span<const double>(delivered_.data(), delivered_.size()));
  };
  hold(t);
  // The first grid point is the right limit at t_k: the new command is already delivered.
  sample_outputs(t, state_, out);
  next_grid = 1;
  // When the solver gives up, wherever in the period: a crash if the truth at the last state it
  // reached (at t_state) is non-finite or outside the envelope (the vehicle diverged), else an
  // error (the run fails). The envelope is a bound on the truth, so the truth is judged, not the
  // state vector.
  Nanoseconds t_state = t;
  const auto solver_failed = [&](const std::string& error) -> std::optional<std::string> {
    model_->outputs(ns_to_seconds(t_state), state_, delivered_, outputs_);
    judge(outputs_, out);
    if (out.crashed || !state_.allFinite()) {
      out.crashed = true;
      if (out.crash_reason.empty()) out.crash_reason = error;
      return std::nullopt;
    }
    return error;
  };
  while (t < t_end) {
    const Nanoseconds t_switch = command_path_.next_switch(t, t_end);
    while (next_grid <= intervals_per_period_ && grid_time(next_grid) <= t_switch) {
      const Nanoseconds t_grid = grid_time(next_grid);
      if (auto error = integrator_.advance(t_grid, t_switch, state_)) return solver_failed(*error);
      t_state = t_grid;
      sample_outputs(t_grid, state_, out);
      ++next_grid;
    }
    if (grid_time(next_grid - 1) != t_switch) {
      if (auto error = integrator_.advance(t_switch, t_switch, state_))
        return solver_failed(*error);
      t_state = t_switch;
    }
    t = t_switch;
    if (t < t_end) hold(t);
  }
  judge(outputs_, out);
  return std::nullopt;
}

}  // namespace indisim::plant
