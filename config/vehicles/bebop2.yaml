# Parrot Bebop 2 of seed 001 (Sun, Wang, Chu & de Visser), the modified vehicle of its Table I, with
# the figures the seed leaves out from the authors' public simulation (SihaoSun/INDI_Quadrotor_FTC,
# simParams.m) and their aerodynamic model (Sun & de Visser, RA-L 2019; Bebop2Model/FM_BB2_6DOF.m
# there). Rotor numbering of seed 001 Fig. 3: 1 front left, 2 front right, 3 rear right, 4 rear left;
# 1 and 3 spin counter-clockwise seen from above, 2 and 4 clockwise.
plant:
  model: bebop2
  output_rate_hz: 1000          # the public simulation's 1000 Hz
  mass_kg: 0.410                # m_v (Table I)
  inertia_kg_m2: [1.45e-3, 1.26e-3, 2.52e-3]   # Ix, Iy, Iz (Table I)
  rotor_inertia_kg_m2: 8.00e-6  # I_p (Table I)
  thrust_coefficient_N_s2: 1.90e-6   # kappa-bar (Table I)
  arm_m: 0.145                  # b (Table I)
  arm_angle_deg: 52.6           # beta (Table I)
  yaw_damping_N_m_s: 1.50e-3    # gamma (Table I)
  drag_thrust_ratio_m: 0.01     # sigma (Table I)
  gravity_m_s2: 9.8124          # simParams.m: gravity in Delft
  air_density_kg_m3: 1.225      # FM_BB2_6DOF.m
  motor:
    time_constant_s: 0.0333333333333333   # 1/30 s (simParams.m t_w)
    omega_min_rad_s: 0                    # simParams.m wMin
    omega_max_rad_s: 1200                 # simParams.m wMax
    acceleration_max_rad_s2: 5.0e4        # simParams.m rateRise, rateFall
  aero:
    enabled: true
    # The identified model of Sun & de Visser, as the authors' simulation runs it (simParams.m
    # aeroModel = 1): rotor thrust and torque from polynomials of each rotor's advance ratio and
    # incidence, in-plane forces and hub moments at each hub, airframe forces and moments (the
    # coefficients are the defaults of vehicles/bebop2/bebop2_params.hpp, from that model's data file
    # model_individual_damage_BB2_v4.mat).
    # `simple` flies seed 001's eqs. (5)-(6) with Table I's kappa, sigma and gamma instead.
    model: sun_de_visser
    k4: -3.96215e-5             # rotor in-plane force along the airflow (FM_BB2_6DOF.m k_model{4})
    k5: 2.29259e-5              # rotor in-plane force across the airflow (k_model{5})
    k6: 4.6444947e-6            # rotor hub moment across the airflow (k_model{6})
    k7: -9.6610559e-7           # rotor hub moment about the airflow (k_model{7})
    k2: [0.0300102, -0.0891891] # airframe drag along x_B (k_model{2})
    k3: [-0.509321, 0.399665]   # airframe drag along y_B (k_model{3})
    # Simple model only: simParams.m rotDrag [5e-5, 5e-5, 1e-4]; its yaw value is replaced by
    # Table I's linear gamma (the public simple model has no gamma; both would damp the yaw twice).
    rotational_damping_N_m_s2: [5.0e-5, 5.0e-5, 0.0]
    rotor_radius_m: 0.075       # Bebop2_guido_parameters.mat R (identified model)
  faults:
    rotors_lost: []             # indices 1..4
    t_s: 0                      # s, the faults apply from this time on
    effectiveness: [1, 1, 1, 1] # partial loss of effectiveness per rotor, from t_s on
  initial:
    position_m: [0, 0, -1.5]    # m, NED: hover 1.5 m above the floor (seed 001 VIII.B: P_ref = [0, 0, -1.5])
    yaw_deg: 0
  envelope:
    max_tilt_deg: 80            # thrust axis from the vertical: beyond it the vehicle is lost
    max_distance_m: 10          # from the start: blown out of the wind tunnel's 2.85 m jet long before
