#include "common/data_files.hpp"

namespace indisim {

std::filesystem::path data_directory() {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return executable.parent_path().parent_path() / "share" / "indisim";
}

std::filesystem::path data_file(std::string_view relative) {
  return data_directory() / relative;
}

}  // namespace indisim
