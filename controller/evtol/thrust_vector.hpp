// The thrust-vector relations of the seed 004 eVTOL controller (Suiçmez & Kutay, "Full envelope
// nonlinear flight controller design for a novel electric VTOL (eVTOL) air taxi", eqs. (12) and
// (21)), from the on-board knowledge of the vehicle: the section lever arms and actuator limits.
//
// Vectors (eq. (12)): U = [T_fl T_fr T_wl T_wr d_fl d_fr d_wl d_wr] (N, rad), the physical inputs;
// U_INDI = [Tx_fl .. Tx_wr Tz_fl .. Tz_wr] (N), the thrust components along body x and "up"
// (Tx = sin(pi/2 - d) T = cos(d) T, Tz = cos(pi/2 - d) T = sin(d) T); v_INDI = [L M N Fz Fx]
// (N m, N), the propulsion moments and forces.
#pragma once

#include <Eigen/Core>

#include "vehicles/evtol/evtol_params.hpp"

namespace indisim::controller::evtol {

using PhysicalInput = Eigen::Matrix<double, 8, 1>;  // U
using IndiInput = Eigen::Matrix<double, 8, 1>;      // U_INDI
using VirtualInput = Eigen::Matrix<double, 5, 1>;   // v_INDI
using IndiEffectiveness = Eigen::Matrix<double, 5, 8>;

/// T_v,INDI of eq. (12) from the section positions r_i: a section's forces [Tx, 0, -Tz] give
/// L = -y Tz, M = x Tz, N = -y Tx, Fz = -Tz, Fx = Tx (the EDF torques are left to the
/// sensor-based increment, as in the paper). With Table 3's signed lever arms this is eq. (12).
IndiEffectiveness indi_effectiveness(const vehicles::evtol::EvtolParams& vehicle);

/// U -> U_INDI (eq. (12)).
IndiInput to_indi_input(const PhysicalInput& physical);
/// U_INDI -> U: T = sqrt(Tx^2 + Tz^2), d = atan2(Tz, Tx).
PhysicalInput to_physical_input(const IndiInput& indi);

/// True when every section of U is within [0, T_max] and [d_min, d_max] (Table 4).
bool within_limits(const PhysicalInput& physical, const vehicles::evtol::EvtolParams& vehicle);

/// Eq. (21): the bounds of the increment Delta U_INDI around `current` (the U_INDI the increment
/// is added to, the paper's T_x,act, T_z,act), per section with T = |current|:
///   Tx in [sin(pi/2 - d_max) T, sqrt(T_max^2 - Tz^2)], Tz in [cos(pi/2 - d_min) T,
///   sqrt(T_max^2 - Tx^2)], each minus the current component (square roots of negative numbers,
///   when |current| exceeds T_max, taken as 0; an upper bound below its lower bound is raised to
///   it).
void incremental_limits(const IndiInput& current, const vehicles::evtol::EvtolParams& vehicle,
                        IndiInput& lower, IndiInput& upper);

}  // namespace indisim::controller::evtol
