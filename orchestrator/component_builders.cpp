#include "orchestrator/component_builders.hpp"

#include "controller/controller_factory.hpp"
#include "plant/plant_factory.hpp"
#include "plant/plant_runner.hpp"
#include "scenario/composition.hpp"
#include "sensors/sensor_emulator.hpp"

namespace indisim::orchestrator {
namespace {

class Builders final : public scenario::ComponentBuilders {
 public:
  scenario::PlantFacts build_plant(const config::ParamReader& block,
                                   std::uint64_t seed) const override {
    plant::PlantSetup setup = plant::build_plant(block, seed);
    scenario::PlantFacts facts;
    facts.model = setup.model_name;
    facts.truth = setup.model->truth_signals();
    facts.actuators = setup.model->actuators();
    for (const auto& range : setup.model->actuator_ranges())
      facts.actuator_ranges.emplace_back(range.min, range.max);
    Eigen::VectorXd y(static_cast<Eigen::Index>(facts.truth.size()));
    setup.model->outputs(0.0, setup.model->initial_state(), setup.model->initial_command(), y);
    facts.initial_truth.assign(y.data(), y.data() + y.size());
    facts.min_period = plant::PlantRunner::kMinGridIntervals;
    return facts;
  }
  void build_sensors(const config::ParamReader& block, const RunFacts& facts) const override {
    sensors::load_sensor_params(block, facts.truth, facts.actuators);
  }
  std::vector<std::string> build_controller(const config::ParamReader& block, const RunFacts& facts,
                                            const YAML::Node& plant_block) const override {
    const controller::ControllerContext context{facts.truth, facts.references, facts.actuators,
                                                facts.period, &plant_block};
    std::vector<std::string> keys;
    for (const auto& output :
         controller::build_controller(block, facts.plant_model, context)->diagnostic_outputs()) {
      keys.push_back(output.key());
    }
    return keys;
  }
};

}  // namespace

const scenario::ComponentBuilders& component_builders() {
  static const Builders builders;
  return builders;
}

scenario::Scenario load_scenario(const YAML::Node& root, config::LoadContext& context,
                                 std::int64_t seed_override) {
  return scenario::load_scenario(root, context, component_builders(), seed_override);
}

scenario::Scenario load_scenario_file(const std::string& file, const std::vector<std::string>& sets,
                                      const std::vector<std::string>& swaps,
                                      std::int64_t seed_override) {
  config::LoadContext context;
  try {
    YAML::Node root = scenario::resolve_scenario_file(file, sets, context);
    scenario::append_swaps(root, swaps);
    return load_scenario(root, context, seed_override);
  } catch (const YAML::Exception& error) {
    // A conversion no loader checked (a list where a name belongs): still the configuration's.
    throw config::ConfigError(file, error.what());
  }
}

}  // namespace indisim::orchestrator
