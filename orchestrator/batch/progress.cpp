#include "orchestrator/batch/progress.hpp"

#include <unistd.h>

namespace indisim::batch {

ProgressLine::ProgressLine(std::FILE* out, std::uint64_t total, std::uint64_t already,
                           double plain_interval_s)
    : out_(out),
      terminal_(isatty(fileno(out)) == 1),
      total_(total),
      already_(already),
      plain_interval_s_(plain_interval_s) {}

ProgressLine::Pace ProgressLine::pace(std::uint64_t done, double elapsed_s) const {
  // The rate counts only this invocation's runs: rows from before a resume took no time now.
  const double fresh = static_cast<double>(done - already_);
  const double rate = elapsed_s > 0 ? fresh / elapsed_s : 0.0;
  char eta[32] = "--";
  if (rate > 0) {
    const auto seconds = static_cast<long long>(static_cast<double>(total_ - done) / rate + 0.5);
    std::snprintf(eta, sizeof eta, "%lld:%02lld:%02lld", seconds / 3600, seconds / 60 % 60,
                  seconds % 60);
  }
  return {rate, eta};
}

std::string ProgressLine::text(std::uint64_t done, std::uint64_t failed, double elapsed_s) const {
  const Pace now = pace(done, elapsed_s);
  char line[160];
  std::snprintf(line, sizeof line, "%llu/%llu runs done, %llu failed, %.2f runs/s, ETA %s",
                static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
                static_cast<unsigned long long>(failed), now.rate, now.eta.c_str());
  return line;
}

std::string ProgressLine::bar(std::uint64_t done, std::uint64_t failed, double elapsed_s,
                              int width) const {
  const double fraction =
      total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const auto filled = static_cast<std::size_t>(fraction * width);
  const Pace now = pace(done, elapsed_s);
  char counts[160];
  std::snprintf(counts, sizeof counts, "] %3d%% %llu/%llu runs, %llu failed, %.2f runs/s, ETA %s",
                static_cast<int>(fraction * 100), static_cast<unsigned long long>(done),
                static_cast<unsigned long long>(total_), static_cast<unsigned long long>(failed),
                now.rate, now.eta.c_str());
  return "[" + std::string(filled, '#') + std::string(width - filled, '-') + counts;
}

std::string ProgressLine::line(std::uint64_t done, std::uint64_t failed) const {
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - started_).count();
  return terminal_ ? bar(done, failed, elapsed_s) : text(done, failed, elapsed_s);
}

void ProgressLine::update(std::uint64_t done, std::uint64_t failed) {
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (since < (terminal_ ? 0.2 : plain_interval_s_)) return;
  last_print_ = now;
  if (terminal_)
    std::fprintf(out_, "\r%s\033[K", line(done, failed).c_str());
  else
    std::fprintf(out_, "%s\n", line(done, failed).c_str());
  std::fflush(out_);
}

void ProgressLine::finish(std::uint64_t done, std::uint64_t failed) {
  std::fprintf(out_, terminal_ ? "\r%s\033[K\n" : "%s\n", line(done, failed).c_str());
  std::fflush(out_);
}

}  // namespace indisim::batch
