// A controller type compiled outside indisim, in a shared library of its own (docs/PLUGINS.md).
//
// The library declares its type exactly as a built-in type does, with a ControllerDescriptor
// (controller_descriptor.hpp: type name, plant.model, loader, checks, factory), and exports it with
// one line at namespace scope:
//
//   INDISIM_CONTROLLER_PLUGIN(ControllerDescriptor<MyParams>{.type = "my_indi", ...});
//
// A scenario selects it with `type: plugin` and `library: PATH` in a controller block; the factory
// (controller_factory.hpp) loads the library once per process and builds the controller with the
// descriptor's loader, checks and factory, so the plug-in's keys are validated like a built-in
// type's and it serves wherever a built-in does (controller, standby, hot-plug, batch).
//
// What crosses the boundary is C++ (std::string, Eigen matrices, yaml-cpp nodes, ParamReader,
// exceptions), so there is one copy of each: the plug-in takes the code of ParamReader and
// SignalLayout from the indisim executable that loads it (which exports those symbols,
// controller/sdk_symbols.list), and yaml-cpp and the C++ runtime from the same shared libraries.
// kPluginAbiVersion guards the layouts: the loader reads it first, through a plain C symbol, and
// refuses a library built for another one.
#pragma once

#include <cstdint>

#include "controller/controller_descriptor.hpp"

namespace indisim::controller {

/// The layout version of every type a plug-in shares with indisim (Controller, ControllerContext,
/// ControllerInput, DiagnosticOutput, KeyError, ControllerDescriptor, RegisteredController,
/// config::ParamReader and LoadContext, SignalLayout). It changes whenever one of them changes.
inline constexpr std::uint32_t kPluginAbiVersion = 2;

/// What the exported function returns: the ABI version first, then the type, built only once the
/// loader has accepted the version.
struct PluginRegistration {
  std::uint32_t abi_version;
  RegisteredController (*controller)();
};

/// The C name of the exported function (`extern "C" const PluginRegistration* NAME()`).
inline constexpr const char* kPluginEntryPoint = "indisim_controller_plugin";

}  // namespace indisim::controller

/// Exports the plug-in's controller type. The argument is a ControllerDescriptor (an expression;
/// commas inside it are fine). One per library.
#define INDISIM_CONTROLLER_PLUGIN(...)                                                \
  extern "C" __attribute__((visibility("default")))                                   \
  const ::indisim::controller::PluginRegistration*                                    \
  indisim_controller_plugin() {                                                       \
    static const ::indisim::controller::PluginRegistration registration{              \
        ::indisim::controller::kPluginAbiVersion,                                     \
        []() -> ::indisim::controller::RegisteredController { return __VA_ARGS__; }}; \
    return &registration;                                                             \
  }
