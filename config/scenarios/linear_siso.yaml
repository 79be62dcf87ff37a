# Seed 000 section III, Fig. 1: first-order plant x' = F x + G u (eq. 13) with a first-order actuator
# u' = K_u (u_c - u) (eq. 14), discrete INDI eq. (11) with the P outer loop eq. (15), T = 0.01 s.
# F = 2, K_u = 13, K_x = 7 are the values of seed 000 Figs. 2-4 ("typical for the PH-LAB Citation").
name: linear_siso
description: seed 000 section III linear test system, unit step reference
duration_s: 10
seed: 1
plant:
  model: linear
  F: 2            # 1/s, unstable open loop
  G: 1            # 1/s
  actuator:
    model: first_order
    K_u: 13       # 1/s
  envelope:
    x_max: 1000
  integrator:
    method: exact   # matrix exponential per hold interval; adams, bdf, dormand_prince integrate
sensors:
  profile: ideal
controller:
  type: indi
  period_s: 0.01
  K_x: 7          # 1/s
  G_hat: 1        # the controller's own estimate of G
  G_hat_scale: 1
  actuator_unit_delay: false
  derivative_unit_delay: false
reference:
  signal: x
  type: step
  t_step_s: 0
  value: 1
