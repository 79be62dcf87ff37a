# Seed 004 section 4.4 as a batch over the roll disturbance (docs/studies/seed004.md): max |phi| with
# the control allocation on (wls) and off (pseudo_inverse), for roll moment steps of 0 to 6000 N m (every
# 250 N m) at 3 s during the strong climb command: 2 x 25 = 50 runs of 15 s, each with its own noise seed.
#   indisim batch config/studies/seed004_roll_disturbance.yaml --out build/study-seed004/batch
base: ../scenarios/evtol_roll_disturbance.yaml
seed: 1
sweep:
  controller.allocation: [wls, pseudo_inverse]
  plant.disturbances.moment_body_Nm.x: [
    [{shape: step, t_start_s: 3, amplitude: 0}],
    [{shape: step, t_start_s: 3, amplitude: 250}],
    [{shape: step, t_start_s: 3, amplitude: 500}],
    [{shape: step, t_start_s: 3, amplitude: 750}],
    [{shape: step, t_start_s: 3, amplitude: 1000}],
    [{shape: step, t_start_s: 3, amplitude: 1250}],
    [{shape: step, t_start_s: 3, amplitude: 1500}],
    [{shape: step, t_start_s: 3, amplitude: 1750}],
    [{shape: step, t_start_s: 3, amplitude: 2000}],
    [{shape: step, t_start_s: 3, amplitude: 2250}],
    [{shape: step, t_start_s: 3, amplitude: 2500}],
    [{shape: step, t_start_s: 3, amplitude: 2750}],
    [{shape: step, t_start_s: 3, amplitude: 3000}],
    [{shape: step, t_start_s: 3, amplitude: 3250}],
    [{shape: step, t_start_s: 3, amplitude: 3500}],
    [{shape: step, t_start_s: 3, amplitude: 3750}],
    [{shape: step, t_start_s: 3, amplitude: 4000}],
    [{shape: step, t_start_s: 3, amplitude: 4250}],
    [{shape: step, t_start_s: 3, amplitude: 4500}],
    [{shape: step, t_start_s: 3, amplitude: 4750}],
    [{shape: step, t_start_s: 3, amplitude: 5000}],
    [{shape: step, t_start_s: 3, amplitude: 5250}],
    [{shape: step, t_start_s: 3, amplitude: 5500}],
    [{shape: step, t_start_s: 3, amplitude: 5750}],
    [{shape: step, t_start_s: 3, amplitude: 6000}]]
