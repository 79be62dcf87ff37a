// Google Benchmark of the per-step work of each component, without DDS: how much of a control step
// is integration, sensor emulation and control law (the split scripts/bench prints next to the DDS
// hops).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <vector>

#include "common/component_names.hpp"
#include "controller/controller_factory.hpp"
#include "orchestrator/component_builders.hpp"
#include "orchestrator/trace_writer.hpp"
#include "plant/plant_factory.hpp"
#include "plant/plant_runner.hpp"
#include "scenario/composition.hpp"
#include "sensors/sensor_emulator.hpp"
#include "sensors/truth_history.hpp"

namespace {

using namespace indisim;

scenario::Scenario scenario_for(const std::string& file, const std::vector<std::string>& sets) {
  config::LoadContext context;
  const YAML::Node root = scenario::resolve_scenario_file(
      std::string(INDISIM_CONFIG_DIR) + "/scenarios/" + file, sets, context);
  return orchestrator::load_scenario(root, context);
}

plant::PlantRunner make_runner(const scenario::Scenario& s) {
  config::LoadContext context;
  const config::ParamReader root(s.root, "", context);
  plant::PlantSetup setup = plant::build_plant(root.child("plant"), s.facts.seed);
  const auto sensors =
      sensors::load_sensor_params(root.child("sensors"), s.facts.truth, s.facts.actuators);
  return plant::PlantRunner(std::move(setup.disturbances), std::move(setup.model), setup.integrator,
                            sensors.command, s.facts.period, setup.output_step);
}

// One control period of plant integration (the solver restarted for the new command) and output
// sampling; the counter gives the right-hand-side evaluations per period.
void integrate_periods(benchmark::State& state, const std::string& file,
                       const std::vector<std::string>& sets = {}) {
  const auto s = scenario_for(file, sets);
  auto runner = make_runner(s);
  plant::TruthSegment segment;
  runner.initial_segment(segment);
  const Eigen::VectorXd trim = runner.model().initial_command();
  std::vector<double> command(trim.data(), trim.data() + trim.size());
  std::int64_t k = 0;
  for (auto _ : state) {
    command[0] = trim(0) + 1e-3 * static_cast<double>(k % 7);  // a new input every period
    if (runner.step(k++, command, segment)) state.SkipWithError("integrator failed");
    benchmark::DoNotOptimize(segment.values.data());
  }
  state.counters["rhs_per_period"] =
      static_cast<double>(runner.integrator().rhs_evaluations()) / static_cast<double>(k);
}
void BM_PlantPeriodLinear(benchmark::State& state) {
  integrate_periods(state, "linear_siso.yaml");
}
void BM_PlantPeriodCitation(benchmark::State& state) {
  integrate_periods(state, "citation_3211.yaml");
}
// The Citation with the CVODE Adams method instead of its default Dormand-Prince: what the one-step
// method saves when the command jumps every period.
void BM_PlantPeriodCitationAdams(benchmark::State& state) {
  integrate_periods(state, "citation_3211.yaml", {"plant.integrator.method=adams"});
}
// The Bebop 2 spinning on two rotors (seed 001), one 2 ms period with its 1 kHz truth grid.
void BM_PlantPeriodBebop2(benchmark::State& state) {
  integrate_periods(state, "bebop_two_rotor_loss.yaml");
}
BENCHMARK(BM_PlantPeriodLinear);
BENCHMARK(BM_PlantPeriodCitation);
BENCHMARK(BM_PlantPeriodCitationAdams);
BENCHMARK(BM_PlantPeriodBebop2);

// The sensor emulator at one control instant with a sensor profile: the Citation scenario's default
// (ideal) or the full seed 000 Table 2 profile (phlab); the Bebop 2 with OptiTrack positions.
void measure_instants(benchmark::State& state, const std::string& file,
                      const std::string& profile) {
  const auto s = scenario_for(file, {"sensors.profile=" + profile});
  config::LoadContext context;
  const config::ParamReader root(s.root, "", context);
  sensors::SensorEmulator emulator(
      sensors::load_sensor_params(root.child("sensors"), s.facts.truth, s.facts.actuators),
      s.facts.truth, s.facts.seed);
  sensors::TruthHistory history(s.facts.truth.size(), emulator.history_needed(s.facts.period));
  auto runner = make_runner(s);
  plant::TruthSegment segment;
  runner.initial_segment(segment);
  history.append(segment.times, segment.values);
  std::vector<double> values(s.facts.truth.size());
  std::vector<std::uint8_t> stale(s.facts.truth.size());
  std::vector<Nanoseconds> times(s.facts.truth.size());
  const Eigen::VectorXd trim = runner.model().initial_command();
  std::vector<double> command(trim.data(), trim.data() + trim.size());
  std::int64_t k = 0;
  for (auto _ : state) {
    state.PauseTiming();
    runner.step(k, command, segment);
    history.append(segment.times, segment.values);
    state.ResumeTiming();
    ++k;
    emulator.measure(k * s.facts.period, history, values, stale, times);
    benchmark::DoNotOptimize(values.data());
  }
}
void BM_CitationSensors(benchmark::State& state, const std::string& profile) {
  measure_instants(state, "citation_3211.yaml", profile);
}
BENCHMARK_CAPTURE(BM_CitationSensors, ideal, std::string("ideal"));
BENCHMARK_CAPTURE(BM_CitationSensors, phlab, std::string("phlab"));
void BM_Bebop2Sensors(benchmark::State& state) {
  measure_instants(state, "bebop_two_rotor_loss.yaml", "optitrack");
}
BENCHMARK(BM_Bebop2Sensors);

// One control-law evaluation of a controller type on its scenario's initial truth.
void control_steps(benchmark::State& state, const std::string& file, const std::string& type) {
  const auto s = scenario_for(file, {"controller.type=" + type});
  config::LoadContext context;
  const config::ParamReader root(s.root, "", context);
  const YAML::Node plant_node = s.root["plant"];
  const controller::ControllerContext ctx{s.facts.truth, s.facts.references, s.facts.actuators,
                                          s.facts.period, &plant_node};
  auto controller =
      controller::build_controller(root.child("controller"), s.facts.plant_model, ctx);
  std::vector<double> measured = s.facts.initial_truth;
  std::vector<std::uint8_t> stale(measured.size(), 0);
  std::vector<double> reference(s.facts.references.size(), 0.0);
  std::vector<double> applied(s.facts.actuators.size(), 0.0), command(s.facts.actuators.size());
  std::int64_t k = 0;
  for (auto _ : state) {
    controller::ControllerInput input{k, k * s.facts.period, measured, stale, reference, applied};
    controller->step(input, command);
    ++k;
    benchmark::DoNotOptimize(command.data());
  }
}
void BM_CitationController(benchmark::State& state, const std::string& type) {
  control_steps(state, "citation_3211.yaml", type);
}
BENCHMARK_CAPTURE(BM_CitationController, indi, std::string("indi"));
BENCHMARK_CAPTURE(BM_CitationController, indi_plus, std::string("indi_plus"));
BENCHMARK_CAPTURE(BM_CitationController, pid, std::string("pid"));
void BM_Bebop2Controller(benchmark::State& state, const std::string& type) {
  control_steps(state, "bebop_two_rotor_loss.yaml", type);
}
BENCHMARK_CAPTURE(BM_Bebop2Controller, indi_ftc, std::string("indi_ftc"));
BENCHMARK_CAPTURE(BM_Bebop2Controller, lqr_relaxed_hover, std::string("lqr_relaxed_hover"));

// Formatting and writing one Citation trace row. This runs on the trace writer's own thread, beside
// the simulation; the simulation thread only copies the row (the loop waits for the formatter when
// it is 16 blocks behind, so the time per iteration is the formatter's).
void BM_TraceRowCitation(benchmark::State& state) {
  const auto s = scenario_for("citation_3211.yaml", {});
  const auto file = std::filesystem::temp_directory_path() / "indisim_bench_trace.csv";
  orchestrator::TraceWriter writer(file, s.facts.truth, s.facts.references, s.facts.truth,
                                   s.facts.actuators);
  std::vector<double> truth = s.facts.initial_truth;
  const std::vector<double> reference(s.facts.references.size(), 0.1);
  const std::vector<std::uint8_t> stale(truth.size(), 0);
  const std::vector<double> command(s.facts.actuators.size(), 0.01);
  const std::string in_charge(kMainController);
  std::int64_t k = 0;
  for (auto _ : state) {
    truth[0] += 1e-3;  // values of full precision, as a run's are
    writer.write_row(k++ * s.facts.period, truth, reference, truth, stale, command, {}, in_charge,
                     {});
  }
  writer.close();
  std::filesystem::remove(file);
}
BENCHMARK(BM_TraceRowCitation);

}  // namespace

BENCHMARK_MAIN();
