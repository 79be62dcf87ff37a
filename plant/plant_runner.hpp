// The plant component's stepping logic, without DDS (the plant node only translates to and from
// topics).
//
// Inputs:  the command u_c(k) accepted at control instant t_k (from the active controller).
// Outputs: per control period, the truth on a fine grid over [t_k, t_k+1] (TruthSegment), the
//          envelope verdict at t_k+1, and the first segment: the initial truth at t_0.
// States:  the model state (integrated by CVODE), the command path's recent commands, the
//          disturbances' turbulence filters.
// Rates:   one step() per control period T; the grid has M = max(3, ceil(T / output_step))
//          intervals per period (at least 4 points, so the sensor emulator can interpolate with
//          cubics).
// Parameters (plant block): output_rate_hz (fine grid, default 1000), integrator.*
//          (integrator.hpp), disturbances.* (disturbances.hpp), model and its own keys
//          (plant_factory.hpp); the command path's channels (sensors.cmd.*,
//          command_path/command_path_params.hpp).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "command_path/command_path.hpp"
#include "common/time.hpp"
#include "plant/disturbances.hpp"
#include "plant/integrator.hpp"
#include "plant/plant_model.hpp"

namespace indisim::plant {

struct TruthSegment {
  std::vector<Nanoseconds> times;  // ns, grid instants
  std::vector<double> values;      // row-major [point][truth signal]
  bool crashed = false;            // truth at the segment end non-finite or outside the envelope
  std::string crash_reason;
};

class PlantRunner {
 public:
  /// The fewest grid intervals per control period; each is at least 1 ns, so this is also the
  /// shortest control period (ns) whose grid instants are distinct.
  static constexpr Nanoseconds kMinGridIntervals = 3;

  PlantRunner(std::unique_ptr<Disturbances> disturbances, std::unique_ptr<PlantModel> model,
              const IntegratorParams& integrator,
              std::vector<command_path::CommandChannelParams> command_path, Nanoseconds period,
              Nanoseconds output_step);

  const PlantModel& model() const { return *model_; }
  const Integrator& integrator() const { return integrator_; }
  /// The initial truth at t_0 (a single point) with the envelope verdict.
  void initial_segment(TruthSegment& out);
  /// Integrates [t_k, t_k+1] with command u_c(k) entering the command path at t_k.
  /// Returns an error text when the integrator fails while the state is finite and inside the
  /// envelope (a failed run); an integrator failure with a diverged state is reported as a crash in
  /// `out`.
  std::optional<std::string> step(std::int64_t k, std::span<const double> command,
                                  TruthSegment& out);

 private:
  void sample_outputs(Nanoseconds t, const Eigen::VectorXd& state, TruthSegment& out);
  void judge(const Eigen::VectorXd& y, TruthSegment& out) const;

  std::unique_ptr<Disturbances> disturbances_;
  std::unique_ptr<PlantModel> model_;
  Integrator integrator_;
  command_path::CommandPath command_path_;
  Nanoseconds period_;
  int intervals_per_period_;
  Eigen::VectorXd state_;
  Eigen::VectorXd delivered_;
  Eigen::VectorXd outputs_;
};

}  // namespace indisim::plant
