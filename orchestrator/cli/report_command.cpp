// `indisim report DIR`: statistics and plots of a batch's result store
// (orchestrator/batch/report.hpp).
#include <cstdio>
#include <iostream>

#include "orchestrator/batch/report.hpp"
#include "orchestrator/batch/result_store.hpp"
#include "orchestrator/cli/commands.hpp"

namespace indisim::cli {

void register_report_command(CLI::App& app, int& exit_code) {
  auto directory = std::make_shared<std::string>();
  CLI::App* command =
      app.add_subcommand("report", "summarise a batch: DIR/report.md, report.csv, plots/");
  command->footer("Example: indisim report out/example_sweep");
  command->add_option("dir", *directory, "batch output directory")->required();
  command->callback([directory, &exit_code] {
    if (!batch::ResultStore::exists(*directory)) {
      std::cerr << "indisim: no result store (results.sqlite) in " << *directory << "\n";
      exit_code = kExitUsage;
      return;
    }
    if (const auto warning = batch::write_report(*directory, batch::ReportPlots::drawn);
        !warning.empty()) {
      std::cerr << "indisim: warning: " << warning << "\n";
    }
    std::printf("report in %s/report.md\n", directory->c_str());
    exit_code = kExitCompleted;
  });
}

}  // namespace indisim::cli
