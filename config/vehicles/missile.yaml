# Longitudinal missile of seed 002 (Acquatella, van Ekeren & Chu), section 4, eq. (31).
# Aerodynamic polynomials b_z, b_m and C_z, C_m: seed 002 eq. (31), in the model code, valid for
# |alpha| <= 10 deg and 1.8 <= Mach <= 2.6.
# Airframe: Kim, Kim & Song (2004), the Reichert missile geometry. These figures come from student
# implementations of that airframe, not from the 2004 paper itself.
plant:
  model: missile
  mach: 2.0            # -, scenario constant (seed 002 Fig. 2: nominal Mach 2)
  altitude_m: 6000     # m, ISA, scenario constant (seed 002 section 4: "approximately 6000 meters")
  mass_kg: 204.02      # kg (Kim, Kim & Song airframe)
  Iyy_kg_m2: 247.44    # kg m^2 (Kim, Kim & Song airframe)
  S_m2: 0.0409         # m^2, reference area (Kim, Kim & Song airframe)
  d_m: 0.2286          # m, reference diameter (Kim, Kim & Song airframe)
  actuator:
    gain: 1.0              # K_a (seed 002 section 4)
    time_constant_s: 0.01  # tau_a (seed 002 section 4)
  initial:
    alpha_rad: 0.0     # rad, start in the equilibrium at this angle of attack
    theta_rad: 0.0     # rad
