// The shared signal vocabulary (docs/reference/scenarios.md "Signal names"): truth, measurement,
// reference and command use one name per physical quantity. A SignalLayout is an ordered list of
// signals; components resolve names to indices once, at configure time, never in the stepping loop.
// Which names exist is the registered vehicles' business (vehicles/vehicle_catalogue.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace indisim {

/// One named signal. `unit_suffix` is the unit as it appears in trace column names ("rad_s", "" for
/// dimensionless signals such as the generic linear state x).
struct SignalInfo {
  std::string name;
  std::string unit_suffix;
};

class SignalLayout {
 public:
  SignalLayout() = default;
  explicit SignalLayout(std::vector<SignalInfo> signals) : signals_(std::move(signals)) {}

  std::size_t size() const { return signals_.size(); }
  const SignalInfo& operator[](std::size_t i) const { return signals_[i]; }
  const std::vector<SignalInfo>& signals() const { return signals_; }
  auto begin() const { return signals_.begin(); }
  auto end() const { return signals_.end(); }

  /// The signal names in layout order (for error messages that list the valid ones).
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& signal : signals_) out.push_back(signal.name);
    return out;
  }
  std::optional<std::size_t> find(std::string_view name) const {
    for (std::size_t i = 0; i < signals_.size(); ++i) {
      if (signals_[i].name == name) return i;
    }
    return std::nullopt;
  }
  /// Index of `name`; throws std::out_of_range naming the signal when absent.
  std::size_t index(std::string_view name) const;
  void add(SignalInfo info) { signals_.push_back(std::move(info)); }

 private:
  std::vector<SignalInfo> signals_;
};

/// Column name with its unit appended: ("theta", "rad", "_ref") -> "theta_ref_rad".
inline std::string column_name(const SignalInfo& signal, std::string_view role_suffix = "") {
  std::string out = signal.name;
  out += role_suffix;
  if (!signal.unit_suffix.empty()) out += "_" + signal.unit_suffix;
  return out;
}

}  // namespace indisim
