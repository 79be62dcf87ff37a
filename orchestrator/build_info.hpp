// The build fingerprint: what `indisim --version` prints and summary.json ("build") and
// results.sqlite (meta "build.*") record, so a result names the code and libraries that made it.
// Nothing here enters a trace or a score: two builds of one commit give the same numbers.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace indisim {

/// The git commit of the source tree at build time, "<40 hex digits>" with "-dirty" when the work
/// tree differed from it, "unknown" for a source tree that is not a git work tree. Defined in the
/// one generated file cmake/git_commit.cmake writes.
const char* build_git_commit();

struct BuildInfo {
  std::string version;     // project(VERSION) of the top CMakeLists.txt
  std::string git_commit;  // build_git_commit()
  std::string build_type;  // the CMake configuration (Release, Debug, ...)
  std::string fastdds;     // Fast DDS version compiled against
  std::string sundials;    // SUNDIALS version compiled against
  std::string executable;  // "fnv1a64:<16 hex>", a hash of the running executable's bytes

  /// The fields in print order, as (name, value).
  std::vector<std::pair<std::string, std::string>> fields() const;
};

/// This process's build (the executable hash is computed once, on first use).
const BuildInfo& build_info();

/// The `indisim --version` text: "indisim VERSION" and one "name: value" line per field.
std::string version_text();

}  // namespace indisim
