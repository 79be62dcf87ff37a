// Controller plug-ins (docs/PLUGINS.md): the SDK installed with `cmake --install` builds the
// out-of-tree example (examples/controller_plugin/, seed 000's linear INDI law) with a plain cmake
// invocation, and the installed indisim flies it with exactly the numbers of the built-in `indi`
// (same law, same floating-point operations, the SDK's compile options), as the controller, as a
// standby swapped in mid-run and in a batch; a library that is no usable plug-in is refused before
// anything starts (exit 2, its path and the reason).
#include <gtest/gtest.h>

#include "controller/plugin.hpp"
#include "indisim_process.hpp"

namespace indisim::test {
namespace {

// Runs `command` (its first word a path) to its end with its output in `log_dir`/NAME.{out,err};
// returns the exit code and the output.
Completed run_tool(const std::vector<std::string>& command, const fs::path& log_dir,
                   const std::string& name) {
  const fs::path out = log_dir / (name + ".out"), err = log_dir / (name + ".err");
  const pid_t pid = spawn_logged(command, out, err);
  int status = 0;
  waitpid(pid, &status, 0);
  return {decode_status(status), read_text(out), read_text(err)};
}

std::vector<std::string> with(std::vector<std::string> arguments,
                              const std::vector<std::string>& more) {
  arguments.insert(arguments.end(), more.begin(), more.end());
  return arguments;
}

// Whether two traces are the same bytes; on failure the first line where they differ (a trace has
// a thousand lines: printing both would bury the difference).
testing::AssertionResult same_trace(const std::string& a, const std::string& b) {
  if (a == b) return testing::AssertionSuccess();
  std::stringstream in_a(a), in_b(b);
  std::string line_a, line_b;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(in_a, line_a));
    const bool more_b = static_cast<bool>(std::getline(in_b, line_b));
    if (line_a != line_b || more_a != more_b) {
      return testing::AssertionFailure() << "line " << line << ": '" << (more_a ? line_a : "<end>")
                                         << "' vs '" << (more_b ? line_b : "<end>") << "'";
    }
  }
}

// The results in a row of this test's results.csv: steps, crashed, rms.total, rms.x, max_abs.x and
// max_abs.u (the columns after run_id, seed, status, reason and the swept controller.type; the
// columns after them describe the execution: wall time, startup, build, command line).
std::string results_of_row(const std::string& row) {
  std::vector<std::string> cells;
  std::stringstream stream(row);
  for (std::string cell; std::getline(stream, cell, ',');) cells.push_back(cell);
  std::string out;
  for (std::size_t i = 5; i < 11 && i < cells.size(); ++i) out += cells[i] + ",";
  return out;
}

