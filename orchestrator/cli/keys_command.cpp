// `indisim keys SCENARIO.yaml [--set ...]`: every key with its type, unit, range, default and
// current value.
#include <cstdio>

#include "orchestrator/cli/commands.hpp"
#include "orchestrator/component_builders.hpp"
#include "scenario/composition.hpp"

namespace indisim::cli {

void register_keys_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string scenario_file;
    std::vector<std::string> sets;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("keys", "list every configuration key of a scenario");
  command->footer(
      "Example: indisim keys config/scenarios/citation_3211.yaml --set sensors.profile=phlab");
  command->add_option("scenario", options->scenario_file, "scenario YAML file")->required();
  command->add_option("--set", options->sets, "override KEY=VALUE");
  command->callback([options, &exit_code] {
    std::vector<config::KeyInfo> catalog;
    config::LoadContext context;
    context.catalog = &catalog;
    const YAML::Node root =
        scenario::resolve_scenario_file(options->scenario_file, options->sets, context);
    orchestrator::load_scenario(root, context);
    std::printf("%-44s %-8s %-8s %-22s %-16s %s\n", "key", "type", "unit", "range", "default",
                "value");
    for (const auto& key : catalog) {
      std::printf("%-44s %-8s %-8s %-22s %-16s %s\n", key.path.c_str(), key.type.c_str(),
                  key.unit.c_str(), key.range.c_str(), key.default_value.c_str(),
                  key.current_value.c_str());
    }
    exit_code = kExitCompleted;
  });
}

}  // namespace indisim::cli
