# Seed 001 Table III, INDI rows: the wind grown by 0.1 m/s per second until the loss of control
# (bebop_max_speed.yaml) for k_ap in {5, 10, 50, 100, 200} 1/s^2 and k_ad in {1, 2, 30, 50} 1/s; the
# table's five pairs (5, 1), (10, 2), (50, 30)*, (100, 30), (200, 50) are among them, the rest maps
# the neighbourhood. Both aerodynamic models. Wind at the crash: max_abs.V_wind (the wind only grows)
# and summary.json at_crash.V_wind_at_crash_m_s. Run: /usr/bin/python3 scripts/study_seed001.py
base: ../scenarios/bebop_max_speed.yaml
seed: 1
# Wall-clock failure detection only (no number depends on it): generous, as studies share the cores.
set: {timeouts.heartbeat_s: 120, timeouts.step_s: 120, timeouts.ready_s: 120}
sweep:
  plant.aero.model: [sun_de_visser, simple]
  controller.k_ap: [5, 10, 50, 100, 200]
  controller.k_ad: [1, 2, 30, 50]
