// `indisim plot RUN_DIR [--signals NAME,...]`: PNG time histories of one run, written into
// RUN_DIR by scripts/plot_run.py from the run's trace.csv and summary.json (docs/reference/cli.md).
// Exit 0 drawn, 1 the script failed or no python with matplotlib, 2 usage (no run in RUN_DIR, a
// signal the run does not have).
#include <filesystem>
#include <iostream>

#include "orchestrator/cli/commands.hpp"
#include "orchestrator/cli/python_script.hpp"

namespace indisim::cli {

void register_plot_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string run_dir;
    std::string signals;
    std::string script = script_path("plot_run.py");
    std::string python;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = app.add_subcommand(
      "plot",
      "draw a run's time histories: RUN_DIR/plot_tracking.png, plot_measurements.png, "
      "plot_commands.png");
  command->footer("Example: indisim plot out/citation_3211 --signals phi,theta,delta_e");
  command->add_option("run_dir", options->run_dir, "a run's output directory")->required();
  command
      ->add_option("--signals", options->signals,
                   "comma-separated signal and actuator names to draw")
      ->default_str("all");
  command->add_option("--plot-script", options->script, "the plotting script")
      ->capture_default_str();
  command->add_option("--python", options->python, "python interpreter with matplotlib")
      ->default_str("python3, then /usr/bin/python3");
  command->callback([options, &exit_code] {
    const std::filesystem::path dir(options->run_dir);
    for (const char* file : {"trace.csv", "summary.json"}) {
      if (!std::filesystem::is_regular_file(dir / file)) {
        std::cerr << "indisim plot: no " << file << " in " << options->run_dir
                  << " (give the output directory of a run)\n";
        exit_code = kExitUsage;
        return;
      }
    }
    if (!std::filesystem::exists(options->script)) {
      std::cerr << "indisim plot: " << options->script << " not found (give --plot-script)\n";
      exit_code = kExitFailed;
      return;
    }
    std::vector<std::string> arguments{options->run_dir};
    if (!options->signals.empty())
      arguments.insert(arguments.end(), {"--signals", options->signals});
    const auto status = run_matplotlib_script(options->python, options->script, arguments);
    if (!status) {
      std::cerr << "indisim plot: no python3 with matplotlib found (install python3-matplotlib or "
                   "give --python)\n";
      exit_code = kExitFailed;
    } else if (*status == kExitUsage) {
      exit_code = kExitUsage;  // the script named the signal
    } else {
      if (*status != 0) std::cerr << "indisim plot: " << options->script << " failed\n";
      exit_code = *status == 0 ? kExitCompleted : kExitFailed;
    }
  });
}

}  // namespace indisim::cli
