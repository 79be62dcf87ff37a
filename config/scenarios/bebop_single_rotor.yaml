# Seed 001 section VI.A and VII (Fig. 11): the Bebop 2 without rotor 3, the same INDI controller and
# gains as for two rotors lost, in its single-rotor mode (eqs. (62)-(74)): outputs Z, h1 and h2 with
# n = [0, 0, -1], which asks the rotor opposite the lost one (rotor 1) for no thrust (its lower limit,
# as in the seed's flight). It starts in that spinning equilibrium and flies the X step of Fig. 8.
include:
  - ../vehicles/bebop2.yaml
name: bebop_single_rotor
description: seed 001 VI.A, Bebop 2 without rotor 3, X step of 3 m at t = 1 s
duration_s: 10
seed: 1
plant:
  faults: {rotors_lost: [3], t_s: 0}
controller:
  type: indi_ftc
  period_s: 0.002
sensors:
  profile: optitrack
reference:
  X: {type: step, initial: 0, value: 3, t_step_s: 1}
  Y: {type: constant, value: 0}
  Z: {type: constant, value: -1.5}
score:
  signals: [X, Y, Z]
