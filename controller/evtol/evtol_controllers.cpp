// The controller types of the seed 004 eVTOL, one line each; the first is the default type.
#include "controller/controller_registry.hpp"
#include "controller/evtol/evtol_indi_controller.hpp"

namespace indisim::controller::evtol {

std::vector<RegisteredController> controllers() {
  return {
      indi_ca_descriptor(),  // seed 004 INDI with control allocation (section 3)
  };
}

}  // namespace indisim::controller::evtol
