#include "orchestrator/batch/batch_spec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "common/config.hpp"
#include "common/names.hpp"
#include "common/random.hpp"

namespace indisim::batch {
namespace fs = std::filesystem;

namespace {

// More runs than a batch can hold: run indices are uint64 and every run is a row of the result
// store, so a product beyond this is a mistake in the file (a pasted axis), and checking it as a
// double keeps the product of the axes from wrapping around before it is checked.
constexpr double kMaxRuns = 1e9;

std::string flow_text(const YAML::Node& node) {
  YAML::Emitter emitter;
  emitter.SetDoublePrecision(17);
  emitter << YAML::Flow << node;
  return emitter.c_str();
}

// By value: a reference to the temporary of `root["key"]` would dangle inside a range-for.
YAML::Node require_map(const YAML::Node& node, const std::string& path) {
  if (!node.IsMap()) throw config::ConfigError(path, "expected a mapping");
  return node;
}

// A list of `count` finite numbers, `shape` naming them for the error ("[lo, hi]").
std::vector<double> reals(const YAML::Node& node, const std::string& path, std::size_t count,
                          const std::string& shape) {
  if (!node.IsSequence() || node.size() != count)
    throw config::ConfigError(path, "expected " + std::to_string(count) + " numbers " + shape);
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) {
    double value = NAN;
    try {
      value = node[i].as<double>();
    } catch (const YAML::Exception&) {
      throw config::ConfigError(path + "[" + std::to_string(i) + "]", "expected a number");
    }
    if (!std::isfinite(value))
      throw config::ConfigError(path + "[" + std::to_string(i) + "]", "not finite");
    out.push_back(value);
  }
  return out;
}

const std::vector<std::string> kDistributions{"uniform", "normal", "lognormal", "truncated_normal",
                                              "choice"};

// Standard normal probability of (-inf, x].
double normal_cdf(double x) {
  return 0.5 * std::erfc(-x / std::numbers::sqrt2);
}

// Below this probability of [lo, hi] under the untruncated normal, rejection would need more than
// a thousand draws per value on average: such an interval is refused.
constexpr double kLeastTruncatedMass = 1e-3;

Distribution parse_distribution(const YAML::Node& node, const std::string& path) {
  require_map(node, path);
  if (node.size() != 1) {
    throw config::ConfigError(path,
                              "expected exactly one of uniform, normal, lognormal, "
                              "truncated_normal, choice");
  }
  const std::string kind = node.begin()->first.as<std::string>();
  const YAML::Node value = node.begin()->second;
  const std::string where = path + "." + kind;
  Distribution d;
  if (kind == "choice") {
    d.kind = Distribution::Kind::choice;
    if (!value.IsSequence() || value.size() == 0)
      throw config::ConfigError(where, "expected a non-empty list");
    for (const auto& entry : value) d.choices.push_back(flow_text(entry));
    return d;
  }
  if (kind == "truncated_normal") {
    d.kind = Distribution::Kind::truncated_normal;
    const auto values = reals(value, where, 4, "[mean, std, lo, hi]");
    d.a = values[0];
    d.b = values[1];
    d.lo = values[2];
    d.hi = values[3];
    if (!(d.b > 0)) throw config::ConfigError(where + "[1]", "the spread must be > 0");
    if (!(d.lo < d.hi)) throw config::ConfigError(where, "needs lo < hi");
    const double mass = normal_cdf((d.hi - d.a) / d.b) - normal_cdf((d.lo - d.a) / d.b);
    if (!(mass >= kLeastTruncatedMass)) {
      throw config::ConfigError(where, "[lo, hi] holds " + config::format_double(mass) +
                                           " of the normal's probability, less than " +
                                           config::format_double(kLeastTruncatedMass) +
                                           ": use uniform, or move the interval");
    }
    return d;
  }
  const auto ab = reals(value, where, 2, "[a, b]");
  d.a = ab[0];
  d.b = ab[1];
  if (kind == "uniform") {
    d.kind = Distribution::Kind::uniform;
    if (!(d.a < d.b)) throw config::ConfigError(where, "needs lo < hi");
  } else if (kind == "normal" || kind == "lognormal") {
    d.kind = kind == "normal" ? Distribution::Kind::normal : Distribution::Kind::lognormal;
    if (!(d.b > 0)) throw config::ConfigError(where + "[1]", "the spread must be > 0");
  } else {
    throw config::ConfigError(where, "unknown distribution" + suggestion(kind, kDistributions));
  }
  return d;
}

}  // namespace

