# Seed 004 section 4.4 (Figs. 12-13): the importance of the control allocation. At hover, a severe
# roll moment disturbance is applied at 3 s while the pilot commands a strong climb, so that the
# thrust cannot serve both. CA on: this file (allocation wls); CA off (INDI alone):
#   indisim run config/scenarios/evtol_roll_disturbance.yaml --set controller.allocation=pseudo_inverse
# The paper gives neither the disturbance nor the climb command in numbers. Our choices: a climb at
# the 5 m/s up to which the hover model holds (section 2.2), commanded as the manual body z velocity
# w = -5 m/s; a roll moment step of 2400 N m, half of what the sections can add about x at hover
# trim without changing the total thrust (wings 2 x 955 N x 2.05 m, front 2 x 494 N x 0.8 m:
# 4705 N m). docs/studies/seed004.md sweeps the magnitude.
include:
  - ../vehicles/evtol.yaml
name: evtol_roll_disturbance
description: seed 004 eVTOL severe roll disturbance at hover with a climb command (section 4.4)
duration_s: 15
seed: 1
plant:
  trim:
    altitude_m: 40        # hovering after the take-off of section 4.1
  disturbances:
    moment_body_Nm:
      x: [{shape: step, t_start_s: 3, amplitude: 2400}]   # N m, body x (roll)
controller:
  type: indi_ca
  period_s: 0.01
  allocation: wls
sensors:
  profile: mems_imu
reference:
  w_body: {type: setpoints, times_s: [3], values: [-5]}   # m/s, manual body z velocity (climb)
  phi: {type: constant, value: 0}                 # rad: wings level, for max |phi| and rms
score:
  signals: [phi]
trace:
  diagnostics: true
