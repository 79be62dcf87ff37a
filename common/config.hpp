// Typed, validated configuration reading (docs/reference/scenarios.md "Precedence and `--set`").
//
// Every component loads its parameter struct with one function that reads a ParamReader. Each read
// names the key, its unit and its range; the reader checks type and range and throws ConfigError
// naming the full key path. Each read also takes the key's description (what it is, with its unit
// and the paper's symbol where it has one), so that no key can be read without one. Every key read
// is recorded in the LoadContext, so that after all
// loaders ran LoadContext::check_unused() can reject keys nobody read (a typo is an error, never
// silently ignored) and `indisim keys` can list every key with its description, type, unit,
// range, default and current value.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/time.hpp"

namespace indisim::config {

/// A configuration problem: the key path ("controller.K_x") and what is wrong with it.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string key_path, std::string reason);
  const std::string& key_path() const { return key_path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string key_path_;
  std::string reason_;
};

/// The description of one key, as `indisim keys` prints it.
struct KeyInfo {
  std::string path;
  std::string description;
  std::string type;
  std::string unit;
  std::string range;
  std::string default_value;
  std::string current_value;
};

/// Unit and admissible range of a numeric key. Bounds are inclusive unless marked open.
struct Spec {
  const char* unit = "";
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
};

/// The spec of a quantity that must be positive: (0, inf) in `unit`.
constexpr Spec positive(const char* unit = "") {
  return Spec{unit, 0, std::numeric_limits<double>::infinity(), true};
}

/// A signal's own sample clock: samples at phase + n·sample_time, n >= 0.
struct SampleClock {
  Nanoseconds sample_time = 0;  // ns; 0: no clock of its own
  Nanoseconds phase = 0;        // ns
};

/// State shared by all readers of one configuration load.
class LoadContext {
 public:
  /// Leaf key paths given with `--set`: such a key that no loader reads is an error, never a
  /// mere warning.
  std::set<std::string> command_line_paths;
  /// When set, every key read is described here (for `indisim keys`).
  std::vector<KeyInfo>* catalog = nullptr;

  void mark_used(const std::string& path) { used_.insert(path); }
  void describe(KeyInfo info);
  /// Declares that keys below `prefix` named in `variant_keys` (relative paths) belong to variants
  /// other than the selected one (another controller type, another model): each unused one gets
  /// a warning.
  void tolerate(const std::string& prefix, const std::set<std::string>& variant_keys,
                const std::string& selected_variant);
  /// Throws ConfigError for the first key below `root` that no loader read (see the class comment).
  /// Keys that only another variant uses are ignored with a warning, unless given with --set.
  void check_unused(const YAML::Node& root);
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// A warning about the configuration that is not about one unused key (summary.json keeps it).
  void warn(std::string text) { warnings_.push_back(std::move(text)); }

 private:
  void check_node(const YAML::Node& node, const std::string& path);
  /// The keys read at the level of `path` (its siblings that a loader knows), for suggestions.
  std::vector<std::string> keys_read_beside(const std::string& path) const;
  std::set<std::string> used_;
  struct Tolerance {
    std::set<std::string> keys;
    std::string selected_variant;
  };
  std::map<std::string, Tolerance> tolerances_;
  std::vector<std::string> warnings_;
};

/// Reads one YAML mapping at `path` ("" for the document root). Absent keys take the given default.
class ParamReader {
 public:
  ParamReader(YAML::Node node, std::string path, LoadContext& context);

  const std::string& path() const { return path_; }
  /// Full key path of `key` below this mapping.
  std::string key_path(std::string_view key) const;
  bool has(std::string_view key) const;
  /// Keys present in this mapping, in file order.
  std::vector<std::string> keys() const;
  LoadContext& context() const { return *context_; }
  const YAML::Node& node() const { return node_; }

  // Every read takes the key and its description ("what it is, unit"; `indisim keys` prints it).
  double real(std::string_view key, std::string_view description, double fallback,
              Spec spec = {}) const;
  double required_real(std::string_view key, std::string_view description, Spec spec = {}) const;
  std::int64_t integer(std::string_view key, std::string_view description, std::int64_t fallback,
                       Spec spec = {}) const;
  bool flag(std::string_view key, std::string_view description, bool fallback) const;
  std::string text(std::string_view key, std::string_view description, const std::string& fallback,
                   const std::vector<std::string>& choices = {}) const;
  /// A duration in seconds in the file, returned in ns (rounded to nearest).
  Nanoseconds duration(std::string_view key, std::string_view description, Nanoseconds fallback,
                       Spec spec = {}) const;
  /// A sample time given either as `<prefix>sample_time_s` or `<prefix>sample_rate_hz` (not both),
  /// of the clock that `clock` names in their descriptions ("the turbulence samples").
  /// Returns 0 when neither is given and fallback is 0.
  Nanoseconds sample_time(std::string_view clock, Nanoseconds fallback,
                          const std::string& prefix = "") const;
  /// sample_time(clock, 0), then `phase_s` (s, >= 0); a phase without a sample time is an error (a
  /// phase only means something on a clock of the signal's own).
  SampleClock sample_clock(std::string_view clock) const;
  /// A matrix as a list of rows; a scalar is accepted for 1x1 and a flat list for a column
  /// (rows x 1) or a row (1 x cols) where the expected shape says so. rows/cols of -1 mean any
  /// size.
  Eigen::MatrixXd matrix(std::string_view key, std::string_view description,
                         const Eigen::MatrixXd& fallback, int rows = -1, int cols = -1,
                         Spec spec = {}) const;
  /// A vector as a flat list; a scalar is broadcast to `size` entries (size -1: a scalar is of
  /// length 1).
  Eigen::VectorXd vector(std::string_view key, std::string_view description,
                         const Eigen::VectorXd& fallback, int size = -1, Spec spec = {}) const;
  std::vector<std::string> text_list(std::string_view key, std::string_view description,
                                     const std::vector<std::string>& fallback) const;
  /// The nested mapping at `key` (an empty one when absent).
  ParamReader child(std::string_view key) const;
  /// Marks `key` and everything below it as read (for blocks another component interprets).
  void accept_subtree(std::string_view key) const;
  /// The leaf key paths below `key`, relative to this mapping ("p.bias", "p.delay_s"): the keys of
  /// a subtree that belongs to another variant (LoadContext::tolerate).
  std::set<std::string> leaf_keys(std::string_view key) const;

  [[noreturn]] void fail(std::string_view key, const std::string& reason) const;

 private:
  YAML::Node lookup(std::string_view key) const;
  void record(std::string_view key, std::string_view description, const char* type,
              const Spec& spec, const std::string& fallback, const YAML::Node& value) const;
  double to_real(std::string_view key, const YAML::Node& value, const Spec& spec) const;

  YAML::Node node_;
  std::string path_;
  LoadContext* context_;
};

/// A typed loader with its result dropped: what a registry keeps of each variant (a plant model, a
/// controller type) to list the keys it reads.
using KeyReader = std::function<void(const ParamReader& block)>;

template <class Params>
KeyReader key_reader(Params (*load)(const ParamReader& block)) {
  return [load](const ParamReader& block) { (void)load(block); };
}

/// The keys `read` reads from an empty block at `prefix`, relative to it (describe mode; where a
/// required key stops the loader, the keys read until then): the keys LoadContext::tolerate needs
/// for a variant that is not selected.
std::set<std::string> keys_read_by(const KeyReader& read, const std::string& prefix);

/// Formats a double in shortest round-trip form ("0.1", "1e-05").
std::string format_double(double value);

}  // namespace indisim::config
