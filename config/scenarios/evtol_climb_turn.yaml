# Seed 004 section 4.2 (Figs. 8-9): after the take-off and transition of section 4.1, climb and
# descent at +-5 deg flight-path angle between 45 and 65 s and a 30 deg coordinated turn at 75 s,
# with indi_ca (allocation wls) and the MEMS IMU. The flight-path angle is commanded by combined
# pitch and body-velocity commands (section 3.2.3); the turn by the roll command, the heading
# following from the coordinated-turn equation. The paper does not give the turn's duration: the
# bank is held to the end (our choice).
include:
  - evtol_takeoff_transition.yaml
name: evtol_climb_turn
description: seed 004 eVTOL climb, descent and coordinated turn at cruise (section 4.2)
duration_s: 90
reference:
  gamma: {type: setpoints, times_s: [45, 55, 65], values: [0.08726646259971647, -0.08726646259971647, 0]}  # rad, +-5 deg
  phi: {type: setpoints, times_s: [75], values: [0.5235987755982988]}   # rad, 30 deg
score:
  signals: [gamma, phi]
