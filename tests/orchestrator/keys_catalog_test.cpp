// Every key `indisim keys` lists carries a description: each shipped scenario is loaded in
// describe mode as keys_command does, with every controller type registered for its plant model,
// and each listed key (plant, integrator, disturbances, sensors of every truth signal, command path
// of every actuator, controller, reference, top level) must say what it is.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "controller/controller_factory.hpp"
#include "orchestrator/component_builders.hpp"
#include "plant/plant_factory.hpp"
#include "scenario/composition.hpp"

namespace indisim::orchestrator {
namespace {

// The catalogue `indisim keys FILE --set controller.type=TYPE` prints, as keys_command builds it;
// empty when the scenario cannot fly that type (it lacks a reference the type needs).
std::vector<config::KeyInfo> catalog_of(const std::filesystem::path& file,
                                        const std::string& type) {
  std::vector<config::KeyInfo> catalog;
  config::LoadContext context;
  context.catalog = &catalog;
  try {
    const YAML::Node root =
        scenario::resolve_scenario_file(file, {"controller.type=" + type}, context);
    (void)load_scenario(root, context);
  } catch (const std::exception&) {
    return {};
  }
  return catalog;
}

// Every shipped scenario with every controller type of its model lists keys of every block, none
// without a description, and every model's every type is listed by at least one scenario.
TEST(KeysCatalog, EveryListedKeyOfEveryModelAndControllerTypeHasADescription) {
  std::set<std::string> covered;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(INDISIM_CONFIG_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    config::LoadContext probe;
    const std::string model =
        scenario::resolve_scenario_file(entry.path(), {}, probe)["plant"]["model"].as<std::string>(
            "linear");
    for (const auto& type : controller::controller_type_names(model)) {
      SCOPED_TRACE(entry.path().filename().string() + " with controller.type " + type);
      const auto catalog = catalog_of(entry.path(), type);
      if (catalog.empty()) continue;
      covered.insert(model + " " + type);
      std::set<std::string> blocks;
      for (const auto& key : catalog) {
        EXPECT_FALSE(key.description.empty()) << key.path;
        blocks.insert(key.path.substr(0, key.path.find('.')));
        if (key.path.rfind("sensors.cmd.", 0) == 0) blocks.insert("sensors.cmd");
      }
      for (const char* block : {"plant", "sensors", "sensors.cmd", "controller", "reference"}) {
        EXPECT_TRUE(blocks.count(block)) << "no key of " << block << " listed";
      }
    }
  }
  for (const auto& model : plant::plant_model_names()) {
    for (const auto& type : controller::controller_type_names(model)) {
      EXPECT_TRUE(covered.count(model + " " + type)) << model << " " << type << ": no scenario";
    }
  }
}

}  // namespace
}  // namespace indisim::orchestrator
