# Cessna Citation II (model 550), the TU Delft PH-LAB flown in seed 000 (plant.aero_set: citation_phlab).
# Source "Cit_par": the TU Delft AE3212 linear-model template, repository dlukens/SVVB03, file Cit_par.py
# (flight-test derivatives). Cit_par gives body-fixed
# stability-axis force derivatives CX_*, CZ_* about an unstated flight-test condition; the plant uses
# lift/drag derivatives (vehicles/citation/citation_params.hpp), converted at the reference point by
#   CL_x = -CZ_x (x = q, alpha_dot, delta_e),   CL_alpha = -CZ_alpha - CD0,   CD_delta_e = -CX_delta_e
# (from CZ = -CL cos(da) - CD sin(da), CX = -CD cos(da) + CL sin(da) at da = 0). Cit_par body axes are its
# stability axes; the inertias are used as body-axis values. Not used: CX_u, CZ_u (the nonlinear model has
# the speed dependence through the dynamic pressure: CZ_u ~ -2 CL), Cm_u = +0.0699 (a Mach/thrust effect
# the form has no term for), CX_alpha_dot = 0.0833, CX_q = -0.2817 (drag changes with pitch rate that the
# lift/drag form has no term for).
plant:
  model: citation
  aero_set: citation_phlab
  geometry:
    wing_area_m2: 30.00     # Cit_par
    span_m: 15.911          # Cit_par
    chord_m: 2.0569         # Cit_par
  mass:
    mass_kg: 4500           # assumption: Cit_par leaves the mass blank; the DASMAT value keeps both sets alike
    Ixx_kgm2: 21645.2       # Cit_par KX2 = 0.019: Ixx = KX2 m b^2
    Iyy_kgm2: 26511.5       # Cit_par KY2 = 1.25 x 1.114 = 1.3925: Iyy = KY2 m c^2
    Izz_kgm2: 47847.2       # Cit_par KZ2 = 0.042: Izz = KZ2 m b^2
    Ixz_kgm2: 2278.4        # Cit_par KXZ = 0.002: Ixz = KXZ m b^2
  aero:
    alpha0_rad: 0.07504     # reference alpha: taken equal to the DASMAT trim (the body frame is a choice)
    delta_e0_rad: 0         # reference elevator: Cm0 = 0 there
    CL0: 0.4460             # derived: W / (q S) at 100 m/s, 6000 m, 4500 kg (Cit_par: CL = 2W/(rho V^2 S))
    CL_alpha: 5.7113        # derived: -CZ_alpha - CD0 = 5.74340 - 0.0321
    CL_alpha_dot: 0.00350   # Cit_par: -CZ_alpha_dot
    CL_q: 5.66290           # Cit_par: -CZ_q
    CL_delta_e: 0.69612     # Cit_par: -CZ_delta_e
    CD0: 0.0321             # assumption: Cit_par leaves CD0 blank; the DASMAT drag force at the same point
                            # (0.0385 x 24.99 / 30)
    CD_alpha: 0.240         # derived: induced-drag slope 2 CL0 CL_alpha / (pi A e), A = b^2/S = 8.44,
                            # e = 0.8 (Cit_par leaves e blank; CL0 - CX_alpha would need its unstated CL)
    CD_delta_e: 0.03728     # Cit_par: -CX_delta_e
    Cm0: 0                  # trim holds at the reference point (thrust through the c.g.)
    Cm_alpha: -0.5626       # Cit_par flight-test value
    Cm_alpha_dot: 0.17800   # Cit_par (positive as printed there)
    Cm_q: -8.79415          # Cit_par
    Cm_delta_e: -1.1642     # Cit_par flight-test value
    CY_beta: -0.7500        # Cit_par
    CY_p: -0.0304           # Cit_par
    CY_r: 0.8495            # Cit_par
    CY_delta_a: -0.0400     # Cit_par
    CY_delta_r: 0.2300      # Cit_par
    Cl_beta: -0.10260       # Cit_par
    Cl_p: -0.71085          # Cit_par
    Cl_r: 0.23760           # Cit_par
    Cl_delta_a: -0.23088    # Cit_par
    Cl_delta_r: 0.03440     # Cit_par
    Cn_beta: 0.1348         # Cit_par
    Cn_p: -0.0602           # Cit_par
    Cn_r: -0.2061           # Cit_par
    Cn_delta_a: -0.0120     # Cit_par
    Cn_delta_r: -0.0939     # Cit_par
  actuators:
    bandwidth_rad_s: 13     # seed 000 section III (PH-LAB)
    # Position limits: DASMAT (the Citation 500 and II share the control system layout).
    # Rate limits: our choice, as in citation500.yaml.
    delta_a: {min_deg: -37, max_deg: 37, rate_deg_s: 40}
    delta_e: {min_deg: -20, max_deg: 15, rate_deg_s: 40}
    delta_r: {min_deg: -22, max_deg: 22, rate_deg_s: 40}
  thrust:
    time_constant_s: 0.5    # DASMAT (JT15D spool); the Citation II has JT15D-4 engines
    min_N: 0
    max_N: 19570            # kept equal to the Citation 500 value (the JT15D-4 is rated 2500 lbf each)
    speed_kp_N_per_m_s: 2250
    speed_ki_N_per_m: 450
  atmosphere:               # ISA troposphere (DASMAT's constants; Cit_par uses the same)
    rho0_kg_m3: 1.225
    T0_K: 288.15
    lapse_K_m: -0.0065
    R_J_kgK: 287.05
    g0_m_s2: 9.80665
  trim:
    V_m_s: 100              # seed 000 section V.B
    altitude_m: 6000        # seed 000 section V.B
  envelope:
    alpha_min_deg: -10
    alpha_max_deg: 20
    V_min_m_s: 40
    V_max_m_s: 200
    h_min_m: 0
    phi_max_deg: 80
    theta_max_deg: 60
