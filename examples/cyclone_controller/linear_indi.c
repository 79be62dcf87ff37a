#include "linear_indi.h"

void linear_indi_init(struct linear_indi* law, const struct linear_indi_params* params,
                      double period_s) {
  law->params = *params;
  law->period_s = period_s;
  law->g_inverse = 1.0 / (params->G_hat_scale * params->G_hat);
  law->pushed = 0;
}

/* Appends a sample to a history of `n` (newest first); before the first sample is `n` old, the
 * older slots read as the first sample. */
static void push(double* history, int n, int pushed, double value) {
  for (int i = n - 1; i > 0; --i) history[i] = pushed == 0 ? value : history[i - 1];
  history[0] = value;
}

double linear_indi_step(struct linear_indi* law, double x, double u, double x_ref) {
  push(law->x, 3, law->pushed, x);
  push(law->u, 2, law->pushed, u);
  if (law->pushed < 3) ++law->pushed;
  const double nu = law->params.K_x * (x_ref - x); /* eq. (15) */
  const int d = law->params.derivative_unit_delay ? 1 : 0;
  const double xdot0 = (law->x[d] - law->x[d + 1]) / law->period_s; /* eq. (11) */
  const double u_0 = law->u[law->params.actuator_unit_delay ? 1 : 0];
  const double increment = law->g_inverse * (nu - xdot0); /* eq. (11) */
  return u_0 + increment;
}
