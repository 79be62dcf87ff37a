# Seed 001 Fig. 13: set points A to G in 5 m/s of wind (bebop_trajectory_wind.yaml), INDI and the LQR
# baseline, on both aerodynamic models. Run: /usr/bin/python3 scripts/study_seed001.py
base: ../scenarios/bebop_trajectory_wind.yaml
seed: 1
# Wall-clock failure detection only (no number depends on it): generous, as studies share the cores.
set: {timeouts.heartbeat_s: 120, timeouts.step_s: 120, timeouts.ready_s: 120}
sweep:
  plant.aero.model: [sun_de_visser, simple]
  controller.type: [indi_ftc, lqr_relaxed_hover]
