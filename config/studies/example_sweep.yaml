# Example batch (docs/reference/batches.md): seed 000's linear test system, a 3 x 2 sweep of the
# outer-loop gain and the open-loop pole, with 4 Monte Carlo samples per point of the actuator
# bandwidth: 24 runs.
#   indisim batch config/studies/example_sweep.yaml --out out/example_sweep
base: ../scenarios/linear_siso.yaml
seed: 1
set: { duration_s: 5 }
sweep: { controller.K_x: [3, 7, 12], plant.F: [0, 2] }
monte_carlo:
  samples: 4
  vary: { plant.actuator.K_u: { uniform: [10.0, 16.0] } }
