# Seed 001 section VIII.B, Fig. 15 and Table III: the Bebop 2 without rotors 2 and 4 hovers in front
# of the wind tunnel at P_ref = [0, 0, -1.5] m while the wind along -x_I grows from 0 until the
# vehicle is lost. The seed's INDI flight lost control at 8.8 m/s after 107 s: a ramp of 0.1 m/s per
# second here (20 m/s at 200 s). summary.json reports the wind at the crash, at_crash
# V_wind_at_crash_m_s. Table III's gain sets: --set controller.k_ap=...,controller.k_ad=... for INDI,
# --set controller.type=lqr_relaxed_hover --set controller.Q=... for the LQR.
include:
  - ../vehicles/bebop2.yaml
name: bebop_max_speed
description: seed 001 Table III, hover in a wind ramped until the loss of control
duration_s: 200
seed: 1
plant:
  faults: {rotors_lost: [2, 4], t_s: 0}
  disturbances:
    wind_profile_m_s:
      x: [{shape: ramp, t_start_s: 0, t_end_s: 200, amplitude: -20}]   # m/s, 0.1 m/s^2 towards -x_I
controller:
  type: indi_ftc
  period_s: 0.002
  chi_deg: 105
sensors:
  profile: optitrack
reference:
  X: {type: constant, value: 0}
  Y: {type: constant, value: 0}
  Z: {type: constant, value: -1.5}
score:
  signals: [X, Y, Z]
