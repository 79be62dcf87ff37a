#include "plant/plant_factory.hpp"

#include <functional>

#include "plant/citation/citation_model.hpp"
#include "plant/citation/citation_params.hpp"
#include "plant/linear_model.hpp"
#include "plant/missile/missile_model.hpp"

namespace indisim::plant {
namespace {

struct ModelEntry {
  std::string name;
  // Loads the model's own keys from the plant block (describe mode: collects the key names).
  std::function<void(const config::ParamReader&)> load_keys;
  std::function<std::unique_ptr<PlantModel>(const config::ParamReader&, const Disturbances*)> make;
  IntegratorParams integrator_defaults;
};

const std::vector<ModelEntry>& models() {
  static const std::vector<ModelEntry> entries = {
      {"linear", [](const config::ParamReader& block) { load_linear_params(block); },
       [](const config::ParamReader& block, const Disturbances*) -> std::unique_ptr<PlantModel> {
         return std::make_unique<LinearModel>(load_linear_params(block));
       },
       IntegratorParams{}},
      // The rigid-body plants are non-stiff. The Citation's command jumps every period, which
      // restarts Adams at order 1 each time (24.8 right-hand sides per 10 ms period);
      // Dormand-Prince keeps its step across the jump (10.5 per period, half the time;
      // bench/components_bench.cpp) and scores the 3211 scenario within 1e-8 of a 1e-12 reference,
      // as Adams does.
      {"citation", [](const config::ParamReader& block) { citation::load_citation_params(block); },
       citation::make_citation_model,
       IntegratorParams{IntegrationMethod::dormand_prince, 1e-8, 1e-10, 0, 100000}},
      {"missile", [](const config::ParamReader& block) { load_missile_params(block); },
       make_missile_model, IntegratorParams{IntegrationMethod::adams, 1e-9, 1e-11, 0, 100000}},
  };
  return entries;
}

// Relative keys of every model's own parameters, to tolerate those of the models not selected.
std::set<std::string> keys_of_other_models(const std::string& selected) {
  std::set<std::string> keys;
  for (const auto& entry : models()) {
    if (entry.name == selected) continue;
    std::vector<config::KeyInfo> catalog;
    config::LoadContext describe;
    describe.catalog = &catalog;
    const YAML::Node empty;
    try {
      entry.load_keys(config::ParamReader(empty, "plant", describe));
    } catch (const config::ConfigError&) {
      // Required keys are absent in describe mode; the catalogue holds what was read until then.
    }
    for (const auto& info : catalog) keys.insert(info.path.substr(std::string("plant.").size()));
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
  setup.model_name = plant_block.text("model", "linear", plant_model_names());
  const ModelEntry* entry = nullptr;
  for (const auto& candidate : models()) {
    if (candidate.name == setup.model_name) entry = &candidate;
  }
  plant_block.context().tolerate("plant", keys_of_other_models(setup.model_name),
                                 "plant.model " + setup.model_name);
  setup.integrator =
      load_integrator_params(plant_block.child("integrator"), entry->integrator_defaults);
  const double output_rate =
      plant_block.real("output_rate_hz", 1000.0, config::Spec{.unit = "Hz", .min = 1, .max = 1e6});
  setup.output_step = static_cast<Nanoseconds>(std::llround(1e9 / output_rate));
  setup.disturbances = std::make_unique<Disturbances>(
      load_disturbance_params(plant_block.child("disturbances")), run_seed);
  setup.model = entry->make(plant_block, setup.disturbances.get());
  return setup;
}

}  // namespace indisim::plant
