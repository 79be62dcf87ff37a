// The command line as a user meets it: every subcommand's --help carries an example, `indisim
// --version` prints the build fingerprint summary.json records, and the executable holds no path
// of the machine that built it (it finds its scripts and profiles next to itself).
#include <gtest/gtest.h>

#include "indisim_process.hpp"

namespace indisim::test {
namespace {

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

// The names under "Subcommands:" of a CLI11 help text (one per line, indented two spaces).
std::vector<std::string> subcommands_in(const std::string& help) {
  std::vector<std::string> out;
  std::istringstream in(help);
  bool listing = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "Subcommands:") {
      listing = true;
    } else if (listing && line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ') {
      out.push_back(split_words(line).front());
    } else if (listing && line.empty()) {
      listing = false;
    }
  }
  return out;
}

// `indisim PATH --help` has an "Example: indisim PATH ..." line, for PATH and every subcommand
// below it (found in the help texts themselves, so a new subcommand without an example fails).
void expect_examples(const TempDir& dir, const std::vector<std::string>& path, int& checked) {
  std::vector<std::string> arguments = path;
  arguments.push_back("--help");
  const auto help = run_indisim(arguments, dir.path(), 30);
  std::string name = "indisim";
  for (const auto& word : path) name += " " + word;
  ASSERT_EQ(help.exit_code, 0) << name << " --help: " << help.standard_error;
  EXPECT_NE(help.standard_output.find("\nExample: " + name + " "), std::string::npos)
      << name << " --help has no example of its own:\n"
      << help.standard_output;
  ++checked;
  for (const auto& sub : subcommands_in(help.standard_output)) {
    auto below = path;
    below.push_back(sub);
    expect_examples(dir, below, checked);
  }
}

// Shows: every subcommand reachable from `indisim --help` documents itself with an example line.
TEST(CliHelp, EverySubcommandHasAnExample) {
  const TempDir dir;
  int checked = 0;
  expect_examples(dir, {}, checked);
  // The top level and at least its seven subcommands (run, node, keys, swap, batch, report,
  // analyze) were reached: the enumeration itself works.
  EXPECT_GE(checked, 8);
}

// "name: value" lines of `indisim --version` after its first line.
std::map<std::string, std::string> version_fields(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto colon = line.find(": ");
    if (colon != std::string::npos) out[line.substr(0, colon)] = line.substr(colon + 2);
  }
  return out;
}

// Shows: `indisim --version` names the version, the commit (40 hex digits or "unknown"), build
// type and library versions, and summary.json's "build" object carries exactly the same values.
TEST(CliVersion, MatchesTheSummaryFingerprint) {
  const TempDir dir;
  const auto version = run_indisim({"--version"}, dir.path(), 30);
  ASSERT_EQ(version.exit_code, 0) << version.standard_error;
  const auto fields = version_fields(version.standard_output);
  for (const char* name :
       {"version", "git_commit", "build_type", "fastdds", "sundials", "executable"}) {
    ASSERT_TRUE(fields.count(name)) << name << " missing from:\n" << version.standard_output;
  }
  EXPECT_TRUE(
      std::regex_match(fields.at("git_commit"), std::regex("[0-9a-f]{40}(-dirty)?|unknown")))
      << fields.at("git_commit");
  EXPECT_EQ(version.standard_output.rfind("indisim " + fields.at("version") + "\n", 0), 0u);

  const auto out = dir / "run";
  const auto run = run_scenario(scenario_path("linear_siso"), out, {"--mode", "inprocess"});
  ASSERT_EQ(run.exit_code, 0) << run.standard_error;
  const std::string summary = read_text(out / "summary.json");
  std::smatch build;
  ASSERT_TRUE(std::regex_search(summary, build, std::regex("\"build\": \\{([^}]*)\\}"))) << summary;
  for (const auto& [name, value] : fields) {
    EXPECT_EQ(json_string_field(build[1].str(), name), value) << name;
  }
}

// Shows: neither the source tree's path nor the build tree's occurs in the executable's bytes, and
// the plotting script `analyze map` runs by default is the build tree's share/indisim copy.
TEST(Executable, HoldsNoPathOfTheBuildMachine) {
  const fs::path source_dir = fs::path(INDISIM_CONFIG_DIR).parent_path();
  const fs::path build_dir = fs::path(INDISIM_BINARY).parent_path().parent_path();
  const std::string bytes = read_text(INDISIM_BINARY);
  ASSERT_GT(bytes.size(), 1000000u);
  EXPECT_EQ(bytes.find(source_dir.string()), std::string::npos) << source_dir;
  EXPECT_EQ(bytes.find(build_dir.string()), std::string::npos) << build_dir;

  const TempDir dir;
  const auto help = run_indisim({"analyze", "map", "--help"}, dir.path(), 30);
  const fs::path script = build_dir / "share" / "indisim" / "scripts" / "plot_stability.py";
  EXPECT_NE(help.standard_output.find("=" + script.string()), std::string::npos)
      << help.standard_output;
  EXPECT_TRUE(fs::exists(script));
}

}  // namespace
}  // namespace indisim::test
