#include "orchestrator/in_process_components.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "common/component_names.hpp"
#include "controller/node/controller_node.hpp"
#include "plant/node/plant_node.hpp"
#include "sensors/node/sensors_node.hpp"

namespace indisim::orchestrator {
namespace {

dds::NodeOptions with_sleep(dds::NodeOptions options, const std::map<std::string, int>& slow,
                            const std::string& component) {
  if (auto found = slow.find(component); found != slow.end()) {
    options.test_step_sleep_us = found->second;
  }
  return options;
}

}  // namespace

InProcessComponents::InProcessComponents(dds::Dispatcher& dispatcher,
                                         const dds::NodeOptions& options,
                                         const std::map<std::string, int>& test_slow,
                                         const std::vector<std::string>& standby_names)
    : plant_participant_({options.domain, options.session, "plant", true}),
      sensors_participant_({options.domain, options.session, "sensors", true}),
      controller_participant_({options.domain, options.session, "controller", true}) {
  nodes_.push_back(
      plant::make_plant_node(plant_participant_, dispatcher,
                             with_sleep(options, test_slow, std::string(kPlantComponent))));
  nodes_.push_back(
      sensors::make_sensors_node(sensors_participant_, dispatcher,
                                 with_sleep(options, test_slow, std::string(kSensorsComponent))));
  nodes_.push_back(controller::make_controller_node(
      controller_participant_, dispatcher,
      with_sleep(options, test_slow, std::string(kMainController))));
  // Standbys share the main controller's participant: in one process a participant per controller
  // would only add discovery traffic.
  for (const auto& name : standby_names) {
    dds::NodeOptions standby = with_sleep(options, test_slow, controller_component(name));
    standby.controller_name = name;
    nodes_.push_back(
        controller::make_controller_node(controller_participant_, dispatcher, standby));
  }
}

InProcessComponents::~InProcessComponents() {
  // The nodes before the participants they use.
  nodes_.clear();
}

bool InProcessComponents::shut_down() const {
  return std::all_of(nodes_.begin(), nodes_.end(),
                     [](const auto& node) { return node->state() == dds::NodeState::shut_down; });
}

SessionNodes::SessionNodes(const Options& options)
    : session_(options.session),
      dispatcher_(options.in_process ? dds::Dispatcher::Mode::dedicated_thread
                                     : dds::Dispatcher::Mode::inline_in_listener) {
  if (options.in_process) {
    dds::NodeOptions node_options;
    node_options.domain = options.domain;
    node_options.session = options.session;
    components_ = std::make_unique<InProcessComponents>(dispatcher_, node_options,
                                                        options.test_slow, options.standby_names);
  }
  participant_ = std::make_unique<dds::Participant>(
      dds::ParticipantOptions{options.domain, options.session, "orchestrator", options.in_process});
  node_ = std::make_unique<OrchestratorNode>(*participant_, dispatcher_);
}

SessionNodes::~SessionNodes() {
  shut_down();
}

void SessionNodes::shut_down() {
  if (!node_) return;
  node_->shutdown(session_);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  dispatcher_.stop();
  node_.reset();
  participant_.reset();
  components_.reset();
}

}  // namespace indisim::orchestrator
