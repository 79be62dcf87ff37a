#include "orchestrator/node_driver.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <iostream>
#include <thread>

#include "orchestrator/exit_codes.hpp"
#include "orchestrator/process_supervisor.hpp"

namespace indisim::orchestrator {

int serve_node(const NodeRequest& request, const std::atomic<int>& interrupt_signal) {
  const dds::NodeOptions& options = request.options;
  // A node started by its invocation (--session) leaves the clean-up to that invocation, which
  // did it before starting it.
  if (options.session == 0) clean_stale_shared_memory_at_start();
  dds::Dispatcher dispatcher(dds::Dispatcher::Mode::inline_in_listener);
  dds::Participant participant({options.domain, options.session, request.name});
  const std::unique_ptr<dds::Node> node = request.make_node(participant, dispatcher, options);
  spdlog::info("{} serving domain {} session {:08x}", request.name, options.domain,
               options.session);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(request.join_timeout_s);
  while (interrupt_signal == 0) {
    const dds::NodeState state = node->state();
    if (state == dds::NodeState::shut_down || state == dds::NodeState::run_ended) break;
    if (state == dds::NodeState::refused) {
      std::cerr << "indisim: configuration error: " << node->refusal() << "\n";
      return kExitUsage;
    }
    if (state == dds::NodeState::waiting && std::chrono::steady_clock::now() > deadline) {
      std::cerr << "indisim: no run " << request.join << " answered within "
                << request.join_timeout_s
                << " s: is it running, on this --domain and discovery option?\n";
      return kExitUsage;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  spdlog::info("{} stopping", request.name);
  return interrupt_signal == SIGINT ? kExitInterrupted : kExitCompleted;
}

}  // namespace indisim::orchestrator
