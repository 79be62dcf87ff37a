# Seed 001 section VI.B: the Bebop 2 with all four rotors, the same INDI controller and gains in its
# nominal mode (eqs. (75)-(76): a fourth output r and a yaw PD loop on psi), flying the X step of
# Fig. 8 with the heading held at 0.
include:
  - ../vehicles/bebop2.yaml
name: bebop_nominal
description: seed 001 VI.B, nominal Bebop 2, X step of 3 m at t = 1 s, heading held
duration_s: 10
seed: 1
controller:
  type: indi_ftc
  period_s: 0.002
sensors:
  profile: optitrack
reference:
  X: {type: step, initial: 0, value: 3, t_step_s: 1}
  Y: {type: constant, value: 0}
  Z: {type: constant, value: -1.5}
  psi: {type: constant, value: 0}
score:
  signals: [X, Y, Z]
