// The include rules of tests/architecture/include_rules.txt hold for every source file: a component
// includes only its own headers and those of the folders below it (common, vehicles, command_path,
// scenario for its node), never another component's or the orchestrator's. The rules, the folders
// and their edges are written down in that file alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Rules {
  std::map<std::string, std::set<std::string>> allowed;      // folder -> folders it may include
  std::set<std::string> any;                                 // folders that may include anything
  std::set<std::pair<std::string, std::string>> exceptions;  // (file, header)
};

Rules parse_rules(std::istream& in) {
  Rules rules;
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    if (first == "exception") {
      std::string file, arrow, header;
      words >> file >> arrow >> header;
      rules.exceptions.emplace(file, header);
      continue;
    }
    const std::string folder = first.substr(0, first.size() - 1);  // "plant:" -> "plant"
    auto& allowed = rules.allowed[folder];
    for (std::string target; words >> target;) {
      if (target == "*")
        rules.any.insert(folder);
      else
        allowed.insert(target);
    }
  }
  return rules;
}

// The longest rule folder that holds `path` ("plant/node/plant_node.cpp" -> "plant/node"); "" if
// none does.
std::string folder_of(const Rules& rules, const std::string& path) {
  std::string best;
  for (const auto& [folder, allowed] : rules.allowed) {
    if (path.rfind(folder + "/", 0) == 0 && folder.size() > best.size()) best = folder;
  }
  return best;
}

struct SourceFile {
  std::string path;                   // relative to the source tree
  std::vector<std::string> includes;  // the quoted includes, as written
};

// What breaks the rules: "FILE: includes HEADER" for each forbidden include, "FILE: no rule" for a
// file outside every folder, "exception FILE -> HEADER: no longer needed" for an unused exception.
std::vector<std::string> violations(const Rules& rules, const std::vector<SourceFile>& files) {
  std::set<std::string> top_folders;
  for (const auto& [folder, allowed] : rules.allowed) {
    top_folders.insert(folder.substr(0, folder.find('/')));
  }
  std::vector<std::string> out;
  std::set<std::pair<std::string, std::string>> used_exceptions;
  for (const auto& file : files) {
    const std::string own = folder_of(rules, file.path);
    if (own.empty()) {
      out.push_back(file.path + ": no rule for its folder");
      continue;
    }
    for (const auto& header : file.includes) {
      // An include that does not start with a folder of the tree is relative to the file.
      if (!top_folders.contains(header.substr(0, header.find('/')))) continue;
      const std::string target = folder_of(rules, header);
      if (target == own || rules.any.contains(own) || rules.allowed.at(own).contains(target)) {
        continue;
      }
      if (rules.exceptions.contains({file.path, header})) {
        used_exceptions.emplace(file.path, header);
        continue;
      }
      out.push_back(file.path + ": includes " + header + " (" + own + " may not include " +
                    (target.empty() ? header : target) + ")");
    }
  }
  for (const auto& exception : rules.exceptions) {
    if (!used_exceptions.contains(exception)) {
      out.push_back("exception " + exception.first + " -> " + exception.second +
                    ": no longer needed");
    }
  }
  return out;
}

SourceFile read_source(const fs::path& root, const fs::path& file) {
  static const std::regex include(R"re(^\s*#\s*include\s*"([^"]+)")re");
  SourceFile source{fs::relative(file, root).generic_string(), {}};
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::smatch match;
    if (std::regex_search(line, match, include)) source.includes.push_back(match[1].str());
  }
  return source;
}

// Every C++ source of the tree, build trees and hidden folders aside.
std::vector<SourceFile> source_files(const fs::path& root) {
  std::vector<SourceFile> out;
  for (const auto& top : fs::directory_iterator(root)) {
    const std::string name = top.path().filename().string();
    if (!top.is_directory() || name.starts_with(".") || fs::exists(top.path() / "CMakeCache.txt"))
      continue;
    for (const auto& entry : fs::recursive_directory_iterator(top.path())) {
      const std::string extension = entry.path().extension().string();
      if (entry.is_regular_file() && (extension == ".cpp" || extension == ".hpp")) {
        out.push_back(read_source(root, entry.path()));
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const SourceFile& a, const SourceFile& b) { return a.path < b.path; });
  return out;
}

Rules example_rules() {
  std::istringstream text(
      "common:\nscenario: common\nplant: common\nplant/node: plant common scenario\n"
      "controller: common\norchestrator: *\n"
      "exception controller/b.cpp -> plant/model.hpp\n");
  return parse_rules(text);
}

// The tree as it is breaks no rule, and every temporary exception is still needed.
TEST(IncludeRules, EverySourceFileIncludesOnlyWhatItsFolderMay) {
  std::ifstream file(std::string(INDISIM_SOURCE_DIR) + "/tests/architecture/include_rules.txt");
  ASSERT_TRUE(file) << "no rule file";
  const Rules rules = parse_rules(file);
  const auto files = source_files(INDISIM_SOURCE_DIR);
  ASSERT_GT(files.size(), 100u) << "the source tree was not found";
  const auto broken = violations(rules, files);
  std::string list;
  for (const auto& line : broken) list += "\n  " + line;
  EXPECT_TRUE(broken.empty()) << list;
}

// The check finds what it is for: a component including the orchestrator's or another component's
// header; while a node including the scenario library, the orchestrator including anything, a
// relative include and a listed exception pass.
TEST(IncludeRules, ReportsAComponentIncludingTheOrchestratorOrAnotherComponent) {
  const Rules rules = example_rules();
  const std::vector<SourceFile> files{
      {"plant/a.cpp", {"plant/b.hpp", "common/c.hpp", "orchestrator/scenario.hpp"}},
      {"controller/a.cpp", {"plant/model.hpp", "local.hpp"}},
      {"controller/b.cpp", {"plant/model.hpp"}},
      {"plant/node/n.cpp", {"plant/b.hpp", "scenario/s.hpp"}},
      {"orchestrator/o.cpp", {"plant/node/n.hpp", "controller/a.hpp"}},
  };
  const auto broken = violations(rules, files);
  ASSERT_EQ(broken.size(), 2u);
  EXPECT_EQ(broken[0].rfind("plant/a.cpp: includes orchestrator/scenario.hpp", 0), 0u) << broken[0];
  EXPECT_EQ(broken[1].rfind("controller/a.cpp: includes plant/model.hpp", 0), 0u) << broken[1];
}

// A file outside every folder of the rules, and an exception nothing needs any more, are reported
// too, so the rule file keeps up with the tree.
TEST(IncludeRules, ReportsUnknownFoldersAndStaleExceptions) {
  const Rules rules = example_rules();
  const auto broken = violations(rules, {{"newfolder/x.cpp", {}}});
  ASSERT_EQ(broken.size(), 2u);
  EXPECT_EQ(broken[0], "newfolder/x.cpp: no rule for its folder");
  EXPECT_EQ(broken[1], "exception controller/b.cpp -> plant/model.hpp: no longer needed");
}

}  // namespace
