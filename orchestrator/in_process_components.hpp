// The component nodes of one run's set in one process, on one dispatcher, over the same topics as
// separate processes, and the session's orchestrator node with them (SessionNodes): `indisim run`
// (with or without its components) and the in-process batch lanes, `indisim node lane`, whose
// orchestrator is in the lane process too.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/dds/component_node.hpp"
#include "common/dds/participant.hpp"
#include "orchestrator/node/orchestrator_node.hpp"

namespace indisim::orchestrator {

class InProcessComponents {
 public:
  /// The plant, sensors and main controller nodes, and one controller node per name of
  /// `standby_names`, serving `options.session`, their participants local_only: every peer, the
  /// orchestrator too, is in this process (the "step_local" profile and local delivery, which
  /// need `dispatcher` on a dedicated thread). `test_slow`: test only, component -> microseconds
  /// of sleep before each output.
  InProcessComponents(dds::Dispatcher& dispatcher, const dds::NodeOptions& options,
                      const std::map<std::string, int>& test_slow,
                      const std::vector<std::string>& standby_names);
  ~InProcessComponents();
  InProcessComponents(const InProcessComponents&) = delete;
  InProcessComponents& operator=(const InProcessComponents&) = delete;

  /// True once every node stopped serving (RUN_SHUTDOWN of its session).
  bool shut_down() const;

 private:
  dds::Participant plant_participant_, sensors_participant_, controller_participant_;
  std::vector<std::unique_ptr<dds::Node>> nodes_;
};

/// The orchestrator node of one session and, `in_process`, every component node of it, in this
/// process: then all on one dispatcher thread with every participant local_only, so that a step
/// is a chain of direct calls (local delivery); else the orchestrator alone, its work run in the
/// listeners, for components in other processes.
class SessionNodes {
 public:
  struct Options {
    int domain = 0;
    std::uint32_t session = 0;
    bool in_process = false;
    std::map<std::string, int> test_slow;    // InProcessComponents
    std::vector<std::string> standby_names;  // InProcessComponents
  };
  explicit SessionNodes(const Options& options);
  /// shut_down(), unless done.
  ~SessionNodes();
  SessionNodes(const SessionNodes&) = delete;
  SessionNodes& operator=(const SessionNodes&) = delete;

  OrchestratorNode& orchestrator() { return *node_; }
  /// The orchestrator's participant (partition of the session), for other topics of the session.
  dds::Participant& participant() { return *participant_; }
  dds::Dispatcher& dispatcher() { return dispatcher_; }
  /// True once every component node in this process stopped serving (RUN_SHUTDOWN).
  bool components_shut_down() const { return components_ && components_->shut_down(); }
  /// Tells every node of the session to exit (RUN_SHUTDOWN), lets the sample leave, then deletes
  /// the nodes, the dispatcher stopped first: no dispatched work may run once its node is gone.
  void shut_down();

 private:
  std::uint32_t session_;
  dds::Dispatcher dispatcher_;
  std::unique_ptr<InProcessComponents> components_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<OrchestratorNode> node_;
};

}  // namespace indisim::orchestrator
