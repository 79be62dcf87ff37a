# Cessna Citation 500, TU Delft DASMAT data set (the default aero set of the Citation plant).
# Source "DASMAT": repository kdally/fault-tolerant-flight-control-drl, commit
# 8caa3a69393f9894fca6584df0f4cd482af8a0a1, folder envs/phlab/ (later deleted there, hence the commit).
# "Derived" values were computed from the DASMAT tables at 100 m/s, 6000 m, not printed there.
# Stability-derivative form: see vehicles/citation/citation_params.hpp.
plant:
  model: citation
  aero_set: citation500
  geometry:
    wing_area_m2: 24.99     # DASMAT
    span_m: 13.325          # DASMAT
    chord_m: 1.991          # DASMAT, mean aerodynamic chord
  mass:
    mass_kg: 4500           # DASMAT (allowed 3338..5375 kg); seed 003 Table 1
    Ixx_kgm2: 11187.8       # DASMAT, body axes
    Iyy_kgm2: 22854.8       # DASMAT
    Izz_kgm2: 31974.8       # DASMAT
    Ixz_kgm2: 1930.1        # DASMAT; tensor [Ixx 0 -Ixz; 0 Iyy 0; -Ixz 0 Izz], sign checked by test
  aero:
    # Reference point of the derivatives: the derived DASMAT trim at 100 m/s, 6000 m.
    alpha0_rad: 0.07504     # derived trim alpha
    delta_e0_rad: -0.04099  # derived trim elevator
    CL0: 0.5325             # derived, CL at the reference point
    CL_alpha: 5.50          # derived
    CL_alpha_dot: 0         # derived from DASMAT
    CL_q: 5.42              # derived, per q c / V
    CL_delta_e: 0.58        # derived
    CD0: 0.0385             # derived, CD at the reference point
    CD_alpha: 0.341         # derived
    CD_delta_e: 0.030       # derived
    Cm0: 0                  # such that trim holds at the reference point: thrust through the c.g., q = 0
    Cm_alpha: -0.884        # derived
    Cm_alpha_dot: 0         # derived from DASMAT
    Cm_q: -10.21            # derived, per q c / V
    Cm_delta_e: -1.435      # derived
    CY_beta: -0.75          # derived
    CY_p: 0                 # derived, per p b / 2V
    CY_r: 0.85              # derived, per r b / 2V
    CY_delta_a: -0.04       # derived
    CY_delta_r: 0.23        # derived
    Cl_beta: -0.1002        # derived
    Cl_p: -0.440            # derived
    Cl_r: 0.203             # derived
    Cl_delta_a: -0.185      # derived
    Cl_delta_r: 0.0325      # derived
    Cn_beta: 0.1478         # derived
    Cn_p: -0.0873           # derived
    Cn_r: -0.206            # derived
    Cn_delta_a: -0.0115     # derived
    Cn_delta_r: -0.102      # derived
  actuators:
    bandwidth_rad_s: 13     # seed 000 section III: value typical of the PH-LAB actuators
    # Position limits: DASMAT. Rate limits: our choice, 40 deg/s on all three surfaces.
    # Neither seed 000 nor the DASMAT data gives one; 40 deg/s is of the order of servo-driven
    # transport-aircraft surfaces. It binds in seed 000's 10 deg 3211 maneuvers (any command more than
    # 3 deg from the surface moves it at the limit), so config/scenarios/citation_3211.yaml, the seed 000
    # study, sets 1000 deg/s, which never binds (docs/studies/seed000.md).
    delta_a: {min_deg: -37, max_deg: 37, rate_deg_s: 40}
    delta_e: {min_deg: -20, max_deg: 15, rate_deg_s: 40}
    delta_r: {min_deg: -22, max_deg: 22, rate_deg_s: 40}
  thrust:
    time_constant_s: 0.5    # DASMAT JT15D fan spool dN1/dt = 2 (N1_demand - N1)
    min_N: 0                # idle taken as zero net thrust
    max_N: 19570            # 2 x 2200 lbf sea-level static (JT15D-1); no altitude lapse modelled
    # Airspeed-hold PI on thrust (our tuning): kp / m = 0.5 1/s speed-loop bandwidth, PI zero at 0.2 rad/s.
    speed_kp_N_per_m_s: 2250
    speed_ki_N_per_m: 450
  atmosphere:               # ISA troposphere (the DASMAT constants)
    rho0_kg_m3: 1.225
    T0_K: 288.15
    lapse_K_m: -0.0065
    R_J_kgK: 287.05
    g0_m_s2: 9.80665
  trim:
    V_m_s: 100              # seed 000 section V.B
    altitude_m: 6000        # seed 000 section V.B
  envelope:                 # our choice: well outside the 10 deg 3211 maneuvers, inside the model's validity
    alpha_min_deg: -10
    alpha_max_deg: 20
    V_min_m_s: 40
    V_max_m_s: 200
    h_min_m: 0
    phi_max_deg: 80
    theta_max_deg: 60
