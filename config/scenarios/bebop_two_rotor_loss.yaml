# Seed 001 section V.C and Fig. 8: the Bebop 2 without rotors 2 and 4 (s_n = -1, s_l = 1), flying from
# the start in that configuration (the relaxed-hover spin of eq. (60)), hovering at [0, 0, -1.5] m and
# commanded from X = 0 to X = 3 m at t = 1 s. INDI at 500 Hz (the flight code's rate, section VII),
# the plant at the public simulation's 1 kHz truth grid, OptiTrack positions at 120 Hz.
# Fig. 8: indisim run config/scenarios/bebop_two_rotor_loss.yaml --set controller.chi_deg=70 (fails:
# r_B < 1), =105 (succeeds), =140 (fails: unstable internal dynamics).
include:
  - ../vehicles/bebop2.yaml
name: bebop_two_rotor_loss
description: seed 001 Fig. 8, Bebop 2 without rotors 2 and 4, X step of 3 m at t = 1 s
duration_s: 10
seed: 1
plant:
  faults: {rotors_lost: [2, 4], t_s: 0}
controller:
  type: indi_ftc
  period_s: 0.002      # s, 500 Hz (seed 001 VII)
  chi_deg: 105         # |chi| (seed 001 VIII: "roughly in the center of its admissible region")
sensors:
  profile: optitrack
reference:
  X: {type: step, initial: 0, value: 3, t_step_s: 1}
  Y: {type: constant, value: 0}
  Z: {type: constant, value: -1.5}
score:
  signals: [X, Y, Z]
