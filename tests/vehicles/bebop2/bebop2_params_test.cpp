// The Bebop 2 parameter loader: Table I defaults, the faults' validation with key paths.
#include <gtest/gtest.h>

#include "vehicles/bebop2/bebop2_params.hpp"

namespace indisim::vehicles::bebop2 {
namespace {

Bebop2Params load(const std::string& yaml) {
  config::LoadContext context;
  const YAML::Node node = YAML::Load(yaml);
  return load_bebop2_params(config::ParamReader(node, "plant", context));
}

std::string error_of(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const config::ConfigError& error) {
    return error.what();
  }
  return "";
}

// Without keys the struct holds seed 001 Table I (and the public simulation's motor).
TEST(Bebop2Params, DefaultsAreTableI) {
  const Bebop2Params p = load("{}");
  EXPECT_EQ(p.vehicle.mass, 0.410);
  EXPECT_EQ(p.vehicle.inertia, Eigen::Vector3d(1.45e-3, 1.26e-3, 2.52e-3));
  EXPECT_EQ(p.vehicle.rotor_inertia, 8.00e-6);
  EXPECT_EQ(p.vehicle.thrust_coefficient, 1.90e-6);
  EXPECT_EQ(p.vehicle.arm, 0.145);
  EXPECT_NEAR(p.vehicle.arm_angle, 52.6 * kDegree, 1e-15);
  EXPECT_EQ(p.vehicle.yaw_damping, 1.50e-3);
  EXPECT_EQ(p.vehicle.drag_thrust_ratio, 0.01);
  EXPECT_NEAR(p.vehicle.motor.time_constant_s, 1.0 / 30.0, 1e-15);
  EXPECT_EQ(p.vehicle.motor.omega_max, 1200.0);
  EXPECT_TRUE(p.faults.rotors_lost.empty());
}

// Rotor indices are 1..4 in the file and 0-based inside; the list is sorted.
TEST(Bebop2Params, RotorsLostAreReadOneBased) {
  const Bebop2Params p = load("{faults: {rotors_lost: [4, 2], t_s: 0.5}}");
  EXPECT_EQ(p.faults.rotors_lost, (std::vector<int>{1, 3}));
  EXPECT_TRUE(p.faults.two_opposing());
  EXPECT_EQ(p.faults.t_s, 0.5);
  EXPECT_FALSE(load("{faults: {rotors_lost: [1, 2], t_s: 1}}").faults.two_opposing());
}

// A rotor index outside 1..4, a repeated rotor, three rotors, two adjacent rotors from t = 0 (no
// hover equilibrium), an effectiveness outside [0, 1]: each is an error naming its key path.
TEST(Bebop2Params, BadFaultsNameTheirKeyPath) {
  EXPECT_NE(error_of("{faults: {rotors_lost: [5]}}").find("plant.faults.rotors_lost"),
            std::string::npos);
  EXPECT_NE(error_of("{faults: {rotors_lost: [0]}}").find("plant.faults.rotors_lost"),
            std::string::npos);
  EXPECT_NE(error_of("{faults: {rotors_lost: [2, 2]}}").find("twice"), std::string::npos);
  EXPECT_NE(error_of("{faults: {rotors_lost: [1, 2, 3]}}").find("at most two"), std::string::npos);
  EXPECT_NE(error_of("{faults: {rotors_lost: [1, 2]}}").find("plant.faults.rotors_lost"),
            std::string::npos);
  EXPECT_NE(
      error_of("{faults: {effectiveness: [1, 1.5, 1, 1]}}").find("plant.faults.effectiveness"),
      std::string::npos);
  EXPECT_NE(error_of("{initial: {position_m: [0, 0, 1]}}").find("plant.initial.position_m"),
            std::string::npos);
}

}  // namespace
}  // namespace indisim::vehicles::bebop2
