#include "orchestrator/batch/slurm_job.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "orchestrator/batch/batch_spec.hpp"
#include "orchestrator/batch/result_store.hpp"
#include "orchestrator/exit_codes.hpp"

namespace indisim::batch {
namespace fs = std::filesystem;

namespace {

std::string join_words(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& word : words) out += (out.empty() ? "" : " ") + shell_word(word);
  return out;
}

// Runs `command` through the shell; its standard output, and whether it exited 0.
std::pair<std::string, bool> capture(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {"", false};
  std::string output;
  std::array<char, 512> buffer{};
  while (const auto n = std::fread(buffer.data(), 1, buffer.size(), pipe))
    output.append(buffer.data(), n);
  const int status = pclose(pipe);
  return {output, WIFEXITED(status) && WEXITSTATUS(status) == 0};
}

// The job id `sbatch --parsable` printed ("123" or "123;cluster"), empty when none.
std::string job_id(const std::string& output) {
  const std::string line = output.substr(0, output.find_first_of(";\n"));
  return line.find_first_not_of("0123456789") == std::string::npos ? line : std::string();
}

bool holds_results(const fs::path& out_dir) {
  if (ResultStore::exists(out_dir)) return true;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(out_dir / "shards", error)) {
    if (ResultStore::exists(entry.path())) return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> split_shell_words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote != 0) {
      if (c == quote)
        quote = 0;
      else if (c == '\\' && quote == '"' && i + 1 < text.size())
        word += text[++i];
      else
        word += c;
    } else if (c == '\'' || c == '"') {
      quote = c;
      in_word = true;
    } else if (c == '\\' && i + 1 < text.size()) {
      word += text[++i];
      in_word = true;
    } else if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (quote != 0) throw std::invalid_argument("unterminated quote in \"" + text + "\"");
  if (in_word) words.push_back(word);
  return words;
}

std::string slurm_script(const SlurmJob& job) {
  const fs::path logs = job.out_dir / "logs";
  const std::string shards = std::to_string(job.shards);
  std::ostringstream out;
  out << "#!/bin/bash\n"
      << "# indisim batch " << job.batch_file.filename().string() << " as a Slurm job array: task I"
      << " runs shard I/" << shards << " into " << (job.out_dir / "shards").string() << "/I.\n"
      << "# Submit: sbatch " << (job.out_dir / kSlurmScript).string() << "\n"
      << "# Rerun failed tasks (each resumes its shard): sbatch --array=I[,J...] "
      << (job.out_dir / kSlurmScript).string() << "\n"
      << "# When the array has ended: " << shell_word(job.executable.string()) << " batch merge "
      << shell_word(job.out_dir.string()) << "\n"
      << "#SBATCH --job-name=indisim-" << job.batch_file.stem().string() << "\n"
      << "#SBATCH --array=0-" << job.shards - 1 << "\n"
      << "#SBATCH --output=" << (logs / "slurm-%A_%a.out").string() << "\n"
      << "set -eu\n"
      << "# One lane per CPU of the task; a DDS domain per task keeps simultaneous tasks apart.\n"
      << "lanes=\"${SLURM_CPUS_PER_TASK:-1}\"\n"
      << "domain=$(( (" << job.domain << " + SLURM_ARRAY_TASK_ID) % 233 ))\n"
      << "exec " << shell_word(job.executable.string()) << " batch "
      << shell_word(job.batch_file.string()) << " --shard \"$SLURM_ARRAY_TASK_ID/" << shards
      << "\" --out " << shell_word(job.out_dir.string())
      << " --resume --lanes \"$lanes\" --domain \"$domain\"";
  if (!job.batch_arguments.empty()) out << " " << join_words(job.batch_arguments);
  out << "\n";
  return out.str();
}

int prepare_slurm_job(const SlurmOptions& options, const fs::path& batch_file,
                      std::uint64_t run_count, const fs::path& out_dir, bool resume,
                      const std::vector<std::string>& batch_arguments, int domain) {
  std::vector<std::string> sbatch_args;
  try {
    sbatch_args = split_shell_words(options.sbatch_args);
  } catch (const std::invalid_argument& error) {
    std::cerr << "indisim: --sbatch-args: " << error.what() << "\n";
    return kExitUsage;
  }
  SlurmJob job;
  job.executable = fs::read_symlink("/proc/self/exe");
  job.batch_file = fs::absolute(batch_file).lexically_normal();
  job.out_dir = fs::absolute(out_dir).lexically_normal();
  job.shards = options.shards > 0 ? options.shards : std::min(run_count, kDefaultShards);
  job.domain = domain;
  job.batch_arguments = batch_arguments;
  if (job.out_dir.string().find_first_of(" \t\n") != std::string::npos) {
    std::cerr << "indisim: --slurm needs an --out path without blanks (#SBATCH lines take it as "
                 "is)\n";
    return kExitUsage;
  }
  if (holds_results(job.out_dir) && !resume) {
    std::cerr << "indisim: " << job.out_dir.string()
              << " already holds result stores: continue them with --resume or choose another "
                 "--out\n";
    return kExitUsage;
  }
  fs::create_directories(job.out_dir / "logs");
  const fs::path script = job.out_dir / kSlurmScript;
  {
    std::ofstream file(script, std::ios::trunc);
    file << slurm_script(job);
    if (!file) throw std::runtime_error("cannot write " + script.string());
  }
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  const std::string merge =
      shell_word(job.executable.string()) + " batch merge " + shell_word(job.out_dir.string());
  std::cout << "wrote " << script.string() << ": " << job.shards << " array tasks for " << run_count
            << " runs\n";
  const std::string extra = sbatch_args.empty() ? "" : " " + join_words(sbatch_args);
  if (!options.submit) {
    std::cout << "submit it:  sbatch" << extra << " " << shell_word(script.string()) << "\n"
              << "then merge: sbatch" << extra << " --dependency=afterany:<array job id> --wrap "
              << shell_word("exec " + merge) << "\n"
              << "        or, when the array has ended: " << merge << "\n";
    return kExitCompleted;
  }
  const auto [array_output, array_ok] =
      capture("sbatch --parsable" + extra + " " + shell_word(script.string()));
  const std::string array_job = job_id(array_output);
  if (!array_ok || array_job.empty()) {
    std::cerr << "indisim: sbatch did not accept " << script.string()
              << " (see its message above)\n";
    return kExitUsage;
  }
  std::cout << "submitted job array " << array_job << " (" << job.shards << " tasks), logs in "
            << (job.out_dir / "logs").string() << "/slurm-" << array_job << "_<task>.out\n";
  const auto [merge_output, merge_ok] =
      capture("sbatch --parsable" + extra + " --dependency=afterany:" + array_job +
              " --job-name=" + shell_word("indisim-merge-" + job.batch_file.stem().string()) +
              " --output=" + shell_word((job.out_dir / "logs" / "slurm-merge-%j.out").string()) +
              " --wrap " + shell_word("exec " + merge));
  const std::string merge_job = job_id(merge_output);
  if (!merge_ok || merge_job.empty()) {
    std::cerr << "indisim: the merge job was not accepted: run `" << merge
              << "` when the array has ended\n";
    return kExitFailed;
  }
  std::cout << "submitted merge job " << merge_job
            << " (starts when the array has ended): " << merge << "\n";
  return kExitCompleted;
}

}  // namespace indisim::batch
