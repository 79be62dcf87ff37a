// How a controller type registers itself (controller_factory.hpp joins the registrations).
//
// A controller type is one ControllerDescriptor of its parameter struct, returned by a function
// next to the controller (e.g. pitch_rate_indi_descriptor() in controller/citation/). Each vehicle
// folder controller/<v>/ keeps the list of its types in `controller::<v>::controllers()` (file
// controller/<v>/<v>_controllers.cpp, one line per type); the factory joins those lists for every
// name in INDISIM_VEHICLES (the top-level CMakeLists.txt) through the generated vehicle_list.inc.
// A plug-in library registers one more type the same way, from outside the build
// (controller/plugin.hpp); the factory loads it when a block says `type: plugin`.
//
// Building a type from its block (build_controller): load, then validate, then make. Errors name
// the key path: the loader's through ParamReader::fail, a KeyError (controller.hpp) from validate
// or make as <block>.<key>, any other std::invalid_argument (e.g. a signal the run lacks) as
// <block>.
#pragma once

#include <vector>

#include "controller/controller_descriptor.hpp"

namespace indisim::controller {

// Declares controller::<v>::controllers() for every registered vehicle.
#define INDISIM_VEHICLE(v)                         \
  namespace v {                                    \
  std::vector<RegisteredController> controllers(); \
  }
#include "vehicle_list.inc"
#undef INDISIM_VEHICLE

}  // namespace indisim::controller
