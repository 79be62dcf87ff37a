// The matplotlib scripts of scripts/ that `indisim analyze` and `indisim plot` run: where they are
// found and how they are started (a python with matplotlib, without a shell).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace indisim::cli {

/// The path of scripts/`name` as the executable finds it (common/data_files.hpp).
std::string script_path(const std::string& name);

/// Runs `python script arguments...` with the first interpreter that imports matplotlib: `python`
/// when given, else python3, then /usr/bin/python3. Returns the script's exit status (-1 when it
/// did not exit normally), or nullopt when no such interpreter was found.
std::optional<int> run_matplotlib_script(const std::string& python, const std::string& script,
                                         const std::vector<std::string>& arguments);

}  // namespace indisim::cli
