# Seed 001 section VIII.A and Fig. 13: the Bebop 2 without rotors 2 and 4 flies set points A to G in
# 5 m/s of wind along -x_I (the open jet blows towards the vehicle's back when it faces +x). The seed
# gives the sequence and timing (a new set point every 3 s, each step smoothed by a first-order filter
# of 1 s) but prints the points only in its 3-D figure; these are ours, within the 2.85 m jet:
#   A (0, 0, -1.5), B (1, 0, -1.5) upwind, C (1, 0, -2), D (0, 0, -2), E (0, 1, -2) across the
#   wind (the transition where the seed's LQR failed), F (0, 1, -1.5), G (0, 0, -1.5).
# The wind grows from 0 to 5 m/s in the first 3 s (the vehicle starts in still-air hover) and A is
# held until t = 6 s. INDI by default; the LQR baseline with --set controller.type=lqr_relaxed_hover.
include:
  - ../vehicles/bebop2.yaml
name: bebop_trajectory_wind
description: seed 001 Fig. 13, set points A to G every 3 s in 5 m/s wind, two opposing rotors lost
duration_s: 26
seed: 1
plant:
  faults: {rotors_lost: [2, 4], t_s: 0}
  disturbances:
    wind_profile_m_s:
      x: [{shape: ramp, t_start_s: 0, t_end_s: 3, amplitude: -5}]   # m/s, towards -x_I (seed 001 VIII.A)
controller:
  type: indi_ftc
  period_s: 0.002
  chi_deg: 105
sensors:
  profile: optitrack
reference:
  X: {type: setpoints, times_s: [6, 9, 12, 15, 18, 21], values: [1, 1, 0, 0, 0, 0], time_constant_s: 1}
  Y: {type: setpoints, times_s: [6, 9, 12, 15, 18, 21], values: [0, 0, 0, 1, 1, 0], time_constant_s: 1}
  Z: {type: setpoints, initial: -1.5, times_s: [6, 9, 12, 15, 18, 21],
      values: [-1.5, -2, -2, -2, -1.5, -1.5], time_constant_s: 1}
score:
  signals: [X, Y, Z]
