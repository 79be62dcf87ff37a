// The wiring of every component for validation: scenario::load_scenario builds each block with
// these (the plant's model, the sensor emulator's parameters, each controller), so that a bad
// configuration is rejected before anything runs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "scenario/scenario.hpp"

namespace indisim::orchestrator {

/// The builders of the components this executable holds.
const scenario::ComponentBuilders& component_builders();

/// scenario::load_scenario with component_builders().
scenario::Scenario load_scenario(const YAML::Node& root, config::LoadContext& context,
                                 std::int64_t seed_override = -1);

/// The validation `indisim run` does before it starts anything: `file` with its includes and
/// profiles, the `--set` overrides and `--swap` entries applied, every block built. Throws
/// config::ConfigError naming the key path, also for a YAML conversion no loader checked.
scenario::Scenario load_scenario_file(const std::string& file, const std::vector<std::string>& sets,
                                      const std::vector<std::string>& swaps,
                                      std::int64_t seed_override = -1);

}  // namespace indisim::orchestrator
