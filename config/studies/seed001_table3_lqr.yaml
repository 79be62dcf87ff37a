# Seed 001 Table III, LQR rows: the same growing wind for the reduced-attitude cost Q in {1, 3, 10,
# 20*, 30}, both aerodynamic models. Run: /usr/bin/python3 scripts/study_seed001.py
base: ../scenarios/bebop_max_speed.yaml
seed: 1
# Wall-clock failure detection only (no number depends on it): generous, as studies share the cores.
set: {timeouts.heartbeat_s: 120, timeouts.step_s: 120, timeouts.ready_s: 120,
      controller.type: lqr_relaxed_hover}
sweep:
  plant.aero.model: [sun_de_visser, simple]
  controller.Q: [1, 3, 10, 20, 30]
