# Seed 001 section VIII.C: the growing wind with 10 Hz positions and the on-board estimator
# (bebop_max_speed_onboard.yaml), five noise seeds, against the OptiTrack runs of Table III's starred
# gains. Run: /usr/bin/python3 scripts/study_seed001.py
base: ../scenarios/bebop_max_speed_onboard.yaml
seed: 1
# Wall-clock failure detection only (no number depends on it): generous, as studies share the cores.
set: {timeouts.heartbeat_s: 120, timeouts.step_s: 120, timeouts.ready_s: 120}
sweep:
  plant.aero.model: [sun_de_visser, simple]
monte_carlo:
  samples: 5
