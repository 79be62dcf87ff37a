// The facts of one run that every component node needs, decided once by the orchestrator from the
// validated scenario and sent with CONFIGURE (idl/RunFacts.idl), so that a node builds only its own
// block and never composes, validates or builds the rest of the scenario.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "common/signals.hpp"
#include "common/swap_schedule.hpp"
#include "common/time.hpp"

namespace indisim {

/// One block of the resolved scenario, as YAML text.
struct ConfigBlock {
  /// Its key path: "plant", "sensors", "reference", "controller", "controllers.<NAME>".
  std::string path;
  std::string yaml;  // a mapping ("{}" when the scenario has no such block)
  bool operator==(const ConfigBlock&) const = default;
};

struct RunFacts {
  std::string scenario;     // scenario name (logs only)
  std::uint64_t seed = 0;   // run seed: every random stream of the run derives from it
  Nanoseconds period = 0;   // ns, control period T
  std::int64_t steps = 0;   // control steps (trace rows): floor(duration / T)
  std::string plant_model;  // plant.model
  SignalLayout truth;       // truth signals in truth-frame order; also the measured signals
  std::vector<double> initial_truth;  // truth at t = 0 (trimmed), truth order, signal units
  SignalLayout actuators;             // commands, in command order
  SignalLayout references;            // signals with a reference, in reference order
  SwapSchedule swaps;                 // the controller schedule at the start (scenario `swaps`)
  std::vector<std::string> standby_controllers;  // the NAMEs of the `controllers.<NAME>` blocks
  /// What the components build from: the blocks plant, sensors, reference, controller, and
  /// controllers.<NAME> of each standby.
  std::vector<ConfigBlock> blocks;

  /// The block at `path`; throws std::out_of_range naming it when the facts have none.
  const ConfigBlock& block(std::string_view path) const;
  bool has_block(std::string_view path) const;
};

}  // namespace indisim
