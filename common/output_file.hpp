// Writing an output file so that it is either complete or absent: into a temporary file beside it
// (same directory, so the rename stays on one file system), every write checked, flushed to disk
// and closed with the result checked, then renamed over the final name. A reader never sees a
// half-written file, and a full disk or an I/O error is reported with the path and the system's
// reason instead of leaving an empty or truncated file behind a successful exit.
#pragma once

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace indisim {

/// An output that could not be written ("cannot write <file>: <reason>"): a fault of where the
/// output goes (a full disk, an I/O error), not of what produced it.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The temporary name `file` is written under before it is renamed into place.
std::filesystem::path temporary_path_of(const std::filesystem::path& file);

/// Writes `text` to `file` as above. Throws OutputError "cannot write <file>: <reason>"
/// (errno's text); the temporary file is removed then, and an older `file` stays as it was.
void write_file_atomically(const std::filesystem::path& file, std::string_view text);

/// The failure of an output operation on `file` with errno `error`, as write_file_atomically
/// reports it.
std::string output_error(const std::filesystem::path& file, int error);

/// A stdio stream on the temporary of a file written incrementally (trace.csv): commit() checks
/// the stream, flushes it to disk, closes it and renames it into place; a stream never committed
/// is removed on destruction.
class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& file);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* stream() const { return stream_; }
  const std::filesystem::path& path() const { return file_; }
  /// Throws OutputError as write_file_atomically does (`first_error`: an errno seen by a
  /// write before, 0 for none).
  void commit(int first_error = 0);
  /// Closes and removes the temporary file without renaming it.
  void discard();

 private:
  std::filesystem::path file_;
  std::filesystem::path temporary_;
  std::FILE* stream_ = nullptr;
};

}  // namespace indisim
