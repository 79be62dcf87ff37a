#include "common/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace indisim {
namespace fs = std::filesystem;

fs::path temporary_path_of(const fs::path& file) {
  return fs::path(file.string() + ".partial");
}

std::string output_error(const fs::path& file, int error) {
  return "cannot write " + file.string() + ": " + std::strerror(error);
}

void write_file_atomically(const fs::path& file, std::string_view text) {
  OutputFile out(file);
  int error = 0;
  if (!text.empty() && std::fwrite(text.data(), 1, text.size(), out.stream()) != text.size())
    error = errno;
  out.commit(error);
}

OutputFile::OutputFile(const fs::path& file) : file_(file), temporary_(temporary_path_of(file)) {
  stream_ = std::fopen(temporary_.c_str(), "w");
  if (stream_ == nullptr) throw OutputError(output_error(file_, errno));
}

OutputFile::~OutputFile() {
  discard();
}

void OutputFile::discard() {
  if (stream_ == nullptr) return;
  std::fclose(stream_);
  stream_ = nullptr;
  std::error_code ignored;
  fs::remove(temporary_, ignored);
}

void OutputFile::commit(int first_error) {
  int error = first_error;
  // stdio buffers: a full disk may show only at fflush or fclose (a network file system's only
  // at close), so both are checked. No fsync: outputs are results to read, not a journal, and
  // it would cost a disk round trip per run.
  if (error == 0 && (std::ferror(stream_) != 0 || std::fflush(stream_) != 0))
    error = errno != 0 ? errno : EIO;
  const int closed = std::fclose(stream_);
  stream_ = nullptr;
  if (error == 0 && closed != 0) error = errno;
  std::error_code ignored;
  if (error != 0) {
    fs::remove(temporary_, ignored);
    throw OutputError(output_error(file_, error));
  }
  if (std::rename(temporary_.c_str(), file_.c_str()) != 0) {
    error = errno;
    fs::remove(temporary_, ignored);
    throw OutputError(output_error(file_, error));
  }
}

}  // namespace indisim
