// A controller's DDS node: measurements in, commands out (one hop of the lockstep ring).
//
// Inputs:  run_control, measurement_frames (frame k of a run).
// Outputs: command k from the controller named `options.controller_name` ("controller" is
//          the scenario's `controller` block, any other name its `controllers.<NAME>` block), with
//          the controller's diagnostic outputs (controller.hpp) after that step; the reference is
//          evaluated here from the scenario text (orchestrator/reference.hpp), never received; the
//          commands of every run of a session whose measurements were available together go out
//          in one actuator_commands sample keyed by the controller's name.
//          component_status "controller:<name>".
// Lockstep: measurement frames are taken in step order; any other step is out of order and ignored.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>

#include "common/dds/node_support.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/MeasurementFramesPubSubTypes.h"
#include "idl/RunControlPubSubTypes.h"

namespace indisim::controller {

class ControllerNode {
 public:
  ControllerNode(dds::Participant& participant, dds::Dispatcher& dispatcher,
                 const dds::NodeOptions& options);
  ~ControllerNode();
  bool shutdown_requested() const { return shutdown_; }

 private:
  struct Run;
  void on_control(const RunControl& control);
  void on_measurements(const MeasurementFrames& frames);
  void on_measurement(const dds::RunKey& key, const MeasurementFrame& frame);
  void flush_commands();
  void check_readiness();

  dds::NodeOptions options_;
  dds::BatchWriter<ActuatorCommands> command_writer_;
  dds::StatusReporter status_;
  std::mutex mutex_;
  std::map<dds::RunKey, std::unique_ptr<Run>> runs_;
  std::atomic<bool> shutdown_{false};
  std::unique_ptr<dds::Reader<RunControl>> control_reader_;
  std::unique_ptr<dds::Reader<MeasurementFrames>> measurement_reader_;
};

}  // namespace indisim::controller
