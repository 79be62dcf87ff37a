# Seed 001 Fig. 8: the X step of 3 m at t = 1 s with |chi| = 70, 105 and 140 deg (traces kept for the
# time series of y2, eta1 and u1 - u2). Run: /usr/bin/python3 scripts/study_seed001.py
base: ../scenarios/bebop_two_rotor_loss.yaml
seed: 1
# Wall-clock failure detection only (no number depends on it): generous, as studies share the cores.
set: {timeouts.heartbeat_s: 120, timeouts.step_s: 120, timeouts.ready_s: 120}
sweep:
  controller.chi_deg: [70, 105, 140]
