#include "orchestrator/row_assembler.hpp"

#include <algorithm>
#include <bit>
#include <limits>

#include "common/signals.hpp"

namespace indisim::orchestrator {
namespace {

// Bit for bit, so that a non-finite command (a diverged controller) equals itself.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  });
}

scenario::ReferenceGenerator reference_of(const scenario::Scenario& s) {
  config::LoadContext context;
  return scenario::ReferenceGenerator(config::ParamReader(s.root, "", context).child("reference"),
                                      s.facts.truth, s.facts.initial_truth);
}

}  // namespace

RowAssembler::RowAssembler(const scenario::Scenario& scenario,
                           const std::filesystem::path& trace_file, std::size_t window)
    : scenario_(scenario),
      reference_(reference_of(scenario)),
      scorer_(scenario.facts.truth, scenario.facts.references, scenario.score_signals),
      slots_(window),
      reference_values_(scenario.facts.references.size()),
      diagnostic_values_(scenario.trace_diagnostics.size()),
      recorded_(scenario.facts.standby_controllers.size(), 1) {
  const RunFacts& facts = scenario.facts;
  if (!trace_file.empty()) {
    trace_ = std::make_unique<TraceWriter>(trace_file, facts.truth, facts.references, facts.truth,
                                           facts.actuators, scenario.trace_diagnostics,
                                           facts.standby_controllers);
  }
}

std::ptrdiff_t RowAssembler::standby_index(const std::string& name) const {
  const auto& standbys = scenario_.facts.standby_controllers;
  const auto found = std::find(standbys.begin(), standbys.end(), name);
  return found == standbys.end() ? -1 : found - standbys.begin();
}

bool RowAssembler::leave_out(const std::string& name) {
  const auto index = standby_index(name);
  if (index < 0 || !recorded_[static_cast<std::size_t>(index)]) return false;
  recorded_[static_cast<std::size_t>(index)] = 0;
  return true;
}

RowAssembler::Slot* RowAssembler::slot_for(std::int64_t step) {
  if (step < next_row_ || step >= next_row_ + static_cast<std::int64_t>(slots_.size())) {
    return nullptr;
  }
  Slot& s = slot(step);
  if (s.step != step) {
    s.step = step;
    s.has_truth = s.has_measurement = s.has_command = false;
    s.crashed = false;
    s.standby_commands.assign(recorded_.size() * scenario_.facts.actuators.size(),
                              std::numeric_limits<double>::quiet_NaN());
    s.has_standby.assign(recorded_.size(), 0);
  }
  return &s;
}

bool RowAssembler::add_truth(const TruthFrame& frame) {
  const std::size_t n = scenario_.facts.truth.size();
  const auto& values = frame.values();
  Slot* s = slot_for(frame.step());
  // The frame's grid holds signal_count values per instant; row k is its last instant, t_k.
  if (s == nullptr || s->has_truth || frame.signal_count() != n || frame.times_ns().empty() ||
      values.size() != frame.times_ns().size() * n) {
    return false;
  }
  s->truth.assign(values.end() - static_cast<std::ptrdiff_t>(n), values.end());
  s->applied.assign(frame.applied_command().begin(), frame.applied_command().end());
  s->crashed = frame.crashed();
  s->crash_reason = frame.crash_reason();
  s->has_truth = true;
  return true;
}

bool RowAssembler::add_measurement(const MeasurementFrame& frame) {
  Slot* s = slot_for(frame.step());
  if (s == nullptr || s->has_measurement || frame.values().size() != scenario_.facts.truth.size() ||
      frame.stale().size() != frame.values().size()) {
    return false;
  }
  s->measured.assign(frame.values().begin(), frame.values().end());
  s->stale.assign(frame.stale().begin(), frame.stale().end());
  s->has_measurement = true;
  return true;
}

