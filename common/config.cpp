#include "common/config.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "common/names.hpp"

namespace indisim::config {
namespace {

std::string describe_range(const Spec& spec) {
  const bool has_min = std::isfinite(spec.min);
  const bool has_max = std::isfinite(spec.max);
  if (!has_min && !has_max) return "";
  std::string out = has_min ? (spec.min_open ? "(" : "[") + format_double(spec.min) : "(-inf";
  out += ", ";
  out += has_max ? format_double(spec.max) + (spec.max_open ? ")" : "]") : "inf)";
  return out;
}

std::string node_text(const YAML::Node& node) {
  if (!node || node.IsNull()) return "";
  YAML::Emitter emitter;
  emitter.SetSeqFormat(YAML::Flow);
  emitter.SetMapFormat(YAML::Flow);
  emitter << node;
  return emitter.c_str();
}

std::string matrix_text(const Eigen::MatrixXd& m) {
  if (m.size() == 1) return format_double(m(0, 0));
  std::string out = "[";
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out += r ? ", [" : "[";
    for (Eigen::Index c = 0; c < m.cols(); ++c) out += (c ? ", " : "") + format_double(m(r, c));
    out += "]";
  }
  return out + "]";
}

void collect_leaf_keys(const YAML::Node& node, const std::string& relative,
                       std::set<std::string>& out) {
  if (node.IsMap()) {
    for (const auto& item : node) {
      collect_leaf_keys(item.second, relative + "." + item.first.as<std::string>(), out);
    }
    return;
  }
  out.insert(relative);
}

}  // namespace

ConfigError::ConfigError(std::string key_path, std::string reason)
    : std::runtime_error((key_path.empty() ? std::string("configuration") : key_path) + ": " +
                         reason),
      key_path_(std::move(key_path)),
      reason_(std::move(reason)) {}

std::string format_double(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void LoadContext::describe(KeyInfo info) {
  if (catalog == nullptr) return;
  for (auto& existing : *catalog) {
    if (existing.path == info.path) {
      existing = std::move(info);
      return;
    }
  }
  catalog->push_back(std::move(info));
}

void LoadContext::tolerate(const std::string& prefix, const std::set<std::string>& variant_keys,
                           const std::string& selected_variant) {
  tolerances_[prefix] = Tolerance{variant_keys, selected_variant};
}

void LoadContext::check_unused(const YAML::Node& root) {
  check_node(root, "");
}

void LoadContext::check_node(const YAML::Node& node, const std::string& path) {
  if (!path.empty() && used_.count(path)) return;
  if (node.IsMap()) {
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      check_node(item.second, path.empty() ? key : path + "." + key);
    }
    return;
  }
  if (path.empty()) return;
  // An unread leaf: tolerated only when another variant of its block uses it.
  for (const auto& [prefix, tolerance] : tolerances_) {
    if (path.rfind(prefix + ".", 0) != 0) continue;
    const std::string relative = path.substr(prefix.size() + 1);
    if (!tolerance.keys.count(relative)) continue;
    const std::string why = "not used by " + tolerance.selected_variant;
    if (command_line_paths.count(path)) throw ConfigError(path, why + " (given with --set)");
    warnings_.push_back(path + ": ignored, " + why);
    return;
  }
  throw ConfigError(
      path, "unknown key" + suggestion(path.substr(path.rfind('.') + 1), keys_read_beside(path)));
}

std::vector<std::string> LoadContext::keys_read_beside(const std::string& path) const {
  // Every key read is in used_ with its full path (a block read as "path."): the names one level
  // below the parent of `path`, in sorted order, without duplicates.
  const auto dot = path.rfind('.');
  const std::string parent = dot == std::string::npos ? "" : path.substr(0, dot + 1);
  std::vector<std::string> out;
  for (auto it = used_.lower_bound(parent); it != used_.end(); ++it) {
    if (it->compare(0, parent.size(), parent) != 0) break;
    const std::string rest = it->substr(parent.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (!name.empty() && (out.empty() || out.back() != name)) out.push_back(name);
  }
  return out;
}

ParamReader::ParamReader(YAML::Node node, std::string path, LoadContext& context)
    : node_(std::move(node)), path_(std::move(path)), context_(&context) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(path_, "expected a mapping of keys");
  }
  if (!path_.empty()) context_->mark_used(path_ + ".");
}

