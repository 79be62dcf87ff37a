// The sensor emulator's DDS node: truth in, measurements out (one hop of the lockstep ring).
//
// Inputs:  run_control, truth_frames (frame k of a run: the truth over [t_k-1, t_k]).
// Outputs: measurement frame k (SensorEmulator at t_k), the frames of every run of a session
//          whose truth was available together in one measurement_frames sample;
//          component_status "sensors".
// Lockstep: truth frames are taken in step order; any other step is counted as out of order and
// ignored.
#pragma once

#include <atomic>
#include <map>
#include <memory>
#include <mutex>

#include "common/dds/node_support.hpp"
#include "idl/MeasurementFramesPubSubTypes.h"
#include "idl/RunControlPubSubTypes.h"
#include "idl/TruthFramesPubSubTypes.h"

namespace indisim::sensors {

class SensorsNode {
 public:
  SensorsNode(dds::Participant& participant, dds::Dispatcher& dispatcher,
              const dds::NodeOptions& options);
  ~SensorsNode();
  bool shutdown_requested() const { return shutdown_; }

 private:
  struct Run;
  void on_control(const RunControl& control);
  void on_truths(const TruthFrames& frames);
  void on_truth(const dds::RunKey& key, const TruthFrame& frame);
  void flush_measurements();
  void check_readiness();

  dds::NodeOptions options_;
  dds::BatchWriter<MeasurementFrames> measurement_writer_;
  dds::StatusReporter status_;
  std::mutex mutex_;
  std::map<dds::RunKey, std::unique_ptr<Run>> runs_;
  std::atomic<bool> shutdown_{false};
  std::unique_ptr<dds::Reader<RunControl>> control_reader_;
  std::unique_ptr<dds::Reader<TruthFrames>> truth_reader_;
};

}  // namespace indisim::sensors
