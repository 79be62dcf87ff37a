#include "controller/controller_factory.hpp"

#include <functional>
#include <stdexcept>

#include "controller/citation/citation_controllers.hpp"
#include "controller/citation/pitch_rate_indi.hpp"
#include "controller/linear_indi.hpp"
#include "controller/missile/missile_rate_control.hpp"

namespace indisim::controller {
namespace {

struct TypeEntry {
  std::string plant_model;
  std::string type;
  std::function<void(const config::ParamReader&)> load_keys;
  std::function<std::unique_ptr<Controller>(const config::ParamReader&, const ControllerContext&)>
      make;
};

const std::vector<TypeEntry>& types() {
  static const std::vector<TypeEntry> entries = [] {
    std::vector<TypeEntry> out = {
        {"linear", "indi", [](const config::ParamReader& block) { load_linear_indi_params(block); },
         [](const config::ParamReader& block,
            const ControllerContext& context) -> std::unique_ptr<Controller> {
           return std::make_unique<LinearIndi>(load_linear_indi_params(block), context);
         }},
    };
    for (const auto& type : citation::citation_controller_types()) {
      out.push_back({"citation", type,
                     [type](const config::ParamReader& block) {
                       citation::load_citation_controller_params(type, block);
                     },
                     [type](const config::ParamReader& block, const ControllerContext& context) {
                       return citation::make_citation_controller(type, block, context);
                     }});
    }
    out.push_back(
        {"citation", "pitch_rate_indi",
         [](const config::ParamReader& block) { citation::load_pitch_rate_indi_params(block); },
         [](const config::ParamReader& block, const ControllerContext& context) {
           return citation::make_pitch_rate_indi(block, context);
         }});
    for (const auto& type : missile_controller_types()) {
      out.push_back({"missile", type,
                     [type](const config::ParamReader& block) {
                       if (type == "indi_rate")
                         load_indi_rate_params(block);
                       else
                         load_pi_incremental_params(block);
                     },
                     [type](const config::ParamReader& block, const ControllerContext& context) {
                       return make_missile_controller(type, block, context);
                     }});
    }
    return out;
  }();
  return entries;
}

std::set<std::string> keys_of_other_types(const std::string& plant_model, const std::string& type,
                                          const std::string& prefix) {
  std::set<std::string> keys;
  for (const auto& entry : types()) {
    if (entry.plant_model != plant_model || entry.type == type) continue;
    std::vector<config::KeyInfo> catalog;
    config::LoadContext describe;
    describe.catalog = &catalog;
    try {
      entry.load_keys(config::ParamReader(YAML::Node(), prefix, describe));
    } catch (const config::ConfigError&) {
      // Required keys are absent in describe mode; what was read until then is in the catalogue.
    }
    for (const auto& info : catalog) keys.insert(info.path.substr(prefix.size() + 1));
  }
  return keys;
}

}  // namespace

std::vector<std::string> controller_type_names(const std::string& plant_model) {
  std::vector<std::string> out;
  for (const auto& entry : types()) {
    if (entry.plant_model == plant_model) out.push_back(entry.type);
  }
  return out;
}

std::unique_ptr<Controller> build_controller(const config::ParamReader& block,
                                             const std::string& plant_model,
                                             const ControllerContext& context) {
  const auto names = controller_type_names(plant_model);
  if (names.empty()) block.fail("type", "no controller exists for plant.model " + plant_model);
  const std::string type = block.text("type", names.front(), names);
  block.context().tolerate(block.path(), keys_of_other_types(plant_model, type, block.path()),
                           block.path() + ".type " + type);
  for (const auto& entry : types()) {
    if (entry.plant_model != plant_model || entry.type != type) continue;
    try {
      return entry.make(block, context);
    } catch (const std::invalid_argument& error) {
      throw config::ConfigError(block.path(), error.what());
    }
  }
  block.fail("type", "unknown controller type " + type);
}

}  // namespace indisim::controller
