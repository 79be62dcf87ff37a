// The sensor emulator's DDS node: truth in, measurements out (one hop of the lockstep ring; its
// lifecycle: common/dds/component_node.hpp).
//
// Inputs:  run_control (the run facts and the block `sensors`), truth_frames (frame k of a run:
//          the truth over [t_k-1, t_k]).
// Outputs: measurement frame k (SensorEmulator at t_k), with the command the plant applied; the
//          frames of every run of a session whose truth was available together in one
//          measurement_frames sample; component_status "sensors".
// Lockstep: truth frames are taken in step order; any other step is counted as out of order and
// ignored.
#pragma once

#include "common/dds/component_node.hpp"

namespace indisim::sensors {

extern dds::NodeFactory* const make_sensors_node;

}  // namespace indisim::sensors
