// `indisim keys SCENARIO.yaml [--set ...] [--json]`: every key with its type, unit, range, default,
// current value and description.
#include <cstdio>

#include "orchestrator/cli/commands.hpp"
#include "orchestrator/component_builders.hpp"
#include "orchestrator/run_result.hpp"
#include "scenario/composition.hpp"

namespace indisim::cli {
namespace {

void print_table(const std::vector<config::KeyInfo>& catalog) {
  // The description last: it is the longest column, and the others stay aligned before it.
  std::printf("%-44s %-8s %-8s %-22s %-16s %-16s %s\n", "key", "type", "unit", "range", "default",
              "value", "description");
  for (const auto& key : catalog) {
    std::printf("%-44s %-8s %-8s %-22s %-16s %-16s %s\n", key.path.c_str(), key.type.c_str(),
                key.unit.c_str(), key.range.c_str(), key.default_value.c_str(),
                key.current_value.c_str(), key.description.c_str());
  }
}

// One object per key, the table's columns as text fields, in the table's order.
void print_json(const std::vector<config::KeyInfo>& catalog) {
  using orchestrator::json_string;
  std::printf("[");
  for (std::size_t i = 0; i < catalog.size(); ++i) {
    const auto& key = catalog[i];
    std::printf(
        "%s\n  {\"key\": %s, \"type\": %s, \"unit\": %s, \"range\": %s, \"default\": %s, "
        "\"value\": %s, \"description\": %s}",
        i ? "," : "", json_string(key.path).c_str(), json_string(key.type).c_str(),
        json_string(key.unit).c_str(), json_string(key.range).c_str(),
        json_string(key.default_value).c_str(), json_string(key.current_value).c_str(),
        json_string(key.description).c_str());
  }
  std::printf("\n]\n");
}

}  // namespace

void register_keys_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string scenario_file;
    std::vector<std::string> sets;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand("keys", "list every configuration key of a scenario");
  command->footer(
      "Example: indisim keys config/scenarios/citation_3211.yaml --set sensors.profile=phlab");
  command->add_option("scenario", options->scenario_file, "scenario YAML file")->required();
  command->add_option("--set", options->sets, "override KEY=VALUE");
  command->add_flag("--json", options->json, "print a JSON array of objects instead of a table");
  command->callback([options, &exit_code] {
    std::vector<config::KeyInfo> catalog;
    config::LoadContext context;
    context.catalog = &catalog;
    const YAML::Node root =
        scenario::resolve_scenario_file(options->scenario_file, options->sets, context);
    orchestrator::load_scenario(root, context);
    if (options->json)
      print_json(catalog);
    else
      print_table(catalog);
    exit_code = kExitCompleted;
  });
}

}  // namespace indisim::cli
