// The names components go by in component_status, summary.json "lockstep" and the logs: "plant",
// "sensors", and "controller:<NAME>" for the controller built from the block `controller`
// (NAME = "controller", the one in charge at the start) or `controllers.<NAME>` (a standby).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace indisim {

inline constexpr std::string_view kPlantComponent = "plant";
inline constexpr std::string_view kSensorsComponent = "sensors";
/// The controller of the scenario's `controller` block, in charge until the first swap.
inline constexpr std::string_view kMainController = "controller";

/// "controller:<name>", the component name of the controller called `name`.
inline std::string controller_component(std::string_view name) {
  std::string out = "controller:";
  out += name;
  return out;
}

/// The controller's name when `component` is a controller's component name, else nullopt.
inline std::optional<std::string> controller_of_component(std::string_view component) {
  constexpr std::string_view prefix = "controller:";
  if (component.substr(0, prefix.size()) != prefix) return std::nullopt;
  return std::string(component.substr(prefix.size()));
}

}  // namespace indisim
