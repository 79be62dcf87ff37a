// Tests of the International Standard Atmosphere (vehicles/atmosphere.hpp) against the standard
// tables.
#include "vehicles/atmosphere.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace indisim::vehicles {
namespace {

// The derived DASMAT trim has q = 3298.5 Pa at 100 m/s and 6000 m, i.e. rho = 0.65970 kg/m^3; the
// ISA tables give 1.2250 at sea level and 0.36391 kg/m^3 at 11000 m (tolerance: the 5 printed
// digits).
TEST(IsaAtmosphere, DensityMatchesStandardAtmosphereValues) {
  EXPECT_DOUBLE_EQ(isa_density(0.0), 1.225);
  EXPECT_NEAR(isa_density(6000.0), 2.0 * 3298.5 / (100.0 * 100.0), 5e-5);
  EXPECT_NEAR(isa_density(11000.0), 0.36391, 5e-5);
  EXPECT_NEAR(isa_temperature(6000.0), 249.15, 1e-9);
}

// ISA at 6000 m matches the standard atmosphere table (T 249.15 K, p 47181 Pa, ρ 0.66011 kg/m³,
// a 316.43 m/s) to 1e-3 relative (the table uses R = 287.053 J/(kg K), the model 287.05).
TEST(IsaAtmosphere, StateMatchesStandardTableAt6000m) {
  const AtmosphereState air = isa_state(6000.0);
  EXPECT_NEAR(air.temperature_K, 249.15, 1e-9);
  EXPECT_NEAR(air.pressure_Pa / 47181.0, 1.0, 1e-3);
  EXPECT_NEAR(air.density_kg_m3 / 0.66011, 1.0, 1e-3);
  EXPECT_NEAR(air.speed_of_sound_m_s / 316.43, 1.0, 1e-3);
}

// The state is the ideal gas at the temperature and density of the other two functions: p = rho R
// T and a = sqrt(gamma R T) (to 4 ulp), also for changed constants.
TEST(IsaAtmosphere, StateIsIdealGasAtTemperatureAndDensity) {
  IsaConstants hot;
  hot.T0 = 303.15;
  hot.lapse = -0.008;
  for (const double h : {0.0, 2500.0, 9000.0}) {
    const AtmosphereState air = isa_state(h, hot);
    EXPECT_DOUBLE_EQ(air.temperature_K, isa_temperature(h, hot));
    EXPECT_DOUBLE_EQ(air.density_kg_m3, isa_density(h, hot));
    EXPECT_DOUBLE_EQ(air.pressure_Pa, air.density_kg_m3 * hot.R * air.temperature_K);
    EXPECT_DOUBLE_EQ(air.speed_of_sound_m_s, std::sqrt(1.4 * hot.R * air.temperature_K));
  }
}

}  // namespace
}  // namespace indisim::vehicles
