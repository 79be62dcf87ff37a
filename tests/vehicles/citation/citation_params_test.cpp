// Tests of the Citation parameter loading (vehicles/citation/citation_params.hpp).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "common/config.hpp"
#include "vehicles/citation/citation_params.hpp"

namespace indisim::vehicles::citation {
namespace {

CitationParams load_from_text(const std::string& yaml_text) {
  config::LoadContext context;
  const YAML::Node root = YAML::Load(yaml_text);
  const config::ParamReader plant(root["plant"], "plant", context);
  return load_citation_params(plant);
}

/// Every number of the struct, in a fixed order, so that two parameter sets can be compared whole.
std::vector<double> all_values(const CitationParams& p) {
  const CitationAeroDerivatives& a = p.aero;
  const CitationActuators& s = p.actuators;
  return {p.geometry.wing_area,
          p.geometry.span,
          p.geometry.chord,
          p.mass.mass,
          p.mass.Ixx,
          p.mass.Iyy,
          p.mass.Izz,
          p.mass.Ixz,
          a.alpha0,
          a.delta_e0,
          a.CL0,
          a.CL_alpha,
          a.CL_alpha_dot,
          a.CL_q,
          a.CL_delta_e,
          a.CD0,
          a.CD_alpha,
          a.CD_delta_e,
          a.Cm0,
          a.Cm_alpha,
          a.Cm_alpha_dot,
          a.Cm_q,
          a.Cm_delta_e,
          a.CY_beta,
          a.CY_p,
          a.CY_r,
          a.CY_delta_a,
          a.CY_delta_r,
          a.Cl_beta,
          a.Cl_p,
          a.Cl_r,
          a.Cl_delta_a,
          a.Cl_delta_r,
          a.Cn_beta,
          a.Cn_p,
          a.Cn_r,
          a.Cn_delta_a,
          a.Cn_delta_r,
          s.bandwidth,
          s.delta_a.min,
          s.delta_a.max,
          s.delta_a.rate_max,
          s.delta_e.min,
          s.delta_e.max,
          s.delta_e.rate_max,
          s.delta_r.min,
          s.delta_r.max,
          s.delta_r.rate_max,
          p.thrust.time_constant,
          p.thrust.min,
          p.thrust.max,
          p.thrust.speed_kp,
          p.thrust.speed_ki,
          p.atmosphere.rho0,
          p.atmosphere.T0,
          p.atmosphere.lapse,
          p.atmosphere.R,
          p.atmosphere.g0,
          p.trim.airspeed,
          p.trim.altitude,
          p.envelope.alpha_min,
          p.envelope.alpha_max,
          p.envelope.V_min,
          p.envelope.V_max,
          p.envelope.h_min,
          p.envelope.phi_max,
          p.envelope.theta_max};
}

// The shipped vehicle files state every value with its source: loading them must read every key (no
// unknown key) and give exactly the built-in defaults of the set they name.
TEST(CitationParams, VehicleFilesMatchTheBuiltInSets) {
  for (const std::string name : {"citation500", "citation_phlab"}) {
    SCOPED_TRACE(name);
    const YAML::Node root =
        YAML::LoadFile(std::string(INDISIM_CONFIG_DIR) + "/vehicles/" + name + ".yaml");
    config::LoadContext context;
    const config::ParamReader plant(root["plant"], "plant", context);
    const CitationParams from_file = load_citation_params(plant);
    plant.text("model", "plant model", "");  // read by the plant runner
    EXPECT_NO_THROW(context.check_unused(root));
    EXPECT_EQ(from_file.aero_set, name);
    const CitationParams built_in =
        name == "citation500" ? CitationParams{} : citation_phlab_defaults();
    const std::vector<double> expected = all_values(built_in);
    const std::vector<double> actual = all_values(from_file);
    ASSERT_EQ(actual.size(), expected.size());
    for (std::size_t i = 0; i < actual.size(); ++i) {
      // Files give angles in degrees with 4 to 6 digits: 1e-6 relative covers the conversion.
      EXPECT_NEAR(actual[i], expected[i], 1e-6 * std::max(1.0, std::abs(expected[i])))
          << "value " << i;
    }
  }
}

// The PH-LAB set replaces the DASMAT geometry (Cit_par: S 30 m^2, b 15.911 m) and keeps overrides
// working.
TEST(CitationParams, AeroSetSelectsPhlabDefaultsAndKeysOverrideThem) {
  const CitationParams phlab =
      load_from_text("plant: {aero_set: citation_phlab, aero: {Cm_alpha: -0.6}}");
  EXPECT_EQ(phlab.geometry.wing_area, 30.0);
  EXPECT_EQ(phlab.geometry.span, 15.911);
  EXPECT_EQ(phlab.aero.Cm_alpha, -0.6);
  EXPECT_EQ(phlab.aero.Cn_delta_r, -0.0939);
  const CitationParams dasmat = load_from_text("plant: {}");
  EXPECT_EQ(dasmat.geometry.wing_area, 24.99);
  EXPECT_EQ(dasmat.aero.Cm_alpha, -0.884);
}

// Invalid values are rejected with the full key path (docs/reference/scenarios.md).
TEST(CitationParams, InvalidValuesThrowNamingTheKeyPath) {
  auto key_path_of_error = [](const std::string& yaml_text) {
    try {
      load_from_text(yaml_text);
    } catch (const config::ConfigError& error) {
      return error.key_path();
    }
    return std::string("no error");
  };
  EXPECT_EQ(key_path_of_error("plant: {mass: {mass_kg: -1}}"), "plant.mass.mass_kg");
  EXPECT_EQ(key_path_of_error("plant: {aero_set: citation700}"), "plant.aero_set");
  EXPECT_EQ(key_path_of_error("plant: {actuators: {delta_e: {min_deg: 10}}}"),
            "plant.actuators.delta_e.min_deg");
  EXPECT_EQ(key_path_of_error("plant: {mass: {Ixz_kgm2: 20000}}"), "plant.mass.Ixz_kgm2");
  EXPECT_EQ(key_path_of_error("plant: {thrust: {max_N: 0}}"), "plant.thrust.max_N");
  EXPECT_EQ(key_path_of_error("plant: {aero: {CL_alpha: fast}}"), "plant.aero.CL_alpha");
}

// Limits are given in degrees in the file and stored in radians: -20 deg is -0.349066 rad.
TEST(CitationParams, AnglesInDegreesAreConvertedToRadians) {
  const CitationParams params =
      load_from_text("plant: {actuators: {delta_e: {min_deg: -10, rate_deg_s: 90}}}");
  EXPECT_NEAR(params.actuators.delta_e.min, -0.174533, 1e-6);
  EXPECT_NEAR(params.actuators.delta_e.rate_max, 1.570796, 1e-6);
}

// Seed 000 eq. (17) uses the full tensor; the off-diagonal term is -Ixz with Ixz = integral x z dm.
TEST(CitationParams, InertiaMatrixCarriesMinusIxzOffDiagonal) {
  const Eigen::Matrix3d inertia = inertia_matrix(CitationMassProperties{});
  EXPECT_EQ(inertia(0, 2), -1930.1);
  EXPECT_EQ(inertia(2, 0), -1930.1);
  EXPECT_EQ(inertia(0, 1), 0.0);
  EXPECT_EQ(inertia(1, 1), 22854.8);
}

}  // namespace
}  // namespace indisim::vehicles::citation