// One install, one configure and build of the example, then every run that needs the plug-in.
TEST(ControllerPlugin, InstalledSdkBuildsTheExampleThatFliesExactlyLikeTheBuiltInIndi) {
  TempDir dir;
  const fs::path prefix = dir / "prefix", example = dir / "example";
  const auto install =
      run_tool({INDISIM_CMAKE, "--install", INDISIM_BUILD_DIR, "--prefix", prefix.string()},
               dir.path(), "install");
  ASSERT_EQ(install.exit_code, 0) << install.standard_error;
  for (const char* file :
       {"bin/indisim", "include/indisim/controller/plugin.hpp", "include/indisim/common/config.hpp",
        "lib/cmake/indisim/indisimConfig.cmake", "lib/cmake/indisim/indisimConfigVersion.cmake"}) {
    EXPECT_TRUE(fs::exists(prefix / file)) << file << " not installed";
  }
  // A plain configure: the only hint is where indisim is installed.
  const auto configure = run_tool(
      {INDISIM_CMAKE, "-S", std::string(INDISIM_SOURCE_DIR) + "/examples/controller_plugin", "-B",
       example.string(), "-DCMAKE_PREFIX_PATH=" + prefix.string()},
      dir.path(), "configure");
  ASSERT_EQ(configure.exit_code, 0) << configure.standard_output << configure.standard_error;
  const auto build = run_tool({INDISIM_CMAKE, "--build", example.string()}, dir.path(), "build");
  ASSERT_EQ(build.exit_code, 0) << build.standard_output << build.standard_error;
  const fs::path library = example / "libseed000_indi.so";
  ASSERT_TRUE(fs::exists(library));

  const std::string indisim = (prefix / "bin/indisim").string();
  const std::string linear = scenario_path("linear_siso");
  const auto run = [&](const std::string& name, const std::vector<std::string>& extra) {
    fs::create_directories(dir / name);
    const auto result = run_tool(
        with({indisim, "run", linear, "--out", (dir / name).string()}, extra), dir / name, "run");
    EXPECT_EQ(result.exit_code, 0) << name << ": " << result.standard_error;
    return read_text(dir / name / "trace.csv");
  };
  const std::vector<std::string> plugin_main{"--set", "controller.type=plugin", "--set",
                                             "controller.library=" + library.string()};

  // As the controller, in both deployments: the trace of the built-in law, byte for byte.
  const std::string builtin = run("builtin", {});
  ASSERT_FALSE(builtin.empty());
  EXPECT_TRUE(same_trace(run("plugin", plugin_main), builtin));
  EXPECT_TRUE(
      same_trace(run("plugin_inprocess", with(plugin_main, {"--mode", "inprocess"})), builtin));

  // As a standby swapped in at t = 5 s: a standby runs warm from step 0 on the same measurements,
  // so handing over to the same law is bumpless; the trace equals the swap to a built-in standby.
  const std::string to_builtin =
      run("swap_builtin", {"--set", "controllers.alt.type=indi", "--swap", "5:alt"});
  ASSERT_FALSE(to_builtin.empty());
  EXPECT_TRUE(same_trace(
      run("swap_plugin", {"--set", "controllers.alt.type=plugin", "--set",
                          "controllers.alt.library=" + library.string(), "--swap", "5:alt"}),
      to_builtin));

  // The plug-in declares plant.model linear: on the missile it is refused, naming the key.
  const auto missile = run_tool({indisim, "run", scenario_path("missile_pitch_rate"), "--out",
                                 (dir / "missile").string(), "--set", "controllers.alt.type=plugin",
                                 "--set", "controllers.alt.library=" + library.string()},
                                dir.path(), "missile");
  EXPECT_EQ(missile.exit_code, 2);
  EXPECT_NE(missile.standard_error.find("controllers.alt.library"), std::string::npos)
      << missile.standard_error;
  EXPECT_NE(missile.standard_error.find("not missile"), std::string::npos)
      << missile.standard_error;

  // In a batch, from a scenario whose included part names the library relative to the part's own
  // folder: the lanes (other processes, another working directory) get the resolved path, and the
  // plug-in's row has the built-in's results.
  {
    fs::create_directories(dir / "parts");
    std::ofstream(dir / "parts" / "plugin_controller.yaml")
        << "controller: {type: plugin, library: ../example/" << library.filename().string()
        << "}\n";
    std::ofstream(dir / "plugin_scenario.yaml")
        << "include: [" << linear << ", parts/plugin_controller.yaml]\n";
    std::ofstream(dir / "batch.yaml") << "base: plugin_scenario.yaml\nset: {duration_s: 2}\n"
                                         "sweep: {controller.type: [indi, plugin]}\n";
    const auto batch = run_tool({indisim, "batch", (dir / "batch.yaml").string(), "--out",
                                 (dir / "batch").string(), "--lanes", "1", "--no-plots"},
                                dir.path(), "batch");
    ASSERT_EQ(batch.exit_code, 0) << batch.standard_error;
    std::stringstream rows(read_text(dir / "batch" / "results.csv"));
    std::string header, indi_row, plugin_row;
    std::getline(rows, header);
    std::getline(rows, indi_row);
    std::getline(rows, plugin_row);
    EXPECT_NE(plugin_row.find(",plugin,"), std::string::npos) << plugin_row;
    EXPECT_EQ(results_of_row(plugin_row), results_of_row(indi_row)) << header;
  }
}

// A configuration that names a library that is no usable plug-in: exit 2 before anything starts,
// with the key, the library's path and `reason` in the message.
void expect_refused(const std::string& library, const std::string& reason) {
  TempDir dir;
  const auto run = run_scenario(
      scenario_path("linear_siso"), dir / "run",
      {"--set", "controller.type=plugin", "--set", "controller.library=" + library}, 30);
  EXPECT_EQ(run.exit_code, 2) << run.standard_error;
  EXPECT_NE(run.standard_error.find("controller.library: " + library + ": "), std::string::npos)
      << run.standard_error;
  EXPECT_NE(run.standard_error.find(reason), std::string::npos) << run.standard_error;
  EXPECT_FALSE(fs::exists(dir / "run" / "trace.csv")) << "a run was started";
}

// A path where no shared library is: the dynamic loader's own reason is given.
TEST(ControllerPlugin, LibraryThatDoesNotLoadIsRefusedWithItsPathAndTheLoadersReason) {
  const std::string missing = (fs::temp_directory_path() / "no_such_plugin.so").string();
  expect_refused(missing, "cannot be loaded: ");
  expect_refused(missing, "No such file or directory");
}

// A shared library without INDISIM_CONTROLLER_PLUGIN loads but registers no controller.
TEST(ControllerPlugin, LibraryWithoutRegistrationIsRefusedWithItsPath) {
  expect_refused(INDISIM_PLUGIN_NO_REGISTRATION, "has no controller registration");
}

// A library registered for another ABI version is refused before any of its code builds a
// controller, naming both versions.
TEST(ControllerPlugin, LibraryOfAnotherAbiVersionIsRefusedWithBothVersions) {
  using controller::kPluginAbiVersion;
  expect_refused(INDISIM_PLUGIN_OTHER_ABI, "was built for controller plug-in ABI version " +
                                               std::to_string(kPluginAbiVersion + 1) +
                                               ", this indisim has version " +
                                               std::to_string(kPluginAbiVersion));
}

}  // namespace
}  // namespace indisim::test
