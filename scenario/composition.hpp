// Scenario files: composition and overrides (docs/reference/scenarios.md).
//
// A scenario is one YAML file in config/scenarios/, composed from reusable parts:
//   include: [../vehicles/citation500.yaml, ...]  merged first, in order (paths relative to the
//                                                 file);
//   sensors.profile: phlab                        config/sensors/phlab.yaml merged under `sensors`;
//   controller.library: build/libmy.so            a plug-in, made absolute against the file.
// Precedence: named profile < included parts < scenario file < --set KEY=VALUE (VALUE is YAML
// flow). The resolved document (DIR/scenario.yaml) is the only configuration of a run; what each
// component builds from travels with the run (scenario.hpp, common/run_facts.hpp), so a remote node
// needs no file system.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "common/config.hpp"

namespace indisim::scenario {

/// Reads a scenario file with its includes and profiles and applies `--set` overrides
/// ("key.path=VALUE"). Records the --set leaf paths in `context`. Throws ConfigError.
YAML::Node resolve_scenario_file(const std::filesystem::path& file,
                                 const std::vector<std::string>& overrides,
                                 config::LoadContext& context);

/// Makes the plug-in library paths of a document's controller blocks (`controller.library`,
/// `controllers.<NAME>.library`) that are relative absolute against `directory`. A path is relative
/// to the file that names it (a --set value: to the scenario file); the resolved document then
/// holds paths every process of the run can open (batch lanes, nodes started elsewhere).
void resolve_library_paths(YAML::Node& document, const std::filesystem::path& directory);

/// Applies one "key.path=VALUE" override to a document (used for --set and batch variations).
void apply_override(YAML::Node& root, const std::string& assignment, config::LoadContext& context);

/// Appends "T:NAME" swaps (indisim run --swap) to a document's `swaps` list.
void append_swaps(YAML::Node& root, const std::vector<std::string>& swaps);

/// Emits a document as block YAML text.
std::string emit_yaml(const YAML::Node& root);

}  // namespace indisim::scenario
