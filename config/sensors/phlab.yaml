# Sensor profile "phlab": the PH-LAB Cessna Citation's real-world phenomena of seed 000, section V.A and
# Table 2 ("PH-LAB Cessna Citation real-world phenomena characteristics"): bias = the mean of the
# disturbances, noise_variance = their variance σ², transport delay and sampling time per feedback signal.
# Units are the signals' (docs/reference/scenarios.md "Signal names"): rad/s, m/s, rad, g.
p: {bias: 3.0e-5, noise_variance: 4.0e-7, delay_s: 0.128, sample_time_s: 0.0192}            # seed 000 Table 2, p q r [rad/s]
q: {bias: 3.0e-5, noise_variance: 4.0e-7, delay_s: 0.128, sample_time_s: 0.0192}            # seed 000 Table 2, p q r [rad/s]
r: {bias: 3.0e-5, noise_variance: 4.0e-7, delay_s: 0.128, sample_time_s: 0.0192}            # seed 000 Table 2, p q r [rad/s]
V: {bias: 2.5, noise_variance: 8.5e-4, delay_s: 0.1, sample_time_s: 0.0625}                 # seed 000 Table 2, V [m/s]
delta_a: {bias: 4.5e-3, noise_variance: 5.5e-7, delay_s: 0.0397, sample_time_s: 0.01}       # seed 000 Table 2, δa δe δr [rad]
delta_e: {bias: 4.5e-3, noise_variance: 5.5e-7, delay_s: 0.0397, sample_time_s: 0.01}       # seed 000 Table 2, δa δe δr [rad]
delta_r: {bias: 4.5e-3, noise_variance: 5.5e-7, delay_s: 0.0397, sample_time_s: 0.01}       # seed 000 Table 2, δa δe δr [rad]
phi: {bias: 4.0e-3, noise_variance: 1.0e-9, delay_s: 0.128, sample_time_s: 0.0192}          # seed 000 Table 2, φ θ [rad]
theta: {bias: 4.0e-3, noise_variance: 1.0e-9, delay_s: 0.128, sample_time_s: 0.0192}        # seed 000 Table 2, φ θ [rad]
ny: {bias: 2.5e-3, noise_variance: 1.5e-5, delay_s: 0.128, sample_time_s: 0.0192}           # seed 000 Table 2, n_y [g]
