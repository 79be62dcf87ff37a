#include "controller/allocation/control_allocator.hpp"

#include <stdexcept>
#include <string>

namespace indisim::controller::allocation {

void ControlAllocator::set_effectiveness(const Eigen::Ref<const Eigen::MatrixXd>& effectiveness) {
  const auto rows = effectiveness.rows();
  const auto cols = effectiveness.cols();
  if (rows < 1 || rows > kMaxVirtualControls || cols < 1 || cols > kMaxActuators) {
    throw std::invalid_argument("control effectiveness must be k x m with 1 <= k <= " +
                                std::to_string(kMaxVirtualControls) +
                                " and 1 <= m <= " + std::to_string(kMaxActuators) + ", got " +
                                std::to_string(rows) + " x " + std::to_string(cols));
  }
  if (!effectiveness.allFinite()) {
    throw std::invalid_argument("control effectiveness has a non-finite entry");
  }
  effectiveness_ = effectiveness;
  effectiveness_changed();
}

}  // namespace indisim::controller::allocation
