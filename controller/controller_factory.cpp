#include "controller/controller_factory.hpp"

#include <algorithm>
#include <stdexcept>

#include "controller/controller_registry.hpp"
#include "controller/plugin_loader.hpp"

namespace indisim::controller {
namespace {

const std::vector<RegisteredController>& registry() {
  static const std::vector<RegisteredController> entries = [] {
    std::vector<RegisteredController> out;
    for (const auto& folder : {
#define INDISIM_VEHICLE(v) v::controllers(),
#include "vehicle_list.inc"
#undef INDISIM_VEHICLE
         }) {
      out.insert(out.end(), folder.begin(), folder.end());
    }
    return out;
  }();
  return entries;
}

std::set<std::string> keys_of_other_types(const std::string& plant_model, const std::string& type,
                                          const std::string& prefix) {
  std::set<std::string> keys;
  for (const auto& entry : registry()) {
    if (entry.plant_model != plant_model || entry.type == type) continue;
    keys.merge(config::keys_read_by(entry.read_keys, prefix));
  }
  return keys;
}

// The block's type selects a plug-in: the type its library registers (controller/plugin.hpp), which
// must control this plant model.
const RegisteredController& plugin_of(const config::ParamReader& block,
                                      const std::string& plant_model) {
  const std::string library = block.text("library",
                                         "with type plugin: the plug-in's shared library "
                                         "(absolute, or relative to the file that names it)",
                                         "");
  if (library.empty()) block.fail("library", "type plugin needs the path of its library");
  try {
    const RegisteredController& entry = load_controller_plugin(library);
    if (entry.plant_model != plant_model) {
      block.fail("library", library + ": its type " + entry.type + " controls plant.model " +
                                entry.plant_model + ", not " + plant_model);
    }
    return entry;
  } catch (const PluginError& error) {
    block.fail("library", library + ": " + error.what());
  }
}

}  // namespace

std::vector<std::string> controller_type_names(const std::string& plant_model) {
  std::vector<std::string> out;
  for (const auto& entry : registry()) {
    if (entry.plant_model == plant_model) out.push_back(entry.type);
  }
  return out;
}

std::unique_ptr<Controller> build_controller(const config::ParamReader& block,
                                             const std::string& plant_model,
                                             const ControllerContext& context) {
  const auto names = controller_type_names(plant_model);
  if (names.empty()) block.fail("type", "no controller exists for plant.model " + plant_model);
  auto choices = names;
  choices.push_back(kPluginType);
  const std::string type = block.text(
      "type", "the controller type (plugin: one from controller.library)", names.front(), choices);
  auto other_keys = keys_of_other_types(plant_model, type, block.path());
  if (type != kPluginType) other_keys.insert("library");
  block.context().tolerate(block.path(), other_keys, block.path() + ".type " + type);
  const RegisteredController* selected = nullptr;
  if (type == kPluginType) {
    selected = &plugin_of(block, plant_model);
  } else {
    const auto& entries = registry();
    const auto found = std::find_if(entries.begin(), entries.end(), [&](const auto& entry) {
      return entry.plant_model == plant_model && entry.type == type;
    });
    if (found != entries.end()) selected = &*found;
  }
  if (selected == nullptr) block.fail("type", "unknown controller type " + type);
  try {
    return selected->build(block, context);
  } catch (const KeyError& error) {
    throw config::ConfigError(block.key_path(error.key()), error.reason());
  } catch (const std::invalid_argument& error) {
    throw config::ConfigError(block.path(), error.what());
  }
}

}  // namespace indisim::controller