std::string ParamReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

YAML::Node ParamReader::lookup(std::string_view key) const {
  if (!node_ || node_.IsNull()) return YAML::Node();
  for (const auto& item : node_) {
    if (item.first.as<std::string>() == key) return item.second;
  }
  return YAML::Node();
}

bool ParamReader::has(std::string_view key) const {
  const YAML::Node value = lookup(key);
  return value && !value.IsNull();
}

std::vector<std::string> ParamReader::keys() const {
  std::vector<std::string> out;
  if (!node_ || !node_.IsMap()) return out;
  for (const auto& item : node_) out.push_back(item.first.as<std::string>());
  return out;
}

void ParamReader::fail(std::string_view key, const std::string& reason) const {
  throw ConfigError(key_path(key), reason);
}

void ParamReader::record(std::string_view key, std::string_view description, const char* type,
                         const Spec& spec, const std::string& fallback,
                         const YAML::Node& value) const {
  const std::string path = key_path(key);
  context_->mark_used(path);
  if (context_->catalog == nullptr) return;
  context_->describe(KeyInfo{path, std::string(description), type, spec.unit, describe_range(spec),
                             fallback, value && !value.IsNull() ? node_text(value) : fallback});
}

double ParamReader::to_real(std::string_view key, const YAML::Node& value, const Spec& spec) const {
  if (!value.IsScalar()) fail(key, "expected a number");
  double number = 0;
  try {
    number = value.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + value.Scalar() + "'");
  }
  // An infinity passes every open range check and then poisons the run (an infinite gain or
  // reference gives a trace of inf and NaN): no parameter has a use for one.
  if (!std::isfinite(number)) fail(key, "must be a finite number, got " + value.Scalar());
  const bool below = spec.min_open ? number <= spec.min : number < spec.min;
  const bool above = spec.max_open ? number >= spec.max : number > spec.max;
  if (below || above) {
    fail(key, format_double(number) + " is outside " + describe_range(spec) +
                  (spec.unit[0] ? std::string(" ") + spec.unit : std::string()));
  }
  return number;
}

double ParamReader::real(std::string_view key, std::string_view description, double fallback,
                         Spec spec) const {
  const YAML::Node value = lookup(key);
  record(key, description, "real", spec, format_double(fallback), value);
  if (!value || value.IsNull()) return fallback;
  return to_real(key, value, spec);
}

double ParamReader::required_real(std::string_view key, std::string_view description,
                                  Spec spec) const {
  const YAML::Node value = lookup(key);
  record(key, description, "real", spec, "(required)", value);
  if (!value || value.IsNull()) fail(key, "required key is missing");
  return to_real(key, value, spec);
}

std::int64_t ParamReader::integer(std::string_view key, std::string_view description,
                                  std::int64_t fallback, Spec spec) const {
  const YAML::Node value = lookup(key);
  record(key, description, "integer", spec, std::to_string(fallback), value);
  if (!value || value.IsNull()) return fallback;
  const double number = to_real(key, value, spec);
  if (number != std::floor(number) || std::fabs(number) > 9.0e15) {
    fail(key, "expected an integer, got '" + value.Scalar() + "'");
  }
  return static_cast<std::int64_t>(number);
}

