// Tests of the seed 002 missile's parameters and eq. (31)-(32) coefficients
// (vehicles/missile/missile_params.hpp).
#include "vehicles/missile/missile_params.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <string>

#include "vehicles/atmosphere.hpp"

namespace indisim::vehicles::missile {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

MissileParams load_from_yaml(const std::string& text, config::LoadContext& context) {
  return load_missile_params(config::ParamReader(YAML::Load(text), "plant", context));
}

// C_z and C_m at α = 5 deg, M = 2 equal the eq. (31) polynomials evaluated by hand (awk, 17
// digits): φz1 + 2φz2 = −1.3691024 and φm1 + 2φm2 = −2.1157441.
TEST(MissileAerodynamics, Eq31CoefficientsAtFiveDegreesMach2) {
  const AerodynamicCoefficients c = aerodynamic_coefficients(5.0 * kDeg, 2.0);
  EXPECT_NEAR(c.C_z, -1.3691024400548522, 1e-12);
  EXPECT_NEAR(c.C_m, -2.1157441232935112, 1e-12);
}

// The airframe is symmetric about its x axis, so eq. (31) is odd in α: C(−α) = −C(α).
TEST(MissileAerodynamics, CoefficientsAreOddInAlpha) {
  for (const double alpha : {0.01, 0.05, 0.1, 0.17}) {
    const AerodynamicCoefficients up = aerodynamic_coefficients(alpha, 2.3);
    const AerodynamicCoefficients down = aerodynamic_coefficients(-alpha, 2.3);
    EXPECT_DOUBLE_EQ(up.C_z, -down.C_z);
    EXPECT_DOUBLE_EQ(up.C_m, -down.C_m);
    // Static stability (C_m falls with α) and lift along −z (C_z falls with α) at positive α.
    EXPECT_LT(up.C_m, 0.0);
    EXPECT_LT(up.C_z, 0.0);
  }
}

// b_z and b_m of eq. (31) at M = 2: 1.6238·2 − 6.7240 = −3.4764 and 12.0393·2 − 48.2246 = −24.146.
TEST(MissileAerodynamics, FinEffectivenessAtMach2) {
  const FlightCondition c = flight_condition(MissileParams{});
  EXPECT_NEAR(c.b_z, -3.4764, 1e-12);
  EXPECT_NEAR(c.b_m, -24.146, 1e-12);
}

// The flight condition follows from its definitions: V = M·a, q̄ = ½ρV² = ½γ·p·M², C1 = q̄S/(mV),
// C2 = q̄Sd/I_yy (eq. (32)), checked through the pressure form of q̄ (independent of ρ) to 1e-12.
TEST(MissileFlightCondition, AtMach2And6000m) {
  const MissileParams params;
  const FlightCondition c = flight_condition(params);
  const AtmosphereState air = isa_state(6000.0);
  const double dynamic_pressure = 0.5 * 1.4 * air.pressure_Pa * 4.0;
  EXPECT_NEAR(c.airspeed_m_s, 2.0 * air.speed_of_sound_m_s, 1e-12);
  EXPECT_NEAR(c.dynamic_pressure_Pa / dynamic_pressure, 1.0, 1e-12);
  EXPECT_NEAR(c.C1, dynamic_pressure * 0.0409 / (204.02 * c.airspeed_m_s), 1e-12);
  EXPECT_NEAR(c.C2, dynamic_pressure * 0.0409 * 0.2286 / 247.44, 1e-9);
}

// A Mach number outside the 1.8..2.6 validity of eq. (31) is a ConfigError naming plant.mach; the
// bounds themselves are accepted.
TEST(MissileParams, MachOutsideValidityIsConfigErrorNamingPlantMach) {
  for (const char* bad : {"mach: 1.7", "mach: 2.61", "mach: fast"}) {
    config::LoadContext context;
    try {
      load_from_yaml(bad, context);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const config::ConfigError& error) {
      EXPECT_EQ(error.key_path(), "plant.mach") << bad;
    }
  }
  config::LoadContext context;
  EXPECT_EQ(load_from_yaml("mach: 1.8", context).mach, 1.8);
  EXPECT_EQ(load_from_yaml("mach: 2.6", context).mach, 2.6);
}

// Invalid airframe and actuator values are ConfigErrors naming their key paths.
TEST(MissileParams, InvalidValuesNameTheirKeyPath) {
  const std::pair<const char*, const char*> cases[] = {
      {"mass_kg: 0", "plant.mass_kg"},
      {"altitude_m: 12000", "plant.altitude_m"},
      {"actuator: {time_constant_s: -0.01}", "plant.actuator.time_constant_s"},
      {"initial: {alpha_rad: 0.2}", "plant.initial.alpha_rad"}};
  for (const auto& [text, path] : cases) {
    config::LoadContext context;
    try {
      load_from_yaml(text, context);
      ADD_FAILURE() << text << " was accepted";
    } catch (const config::ConfigError& error) {
      EXPECT_EQ(error.key_path(), path);
    }
  }
}

// The shipped vehicle file holds the Kim, Kim & Song airframe, and every key in its plant block
// is one the missile loader reads (besides `model`, which the plant factory reads).
TEST(MissileParams, VehicleFileHoldsModelsMdAirframe) {
  const YAML::Node file =
      YAML::LoadFile(std::string(INDISIM_CONFIG_DIR) + "/vehicles/missile.yaml");
  config::LoadContext context;
  const config::ParamReader plant(file["plant"], "plant", context);
  const MissileParams params = load_missile_params(plant);
  EXPECT_EQ(plant.text("model", "plant model", ""), "missile");
  EXPECT_EQ(params.mass_kg, 204.02);
  EXPECT_EQ(params.Iyy_kg_m2, 247.44);
  EXPECT_EQ(params.S_m2, 0.0409);
  EXPECT_EQ(params.d_m, 0.2286);
  EXPECT_EQ(params.altitude_m, 6000.0);
  EXPECT_EQ(params.mach, 2.0);
  EXPECT_EQ(params.actuator_time_constant_s, 0.01);
  EXPECT_NO_THROW(context.check_unused(file));
}

}  // namespace
}  // namespace indisim::vehicles::missile
