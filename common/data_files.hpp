// The data files the executable reads at run time (the plotting scripts, the named sensor
// profiles), found relative to the executable itself: the build copies them into
// <build>/share/indisim/ and `cmake --install` into <prefix>/share/indisim/, so
// bin/../share/indisim holds them in the build tree and in an installed tree alike, and no path of
// the machine that built the executable is compiled into it (cmake/IndisimData.cmake lists the
// files).
#pragma once

#include <filesystem>
#include <string_view>

namespace indisim {

/// <folder of the running executable>/../share/indisim (through /proc/self/exe); empty when the
/// executable's path cannot be read.
std::filesystem::path data_directory();

/// data_directory() / relative, e.g. data_file("scripts/plot_stability.py").
std::filesystem::path data_file(std::string_view relative);

}  // namespace indisim