bool ParamReader::flag(std::string_view key, std::string_view description, bool fallback) const {
  const YAML::Node value = lookup(key);
  record(key, description, "bool", Spec{}, fallback ? "true" : "false", value);
  if (!value || value.IsNull()) return fallback;
  try {
    if (value.IsScalar()) return value.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(key, "expected true or false, got '" + node_text(value) + "'");
}

std::string ParamReader::text(std::string_view key, std::string_view description,
                              const std::string& fallback,
                              const std::vector<std::string>& choices) const {
  const YAML::Node value = lookup(key);
  Spec spec{};
  std::string choice_list;
  for (const auto& choice : choices) choice_list += (choice_list.empty() ? "" : "|") + choice;
  record(key, description, "text", spec, fallback, value);
  if (context_->catalog != nullptr && !choice_list.empty()) {
    for (auto& info : *context_->catalog) {
      if (info.path == key_path(key)) info.range = choice_list;
    }
  }
  if (!value || value.IsNull()) return fallback;
  if (!value.IsScalar()) fail(key, "expected a text value");
  const std::string result = value.Scalar();
  if (!choices.empty()) {
    bool found = false;
    for (const auto& choice : choices) found = found || choice == result;
    if (!found) fail(key, "'" + result + "' is not a valid value" + suggestion(result, choices));
  }
  return result;
}

Nanoseconds ParamReader::duration(std::string_view key, std::string_view description,
                                  Nanoseconds fallback, Spec spec) const {
  if (spec.unit[0] == '\0') spec.unit = "s";
  const double seconds = real(key, description, ns_to_seconds(fallback), spec);
  if (std::fabs(seconds) > 9.2e9) fail(key, "duration too long for int64 nanoseconds");
  return seconds_to_ns(seconds);
}

Nanoseconds ParamReader::sample_time(std::string_view clock, Nanoseconds fallback,
                                     const std::string& prefix) const {
  const std::string time_key = prefix + "sample_time_s";
  const std::string rate_key = prefix + "sample_rate_hz";
  const bool has_time = has(time_key);
  const bool has_rate = has(rate_key);
  if (has_time && has_rate) fail(rate_key, "give either " + time_key + " or " + rate_key);
  const Nanoseconds from_time = duration(time_key, "sample period of " + std::string(clock) + ", s",
                                         fallback, Spec{.unit = "s", .min = 0, .min_open = true});
  const double rate = real(rate_key, "sample rate of " + std::string(clock) + ", Hz",
                           fallback > 0 ? 1e9 / static_cast<double>(fallback) : 0.0,
                           Spec{.unit = "Hz", .min = 0, .min_open = true});
  if (has_rate) {
    const Nanoseconds period = static_cast<Nanoseconds>(std::llround(1e9 / rate));
    if (period <= 0) fail(rate_key, "rate too high for a 1 ns clock");
    return period;
  }
  if (has_time && from_time <= 0) fail(time_key, "must be at least 1 ns");
  return from_time;
}

Eigen::MatrixXd ParamReader::matrix(std::string_view key, std::string_view description,
                                    const Eigen::MatrixXd& fallback, int rows, int cols,
                                    Spec spec) const {
  const YAML::Node value = lookup(key);
  record(key, description, "matrix", spec, matrix_text(fallback), value);
  if (!value || value.IsNull()) return fallback;
  Eigen::MatrixXd result;
  if (value.IsScalar()) {
    result.resize(1, 1);
    result(0, 0) = to_real(key, value, spec);
  } else if (value.IsSequence() && value.size() > 0 && value[0].IsSequence()) {
    const auto n_rows = static_cast<Eigen::Index>(value.size());
    const auto n_cols = static_cast<Eigen::Index>(value[0].size());
    result.resize(n_rows, n_cols);
    for (Eigen::Index r = 0; r < n_rows; ++r) {
      const YAML::Node row = value[static_cast<std::size_t>(r)];
      if (!row.IsSequence() || static_cast<Eigen::Index>(row.size()) != n_cols) {
        fail(key,
             "row " + std::to_string(r) + " does not have " + std::to_string(n_cols) + " entries");
      }
      for (Eigen::Index c = 0; c < n_cols; ++c) {
        result(r, c) = to_real(key, row[static_cast<std::size_t>(c)], spec);
      }
    }
  } else if (value.IsSequence() && value.size() > 0) {
    const auto n = static_cast<Eigen::Index>(value.size());
    const bool as_row = rows == 1;
    result.resize(as_row ? 1 : n, as_row ? n : 1);
    for (Eigen::Index i = 0; i < n; ++i) {
      result(as_row ? 0 : i, as_row ? i : 0) =
          to_real(key, value[static_cast<std::size_t>(i)], spec);
    }
  } else {
    fail(key, "expected a number or a list of rows");
  }
  if ((rows >= 0 && result.rows() != rows) || (cols >= 0 && result.cols() != cols)) {
    fail(key, "expected a " + (rows >= 0 ? std::to_string(rows) : std::string("n")) + "x" +
                  (cols >= 0 ? std::to_string(cols) : std::string("m")) + " matrix, got " +
                  std::to_string(result.rows()) + "x" + std::to_string(result.cols()));
  }
  return result;
}

Eigen::VectorXd ParamReader::vector(std::string_view key, std::string_view description,
                                    const Eigen::VectorXd& fallback, int size, Spec spec) const {
  const YAML::Node value = lookup(key);
  record(key, description, "vector", spec, matrix_text(fallback.transpose()), value);
  if (!value || value.IsNull()) return fallback;
  Eigen::VectorXd result;
  if (value.IsScalar()) {
    result = Eigen::VectorXd::Constant(size >= 0 ? size : 1, to_real(key, value, spec));
  } else if (value.IsSequence()) {
    result.resize(static_cast<Eigen::Index>(value.size()));
    for (std::size_t i = 0; i < value.size(); ++i) {
      result(static_cast<Eigen::Index>(i)) = to_real(key, value[i], spec);
    }
  } else {
    fail(key, "expected a number or a list of numbers");
  }
  if (size >= 0 && result.size() != size) {
    fail(key, "expected " + std::to_string(size) + " values, got " + std::to_string(result.size()));
  }
  return result;
}

std::vector<std::string> ParamReader::text_list(std::string_view key, std::string_view description,
                                                const std::vector<std::string>& fallback) const {
  const YAML::Node value = lookup(key);
  std::string fallback_text;
  for (const auto& item : fallback) fallback_text += (fallback_text.empty() ? "" : ", ") + item;
  record(key, description, "list", Spec{}, "[" + fallback_text + "]", value);
  if (!value || value.IsNull()) return fallback;
  std::vector<std::string> result;
  if (value.IsScalar()) return {value.Scalar()};
  if (!value.IsSequence()) fail(key, "expected a list of names");
  for (const auto& item : value) {
    if (!item.IsScalar()) fail(key, "expected a list of names");
    result.push_back(item.Scalar());
  }
  return result;
}

ParamReader ParamReader::child(std::string_view key) const {
  const YAML::Node value = lookup(key);
  if (value && !value.IsNull() && !value.IsMap()) fail(key, "expected a mapping of keys");
  return ParamReader(value ? value : YAML::Node(), key_path(key), *context_);
}

std::set<std::string> keys_read_by(const KeyReader& read, const std::string& prefix) {
  std::vector<KeyInfo> catalog;
  LoadContext describe;
  describe.catalog = &catalog;
  try {
    read(ParamReader(YAML::Node(), prefix, describe));
  } catch (const ConfigError&) {
    // Required keys are absent in describe mode; the catalogue holds what was read until then.
  }
  std::set<std::string> keys;
  for (const auto& info : catalog) keys.insert(info.path.substr(prefix.size() + 1));
  return keys;
}

SampleClock ParamReader::sample_clock(std::string_view clock_name) const {
  SampleClock clock;
  clock.sample_time = sample_time(clock_name, 0);
  clock.phase = duration(
      "phase_s", "phase of the sample clock of " + std::string(clock_name) + ", s", 0, {.min = 0});
  if (clock.phase != 0 && clock.sample_time == 0) {
    fail("phase_s", "a phase needs sample_time_s or sample_rate_hz");
  }
  return clock;
}

void ParamReader::accept_subtree(std::string_view key) const {
  context_->mark_used(key_path(key));
}

std::set<std::string> ParamReader::leaf_keys(std::string_view key) const {
  std::set<std::string> out;
  collect_leaf_keys(lookup(key), std::string(key), out);
  return out;
}

}  // namespace indisim::config