std::optional<bool> RowAssembler::add_command(const std::string& from, const std::string& in_charge,
                                              const ActuatorCommand& command) {
  const bool charge = from == in_charge;
  const std::ptrdiff_t standby = standby_index(from);
  const bool shadow = standby >= 0 && recorded_[static_cast<std::size_t>(standby)];
  if (!charge && !shadow) return std::nullopt;
  const std::size_t n = scenario_.facts.actuators.size();
  Slot* s = slot_for(command.step());
  if (s == nullptr || command.values().size() != n || (charge && s->has_command) ||
      (shadow && s->has_standby[static_cast<std::size_t>(standby)])) {
    return false;
  }
  if (charge) {
    s->command.assign(command.values().begin(), command.values().end());
    s->diagnostic_names.assign(command.diagnostic_names().begin(),
                               command.diagnostic_names().end());
    s->diagnostic_values.assign(command.diagnostic_values().begin(),
                                command.diagnostic_values().end());
    s->in_charge = in_charge;
    s->has_command = true;
  }
  if (shadow) {
    const auto index = static_cast<std::size_t>(standby);
    std::copy(command.values().begin(), command.values().end(),
              s->standby_commands.begin() + static_cast<std::ptrdiff_t>(index * n));
    s->has_standby[index] = 1;
  }
  return true;
}

std::ptrdiff_t RowAssembler::missing_standby(const Slot& s) const {
  for (std::size_t i = 0; i < recorded_.size(); ++i) {
    if (recorded_[i] && !s.has_standby[i]) return static_cast<std::ptrdiff_t>(i);
  }
  return -1;
}

RowAssembler::Outcome RowAssembler::complete() {
  Outcome outcome;
  while (true) {
    Slot& s = slot(next_row_);
    if (s.step != next_row_ || !s.has_truth || !s.has_measurement || !s.has_command ||
        missing_standby(s) >= 0) {
      break;
    }
    if (next_row_ > 0 && !same_bits(s.applied, previous_command_)) {
      outcome.end = Outcome::End::inconsistent;
      outcome.reason = "the plant applied another command over step " +
                       std::to_string(next_row_ - 1) + " than the trace records";
      return outcome;
    }
    const Nanoseconds t = next_row_ * scenario_.facts.period;
    reference_.evaluate(t, reference_values_);
    if (trace_) {
      // A controller in charge whose diagnostics are not the main controller's leaves NaN.
      const bool same = s.diagnostic_names == scenario_.trace_diagnostics &&
                        s.diagnostic_values.size() == diagnostic_values_.size();
      for (std::size_t i = 0; i < diagnostic_values_.size(); ++i) {
        diagnostic_values_[i] =
            same ? s.diagnostic_values[i] : std::numeric_limits<double>::quiet_NaN();
      }
      trace_->write_row(t, s.truth, reference_values_, s.measured, s.stale, s.command,
                        diagnostic_values_, s.in_charge, s.standby_commands);
    }
    scorer_.add_row(s.truth, reference_values_);
    previous_command_ = s.command;
    ++next_row_;
    ++outcome.rows;
    if (s.crashed) {
      outcome.end = Outcome::End::crashed;
      outcome.reason = s.crash_reason;
      for (std::size_t i = 0; i < s.truth.size(); ++i) {
        outcome.at_crash.emplace_back(column_name(scenario_.facts.truth[i], "_at_crash"),
                                      s.truth[i]);
      }
      return outcome;
    }
    if (next_row_ == scenario_.facts.steps) {
      outcome.end = Outcome::End::last_row;
      return outcome;
    }
  }
  return outcome;
}

std::string RowAssembler::waiting_for(const SwapSchedule& schedule) const {
  const Slot& s = slot(next_row_);
  const bool here = s.step == next_row_;
  if (!(here && s.has_truth)) return std::string(kPlantComponent);
  if (!(here && s.has_measurement)) return std::string(kSensorsComponent);
  const std::ptrdiff_t standby = missing_standby(s);
  if (!s.has_command || standby < 0) return controller_component(schedule.active_at(next_row_));
  return controller_component(
      scenario_.facts.standby_controllers[static_cast<std::size_t>(standby)]);
}

std::vector<std::pair<std::string, double>> RowAssembler::last_diagnostics() const {
  // The slot of the last row written still holds it: a frame can only overwrite it for step
  // next_row + window - 1, which the lookahead never grants before that row is written.
  std::vector<std::pair<std::string, double>> out;
  if (next_row_ == 0) return out;
  const Slot& last = slot(next_row_ - 1);
  if (last.step != next_row_ - 1) return out;
  for (std::size_t i = 0; i < last.diagnostic_names.size() && i < last.diagnostic_values.size();
       ++i) {
    out.emplace_back(last.diagnostic_names[i], last.diagnostic_values[i]);
  }
  return out;
}

void RowAssembler::close_trace() {
  if (trace_) trace_->close();
}

}  // namespace indisim::orchestrator
