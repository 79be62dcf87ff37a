// Builds controllers from `controller` / `controllers.<NAME>` blocks, with the types registered by
// the vehicles' folders (controller_registry.hpp).
//
// Keys read here: `type` (which controllers exist depends on plant.model; the first registered type
// is the default), and with `type: plugin` the plug-in library's path `library`
// (controller/plugin.hpp; the scenario composition has made a relative path absolute). The
// remaining keys belong to the type; keys that only another type of the same plant uses are ignored
// with a warning (errors when given with --set). `controller.period_s` is the scenario's control
// period, read by the scenario loader.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "common/config.hpp"
#include "controller/controller.hpp"

namespace indisim::controller {

/// The `type` of a block whose controller comes from a plug-in library (`library`).
inline constexpr const char* kPluginType = "plugin";

/// Controller types available for a plant model, in registration order.
std::vector<std::string> controller_type_names(const std::string& plant_model);

/// Reads and validates a controller block and builds the controller (throws ConfigError naming the
/// key path, an unknown type with the list of the plant model's types).
std::unique_ptr<Controller> build_controller(const config::ParamReader& block,
                                             const std::string& plant_model,
                                             const ControllerContext& context);

}  // namespace indisim::controller
