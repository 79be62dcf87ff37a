// A closed loop without DDS for fast reference tests: the plant runner, the sensor emulator with
// its truth history and the scenario's controllers stepped directly, in the order the nodes step
// them (docs/ARCHITECTURE.md "One control step"): row k holds the truth at t_k, the measurement at
// t_k, the command the controller in charge computed at t_k and its diagnostic outputs; the run
// ends after the row whose truth crashed, or after the scenario's steps. Every controller (main
// block and controllers.<NAME>) is stepped from step 0, so standbys are warm, and the scenario's
// `swaps` hand control over at their steps, as in a co-simulation. Its rows equal those of `indisim
// run` (tests/reference/bebop2_closed_loop_test.cpp checks that on a Bebop 2 run).
#pragma once

#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "controller/controller_factory.hpp"
#include "orchestrator/component_builders.hpp"
#include "plant/plant_factory.hpp"
#include "plant/plant_runner.hpp"
#include "scenario/composition.hpp"
#include "scenario/reference.hpp"
#include "sensors/sensor_emulator.hpp"
#include "sensors/truth_history.hpp"

namespace indisim::test {

struct ClosedLoopRun {
  SignalLayout truth;
  SignalLayout actuators;
  std::vector<std::string> diagnostic_keys;  // of the main controller
  std::vector<double> times_s;
  SignalLayout references;
  std::vector<std::vector<double>> truth_rows;
  std::vector<std::vector<double>> reference_rows;
  std::vector<std::vector<double>> command_rows;
  std::vector<std::vector<double>> diagnostic_rows;  // of the controller in charge
  bool crashed = false;
  std::string crash_reason;

  std::vector<double> column(const std::string& name) const {
    const std::size_t index = truth.index(name);
    std::vector<double> out;
    for (const auto& row : truth_rows) out.push_back(row[index]);
    return out;
  }
  /// sqrt(mean((ref - truth)^2)) over the rows, as summary.json's rms.<signal>.
  double rms(const std::string& name) const {
    const std::size_t t = truth.index(name), r = references.index(name);
    double sum = 0;
    for (std::size_t k = 0; k < truth_rows.size(); ++k) {
      const double e = reference_rows[k][r] - truth_rows[k][t];
      sum += e * e;
    }
    return std::sqrt(sum / static_cast<double>(truth_rows.size()));
  }
  std::vector<double> command(const std::string& name) const {
    const std::size_t index = actuators.index(name);
    std::vector<double> out;
    for (const auto& row : command_rows) out.push_back(row[index]);
    return out;
  }
  std::vector<double> diagnostic(const std::string& key) const {
    std::size_t index = 0;
    while (index < diagnostic_keys.size() && diagnostic_keys[index] != key) ++index;
    std::vector<double> out;
    for (const auto& row : diagnostic_rows) out.push_back(row.at(index));
    return out;
  }
};

/// Runs config/scenarios/<name>.yaml with `--set` style overrides; throws on a configuration
/// error or an integrator failure.
inline ClosedLoopRun run_closed_loop(const std::string& scenario_name,
                                     const std::vector<std::string>& overrides = {}) {
  config::LoadContext load_context;
  const YAML::Node root_node = scenario::resolve_scenario_file(
      std::string(INDISIM_CONFIG_DIR) + "/scenarios/" + scenario_name + ".yaml", overrides,
      load_context);
  const scenario::Scenario scenario = orchestrator::load_scenario(root_node, load_context);
  const RunFacts& s = scenario.facts;
  config::LoadContext context;
  const config::ParamReader root(scenario.root, "", context);

  plant::PlantSetup setup = plant::build_plant(root.child("plant"), s.seed);
  const auto sensor_params =
      sensors::load_sensor_params(root.child("sensors"), s.truth, s.actuators);
  plant::PlantRunner runner(std::move(setup.disturbances), std::move(setup.model), setup.integrator,
                            sensor_params.command, s.period, setup.output_step);
  sensors::SensorEmulator emulator(sensor_params, s.truth, s.seed);
  sensors::TruthHistory history(s.truth.size(), emulator.history_needed(s.period));
  const scenario::ReferenceGenerator reference(root.child("reference"), s.truth, s.initial_truth);

  const YAML::Node plant_node = scenario.root["plant"];
  const controller::ControllerContext controller_context{s.truth, s.references, s.actuators,
                                                         s.period, &plant_node};
  std::map<std::string, std::unique_ptr<controller::Controller>> controllers;
  controllers[std::string(kMainController)] =
      controller::build_controller(root.child("controller"), s.plant_model, controller_context);
  for (const auto& name : s.standby_controllers) {
    controllers[name] = controller::build_controller(root.child("controllers").child(name),
                                                     s.plant_model, controller_context);
  }

  ClosedLoopRun out;
  out.truth = s.truth;
  out.actuators = s.actuators;
  out.references = s.references;
  for (const auto& output : controllers.at(std::string(kMainController))->diagnostic_outputs()) {
    out.diagnostic_keys.push_back(output.key());
  }
  plant::TruthSegment segment;
  runner.initial_segment(segment);
  history.append(segment.times, segment.values);
  const Eigen::VectorXd initial = runner.model().initial_command();
  std::vector<double> applied(initial.data(), initial.data() + initial.size());
  std::vector<double> measured(s.truth.size()), references(s.references.size());
  std::vector<std::uint8_t> stale(s.truth.size());
  std::vector<Nanoseconds> sample_times(s.truth.size());
  std::map<std::string, std::vector<double>> commands;
  for (std::int64_t k = 0; k < s.steps; ++k) {
    const std::string& active = s.swaps.active_at(k);
    const Nanoseconds t = k * s.period;
    emulator.measure(t, history, measured, stale, sample_times);
    reference.evaluate(t, references);
    const controller::ControllerInput input{k, t, measured, stale, references, applied};
    for (auto& [name, controller] : controllers) {
      auto& command = commands[name];
      command.resize(s.actuators.size());
      controller->step(input, command);
    }
    auto& in_charge = *controllers.at(active);
    std::vector<double> diagnostics(in_charge.diagnostic_outputs().size());
    in_charge.diagnostics(diagnostics);
    out.times_s.push_back(ns_to_seconds(t));
    out.truth_rows.emplace_back(segment.values.end() - static_cast<std::ptrdiff_t>(s.truth.size()),
                                segment.values.end());
    out.reference_rows.push_back(references);
    out.command_rows.push_back(commands.at(active));
    out.diagnostic_rows.push_back(diagnostics);
    if (segment.crashed) {
      out.crashed = true;
      out.crash_reason = segment.crash_reason;
      break;
    }
    if (const auto failure = runner.step(k, commands.at(active), segment)) {
      throw std::runtime_error("integrator failed: " + *failure);
    }
    applied = commands.at(active);
    history.append(segment.times, segment.values);
  }
  return out;
}

}  // namespace indisim::test
