# Seed 004 section 4.3 (Figs. 10-11): after the take-off and transition of section 4.1, zero angle
# of attack at 45 s, deceleration to hover between 50 and 70 s while holding the altitude, vertical
# landing from 70 s with a heading change, with indi_ca (allocation wls) and the MEMS IMU. The
# paper gives no heading value for the landing: back to 0 deg (our choice).
include:
  - evtol_takeoff_transition.yaml
name: evtol_back_transition
description: seed 004 eVTOL back-transition to hover and vertical landing (section 4.3)
duration_s: 90
reference:
  h: {type: setpoints, times_s: [3, 70], values: [40, 0]}                         # m
  psi: {type: setpoints, times_s: [5, 70], values: [0.3490658503988659, 0]}       # rad, 20 deg, 0
  u_body: {type: setpoints, times_s: [15, 50], values: [78, 0]}                   # m/s
  alpha: {type: setpoints, times_s: [35, 45], values: [0.06981317007977318, 0]}   # rad, 4 deg, 0
score:
  signals: [h, psi]
