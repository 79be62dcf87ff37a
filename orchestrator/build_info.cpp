#include "orchestrator/build_info.hpp"

#include <fastrtps/config.h>
#include <sundials/sundials_config.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "common/random.hpp"

namespace indisim {
namespace {

std::string executable_hash() {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx",
                static_cast<unsigned long long>(hash_name(bytes.str())));
  return text;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> BuildInfo::fields() const {
  return {{"version", version}, {"git_commit", git_commit}, {"build_type", build_type},
          {"fastdds", fastdds}, {"sundials", sundials},     {"executable", executable}};
}

const BuildInfo& build_info() {
  static const BuildInfo info{INDISIM_VERSION,      build_git_commit(), INDISIM_BUILD_TYPE,
                              FASTRTPS_VERSION_STR, SUNDIALS_VERSION,   executable_hash()};
  return info;
}

std::string version_text() {
  std::string out = "indisim " + build_info().version + "\n";
  for (const auto& [name, value] : build_info().fields()) out += name + ": " + value + "\n";
  return out;
}

}  // namespace indisim
