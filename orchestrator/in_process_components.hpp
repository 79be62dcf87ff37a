// The component nodes of one run's set in one process, on one dispatcher, over the same topics as
// separate processes: `indisim run --mode inprocess` (with its orchestrator in the same process)
// and the in-process batch lanes, `indisim node lane` (whose orchestrator is in the batch
// process).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/dds/component_node.hpp"
#include "common/dds/participant.hpp"

namespace indisim::orchestrator {

class InProcessComponents {
 public:
  /// The plant, sensors and main controller nodes, and one controller node per name of
  /// `standby_names`, serving `options.session`. `local_only`: every peer, the orchestrator too,
  /// is in this process (the "step_local" profile and local delivery, which need a dispatcher on
  /// a dedicated thread); false when the orchestrator is in another process. `test_slow`: test
  /// only, component -> microseconds of sleep before each output.
  InProcessComponents(dds::Dispatcher& dispatcher, const dds::NodeOptions& options, bool local_only,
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

}  // namespace indisim::orchestrator
