# Seed 004 section 4.1 (Figs. 6-7): vertical take-off to 40 m, heading change during the climb,
# transition to the 78 m/s cruise and 4 deg angle of attack, with the INDI + control allocation
# controller (indi_ca, allocation wls) and the MEMS IMU of section 3.2.2.
# Timeline (section 4.1): altitude command at 3 s; heading command at 5 s; body x velocity command
# between 15 and 35 s (the command filter's 3.9 m/s^2 rate limit ramps 0 to 78 m/s in those 20 s);
# angle of attack 4 deg between 35 and 40 s (0.8 deg/s). The paper gives no heading value: 20 deg
# (our choice), flown at the command filter's 3 deg/s. The run ends 10 s into the cruise.
# One deviation from the paper, K_psi_dot = 6 instead of Table 5's 3: with Table 4's tilt dynamics
# (10 rad/s, lag 2 zeta / w = 0.2 s) the INDI cancels the unstable yaw moment of Fig. 3's C_n_beta
# (-0.0066 per deg, tailless) only after the actuator lag, which leaves an anti-damping of about
# (0.2 + 0.025 + 0.01 s) |N_beta| / I_z = 5.8 1/s at 78 m/s in the heading loop; with K_psi_dot = 3
# every seed diverges in yaw above about 55 m/s (docs/studies/seed004.md, "Directional
# stability"). --set controller.gains.K_psi_dot=3 flies the paper's gain.
include:
  - ../vehicles/evtol.yaml
name: evtol_takeoff_transition
description: seed 004 eVTOL take-off, transition to cruise (section 4.1)
duration_s: 50
seed: 1
controller:
  type: indi_ca
  period_s: 0.01        # s, 100 Hz (section 3.2)
  allocation: wls       # pseudo_inverse: CA off
  gains:
    K_psi_dot: 6        # 1/s, Table 5: 3 (see the header)
sensors:
  profile: mems_imu     # section 3.2.2
reference:
  h: {type: setpoints, times_s: [3], values: [40]}                         # m
  psi: {type: setpoints, times_s: [5], values: [0.3490658503988659]}       # rad, 20 deg
  u_body: {type: setpoints, times_s: [15], values: [78]}                   # m/s
  alpha: {type: setpoints, times_s: [35], values: [0.06981317007977318]}   # rad, 4 deg
score:
  signals: [h, psi]
trace:
  diagnostics: true     # the allocator's activity and iterations per step (Fig. 7)
