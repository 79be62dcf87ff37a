#include "vehicles/missile/missile_params.hpp"

#include <cmath>

#include "vehicles/atmosphere.hpp"
#include "vehicles/vehicle_catalogue.hpp"

namespace indisim::vehicles::missile {
namespace {

// Eq. (31) holds in the troposphere only (the ISA of vehicles/atmosphere.hpp).
constexpr double kTropopause_m = 11000;

}  // namespace

MissileParams load_missile_params(const config::ParamReader& plant_block) {
  MissileParams p;
  // Seed 002 section 4: the polynomials of eq. (31) hold for 1.8 <= M <= 2.6.
  p.mach = plant_block.real(
      "mach",
      "Mach number M of the constant flight condition (eq. (31) holds for 1.8 to 2.6, seed 002)",
      p.mach, {.unit = "-", .min = 1.8, .max = 2.6});
  p.altitude_m = plant_block.real("altitude_m",
                                  "altitude of the constant flight condition (ISA troposphere), m",
                                  p.altitude_m, {.unit = "m", .min = 0, .max = kTropopause_m});
  const config::Spec positive_mass{.unit = "kg", .min = 0, .min_open = true};
  p.mass_kg = plant_block.real("mass_kg", "missile mass m, kg", p.mass_kg, positive_mass);
  p.Iyy_kg_m2 = plant_block.real("Iyy_kg_m2", "pitch moment of inertia I_yy, kg m^2", p.Iyy_kg_m2,
                                 {.unit = "kg m2", .min = 0, .min_open = true});
  p.S_m2 = plant_block.real("S_m2", "aerodynamic reference area S, m^2", p.S_m2,
                            {.unit = "m2", .min = 0, .min_open = true});
  p.d_m = plant_block.real("d_m", "aerodynamic reference length d (diameter), m", p.d_m,
                           {.unit = "m", .min = 0, .min_open = true});
  const config::ParamReader actuator = plant_block.child("actuator");
  p.actuator_gain =
      actuator.real("gain", "fin actuator gain K_a of seed 002 eq. (5), dimensionless",
                    p.actuator_gain, {.unit = "-", .min = 0, .min_open = true});
  p.actuator_time_constant_s =
      actuator.real("time_constant_s", "fin actuator time constant τ_a of seed 002 eq. (5), s",
                    p.actuator_time_constant_s, {.unit = "s", .min = 0, .min_open = true});
  const config::ParamReader initial = plant_block.child("initial");
  p.initial_alpha_rad = initial.real(
      "alpha_rad", "initial angle of attack α: the run starts in the steady pull-up at this α, rad",
      p.initial_alpha_rad, {.unit = "rad", .min = -kAlphaValidity_rad, .max = kAlphaValidity_rad});
  p.initial_theta_rad =
      initial.real("theta_rad", "initial pitch angle θ, rad", p.initial_theta_rad, {.unit = "rad"});
  return p;
}

FlightCondition flight_condition(const MissileParams& params) {
  const AtmosphereState air = isa_state(params.altitude_m);
  FlightCondition c;
  c.airspeed_m_s = params.mach * air.speed_of_sound_m_s;
  c.dynamic_pressure_Pa = 0.5 * air.density_kg_m3 * c.airspeed_m_s * c.airspeed_m_s;
  c.C1 = c.dynamic_pressure_Pa * params.S_m2 / (params.mass_kg * c.airspeed_m_s);
  c.C2 = c.dynamic_pressure_Pa * params.S_m2 * params.d_m / params.Iyy_kg_m2;
  // Seed 002 eq. (31).
  c.b_z = 1.6238 * params.mach - 6.7240;
  c.b_m = 12.0393 * params.mach - 48.2246;
  return c;
}

AerodynamicCoefficients aerodynamic_coefficients(double alpha_rad, double mach) {
  const double a = alpha_rad;
  const double a_abs_a = a * std::fabs(a);
  const double a3 = a * a * a;
  // Seed 002 eq. (31): φ_z1, φ_z2, φ_m1, φ_m2 and C_z = φ_z1 + φ_z2·M, C_m = φ_m1 + φ_m2·M.
  const double phi_z1 = -288.7 * a3 + 50.32 * a_abs_a - 23.89 * a;
  const double phi_z2 = -13.53 * a_abs_a + 4.185 * a;
  const double phi_m1 = 303.1 * a3 - 246.3 * a_abs_a - 37.56 * a;
  const double phi_m2 = 71.51 * a_abs_a + 10.01 * a;
  return {phi_z1 + phi_z2 * mach, phi_m1 + phi_m2 * mach};
}

const SignalLayout& truth_signals() {
  static const SignalLayout layout({{"alpha", "rad"},
                                    {"q", "rad_s"},
                                    {"theta", "rad"},
                                    {"delta_e", "rad"},
                                    {"Az", "m_s2"},
                                    {"V", "m_s"},
                                    {"Mach", ""}});
  return layout;
}

const SignalLayout& actuator_signals() {
  static const SignalLayout layout(std::vector<SignalInfo>{{"delta_e", "rad"}});
  return layout;
}

Vehicle vehicle() {
  return {"missile", [](std::string_view signal) {
            return in_layouts(signal, truth_signals(), actuator_signals());
          }};
}

}  // namespace indisim::vehicles::missile
