#include "orchestrator/batch/run_resolution.hpp"

#include <functional>
#include <string>

#include "orchestrator/component_builders.hpp"
#include "scenario/composition.hpp"

namespace indisim::batch {
namespace {

std::shared_ptr<scenario::Scenario> resolve_run(const BatchSpec& spec, const RunPoint& point) {
  config::LoadContext context;
  const YAML::Node root = scenario::resolve_scenario_file(spec.base, point.overrides, context);
  auto s = std::make_shared<scenario::Scenario>(
      orchestrator::load_scenario(root, context, static_cast<std::int64_t>(point.seed)));
  scenario::record_seed(*s);
  return s;
}

// ", where KEY = VALUE (the sweep's or the Monte Carlo draw)" for the varied key at or above
// `key_path`, so that a drawn value a key's validator rejects names the draw; empty for a key the
// batch does not vary.
std::string varied_value_of(const RunPoint& point, const std::string& key_path) {
  for (const auto& [key, value] : point.varied) {
    if (key_path == key || key_path.rfind(key + ".", 0) == 0 || key_path.rfind(key + "[", 0) == 0)
      return ", where " + key + " = " + value;
  }
  return "";
}

}  // namespace

std::shared_ptr<scenario::Scenario> resolve_named(const BatchSpec& spec, const RunPoint& point) {
  try {
    return resolve_run(spec, point);
  } catch (const config::ConfigError& error) {
    throw config::ConfigError(error.key_path(), "run " + std::to_string(point.index) +
                                                    varied_value_of(point, error.key_path()) +
                                                    ": " + error.reason());
  }
}

std::size_t scenario_text_hash(const scenario::Scenario& s) {
  return std::hash<std::string>{}(s.text);
}

std::shared_ptr<scenario::Scenario> resolve_validated(const BatchSpec& spec, const RunPoint& point,
                                                      std::size_t text_hash) {
  auto s = resolve_named(spec, point);
  if (scenario_text_hash(*s) != text_hash) {
    throw config::ConfigError(
        "base", "run " + std::to_string(point.index) + ": its configuration (" +
                    spec.base.string() +
                    " or a file it includes) changed since the batch validated it: the batch stops "
                    "(--resume continues it with the files as they are then)");
  }
  return s;
}

}  // namespace indisim::batch
