// The internal dynamics of seed 001's two-opposing-rotor INDI (Sun, Wang, Chu & de Visser, section
// V.B, Proposition 1): with the outputs y1 = Z and y2 = h1 cos chi + h2 sin chi held at zero, the
// reduced attitude keeps two internal states, eta1 = -h1 sin chi + h2 cos chi and
// eta2 = q cos zeta - s_l p sin zeta (eq. (48)), whose linearisation at the relaxed hover
// (eqs. (47), (60)) is eta' = A1 eta.
//
// Derived here from eqs. (8) and (27) at h3 = -1, r = r_bar, omega = omega_bar (Assumptions 1-3;
// a = A_x r_bar - 2 a_x omega_bar s_n, c = A_y r_bar + 2 a_y omega_bar s_n):
//   A1 = s_l / sin(|chi| - zeta) [ -r_bar cos(|chi| - zeta)   -1 ]
//                                [  r_bar K                  Delta ]
//   K = c cos^2 zeta - a sin^2 zeta,  Delta = c cos zeta cos|chi| - a sin zeta sin|chi|.
// Delta is eq. (52). The printed eqs. (50)-(51) differ: entries (1,2) = +1 and (2,1) = -r_bar
// Lambda with Lambda = a sin^2 zeta + c cos^2 zeta. The sign of (1,2) with (2,1) is a similarity
// (no change of eigenvalues), but Lambda's "+ a sin^2 zeta" is not: with Table I it puts the
// unstable region at |chi| < 125 deg and the seed's own flights at 90 and 105 deg in it, while the
// A1 above makes 90 and 105 deg stable and 140 and 180 deg unstable, as the seed reports, and its
// eigenvalues are the transmission zeros of the linearised model from u1 - u2 to y2 (tested).
// The printed eq. (57) has the derived K (c cos^2 - a sin^2).
// r_B of eq. (40): |B2| / min(|G_p|, |G_q|) at h3 = -1, with G_p, G_q including the arm b.
#pragma once

#include <Eigen/Core>

#include "vehicles/bebop2/bebop2_params.hpp"

namespace indisim::controller::bebop2 {

/// The relaxed hover of eq. (60) and the rate couplings of eq. (27) there: p' = a q + ...,
/// q' = c p + ... with a = A_x r_bar - 2 a_x omega_bar s_n, c = A_y r_bar + 2 a_y omega_bar s_n.
struct RelaxedHover {
  double yaw_rate = 0;     // rad/s, r_bar = -s_n m g sigma / gamma
  double rotor_speed = 0;  // rad/s, omega_bar = sqrt(m g / (2 kappa))
  double a = 0;            // 1/s
  double c = 0;            // 1/s
};
RelaxedHover relaxed_hover(const vehicles::bebop2::Bebop2Vehicle& vehicle, double s_n);

struct InternalDynamics {
  double zeta = 0;  // rad, eq. (38)
  RelaxedHover hover;
  Eigen::Matrix2d A1;          // the derived matrix above
  Eigen::Matrix2d A1_printed;  // eqs. (50)-(52) as printed
  double r_B = 0;              // eq. (40)
};

/// At |chi| (rad) for the remaining pair's s_l (eqs. (25)-(26)) and handedness s_n.
InternalDynamics internal_dynamics(const vehicles::bebop2::Bebop2Vehicle& vehicle, double s_l,
                                   double s_n, double chi_abs);

}  // namespace indisim::controller::bebop2
