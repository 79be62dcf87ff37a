#include "orchestrator/trace_writer.hpp"

#include <cerrno>
#include <charconv>
#include <stdexcept>

#include "common/busy_time.hpp"

namespace indisim::orchestrator {

TraceWriter::TraceWriter(const std::filesystem::path& file, const SignalLayout& truth,
                         const SignalLayout& references, const SignalLayout& measured,
                         const SignalLayout& actuators, const std::vector<std::string>& diagnostics,
                         const std::vector<std::string>& standbys)
    : command_columns_(actuators.size() + diagnostics.size()),
      standby_columns_(actuators.size() * standbys.size()) {
  file_ = std::make_unique<OutputFile>(file);
  buffer_.resize(1 << 16);
  std::setvbuf(file_->stream(), buffer_.data(), _IOFBF, buffer_.size());
  std::string header = "t";
  for (const auto& s : truth) header += "," + column_name(s);
  for (const auto& s : references) header += "," + column_name(s, "_ref");
  for (const auto& s : measured) header += "," + column_name(s, "_meas");
  for (const auto& s : measured) header += "," + s.name + "_stale";
  for (const auto& s : actuators) header += "," + column_name(s, "_cmd");
  for (const auto& name : diagnostics) header += "," + name;
  header += ",in_charge";
  for (const auto& standby : standbys) {
    for (const auto& s : actuators) header += "," + column_name(s, "_cmd") + "@" + standby;
  }
  header += "\n";
  if (std::fputs(header.c_str(), file_->stream()) < 0) write_error_ = errno;
  formatter_ = std::thread([this] { format_blocks(); });
}

TraceWriter::~TraceWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // A trace abandoned without close() (the run failed): its write error no longer matters.
  }
}

void TraceWriter::write_row(Nanoseconds t, std::span<const double> truth,
                            std::span<const double> reference, std::span<const double> measured,
                            std::span<const std::uint8_t> stale, std::span<const double> command,
                            std::span<const double> diagnostics, const std::string& in_charge,
                            std::span<const double> standby_commands) {
  if (const int error = write_error_.load(std::memory_order_relaxed); error != 0)
    throw OutputError(output_error(file_->path(), error));
  BusyTimer busy(queueing_ns_);
  filling_.times.push_back(t);
  for (const auto part : {truth, reference, measured, command, diagnostics, standby_commands}) {
    filling_.values.insert(filling_.values.end(), part.begin(), part.end());
  }
  filling_.stale.insert(filling_.stale.end(), stale.begin(), stale.end());
  filling_.in_charge.push_back(in_charge);
  if (filling_.times.size() == kRowsPerBlock) hand_over_filling_block();
}

void TraceWriter::hand_over_filling_block() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queued_.size() < kQueuedBlocks; });
  queued_.push_back(std::move(filling_));
  filling_ = Block{};
  if (!spare_.empty()) {
    filling_ = std::move(spare_.back());
    spare_.pop_back();
  }
  changed_.notify_all();
}

void TraceWriter::format_blocks() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !queued_.empty() || closing_; });
    if (queued_.empty()) return;  // closing and nothing left
    Block block = std::move(queued_.front());
    queued_.erase(queued_.begin());
    changed_.notify_all();
    lock.unlock();
    {
      BusyTimer busy(formatting_ns_);
      format(block);
    }
    block.times.clear();
    block.values.clear();
    block.stale.clear();
    block.in_charge.clear();
    lock.lock();
    spare_.push_back(std::move(block));
  }
}

void TraceWriter::append(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  line_ += ',';
  line_.append(buffer, result.ptr);
}

void TraceWriter::format(const Block& block) {
  const std::size_t rows = block.times.size();
  const std::size_t doubles_per_row = block.values.size() / rows;
  const std::size_t stale_per_row = block.stale.size() / rows;
  // Commands and diagnostics come after the stale flags in the file, and the standbys' commands
  // after in_charge, but both follow the measurements in the block.
  const std::size_t before_stale = doubles_per_row - command_columns_ - standby_columns_;
  const std::size_t before_in_charge = doubles_per_row - standby_columns_;
  for (std::size_t row = 0; row < rows; ++row) {
    const double* values = block.values.data() + row * doubles_per_row;
    line_ = format_seconds_exact(block.times[row]);
    for (std::size_t i = 0; i < before_stale; ++i) append(values[i]);
    for (std::size_t i = 0; i < stale_per_row; ++i) {
      line_ += block.stale[row * stale_per_row + i] ? ",1" : ",0";
    }
    for (std::size_t i = before_stale; i < before_in_charge; ++i) append(values[i]);
    line_ += ',';
    line_ += block.in_charge[row];
    for (std::size_t i = before_in_charge; i < doubles_per_row; ++i) append(values[i]);
    line_ += '\n';
    if (std::fwrite(line_.data(), 1, line_.size(), file_->stream()) != line_.size() &&
        write_error_.load(std::memory_order_relaxed) == 0) {
      write_error_.store(errno != 0 ? errno : EIO, std::memory_order_relaxed);
    }
  }
}

void TraceWriter::close() {
  if (!file_) return;
  if (!filling_.times.empty()) hand_over_filling_block();
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  formatter_.join();
  const std::unique_ptr<OutputFile> file = std::move(file_);
  file->commit(write_error_.load(std::memory_order_relaxed));
}

}  // namespace indisim::orchestrator
