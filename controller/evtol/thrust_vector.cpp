#include "controller/evtol/thrust_vector.hpp"

#include <algorithm>
#include <cmath>

namespace indisim::controller::evtol {

using vehicles::evtol::kSectionCount;

IndiEffectiveness indi_effectiveness(const vehicles::evtol::EvtolParams& vehicle) {
  IndiEffectiveness T = IndiEffectiveness::Zero();
  for (int i = 0; i < kSectionCount; ++i) {
    const Eigen::Vector3d& r = vehicle.sections[i].position;
    // Column of Tx_i: force [Tx, 0, 0] at r gives N = -y Tx (and M = z Tx, zero for Table 3).
    T(1, i) = r.z();
    T(2, i) = -r.y();
    T(4, i) = 1.0;
    // Column of Tz_i: force [0, 0, -Tz] at r gives L = -y Tz, M = x Tz, Fz = -Tz.
    T(0, kSectionCount + i) = -r.y();
    T(1, kSectionCount + i) = r.x();
    T(3, kSectionCount + i) = -1.0;
  }
  return T;
}

IndiInput to_indi_input(const PhysicalInput& physical) {
  IndiInput indi;
  for (int i = 0; i < kSectionCount; ++i) {
    const double thrust = physical[i];
    const double tilt = physical[kSectionCount + i];
    indi[i] = std::cos(tilt) * thrust;
    indi[kSectionCount + i] = std::sin(tilt) * thrust;
  }
  return indi;
}

PhysicalInput to_physical_input(const IndiInput& indi) {
  PhysicalInput physical;
  for (int i = 0; i < kSectionCount; ++i) {
    const double tx = indi[i];
    const double tz = indi[kSectionCount + i];
    physical[i] = std::hypot(tx, tz);
    physical[kSectionCount + i] = std::atan2(tz, tx);
  }
  return physical;
}

bool within_limits(const PhysicalInput& physical, const vehicles::evtol::EvtolParams& vehicle) {
  for (int i = 0; i < kSectionCount; ++i) {
    const auto& section = vehicle.sections[i];
    const double thrust = physical[i];
    const double tilt = physical[kSectionCount + i];
    if (thrust < 0 || thrust > section.thrust_max || tilt < section.tilt_min ||
        tilt > section.tilt_max)
      return false;
  }
  return true;
}

void incremental_limits(const IndiInput& current, const vehicles::evtol::EvtolParams& vehicle,
                        IndiInput& lower, IndiInput& upper) {
  for (int i = 0; i < kSectionCount; ++i) {
    const auto& section = vehicle.sections[i];
    const double tx = current[i];
    const double tz = current[kSectionCount + i];
    const double thrust = std::hypot(tx, tz);
    const double t_max2 = section.thrust_max * section.thrust_max;
    lower[i] = std::sin(M_PI / 2 - section.tilt_max) * thrust - tx;
    upper[i] = std::sqrt(std::max(t_max2 - tz * tz, 0.0)) - tx;
    lower[kSectionCount + i] = std::cos(M_PI / 2 - section.tilt_min) * thrust - tz;
    upper[kSectionCount + i] = std::sqrt(std::max(t_max2 - tx * tx, 0.0)) - tz;
    // Only a tilt range that excludes 90 deg can give lower > upper; the allocator needs a box.
    upper[i] = std::max(upper[i], lower[i]);
    upper[kSectionCount + i] = std::max(upper[kSectionCount + i], lower[kSectionCount + i]);
  }
}

}  // namespace indisim::controller::evtol
