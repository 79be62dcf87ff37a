// How a run ended (docs/reference/outputs.md "summary.json", status): completed (also when the
// vehicle crashed: that is a result) or failed (a component died or hung, a timeout, an integrator
// error while the state was finite and inside its envelope).
#pragma once

#include <optional>
#include <string_view>

namespace indisim::orchestrator {

enum class RunStatus { completed, failed };

/// "completed" | "failed", as summary.json and the result store write it.
constexpr std::string_view to_string(RunStatus status) {
  return status == RunStatus::completed ? "completed" : "failed";
}

/// The status called `name` ("completed" | "failed"); nullopt for anything else.
constexpr std::optional<RunStatus> run_status_named(std::string_view name) {
  if (name == "completed") return RunStatus::completed;
  if (name == "failed") return RunStatus::failed;
  return std::nullopt;
}

}  // namespace indisim::orchestrator
