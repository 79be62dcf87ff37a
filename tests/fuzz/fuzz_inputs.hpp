// One fuzz input through the entry points the CLI uses, shared by the libFuzzer targets
// (scenario_fuzzer.cpp, batch_fuzzer.cpp, built by scripts/fuzz with clang and the sanitizers) and
// the unit test that replays every input kept in regressions/ with the default compiler.
//
// A scenario input is a scenario file's text and then, after each NUL byte, one "key.path=VALUE"
// `--set` override. A batch input is a batch file's text. The answer to a bad input is a
// config::ConfigError (the CLI's exit 2 naming the key path); anything else escaping, a crash or a
// sanitizer report is a finding.
#pragma once

#include <filesystem>
#include <string_view>

namespace indisim::fuzz {

/// A scratch copy of a configuration folder (config/), removed with the object: an input written
/// as a file of its scenarios/ folder resolves includes (../vehicles/...) and sensor profiles as a
/// shipped scenario does, without writing into the source tree.
class ConfigCopy {
 public:
  explicit ConfigCopy(const std::filesystem::path& config_directory);
  ~ConfigCopy();
  ConfigCopy(const ConfigCopy&) = delete;
  ConfigCopy& operator=(const ConfigCopy&) = delete;

  std::filesystem::path scenario_file() const { return root_ / "config/scenarios/fuzz_input.yaml"; }
  std::filesystem::path studies_directory() const { return root_ / "config/studies"; }

 private:
  std::filesystem::path root_;
};

/// Writes the scenario part of `input` to `scenario_file` and validates it with the overrides as
/// `indisim run FILE --set ...` does before starting anything (orchestrator::load_scenario_file).
void load_scenario_input(std::string_view input, const std::filesystem::path& scenario_file);

/// Parses `input` as a batch file as `indisim batch` does (relative `base` against `directory`)
/// and draws its run points (their overrides and seeds), the first kMaxPoints of them.
void parse_batch_input(std::string_view input, const std::filesystem::path& directory);

/// How many run points parse_batch_input draws: enough to cover every axis and sample of a small
/// batch, few enough that a batch of 10^6 runs costs one input no more than a small one.
inline constexpr unsigned kMaxPoints = 64;

}  // namespace indisim::fuzz
