# Seed 001 section VII.B and Fig. 12: the Bebop 2 without rotors 2 and 4 hovers at [0, 0, -1.5] m with
# |chi| = 90 deg (stable internal dynamics); at t = 5 s |chi| becomes 180 deg, for which Proposition 1
# predicts unstable internal dynamics, and eta1 diverges. The change is a live swap to the same
# controller with the other chi: the standby has been stepped on the same measurements from the
# start, so its filters are warm and the handover is bumpless. A flight is never exactly at the
# equilibrium: the gyroscopes and accelerometers carry the noise of sensor profile bebop_onboard
# (512 Hz), which is what excites the unstable internal dynamics.
include:
  - ../vehicles/bebop2.yaml
name: bebop_chi_change
description: seed 001 Fig. 12, |chi| from 90 to 180 deg at t = 5 s in hover
duration_s: 10
seed: 1
plant:
  faults: {rotors_lost: [2, 4], t_s: 0}
controller:
  type: indi_ftc
  period_s: 0.002
  chi_deg: 90
controllers:
  chi180:
    type: indi_ftc
    chi_deg: 180
swaps:
  - {t_s: 5, to: chi180}
sensors:
  profile: optitrack
  p: {sample_rate_hz: 512, noise_variance: 1.9e-6}   # (rad/s)^2, as config/sensors/bebop_onboard.yaml
  q: {sample_rate_hz: 512, noise_variance: 1.9e-6}
  r: {sample_rate_hz: 512, noise_variance: 1.9e-6}
  Ax: {sample_rate_hz: 512, noise_variance: 3.9e-3}  # (m/s^2)^2, as config/sensors/bebop_onboard.yaml
  Ay: {sample_rate_hz: 512, noise_variance: 3.9e-3}
  Az: {sample_rate_hz: 512, noise_variance: 3.9e-3}
reference:
  X: {type: constant, value: 0}
  Y: {type: constant, value: 0}
  Z: {type: constant, value: -1.5}
score:
  signals: [X, Y, Z]
