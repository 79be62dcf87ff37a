// Loads controller plug-in libraries (controller/plugin.hpp) for the factory.
#pragma once

#include <stdexcept>
#include <string>

#include "controller/controller_descriptor.hpp"

namespace indisim::controller {

/// Why a library is not a usable plug-in (it does not load, has no registration, or was built for
/// another ABI version); what() is the reason, without the path.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The controller type the library at `path` registers. Each library is loaded once per process
/// and never unloaded: the controllers built from it run its code. Thread-safe. Throws PluginError.
const RegisteredController& load_controller_plugin(const std::string& path);

}  // namespace indisim::controller
