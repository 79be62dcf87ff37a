#include "scenario/scenario.hpp"

#include <algorithm>

#include "common/names.hpp"
#include "scenario/composition.hpp"
#include "scenario/reference.hpp"

namespace indisim::scenario {
namespace {

ConfigBlock block_of(const std::string& path, const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return ConfigBlock{path, "{}\n"};
  return ConfigBlock{path, emit_yaml(node)};
}

std::vector<ScheduledSwap> load_swaps(const YAML::Node& root, const config::ParamReader& top,
                                      const RunFacts& facts) {
  std::vector<ScheduledSwap> swaps;
  if (!root["swaps"]) return swaps;
  top.accept_subtree("swaps");
  const YAML::Node list = root["swaps"];
  if (!list.IsSequence()) top.fail("swaps", "expected a list of {t_s, to}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string path = "swaps[" + std::to_string(i) + "]";
    const YAML::Node item = list[i];
    if (!item.IsMap()) throw config::ConfigError(path, "expected {t_s: T, to: NAME}");
    for (const auto& field : item) {
      const std::string key = field.first.as<std::string>();
      if (key != "t_s" && key != "to") throw config::ConfigError(path + "." + key, "unknown key");
    }
    if (!item["t_s"] || !item["to"]) throw config::ConfigError(path, "needs t_s and to");
    double t_s = 0;
    try {
      t_s = item["t_s"].as<double>();
    } catch (const YAML::Exception&) {
      throw config::ConfigError(path + ".t_s", "expected a number");
    }
    if (!(t_s >= 0)) throw config::ConfigError(path + ".t_s", "must be >= 0 s");
    if (!item["to"].IsScalar()) throw config::ConfigError(path + ".to", "expected a name");
    const std::string to = item["to"].Scalar();
    std::vector<std::string> names{std::string(kMainController)};
    names.insert(names.end(), facts.standby_controllers.begin(), facts.standby_controllers.end());
    if (std::find(names.begin(), names.end(), to) == names.end()) {
      throw config::ConfigError(path + ".to", "no controller named '" + to +
                                                  "' (controllers.<NAME>)" + suggestion(to, names));
    }
    const std::int64_t step = ceil_div(seconds_to_ns(t_s), facts.period);
    if (step >= facts.steps) throw config::ConfigError(path + ".t_s", "after the end of the run");
    swaps.push_back(ScheduledSwap{step, to});
  }
  return swaps;
}

}  // namespace

Scenario load_scenario(const YAML::Node& root, config::LoadContext& context,
                       const ComponentBuilders& builders, std::int64_t seed_override) {
  Scenario s;
  RunFacts& facts = s.facts;
  s.root = root;
  const config::ParamReader top(root, "", context);
  facts.scenario = top.text(
      "name", "the scenario's name: summary.json and the default output directory out/<name>",
      "scenario");
  // The name names the output directory (out/<name>): it must stay one directory below out/.
  if (facts.scenario.empty() || facts.scenario == "." || facts.scenario == ".." ||
      facts.scenario.find_first_of("/\\") != std::string::npos) {
    top.fail("name", "'" + facts.scenario + "' is not a name (no path separators, not . or ..)");
  }
  top.text("description", "free text about the scenario", "");
  constexpr double kMaxSeed = 9.0e15;  // seeds stay exact as doubles (YAML, JSON)
  facts.seed = static_cast<std::uint64_t>(top.integer(
      "seed", "run seed of the noise, dropout and turbulence draws (--seed overrides it)", 1,
      config::Spec{.min = 0, .max = kMaxSeed}));
  if (seed_override > static_cast<std::int64_t>(kMaxSeed)) {
    throw config::ConfigError("--seed", std::to_string(seed_override) + " is outside [0, " +
                                            config::format_double(kMaxSeed) + "]");
  }
  if (seed_override >= 0) facts.seed = static_cast<std::uint64_t>(seed_override);
  s.duration = top.duration("duration_s", "simulated duration of the run, s", seconds_to_ns(10.0),
                            config::Spec{.unit = "s", .min = 0, .max = 1e6, .min_open = true});

  const auto controller_block = top.child("controller");
  facts.period =
      controller_block.duration("period_s", "control period T: the run's step, s", 10'000'000,
                                config::Spec{.unit = "s", .min = 0, .min_open = true});
  if (facts.period <= 0) controller_block.fail("period_s", "must be at least 1 ns");
  facts.steps = s.duration / facts.period;
  if (facts.steps < 1) top.fail("duration_s", "shorter than one control period");
  if (s.duration % facts.period != 0) {
    // Rounded down, as the trace's row count is defined (floor(duration / period)), and said.
    const auto seconds = [](Nanoseconds t) { return config::format_double(ns_to_seconds(t)); };
    context.warn("duration_s " + seconds(s.duration) +
                 " s is not a multiple of controller.period_s " + seconds(facts.period) +
                 " s: the run has " + std::to_string(facts.steps) + " steps (" +
                 seconds(facts.steps * facts.period) + " s)");
  }

  PlantFacts plant = builders.build_plant(top.child("plant"), facts.seed);
  facts.plant_model = plant.model;
  facts.truth = std::move(plant.truth);
  facts.actuators = std::move(plant.actuators);
  facts.initial_truth = std::move(plant.initial_truth);
  s.actuator_ranges = std::move(plant.actuator_ranges);
  if (facts.period < plant.min_period) {
    controller_block.fail("period_s", "must be at least " + std::to_string(plant.min_period) +
                                          " ns: the plant's truth grid needs distinct ns instants");
  }

  builders.build_sensors(top.child("sensors"), facts);

  const ReferenceGenerator reference(top.child("reference"), facts.truth, facts.initial_truth);
  facts.references = reference.signals();
  std::vector<std::string> default_score;
  for (const auto& signal : facts.references) default_score.push_back(signal.name);
  s.score_signals = top.child("score").text_list(
      "signals", "signals whose RMS errors add up to rms.total", default_score);
  for (const auto& name : s.score_signals) {
    if (!facts.references.find(name)) {
      top.child("score").fail("signals", "'" + name + "' has no reference" +
                                             suggestion(name, facts.references.names()));
    }
  }

  const YAML::Node plant_node = root["plant"];
  const std::vector<std::string> main_diagnostics =
      builders.build_controller(controller_block, facts, plant_node);
  if (top.child("trace").flag(
          "diagnostics", "trace.csv gets one column per diagnostic output of the main controller",
          false))
    s.trace_diagnostics = main_diagnostics;
  const auto standbys = top.child("controllers");
  for (const auto& name : standbys.keys()) {
    if (name == kMainController) standbys.fail(name, "the name 'controller' is the main block's");
    const auto block = standbys.child(name);
    if (block.duration("period_s",
                       "control period T of this standby (must equal the scenario's), s",
                       facts.period) != facts.period) {
      block.fail("period_s", "a standby controller runs at the scenario's control period");
    }
    builders.build_controller(block, facts, plant_node);
    facts.standby_controllers.push_back(name);
  }
  facts.swaps = SwapSchedule(load_swaps(root, top, facts));

  s.hot_plug_shadow_steps =
      top.child("hot_plug")
          .integer("shadow_steps",
                   "steps a hot-plugged controller shadows the run before it may take over", 10,
                   config::Spec{.min = 0, .max = 1e9});
  const auto timeouts = top.child("timeouts");
  const config::Spec positive{.unit = "s", .min = 0.05, .max = 3600};
  s.timeouts.ready_s = timeouts.real(
      "ready_s", "longest wait for every component to be ready after the run was configured, s",
      s.timeouts.ready_s, positive);
  s.timeouts.step_s = timeouts.real("step_s", "longest wall time without a new trace row, s",
                                    s.timeouts.step_s, positive);
  // Components send a heartbeat every 0.25 s (StatusReporter): a bound below two periods would
  // fail a run for one late heartbeat.
  s.timeouts.heartbeat_s =
      timeouts.real("heartbeat_s", "longest silence of a component before its process is killed, s",
                    s.timeouts.heartbeat_s, config::Spec{.unit = "s", .min = 0.5, .max = 3600});

  context.check_unused(root);
  s.warnings = context.warnings();
  s.text = emit_yaml(root);

  for (const char* path : {"plant", "sensors", "reference", "controller"}) {
    facts.blocks.push_back(block_of(path, root[path]));
  }
  for (const auto& name : facts.standby_controllers) {
    facts.blocks.push_back(block_of("controllers." + name, root["controllers"][name]));
  }
  return s;
}

void record_seed(Scenario& scenario) {
  YAML::Node resolved = YAML::Clone(scenario.root);
  resolved["seed"] = scenario.facts.seed;
  scenario.root = resolved;
  scenario.text = emit_yaml(resolved);
}

}  // namespace indisim::scenario
