# Seed 001 Fig. 7 by co-simulation: the X step of Fig. 8 (bebop_two_rotor_loss.yaml) for |chi| from
# 45 to 180 deg in steps of 2.5 deg, on the identified aerodynamic model (the authors' simulation) and
# on the simple model of eqs. (5)-(6) that Proposition 1 is derived for. Each run is judged from its
# trace (scripts/study_seed001.py): crashed (summary.json), internal dynamics diverged (tilt of the
# thrust axis above 0.1 rad after t = 7 s, where a stable run has settled below 0.02), or succeeded.
# Run: /usr/bin/python3 scripts/study_seed001.py
base: ../scenarios/bebop_two_rotor_loss.yaml
seed: 1
# Wall-clock failure detection only (no number depends on it): generous, as studies share the cores.
set: {timeouts.heartbeat_s: 120, timeouts.step_s: 120, timeouts.ready_s: 120}
sweep:
  plant.aero.model: [sun_de_visser, simple]
  controller.chi_deg: [45, 47.5, 50, 52.5, 55, 57.5, 60, 62.5, 65, 67.5, 70, 72.5, 75, 77.5, 80,
                       82.5, 85, 87.5, 90, 92.5, 95, 97.5, 100, 102.5, 105, 107.5, 110, 112.5, 115,
                       117.5, 120, 122.5, 125, 127.5, 130, 132.5, 135, 137.5, 140, 142.5, 145, 147.5,
                       150, 152.5, 155, 157.5, 160, 162.5, 165, 167.5, 170, 172.5, 175, 177.5, 180]