std::string shell_word(const std::string& word) {
  const bool plain =
      !word.empty() && word.find_first_not_of(
                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                           "_-+=.,:/@%") == std::string::npos;
  if (plain) return word;
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::uint64_t run_seed(std::uint64_t batch_seed, std::uint64_t index) {
  return mix64(mix64(batch_seed) ^ index) >> 12;
}

std::string Distribution::draw(std::uint64_t seed, const std::string& key) const {
  const RandomStream stream(seed, "batch.vary." + key);
  switch (kind) {
    case Kind::uniform:
      return config::format_double(a + (b - a) * stream.uniform(0));
    case Kind::normal:
      return config::format_double(a + b * stream.normal(0));
    case Kind::lognormal:
      return config::format_double(std::exp(a + b * stream.normal(0)));
    case Kind::truncated_normal:
      // Rejection: the first normal draw inside [lo, hi] is exactly truncated-normal distributed;
      // parsing guaranteed a mass of at least kLeastTruncatedMass, so a run needs 1/mass draws on
      // average and the bound below is never reached in practice ((1 - 1e-3)^1e6 ~ e^-1000).
      for (std::uint64_t n = 0; n < 1000000; ++n) {
        const double x = a + b * stream.normal(n);
        if (x >= lo && x <= hi) return config::format_double(x);
      }
      throw std::runtime_error("monte_carlo.vary." + key + ": no draw inside [lo, hi]");
    case Kind::choice: {
      const auto count = static_cast<double>(choices.size());
      const auto entry = static_cast<std::size_t>(std::floor(stream.uniform(0) * count));
      return choices[std::min(entry, choices.size() - 1)];
    }
  }
  return {};
}

std::uint64_t BatchSpec::sweep_points() const {
  std::uint64_t points = 1;
  for (const auto& axis : sweep) points *= axis.values.size();
  return points;
}

std::vector<std::string> BatchSpec::varied_keys() const {
  std::vector<std::string> keys;
  for (const auto& axis : sweep) keys.push_back(axis.key);
  for (const auto& variable : vary) keys.push_back(variable.key);
  return keys;
}

RunPoint BatchSpec::point(std::uint64_t index) const {
  RunPoint p;
  p.index = index;
  p.seed = run_seed(seed, index);
  p.sweep_point = index / samples;
  for (const auto& [key, value] : set) p.overrides.push_back(key + "=" + value);
  // Row-major: the last sweep key varies fastest, so peel digits from the end.
  std::vector<std::size_t> digits(sweep.size());
  std::uint64_t rest = p.sweep_point;
  for (std::size_t i = sweep.size(); i-- > 0;) {
    digits[i] = rest % sweep[i].values.size();
    rest /= sweep[i].values.size();
  }
  for (std::size_t i = 0; i < sweep.size(); ++i)
    p.varied.emplace_back(sweep[i].key, sweep[i].values[digits[i]]);
  for (const auto& variable : vary)
    p.varied.emplace_back(variable.key, variable.distribution.draw(p.seed, variable.key));
  for (const auto& [key, value] : p.varied) p.overrides.push_back(key + "=" + value);
  return p;
}

BatchSpec parse_batch(const std::string& text, const fs::path& directory) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw config::ConfigError("", "the batch file is not valid YAML: " + std::string(error.what()));
  }
  if (!root.IsMap())
    throw config::ConfigError("",
                              "a batch file is a mapping (base, seed, set, sweep, monte_carlo)");
  config::LoadContext context;
  const config::ParamReader top(root, "", context);
  BatchSpec spec;
  spec.text = text;
  const std::string base =
      top.text("base", "the base scenario file of every run, relative to the batch file", "");
  if (base.empty()) throw config::ConfigError("base", "missing: the base scenario file");
  // The error_code forms: a path the file system cannot even look up (a name longer than the
  // system allows) is the batch file's error, not a failure of the batch.
  const fs::path given = fs::path(base).is_absolute() ? fs::path(base) : directory / base;
  std::error_code error;
  spec.base = fs::weakly_canonical(given, error);
  if (error) throw config::ConfigError("base", given.string() + ": " + error.message());
  if (!fs::is_regular_file(spec.base, error))
    throw config::ConfigError("base", "no such file: " + spec.base.string());
  spec.seed =
      static_cast<std::uint64_t>(top.integer("seed", "the batch seed: the run seeds follow from it",
                                             1, config::Spec{.min = 0, .max = 9.0e15}));

  if (top.has("set")) {
    top.accept_subtree("set");
    for (const auto& entry : require_map(root["set"], "set")) {
      spec.set.emplace_back(entry.first.as<std::string>(), flow_text(entry.second));
    }
  }
  if (top.has("sweep")) {
    top.accept_subtree("sweep");
    for (const auto& entry : require_map(root["sweep"], "sweep")) {
      SweepAxis axis{entry.first.as<std::string>(), {}};
      const std::string path = "sweep." + axis.key;
      if (!entry.second.IsSequence()) throw config::ConfigError(path, "expected a list of values");
      if (entry.second.size() == 0)
        throw config::ConfigError(path, "empty sweep: give at least one value");
      for (const auto& value : entry.second) axis.values.push_back(flow_text(value));
      spec.sweep.push_back(std::move(axis));
      double points = 1;
      for (const auto& each : spec.sweep) points *= static_cast<double>(each.values.size());
      if (points > kMaxRuns) throw config::ConfigError(path, "the sweep has more than 1e9 points");
    }
  }
  if (top.has("monte_carlo")) {
    const config::ParamReader mc = top.child("monte_carlo");
    spec.samples = static_cast<std::uint64_t>(mc.integer(
        "samples", "Monte Carlo runs per sweep point (with no sweep: the number of runs)", 1,
        config::Spec{.min = 1, .max = 1e9}));
    if (mc.has("vary")) {
      mc.accept_subtree("vary");
      for (const auto& entry : require_map(root["monte_carlo"]["vary"], "monte_carlo.vary")) {
        const std::string key = entry.first.as<std::string>();
        spec.vary.push_back({key, parse_distribution(entry.second, "monte_carlo.vary." + key)});
      }
    }
  }
  if (static_cast<double>(spec.sweep_points()) * static_cast<double>(spec.samples) > kMaxRuns) {
    throw config::ConfigError("monte_carlo.samples",
                              std::to_string(spec.sweep_points()) + " sweep points x " +
                                  std::to_string(spec.samples) + " samples is more than 1e9 runs");
  }
  context.check_unused(root);
  std::vector<std::string> seen;
  for (const auto& key : spec.varied_keys()) {
    for (const auto& [fixed, value] : spec.set) {
      if (fixed == key) throw config::ConfigError(key, "given both in `set` and as a varied key");
    }
    for (const auto& other : seen) {
      if (other == key) throw config::ConfigError(key, "varied twice (sweep and monte_carlo)");
    }
    seen.push_back(key);
  }
  return spec;
}

BatchSpec load_batch_file(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw config::ConfigError("", "cannot read the batch file " + file.string());
  std::stringstream text;
  text << in.rdbuf();
  return parse_batch(text.str(), fs::absolute(file).parent_path());
}

std::string run_command_line(const BatchSpec& spec, const RunPoint& point) {
  std::string line = "indisim run " + shell_word(spec.base.string());
  for (const auto& assignment : point.overrides) line += " --set " + shell_word(assignment);
  return line + " --seed " + std::to_string(point.seed);
}

}  // namespace indisim::batch
