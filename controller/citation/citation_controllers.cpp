#include "controller/citation/citation_controllers.hpp"

#include <stdexcept>

#include "controller/citation/control_effectiveness.hpp"

namespace indisim::controller::citation {

const std::vector<std::string>& citation_controller_types() {
  static const std::vector<std::string> types{"indi", "indi_plus", "pid"};
  return types;
}

CitationControllerParams load_citation_controller_params(
    const std::string& type, const config::ParamReader& controller_block) {
  if (type == "indi") return load_indi_params(controller_block);
  if (type == "indi_plus") return load_indi_plus_params(controller_block);
  if (type == "pid") return load_pid_params(controller_block);
  controller_block.fail("type",
                        "'" + type + "' is not a Citation controller (indi, indi_plus, pid)");
}

std::unique_ptr<Controller> make_citation_controller(const std::string& type,
                                                     const config::ParamReader& controller_block,
                                                     const ControllerContext& context) {
  const CitationControllerParams params = load_citation_controller_params(type, controller_block);
  if (const auto* pid = std::get_if<PidAttitudeParams>(&params)) {
    return std::make_unique<PidAttitudeController>(*pid, context);
  }
  return std::make_unique<IndiAttitudeController>(std::get<IndiAttitudeParams>(params),
                                                  load_onboard_model(context, type), context);
}

}  // namespace indisim::controller::citation
