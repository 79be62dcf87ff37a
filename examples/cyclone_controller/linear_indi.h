/* The seed 000 linear INDI law for one state and one actuator (van 't Veld, van Kampen & Chu,
 * "Stability and Robustness Analysis and Improvements for Incremental Nonlinear Dynamic Inversion
 * Control"), as indisim's built-in `indi` of controller/linear/ computes it:
 *
 *   nu_k  = K_x (x_ref(t_k) - x(t_k))                    seed 000 eq. (15)
 *   xdot0 = (x(t_k-d) - x(t_k-d-1)) / T                  backward difference, seed 000 eq. (11)
 *   u_k   = u_0 + (s G_hat)^-1 (nu_k - xdot0)            seed 000 eq. (11)
 *
 * with u_0 the measured actuator position u(t_k) (u(t_k-1) with actuator_unit_delay), d = 0 (1
 * with derivative_unit_delay), s = G_hat_scale, and x(t_-1) = x(t_0), u(t_-1) = u(t_0) at the first
 * step (a controller joining a run starts without a derivative kick). The operations are those
 * of the C++ law in the same order (the inverse first, then its product with the difference, then
 * u_0 added), so that compiled without contraction (-ffp-contract=off) they give the same bits. */
#ifndef INDISIM_LINEAR_INDI_H
#define INDISIM_LINEAR_INDI_H

#include <stdbool.h>

struct linear_indi_params {
  double K_x;         /* 1/s */
  double G_hat;       /* the controller's estimate of G */
  double G_hat_scale; /* multiplies G_hat */
  bool actuator_unit_delay;
  bool derivative_unit_delay;
};

struct linear_indi {
  struct linear_indi_params params;
  double period_s;   /* T */
  double g_inverse;  /* (s G_hat)^-1 */
  double x[3], u[2]; /* x(t_k), x(t_k-1), x(t_k-2); u(t_k), u(t_k-1) */
  int pushed;        /* samples pushed so far (saturates) */
};

void linear_indi_init(struct linear_indi* law, const struct linear_indi_params* params,
                      double period_s);
/* u_k from the measurements x(t_k), u(t_k) and the reference x_ref(t_k). */
double linear_indi_step(struct linear_indi* law, double x, double u, double x_ref);

#endif
