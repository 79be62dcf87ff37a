# The eVTOL air taxi of seed 004 (Suiçmez & Kutay, "Full envelope nonlinear flight controller design
# for a novel electric VTOL (eVTOL) air taxi"), section 2. Every value is the paper's unless marked
# "our choice"; the model and the keys are described in vehicles/evtol/evtol_params.hpp.
plant:
  model: evtol
  mass:
    mass_kg: 500            # Table 1, maximum take-off mass
    Ixx_kgm2: 353           # Table 1, J = diag(353, 732, 1017)
    Iyy_kgm2: 732
    Izz_kgm2: 1017
  gravity_m_s2: 9.80665     # ISA g0
  geometry:
    span_m: 6.6             # Table 1, b_ref
    chord_m: 0.45           # Table 1, mean aerodynamic chord
    wing_area_m2: 2.7       # Table 1, S
    fuselage_length_m: 4    # Table 1, l_fus
    fuselage_height_m: 2    # Table 1, h_fus
  aero:
    forward:                # Fig. 3 curve fits of the DATCOM output; [c0, c1, c2] = c0 + c1 a + c2 a^2, a in deg
      CD0: 0.1425           # C_D = 0.1425 - 0.3395 M + 0.00038 a^2 + 0.5479 M^2
      CD_M: -0.3395
      CD_M2: 0.5479
      CD_alpha2_per_deg2: 0.00038
      CL: [0, 0.1128, 0]    # C_L = 0.1128 a
      CL_q: [0.3726, 0, 0]
      Cm: [0, -0.0425, 0]   # C_m = -0.0425 a
      Cm_q: [-2.554, 0, 0]
      CY_beta: [-0.0075, 0, 0]
      CY_p: [0, -6.5e-5, 0]
      Cl_beta: [0, -6.68e-5, 0]
      Cl_p: [-0.0093, 0, -7.37e-6]
      Cl_r: [0, 4.21e-4, 0]
      Cn_beta: [-0.0066, 0, 0]   # negative: no directional stability (tailless, section 2.1)
      Cn_p: [0, -1.88e-4, 0]
      Cn_r: [-1.11e-4, 0, -9.19e-6]
    hover:                  # eq. (4)
      Cd_x: 0.74            # circular cylinder (ref. [29])
      Cd_y: 1.2             # rectangular plate
      Cd_z: 1.2
    blend:                  # eq. (5)
      u_start_m_s: 10
      u_end_m_s: 20
  propulsion:
    CQ_m: 0.04              # Table 1, Q = C_Q T
  sections:                 # Table 3 (turn direction, mean lever arms; no vertical offset given) and Table 4
    fl: {turn_direction: 1, x_m: 2.1, y_m: -0.8, z_m: 0, thrust_max_N: 1200, tilt_min_deg: -30, tilt_max_deg: 120}
    fr: {turn_direction: -1, x_m: 2.1, y_m: 0.8, z_m: 0, thrust_max_N: 1200, tilt_min_deg: -30, tilt_max_deg: 120}
    wl: {turn_direction: -1, x_m: -0.85, y_m: -2.05, z_m: 0, thrust_max_N: 2700, tilt_min_deg: 0, tilt_max_deg: 120}
    wr: {turn_direction: 1, x_m: -0.85, y_m: 2.05, z_m: 0, thrust_max_N: 2700, tilt_min_deg: 0, tilt_max_deg: 120}
  actuators:                # Table 4
    thrust: {natural_frequency_rad_s: 25, damping_ratio: 1}
    tilt: {natural_frequency_rad_s: 10, damping_ratio: 1, rate_limit_deg_s: 90}
  trim:
    altitude_m: 0           # hover trim at the ground (no ground model, section 2.2)
  envelope:                 # our choice: beyond anything the paper flies
    phi_max_deg: 80
    theta_max_deg: 60
    h_min_m: -2             # no ground model: 2 m below the start counts as a crash
    V_max_m_s: 150
