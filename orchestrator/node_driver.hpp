// One component node alone (`indisim node plant|sensors|controller`): multi-host deployments, the
// children of `indisim run --mode processes`, hot-plugged controllers.
#pragma once

#include <atomic>
#include <string>

#include "common/dds/component_node.hpp"

namespace indisim::orchestrator {

struct NodeRequest {
  dds::NodeFactory* make_node = nullptr;
  std::string name;  // participant name, as the node's component is called
  dds::NodeOptions options;
  double join_timeout_s = 10;  // a hot-plugged node: how long its run may take to answer
  std::string join;            // a hot-plugged node: the run id it joins, for messages
};

/// Serves until the node's session shuts down or its joined run ends (exit 0), its joined run
/// refuses it (exit 2, naming what is wrong), no run answers a join within join_timeout_s (exit 2)
/// or a signal arrives (130 for SIGINT, else 0). Polls `interrupt_signal`.
int serve_node(const NodeRequest& request, const std::atomic<int>& interrupt_signal);

}  // namespace indisim::orchestrator
