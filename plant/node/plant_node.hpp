// The plant's DDS node: translates between topics and PlantRunner, nothing else (its lifecycle:
// common/dds/component_node.hpp).
//
// Inputs:  run_control (the run facts, the blocks `plant` and `sensors`, whose `cmd` keys configure
//          the command path that runs here), step_grant (how far it may go, and the controller
//          schedule), actuator_commands (u_c(k) of every controller; only the one in charge at step
//          k per the schedule drives the plant).
// Outputs: truth frame k+1 after integrating [t_k, t_k+1] with u_c(k), with the command it
//          applied; truth frame 0 (initial truth) after the first grant; the frames of every run
//          of a session advanced while handling the samples available go out in one truth_frames
//          sample; component_status "plant".
// Lockstep: command k is integrated only once truth frame k was published and step k+1 is
//          granted; a command of the controller in charge for any other step, a second one for
//          a step, or a command from a participant the grants do not name for its controller
//          fails the run ("unexpected writer on actuator_commands"). The runs of a session advance
//          together: once every run that may advance has its command, the plant integrates each and
//          sends their frames in one sample, so the runs of a lane move around the ring as one wave
//          (one sample per hop) instead of R samples chasing each other. Runs are independent: this
//          changes no number, only when frames are sent.
#pragma once

#include "common/dds/component_node.hpp"

namespace indisim::plant {

extern dds::NodeFactory* const make_plant_node;

}  // namespace indisim::plant
