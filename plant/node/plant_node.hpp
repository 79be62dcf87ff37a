// The plant's DDS node: translates between topics and PlantRunner, nothing else.
//
// Inputs:  run_control (configure/end/shutdown), step_grant (how far it may go), actuator_commands
//          (u_c(k) from the active controller; commands of standby controllers are ignored).
// Outputs: truth frame k+1 after integrating [t_k, t_k+1] with u_c(k); truth frame 0 (initial
//          truth) after the first grant; the frames of every run of a session advanced while
//          handling the samples available go out in one truth_frames sample; component_status
//          "plant".
// Lockstep: command k is integrated only once truth frame k was published and step k+1 is granted;
// a
//          command for any other step is counted as out of order and ignored. The runs of a
//          session advance together: once every run that may advance has its command
//          (advance_sessions).
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "common/dds/node_support.hpp"
#include "idl/ActuatorCommandsPubSubTypes.h"
#include "idl/RunControlPubSubTypes.h"
#include "idl/StepGrantPubSubTypes.h"
#include "idl/TruthFramesPubSubTypes.h"

namespace indisim::plant {

class PlantNode {
 public:
  PlantNode(dds::Participant& participant, dds::Dispatcher& dispatcher,
            const dds::NodeOptions& options);
  ~PlantNode();
  bool shutdown_requested() const { return shutdown_; }

 private:
  struct Run;
  void on_control(const RunControl& control);
  void on_grant(const StepGrant& grant);
  void on_commands(const ActuatorCommands& commands);
  void on_command(const dds::RunKey& key, const std::string& controller,
                  const ActuatorCommand& command);
  /// Produces the next frame of every run of a session at once, as soon as the inputs of all its
  /// runs that may advance are here, and writes them in one sample: the runs of a lane then move
  /// around the ring as one wave (one sample per hop) instead of R samples chasing each other.
  /// Runs are independent, so this changes no number, only when frames are sent.
  void advance_sessions();
  void advance(const dds::RunKey& key, Run& run, const std::vector<double>& input);
  void check_readiness();

  dds::NodeOptions options_;
  dds::BatchWriter<TruthFrames> truth_writer_;
  dds::StatusReporter status_;
  std::mutex mutex_;
  std::map<dds::RunKey, std::unique_ptr<Run>> runs_;
  std::atomic<bool> shutdown_{false};
  // Readers last: they deliver into the members above.
  std::unique_ptr<dds::Reader<RunControl>> control_reader_;
  std::unique_ptr<dds::Reader<StepGrant>> grant_reader_;
  std::unique_ptr<dds::Reader<ActuatorCommands>> command_reader_;
};

}  // namespace indisim::plant
