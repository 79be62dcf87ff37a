# Seed 003 section V: INDI pitch-rate control of the Cessna Citation (eq. (51) on the pitch axis,
# nu = K_p (q_d - q)), controller at 100 Hz, plant integrated by CVODE between control instants
# (its own internal steps; seed 003 uses a 10 kHz fixed step), level trim at 100 m/s and 6000 m.
# Seed 003 values: first-order surfaces with tau_a = 0.08 s (bandwidth 12.5 rad/s), travel +-30 deg
# on all three surfaces, K_p = 10, mismatch lambda = G_hat / G set by controller.G_hat_scale (the
# paper scales the chord in G_hat, i.e. exactly this entry). This file is Fig. 8's configuration
# with lambda = 1; the other cases of docs/studies/stability.md are --set overrides:
#   Fig. 7 (no actuator dynamics): --set plant.actuators.model=ideal --set controller.K_p=1
#          --set controller.G_hat_scale=0.49 (0.50, 0.51)
#   Fig. 8a-c (lambda rising): --set 'controller.G_hat_scale_ramp={from: 0.05, to: 0.09, end_s: 60}'
#   Fig. 8d: --set controller.G_hat_scale=0.4 (1, 2)
# Not in the seed, our choice: rate limits 1000 deg/s, which never bind (12.5 rad/s x 60 deg of
# travel is at most 750 deg/s), as the paper models the actuator as 1/(tau_a s + 1) alone; the
# doublets: seed 003 says only "doublet inputs for the pitch rate", so six square doublets of
# 0.05 rad/s (2.9 deg/s), 2 s per half, every 10 s from t = 2 s with alternating sign. That is a
# pitch-attitude excursion of 0.1 rad and about 0.5 g, inside the envelope, and 10 s per doublet
# leaves time to see an oscillation grow or decay between maneuvers.
# Score: rms.q (rad/s).
include:
  - ../vehicles/citation500.yaml
name: citation_pitch_rate
description: seed 003 Citation INDI pitch-rate doublets, mismatch lambda = controller.G_hat_scale
duration_s: 60
seed: 1
plant:
  actuators:
    model: first_order
    bandwidth_rad_s: 12.5   # 1 / tau_a, tau_a = 0.08 s (seed 003 section V)
    delta_a: {min_deg: -30, max_deg: 30, rate_deg_s: 1000}
    delta_e: {min_deg: -30, max_deg: 30, rate_deg_s: 1000}
    delta_r: {min_deg: -30, max_deg: 30, rate_deg_s: 1000}
controller:
  type: pitch_rate_indi
  period_s: 0.01            # s, 100 Hz (seed 003 section V)
  K_p: 10                   # 1/s (seed 003: K_p = 10 I)
  G_hat_scale: 1            # lambda_2 = G_hat / G
sensors:
  profile: ideal
reference:
  q: {type: doublet, t_start_s: 2, half_width_s: 2, amplitude: 0.05, repeats: 6, gap_s: 6,
      alternate_sign: true}
score:
  signals: [q]
