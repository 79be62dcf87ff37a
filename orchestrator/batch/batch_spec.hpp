// Batch files (docs/reference/batches.md): what a batch runs, in which order, with which seeds.
//
//   base: ../scenarios/linear_siso.yaml   scenario file, relative to the batch file (or absolute)
//   seed: 1                               batch seed, integer >= 0 (default 1)
//   set: { KEY: VALUE, ... }              fixed overrides applied to every run (optional)
//   sweep: { KEY: [V, ...], ... }         cartesian product, each list non-empty (optional)
//   monte_carlo:                          optional
//     samples: N                          runs per sweep point, integer >= 1
//     vary: { KEY: { uniform: [lo, hi] } | { normal: [mean, std] } | { lognormal: [mu, sigma] }
//                | { truncated_normal: [mean, std, lo, hi] } | { choice: [V, ...] } }
// Keys are scenario key paths ("controller.K_x"); values are YAML, passed on exactly like `--set`.
//
// Run index: row-major over the sweep (first key slowest), Monte Carlo sample fastest:
//   index = ((i_0 * n_1 + i_1) * n_2 + ...) * samples + sample.
// Run seed: seed(index) = mix64(mix64(batch seed) ^ index) >> 12 (common/random.hpp's SplitMix64
//   finaliser; 52 bits, so it is exact as a double and inside the scenario's seed range).
// Monte Carlo draws are functions of the run seed alone: key K draws from RandomStream(run seed,
//   "batch.vary.K"), draw 0 (uniform: lo + (hi - lo) u; normal: mean + std z; lognormal:
//   exp(mu + sigma z); truncated_normal: the first of mean + std z_n, n = 0, 1, ..., inside
//   [lo, hi] (rejection, exact); choice: entry floor(u k)). A run's overrides (set, then sweep,
//   then Monte Carlo, each in file order) and its seed are therefore all that `indisim run --set
//   ... --seed
//   ...` needs to repeat it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace indisim::batch {

struct Distribution {
  enum class Kind { uniform, normal, lognormal, truncated_normal, choice };
  Kind kind = Kind::uniform;
  double a = 0, b = 0;    // uniform lo, hi; (truncated_)normal mean, std; lognormal mu, sigma
  double lo = 0, hi = 0;  // truncated_normal: the interval kept
  std::vector<std::string> choices;  // choice: YAML flow text of each value
  /// The value (YAML flow text) drawn for `key` by the run with seed `run_seed`.
  std::string draw(std::uint64_t run_seed, const std::string& key) const;
};

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  // YAML flow text
};

struct MonteCarloVariable {
  std::string key;
  Distribution distribution;
};

/// One run of a batch: everything needed to configure and to repeat it.
struct RunPoint {
  std::uint64_t index = 0;
  std::uint64_t seed = 0;
  std::uint64_t sweep_point = 0;  // row-major index over the sweep
  std::vector<std::pair<std::string, std::string>>
      varied;                          // sweep then Monte Carlo keys: value text
  std::vector<std::string> overrides;  // "KEY=VALUE": set, sweep, Monte Carlo
};

struct BatchSpec {
  std::filesystem::path base;  // absolute
  std::uint64_t seed = 1;
  std::vector<std::pair<std::string, std::string>> set;
  std::vector<SweepAxis> sweep;
  std::uint64_t samples = 1;  // Monte Carlo samples per sweep point (1 without monte_carlo)
  std::vector<MonteCarloVariable> vary;
  std::string text;  // the batch file as read (a resumed batch must match it)

  std::uint64_t sweep_points() const;
  std::uint64_t run_count() const { return sweep_points() * samples; }
  /// Varied key paths in CSV order: sweep keys then Monte Carlo keys, in file order.
  std::vector<std::string> varied_keys() const;
  RunPoint point(std::uint64_t index) const;
};

/// seed(index) as documented above.
std::uint64_t run_seed(std::uint64_t batch_seed, std::uint64_t index);

/// Reads and validates a batch file (structure, distribution parameters; the scenario keys
/// themselves are validated by loading each run's scenario). Throws config::ConfigError naming the
/// key path.
BatchSpec load_batch_file(const std::filesystem::path& file);
/// The same from text; relative `base` paths resolve against `directory`.
BatchSpec parse_batch(const std::string& text, const std::filesystem::path& directory);

/// `word` as one POSIX shell word: quoted only when it holds characters the shell would interpret.
std::string shell_word(const std::string& word);

/// The `indisim run` command line that repeats `point` alone (POSIX shell quoting where needed).
std::string run_command_line(const BatchSpec& spec, const RunPoint& point);

}  // namespace indisim::batch
