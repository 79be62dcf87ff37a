// The controller types of the seed 001 Bebop 2, one line each; the first is the default type.
#include "controller/bebop2/indi_ftc.hpp"
#include "controller/bebop2/lqr_relaxed_hover.hpp"
#include "controller/controller_registry.hpp"

namespace indisim::controller::bebop2 {

std::vector<RegisteredController> controllers() {
  return {
      indi_ftc_descriptor(),           // seed 001 eqs. (22)-(45), (62)-(76)
      lqr_relaxed_hover_descriptor(),  // seed 001 section VIII baseline
  };
}

}  // namespace indisim::controller::bebop2
