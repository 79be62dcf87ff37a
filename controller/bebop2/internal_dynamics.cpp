#include "controller/bebop2/internal_dynamics.hpp"

#include <algorithm>
#include <cmath>

namespace indisim::controller::bebop2 {

RelaxedHover relaxed_hover(const vehicles::bebop2::Bebop2Vehicle& v, double s_n) {
  const double Ix = v.inertia.x(), Iy = v.inertia.y(), Iz = v.inertia.z();
  RelaxedHover out;
  out.yaw_rate = -s_n * v.mass * v.gravity * v.drag_thrust_ratio / v.yaw_damping;  // eq. (60)
  out.rotor_speed = std::sqrt(v.mass * v.gravity / (2.0 * v.thrust_coefficient));
  // Eqs. (28)-(29): A_x = (Iy - Iz)/Ix, A_y = (Iz - Ix)/Iy, a_x = I_p/Ix, a_y = I_p/Iy.
  out.a = (Iy - Iz) / Ix * out.yaw_rate - 2.0 * v.rotor_inertia / Ix * out.rotor_speed * s_n;
  out.c = (Iz - Ix) / Iy * out.yaw_rate + 2.0 * v.rotor_inertia / Iy * out.rotor_speed * s_n;
  return out;
}

InternalDynamics internal_dynamics(const vehicles::bebop2::Bebop2Vehicle& v, double s_l, double s_n,
                                   double chi_abs) {
  const double Ix = v.inertia.x(), Iy = v.inertia.y();
  InternalDynamics out;
  out.zeta = std::atan(Ix / Iy / std::tan(v.arm_angle));  // eq. (38)
  out.hover = relaxed_hover(v, s_n);
  const double r = out.hover.yaw_rate;
  const double a = out.hover.a;
  const double c = out.hover.c;
  const double sz = std::sin(out.zeta), cz = std::cos(out.zeta);
  const double offset = chi_abs - out.zeta;
  const double scale = s_l / std::sin(offset);
  const double delta = c * cz * std::cos(chi_abs) - a * sz * std::sin(chi_abs);  // eq. (52)
  const double K = c * cz * cz - a * sz * sz;
  out.A1 << -r * std::cos(offset), -1.0, r * K, delta;
  out.A1 *= scale;
  const double Lambda = a * sz * sz + c * cz * cz;  // eq. (51) as printed
  out.A1_printed << -r * std::cos(offset), 1.0, -r * Lambda, delta;
  out.A1_printed *= scale;
  // Eq. (37) at h3 = -1 over eq. (40)'s min(|G_p|, |G_q|).
  const double G_p = v.thrust_coefficient * v.arm_y() / Ix;
  const double G_q = v.thrust_coefficient * v.arm_x() / Iy;
  const double chi = s_l * chi_abs;
  out.r_B = std::fabs(G_p * std::sin(chi) - G_q * std::cos(chi)) / std::min(G_p, G_q);
  return out;
}

}  // namespace indisim::controller::bebop2
