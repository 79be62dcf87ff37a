#include "plant/plant_factory.hpp"

#include <stdexcept>

#include "plant/plant_registry.hpp"

namespace indisim::plant {
namespace {

const std::vector<RegisteredModel>& models() {
  static const std::vector<RegisteredModel> registry = {
#define INDISIM_VEHICLE(v) v::model(),
#include "vehicle_list.inc"
#undef INDISIM_VEHICLE
  };
  return registry;
}

// Relative keys of every model's own parameters, to tolerate those of the models not selected.
std::set<std::string> keys_of_other_models(const std::string& selected) {
  std::set<std::string> keys;
  for (const auto& entry : models()) {
    if (entry.name == selected) continue;
    keys.merge(config::keys_read_by(entry.read_keys, "plant"));
  }
  return keys;
}

}  // namespace

const std::vector<std::string>& plant_model_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : models()) out.push_back(entry.name);
    return out;
  }();
  return names;
}

PlantSetup build_plant(const config::ParamReader& plant_block, std::uint64_t run_seed) {
  PlantSetup setup;
  setup.model_name =
      plant_block.text("model", "the plant model (the vehicle)", "linear", plant_model_names());
  const RegisteredModel* entry = nullptr;
  for (const auto& candidate : models()) {
    if (candidate.name == setup.model_name) entry = &candidate;
  }
  plant_block.context().tolerate("plant", keys_of_other_models(setup.model_name),
                                 "plant.model " + setup.model_name);
  setup.integrator =
      load_integrator_params(plant_block.child("integrator"), entry->integrator_defaults);
  const double output_rate =
      plant_block.real("output_rate_hz",
                       "rate of the truth grid the plant publishes to the sensor emulator (at "
                       "least 4 points per control period), Hz",
                       1000.0, config::Spec{.unit = "Hz", .min = 1, .max = 1e6});
  setup.output_step = static_cast<Nanoseconds>(std::llround(1e9 / output_rate));
  setup.disturbances = std::make_unique<Disturbances>(
      load_disturbance_params(plant_block.child("disturbances")), run_seed);
  try {
    setup.model = entry->build(plant_block, setup.disturbances.get());
  } catch (const std::invalid_argument& error) {
    // A model that cannot be set up from its parameters (the Bebop 2's hover equilibrium beyond
    // omega_max) says so with invalid_argument: the configuration's error, exit 2 like the others.
    throw config::ConfigError("plant", error.what());
  }
  if (setup.integrator.method == IntegrationMethod::exact && !setup.model->linear_system()) {
    plant_block.child("integrator")
        .fail("method", "exact needs a linear time-invariant model (plant.model linear), not " +
                            setup.model_name);
  }
  return setup;
}

}  // namespace indisim::plant
