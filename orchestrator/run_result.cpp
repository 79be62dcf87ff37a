#include "orchestrator/run_result.hpp"

#include <algorithm>
#include <cstdio>

#include "common/config.hpp"
#include "orchestrator/build_info.hpp"

namespace indisim::orchestrator {

Scorer::Scorer(const SignalLayout& truth, const SignalLayout& references,
               const std::vector<std::string>& score_signals)
    : squared_error_sum_(references.size(), 0.0), max_abs_(truth.size(), 0.0) {
  for (const auto& signal : references) truth_of_reference_.push_back(truth.index(signal.name));
  for (const auto& name : score_signals) score_index_.push_back(references.index(name));
}

void Scorer::add_row(std::span<const double> truth, std::span<const double> reference) {
  for (std::size_t i = 0; i < truth_of_reference_.size(); ++i) {
    const double error = reference[i] - truth[truth_of_reference_[i]];
    squared_error_sum_[i] += error * error;
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    // NaN propagates into max_abs on purpose: a diverged run must not look bounded.
    const double magnitude = std::fabs(truth[i]);
    if (!(magnitude <= max_abs_[i])) max_abs_[i] = magnitude;
  }
  ++rows_;
}

std::vector<double> Scorer::rms() const {
  std::vector<double> out;
  for (const double sum : squared_error_sum_) {
    out.push_back(rows_ > 0 ? std::sqrt(sum / static_cast<double>(rows_)) : 0.0);
  }
  return out;
}

double Scorer::total() const {
  const auto values = rms();
  double total = 0;
  for (const auto i : score_index_) total += values[i];
  return total;
}

std::optional<double> RunTiming::overhead_ratio(double wall_time_s) const {
  const double components_s = plant_s + sensors_s + controller_s;
  if (!in_process || components_s <= 0) return std::nullopt;
  return wall_time_s / components_s;
}

std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  return config::format_double(value);
}

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::string RunResult::to_json() const {
  auto pairs = [](const std::vector<std::pair<std::string, double>>& items) {
    std::string out = "{";
    for (std::size_t i = 0; i < items.size(); ++i) {
      out += (i ? ", " : " ") + json_string(items[i].first) + ": " + json_number(items[i].second);
    }
    return out + (items.empty() ? "}" : " }");
  };
  std::string out = "{\n";
  out += "  \"status\": " + json_string(std::string(to_string(status))) + ",\n";
  out += "  \"reason\": " + json_string(reason) + ",\n";
  out += "  \"run_id\": " + json_string(run_id) + ",\n";
  out += "  \"scenario\": " + json_string(scenario) + ",\n";
  out += "  \"seed\": " + std::to_string(seed) + ",\n";
  out += "  \"steps\": " + std::to_string(steps) + ",\n";
  out += "  \"sim_time_s\": " + json_number(sim_time_s) + ",\n";
  out += "  \"wall_time_s\": " + json_number(wall_time_s) + ",\n";
  out += "  \"startup_s\": " + json_number(startup_s) + ",\n";
  out += "  \"rms\": " + pairs(rms) + ",\n";
  out += "  \"crashed\": " + std::string(crashed ? "true" : "false") + ",\n";
  out += "  \"crash_reason\": " + json_string(crash_reason) + ",\n";
  out += "  \"at_crash\": " + pairs(at_crash) + ",\n";
  out += "  \"max_abs\": " + pairs(max_abs) + ",\n";
  out += "  \"controller\": " + pairs(controller) + ",\n";
  out += "  \"swaps\": [";
  for (std::size_t i = 0; i < swaps.size(); ++i) {
    out += (i ? ", " : " ") + std::string("{ \"t\": ") + json_number(swaps[i].t_s) +
           ", \"step\": " + std::to_string(swaps[i].step) +
           ", \"to\": " + json_string(swaps[i].to) + " }";
  }
  out += swaps.empty() ? "],\n" : " ],\n";
  out += "  \"joins\": [";
  for (std::size_t i = 0; i < joins.size(); ++i) {
    out += (i ? ", " : " ") + std::string("{ \"name\": ") + json_string(joins[i].name) +
           ", \"step\": " + std::to_string(joins[i].step);
    if (!joins[i].file.empty()) out += ", \"file\": " + json_string(joins[i].file);
    out += " }";
  }
  out += joins.empty() ? "],\n" : " ],\n";
  auto signal_list = [](const std::vector<TraceSignal>& list,
                        const std::vector<std::pair<double, double>>* ranges) {
    std::string text = "[";
    for (std::size_t i = 0; i < list.size(); ++i) {
      text += (i ? ",\n      " : "\n      ") + std::string("{ \"name\": ") +
              json_string(list[i].name) + ", \"unit\": " + json_string(list[i].unit) +
              ", \"column\": " + json_string(list[i].column);
      if (ranges != nullptr && i < ranges->size()) {
        text += ", \"min\": " + json_number((*ranges)[i].first) +
                ", \"max\": " + json_number((*ranges)[i].second);
      }
      text += " }";
    }
    return text + (list.empty() ? "]" : "\n    ]");
  };
  out += "  \"signals\": {\n";
  out += "    \"truth\": " + signal_list(signals.truth, nullptr) + ",\n";
  out += "    \"references\": " + signal_list(signals.references, nullptr) + ",\n";
  out += "    \"score\": [";
  for (std::size_t i = 0; i < signals.score.size(); ++i)
    out += (i ? ", " : "") + json_string(signals.score[i]);
  out += "],\n";
  out += "    \"actuators\": " + signal_list(signals.actuators, &signals.ranges) + "\n  },\n";
  out += "  \"standbys\": {";
  std::size_t standby_index = 0;
  for (const auto& [name, state] : standbys) {
    out += (standby_index++ ? ", " : " ") + json_string(name) + ": " + json_string(state);
  }
  out += standbys.empty() ? "},\n" : " },\n";
  out += "  \"lockstep\": {";
  std::size_t n = 0;
  for (const auto& [component, counters] : lockstep) {
    out += (n++ ? ",\n    " : "\n    ") + json_string(component) +
           ": { \"frames_in\": " + std::to_string(counters.frames_in) +
           ", \"out_of_order\": " + std::to_string(counters.out_of_order) +
           ", \"foreign\": " + std::to_string(counters.foreign) + " }";
  }
  out += lockstep.empty() ? "},\n" : "\n  },\n";
  const auto ratio = timing.overhead_ratio(wall_time_s);
  out += "  \"timing\": { \"plant_s\": " + json_number(timing.plant_s) +
         ", \"sensors_s\": " + json_number(timing.sensors_s) +
         ", \"controller_s\": " + json_number(timing.controller_s) +
         ", \"trace_s\": " + json_number(timing.trace_s) +
         ", \"overhead_ratio\": " + (ratio ? json_number(*ratio) : std::string("null")) + " },\n";
  out += "  \"warnings\": [";
  for (std::size_t i = 0; i < warnings.size(); ++i)
    out += (i ? ", " : "") + json_string(warnings[i]);
  out += "],\n";
  out += "  \"build\": {";
  const auto fields = build_info().fields();
  for (std::size_t i = 0; i < fields.size(); ++i)
    out += (i ? ", " : " ") + json_string(fields[i].first) + ": " + json_string(fields[i].second);
  out += " }\n}\n";
  return out;
}

}  // namespace indisim::orchestrator
