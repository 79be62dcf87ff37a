// A resolved scenario (composition.hpp) validated completely before anything runs, and the facts of
// its run every component needs (common/run_facts.hpp), decided here once.
//
// Top-level keys: name, description, duration_s (s, up to 1e6), seed (default 1; --seed
// overrides), plant, sensors, controller, controllers.<NAME>, reference, score.signals,
// timeouts.{ready_s, step_s, heartbeat_s}, hot_plug.shadow_steps, swaps: [{t_s: T, to: NAME}, ...]
// (scheduled controller swaps; `indisim run --swap T:NAME` appends to them): control goes to
// `controllers.NAME` ("controller": the main block) at the first control instant at or after T;
// trace.diagnostics (default false): trace.csv gets one column per diagnostic output of the main
// controller (`controller` block), NaN at steps where a controller with other diagnostics is in
// charge. Every key is validated before anything runs; an unknown key is an error naming its path.
//
// Validation builds every component's block, but this library knows no component: the caller (the
// orchestrator) injects the builders (ComponentBuilders), so that scenario/ depends on common/
// alone and the components can depend on it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/config.hpp"
#include "common/run_facts.hpp"
#include "common/signals.hpp"
#include "common/time.hpp"

namespace indisim::scenario {

struct Timeouts {
  double ready_s = 4.0;      // s, every component ready after the run was configured
  double step_s = 3.0;       // s, longest wall time without progress
  double heartbeat_s = 2.5;  // s, longest silence of a component
};

/// What building the plant block tells the rest of the scenario.
struct PlantFacts {
  std::string model;       // plant.model
  SignalLayout truth;      // truth signals (also the measured signals)
  SignalLayout actuators;  // commands
  // Per actuator its travel {min, max} in its unit (infinite where the model has no limit).
  std::vector<std::pair<double, double>> actuator_ranges;
  std::vector<double> initial_truth;  // truth at t = 0, truth order
  /// ns, the shortest control period the plant's truth grid can represent (distinct ns instants)
  Nanoseconds min_period = 1;
};

/// Builds (and so validates) each component's block; every method throws config::ConfigError
/// naming the key path of what is wrong.
class ComponentBuilders {
 public:
  virtual ~ComponentBuilders() = default;
  /// The block `plant`, with the run seed.
  virtual PlantFacts build_plant(const config::ParamReader& block, std::uint64_t seed) const = 0;
  /// The block `sensors` for the run's truth and actuators.
  virtual void build_sensors(const config::ParamReader& block, const RunFacts& facts) const = 0;
  /// A controller block (`controller`, `controllers.<NAME>`) for the run; `plant_block` is the
  /// scenario's plant block (on-board model knowledge). Returns the keys of the controller's
  /// diagnostic outputs ("<name>_<unit>", in the order it reports them).
  virtual std::vector<std::string> build_controller(const config::ParamReader& block,
                                                    const RunFacts& facts,
                                                    const YAML::Node& plant_block) const = 0;
};

struct Scenario {
  std::string text;          // the resolved document as YAML (DIR/scenario.yaml)
  YAML::Node root;           // the resolved document
  Nanoseconds duration = 0;  // ns
  RunFacts facts;            // what every component configures the run from
  std::vector<std::string> score_signals;
  std::vector<std::pair<double, double>> actuator_ranges;  // as PlantFacts says
  /// trace.diagnostics: the keys of the main controller's diagnostic outputs (empty: none traced).
  std::vector<std::string> trace_diagnostics;
  Timeouts timeouts;
  std::int64_t hot_plug_shadow_steps = 10;  // a joined controller shadows this long (steps)
  std::vector<std::string> warnings;

  const std::string& name() const { return facts.scenario; }
};

/// Validates a resolved document completely (plant, sensors, every controller, reference, swaps,
/// timeouts, unknown keys) and decides its run facts. `seed_override` < 0 keeps the document's
/// seed. Throws config::ConfigError.
Scenario load_scenario(const YAML::Node& root, config::LoadContext& context,
                       const ComponentBuilders& builders, std::int64_t seed_override = -1);

/// Writes the seed the run uses into the document and its text, so that the file alone repeats
/// the run.
void record_seed(Scenario& scenario);

}  // namespace indisim::scenario
