// The seed 004 eVTOL's parameters (vehicles/evtol/): the loader's defaults from Tables 1-4, the
// key path of a bad value, the signal names, and the frontal areas of eq. (3).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "vehicles/evtol/evtol_params.hpp"
#include "vehicles/vehicle_catalogue.hpp"

namespace indisim::vehicles::evtol {
namespace {

// The loader takes the paper's defaults and names the key of a bad value.
TEST(EvtolParams, LoaderUsesTheTablesAndNamesBadKeys) {
  config::LoadContext context;
  const EvtolParams defaults =
      vehicles::evtol::load_evtol_params(config::ParamReader(YAML::Node(), "plant", context));
  EXPECT_EQ(defaults.mass.mass, 500);
  EXPECT_EQ(defaults.sections[vehicles::evtol::kWingLeft].thrust_max, 2700);
  EXPECT_DOUBLE_EQ(defaults.sections[vehicles::evtol::kFrontRight].tilt_min, -30 * kDegree);
  EXPECT_DOUBLE_EQ(defaults.tilt_actuator.rate_limit, 90 * kDegree);
  const YAML::Node bad = YAML::Load("{sections: {fl: {turn_direction: 0}}}");
  try {
    vehicles::evtol::load_evtol_params(config::ParamReader(bad, "plant", context));
    FAIL() << "turn_direction 0 accepted";
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(error.key_path(), "plant.sections.fl.turn_direction");
  }
}

// Eq. (3) from Table 1's geometry: S_x = pi h^2 / 4 = pi m^2, S_y = l h = 8 m^2, S_z = l h + S =
// 10.7 m^2 (exact to rounding, 1e-12).
TEST(EvtolParams, HoverDragAreasFollowEquation3) {
  const Eigen::Vector3d areas = hover_drag_areas(EvtolGeometry{});
  EXPECT_NEAR(areas.x(), M_PI, 1e-12);
  EXPECT_NEAR(areas.y(), 8.0, 1e-12);
  EXPECT_NEAR(areas.z(), 10.7, 1e-12);
}

// The signals: U of eq. (12) in order as the actuators, the body velocities and the saturation
// count among the truth signals, all in the shared vocabulary.
TEST(EvtolParams, SignalsAreTheVocabularys) {
  ASSERT_EQ(actuator_signals().size(), 8u);
  EXPECT_EQ(actuator_signals()[0].name, "T_fl");
  EXPECT_EQ(actuator_signals()[7].name, "tilt_wr");
  for (const char* name : {"u_body", "w_body", "gamma", "n_saturated", "T_wl", "tilt_fr"}) {
    EXPECT_TRUE(truth_signals().find(name)) << name;
    EXPECT_TRUE(is_vocabulary_signal(name)) << name;
  }
}

}  // namespace
}  // namespace indisim::vehicles::evtol
