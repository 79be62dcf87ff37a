// A controller's DDS node: measurements in, commands out (one hop of the lockstep ring; its
// lifecycle: common/dds/component_node.hpp).
//
// Inputs:  run_control (the run facts and the blocks `plant`, for on-board model knowledge, and
//          `reference`), measurement_frames (frame k of a run).
// Outputs: command k from the controller named `options.controller_name` ("controller" is the
//          block `controller`, any other name the block `controllers.<NAME>`, or for a hot-plugged
//          controller the `controller:` block of its own file), with the controller's diagnostic
//          outputs (controller.hpp) after that step; the reference is evaluated here from the
//          scenario's `reference` block (scenario/reference.hpp), never received; the commands of
//          every run of a session whose measurements were available together go out in one
//          actuator_commands sample keyed by the controller's name; component_status
//          "controller:<name>".
// A hot-plugged controller's own block is checked like a scenario's: a key no loader reads is an
//          error (the join is refused), one of another controller type a warning.
// Lockstep: measurement frames are taken in step order; any other step is out of order and ignored.
#pragma once

#include "common/dds/component_node.hpp"

namespace indisim::controller {

extern dds::NodeFactory* const make_controller_node;

}  // namespace indisim::controller
