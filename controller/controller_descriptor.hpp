// A controller type as its code declares it: its parameter struct's loader, its checks against the
// run and its factory (ControllerDescriptor), and the same with the parameter type erased
// (RegisteredController), as the registry holds it. Built-in types list their descriptors in their
// vehicle folder (controller_registry.hpp); a plug-in hands one to INDISIM_CONTROLLER_PLUGIN
// (controller/plugin.hpp). Installed with the controller SDK.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "common/config.hpp"
#include "controller/controller.hpp"

namespace indisim::controller {

/// One controller type as its file declares it.
template <class Params>
struct ControllerDescriptor {
  std::string type;         // the block's `type` value
  std::string plant_model;  // the plant.model it controls
  /// Reads every key of the type (units, ranges and defaults) into its typed struct, with the
  /// checks across keys of the block; records each key read, so it also describes the keys.
  Params (*load)(const config::ParamReader& block) = nullptr;
  /// The checks of the parameters against the run that the loader cannot make (shapes against
  /// the measured signals, the on-board model it needs); throws KeyError. May be null.
  void (*validate)(const Params& params, const ControllerContext& context) = nullptr;
  /// Builds the controller from parameters the two steps above accepted.
  std::unique_ptr<Controller> (*make)(const Params& params,
                                      const ControllerContext& context) = nullptr;
};

/// A ControllerDescriptor with its parameter type erased, as the factory holds it.
struct RegisteredController {
  std::string type;
  std::string plant_model;
  /// The loader, for the keys of the types not selected.
  config::KeyReader read_keys;
  /// load, validate, make.
  std::function<std::unique_ptr<Controller>(const config::ParamReader& block,
                                            const ControllerContext& context)>
      build;

  /// Implicit, so that a folder's list is a list of descriptors.
  template <class Params>
  RegisteredController(const ControllerDescriptor<Params>& descriptor)
      : type(descriptor.type),
        plant_model(descriptor.plant_model),
        read_keys(config::key_reader(descriptor.load)),
        build([load = descriptor.load, validate = descriptor.validate, make = descriptor.make](
                  const config::ParamReader& block, const ControllerContext& context) {
          const Params params = load(block);
          if (validate != nullptr) validate(params, context);
          return make(params, context);
        }) {}
};

}  // namespace indisim::controller
