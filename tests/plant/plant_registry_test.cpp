// Tests of the plant model registry (plant/plant_factory.hpp, plant/plant_registry.hpp) and of the
// signal vocabulary the registered vehicles make up (vehicles/vehicle_catalogue.hpp).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "plant/plant_factory.hpp"
#include "vehicles/vehicle_catalogue.hpp"

namespace indisim::plant {
namespace {

PlantSetup build_from_text(const std::string& plant_yaml, config::LoadContext& context) {
  return build_plant(config::ParamReader(YAML::Load(plant_yaml), "plant", context), 1);
}

// Every registered model builds from its defaults alone (`plant: {model: NAME}`), with actuators,
// truth signals and a finite initial truth; the plant models are the catalogue's vehicles, in
// the same order.
TEST(PlantRegistry, EveryRegisteredModelBuildsFromItsDefaults) {
  const auto& catalogue = vehicles::vehicle_catalogue();
  ASSERT_EQ(plant_model_names().size(), catalogue.size());
  for (std::size_t i = 0; i < catalogue.size(); ++i) {
    const std::string& name = plant_model_names()[i];
    EXPECT_EQ(name, catalogue[i].name);
    config::LoadContext context;
    const PlantSetup setup = build_from_text("{model: " + name + "}", context);
    ASSERT_NE(setup.model, nullptr) << name;
    EXPECT_EQ(setup.model_name, name);
    EXPECT_GT(setup.model->actuators().size(), 0u) << name;
    Eigen::VectorXd y(static_cast<Eigen::Index>(setup.model->truth_signals().size()));
    setup.model->outputs(0.0, setup.model->initial_state(), setup.model->initial_command(), y);
    EXPECT_TRUE(y.allFinite()) << name;
    EXPECT_FALSE(setup.model->envelope_violation(y).has_value()) << name;
  }
}

// An unknown plant.model is an error naming the key and listing every registered model.
TEST(PlantRegistry, UnknownModelListsTheRegisteredNames) {
  config::LoadContext context;
  try {
    build_from_text("{model: boat}", context);
    ADD_FAILURE() << "an unknown model was accepted";
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(error.key_path(), "plant.model");
    for (const auto& name : plant_model_names()) {
      EXPECT_NE(error.reason().find(name), std::string::npos) << error.what();
    }
  }
}

// plant.integrator.method exact needs a linear time-invariant model: the linear model takes it, a
// nonlinear one (the missile) is refused with the key's path.
TEST(PlantRegistry, ExactIntegratorOnlyForALinearModel) {
  config::LoadContext context;
  EXPECT_EQ(
      build_from_text("{model: linear, integrator: {method: exact}}", context).integrator.method,
      IntegrationMethod::exact);
  try {
    build_from_text("{model: missile, integrator: {method: exact}}", context);
    ADD_FAILURE() << "a nonlinear model was accepted with the exact integrator";
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(error.key_path(), "plant.integrator.method");
    EXPECT_NE(error.reason().find("linear"), std::string::npos) << error.what();
  }
}

// A key of a model that is not selected is left unread: a warning from a file, an error when given
// with --set; a key no model reads is an error.
TEST(PlantRegistry, OtherModelsKeysWarnAndUnknownKeysFail) {
  const YAML::Node root = YAML::Load("{plant: {model: linear, mach: 2.2}}");
  {
    config::LoadContext context;
    build_plant(config::ParamReader(root["plant"], "plant", context), 1);
    EXPECT_NO_THROW(context.check_unused(root));
    ASSERT_EQ(context.warnings().size(), 1u);
    EXPECT_EQ(context.warnings()[0], "plant.mach: ignored, not used by plant.model linear");
  }
  {
    config::LoadContext context;
    context.command_line_paths.insert("plant.mach");
    build_plant(config::ParamReader(root["plant"], "plant", context), 1);
    EXPECT_THROW(context.check_unused(root), config::ConfigError);
  }
  const YAML::Node typo = YAML::Load("{plant: {model: linear, mahc: 2.2}}");
  config::LoadContext context;
  build_plant(config::ParamReader(typo["plant"], "plant", context), 1);
  EXPECT_THROW(context.check_unused(typo), config::ConfigError);
}

// The vocabulary holds every truth signal and actuator of every registered model, built from its
// defaults and, for the linear system, also as a 2-state 2-actuator MIMO system (x1 x2 u1 u2);
// names no vehicle has are not in it.
TEST(SignalVocabulary, ContainsEveryVehiclesTruthSignalsAndActuators) {
  std::vector<std::string> blocks;
  for (const auto& name : plant_model_names()) blocks.push_back("{model: " + name + "}");
  blocks.push_back("{model: linear, F: [[1, 0], [0, 2]], G: [[1, 0], [0, 1]]}");
  for (const auto& block : blocks) {
    config::LoadContext context;
    const PlantSetup setup = build_from_text(block, context);
    for (const SignalLayout* layout : {&setup.model->truth_signals(), &setup.model->actuators()}) {
      for (const auto& signal : *layout) {
        EXPECT_TRUE(vehicles::is_vocabulary_signal(signal.name)) << block << ": " << signal.name;
      }
    }
  }
  for (const char* stranger : {"zeta", "xdot", "x_1", "u1a", "", "Q"}) {
    EXPECT_FALSE(vehicles::is_vocabulary_signal(stranger)) << stranger;
  }
}

}  // namespace
}  // namespace indisim::plant
