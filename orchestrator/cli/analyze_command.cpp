#include "orchestrator/cli/analyze_command.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common/data_files.hpp"
#include "common/output_file.hpp"
#include "orchestrator/analysis/delay_margin.hpp"
#include "orchestrator/analysis/sampled_loop.hpp"
#include "orchestrator/analysis/stability_map.hpp"
#include "orchestrator/cli/python_script.hpp"

namespace indisim::analysis {
namespace {

/// A usage error: CLI11 prints it like its own errors, and app.exit() returns 2 (exit status of bad
/// usage, docs/reference/cli.md).
class UsageError : public CLI::ParseError {
 public:
  explicit UsageError(std::string message)
      : CLI::ParseError("ValidationError", std::move(message), 2) {}
};

std::string format_complex(std::complex<double> value) {
  if (value.imag() == 0.0) return config::format_double(value.real());
  return config::format_double(value.real()) + (value.imag() < 0.0 ? "-" : "+") +
         config::format_double(std::abs(value.imag())) + "j";
}

std::string format_list(const Eigen::VectorXd& values) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i)
    out += (i ? ", " : "") + config::format_double(values(i));
  return out + "]";
}

std::string format_list(const Eigen::VectorXcd& values) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i)
    out += (i ? ", " : "") + format_complex(values(i));
  return out + "]";
}

// Puts `value` at the dotted `path` below `node`, creating mappings on the way.
void set_path(YAML::Node node, const std::vector<std::string>& parts, std::size_t index,
              const YAML::Node& value) {
  if (index + 1 == parts.size()) {
    node[parts[index]] = value;
    return;
  }
  YAML::Node child = node[parts[index]];
  if (child.IsDefined() && !child.IsMap()) {
    std::string prefix = parts[0];
    for (std::size_t i = 1; i <= index; ++i) prefix += "." + parts[i];
    throw UsageError("--set: " + prefix + " is given a value and also has keys below it");
  }
  set_path(child, parts, index + 1, value);
}

struct LoopOptions {
  std::vector<std::string> assignments;
  std::string variant;
};

void add_loop_options(CLI::App& command, LoopOptions& options) {
  command.add_option("--set", options.assignments,
                     "KEY=VALUE, a loop parameter (plant.F, controller.K_x, ...; VALUE is YAML)");
  command
      .add_option("--variant", options.variant,
                  "unit delays of seed 000 Fig. 3 (overrides the *_unit_delay keys)")
      ->check(CLI::IsMember({"baseline", "derivative_delay", "actuator_delay", "both"}));
}

IndiLoopParams load_loop(const LoopOptions& options) {
  YAML::Node root(YAML::NodeType::Map);
  config::LoadContext context;
  for (const std::string& assignment : options.assignments) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
      throw UsageError("--set " + assignment + ": expected KEY=VALUE");
    const std::string path = assignment.substr(0, equals);
    std::vector<std::string> parts;
    std::stringstream stream(path);
    for (std::string part; std::getline(stream, part, '.');) {
      if (part.empty()) throw UsageError("--set " + assignment + ": empty key in the path");
      parts.push_back(part);
    }
    try {
      set_path(root, parts, 0, YAML::Load(assignment.substr(equals + 1)));
    } catch (const YAML::Exception& error) {
      throw UsageError("--set " + path + ": " + error.what());
    }
    context.command_line_paths.insert(path);
  }
  try {
    IndiLoopParams loop = load_indi_loop_params(config::ParamReader(root, "", context));
    context.check_unused(root);
    if (!options.variant.empty()) {
      loop.derivative_unit_delay =
          options.variant == "derivative_delay" || options.variant == "both";
      loop.actuator_unit_delay = options.variant == "actuator_delay" || options.variant == "both";
    }
    return loop;
  } catch (const config::ConfigError& error) {
    throw UsageError(error.what());
  } catch (const YAML::Exception& error) {
    throw UsageError(std::string("--set: ") + error.what());
  }
}

AxisGrid parse_axis(const std::string& text) {
  // AXIS:FIRST:LAST:N[:log]
  std::vector<std::string> fields;
  std::stringstream stream(text);
  for (std::string field; std::getline(stream, field, ':');) fields.push_back(field);
  if (fields.size() < 4 || fields.size() > 5 || (fields.size() == 5 && fields[4] != "log"))
    throw UsageError("axis '" + text + "': expected AXIS:FIRST:LAST:N[:log]");
  AxisGrid grid;
  try {
    grid.axis = parse_map_axis(fields[0]);
    std::size_t used = 0;
    grid.first = std::stod(fields[1], &used);
    if (used != fields[1].size()) throw std::invalid_argument(fields[1]);
    grid.last = std::stod(fields[2], &used);
    if (used != fields[2].size()) throw std::invalid_argument(fields[2]);
    grid.points = std::stoi(fields[3], &used);
    if (used != fields[3].size()) throw std::invalid_argument(fields[3]);
    grid.logarithmic = fields.size() == 5;
    grid.values();  // validates the range
  } catch (const std::exception& error) {
    throw UsageError("axis '" + text + "': " + error.what());
  }
  if (grid.points > 2000) throw UsageError("axis '" + text + "': at most 2000 points");
  return grid;
}

// The table is complete or absent (common/output_file.hpp): a failed write (a full disk) throws
// "cannot write <path>: <reason>", exit 1, never an empty or cut-off CSV behind a successful exit.
template <typename WriteTable>
void write_csv(const std::string& path, WriteTable write) {
  std::ostringstream out;
  write(out);
  write_file_atomically(path, out.str());
}

struct PlotOptions {
  std::string png;
  bool no_plot = false;
  std::string script = cli::script_path("plot_stability.py");
  std::string python;
};

void add_plot_options(CLI::App& command, PlotOptions& options) {
  command.add_option("--png", options.png, "PNG to draw")->default_str("the CSV path with .png");
  command.add_flag("--no-plot", options.no_plot, "write the CSV only");
  command.add_option("--plot-script", options.script, "the plotting script")->capture_default_str();
  command.add_option("--python", options.python, "python interpreter with matplotlib")
      ->default_str("python3, then /usr/bin/python3");
}

void plot(const PlotOptions& options, const std::string& csv, const std::string& title) {
  if (options.no_plot) return;
  const std::string png = options.png.empty()
                              ? std::filesystem::path(csv).replace_extension(".png").string()
                              : options.png;
  if (!std::filesystem::exists(options.script)) {
    std::cerr << "indisim analyze: not plotting: " << options.script
              << " not found (give --plot-script)\n";
    return;
  }
  const auto status =
      cli::run_matplotlib_script(options.python, options.script, {csv, png, "--title", title});
  if (!status) {
    std::cerr << "indisim analyze: not plotting: no python3 with matplotlib found (install "
                 "python3-matplotlib or give --python); the CSV is written\n";
  } else if (*status == 0) {
    std::cout << "png: " << png << "\n";
  } else {
    std::cerr << "indisim analyze: " << options.script << " failed; the CSV is written\n";
  }
}

std::string variant_name(const IndiLoopParams& loop) {
  std::string name = "baseline";
  if (loop.actuator_unit_delay && loop.derivative_unit_delay)
    name = "both";
  else if (loop.actuator_unit_delay)
    name = "actuator_delay";
  else if (loop.derivative_unit_delay)
    name = "derivative_delay";
  if (loop.feedback_delay_samples > 0)
    name += ", feedback " + std::to_string(loop.feedback_delay_samples) + " samples older";
  if (loop.exact_derivative) name += ", exact derivative";
  return name;
}

std::string describe_loop(const IndiLoopParams& loop) {
  std::ostringstream out;
  out << (loop.actuator == ActuatorModel::ideal ? "ideal actuator" : "first-order actuator");
  if (loop.states() == 1) {
    out << ", F=" << config::format_double(loop.F(0, 0))
        << ", K_x=" << config::format_double(loop.K_x(0));
    if (loop.actuator == ActuatorModel::first_order)
      out << ", K_u=" << config::format_double(loop.K_u(0));
    out << ", lambda="
        << config::format_double(loop.G_hat_scale(0) * loop.G_hat(0, 0) / loop.G(0, 0));
  }
  out << ", T=" << config::format_double(loop.period_s) << " s, " << variant_name(loop);
  return out.str();
}

void register_closed_loop(CLI::App& analyze) {
  auto options = std::make_shared<LoopOptions>();
  CLI::App* command = analyze.add_subcommand(
      "closed-loop", "spectral radius of one configuration of seed 000's Fig. 1 loop");
  command->footer(
      "Example: indisim analyze closed-loop --set controller.period_s=0.05 --variant both");
  add_loop_options(*command, *options);
  command->callback([options]() {
    const IndiLoopParams loop = load_loop(*options);
    const Eigen::MatrixXd matrix =
        sampled_closed_loop(indi_plant(loop), indi_controller(loop), loop.period_s);
    const double radius = spectral_radius(matrix);
    std::cout << "loop: " << describe_loop(loop) << "\n"
              << "spectral_radius: " << config::format_double(radius) << "\n"
              << "stable: " << (radius < 1.0 ? "true" : "false") << "\n"
              << "eigenvalues: " << format_list(Eigen::VectorXcd(matrix.eigenvalues())) << "\n";
    if (loop.states() == 1 && loop.feedback_delay_samples == 0 && !loop.exact_derivative) {
      const Eigen::VectorXd polynomial = indi_characteristic_polynomial(loop);
      std::cout << "characteristic_polynomial: " << format_list(polynomial) << "\n"
                << "jury_stable: " << (jury_stable(polynomial) ? "true" : "false") << "\n";
    }
  });
}

void register_boundary(CLI::App& analyze) {
  struct Options {
    LoopOptions loop;
    double low = 1e-4;
    double high = 1.0;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command = analyze.add_subcommand(
      "boundary", "the mismatch lambda = G_hat_scale at which the SISO sampled loop turns stable");
  command->footer(
      "Example: indisim analyze boundary --set controller.period_s=0.02 --variant both");
  add_loop_options(*command, options->loop);
  command->add_option("--low", options->low, "lower end of the lambda bracket")
      ->capture_default_str();
  command->add_option("--high", options->high, "upper end of the lambda bracket")
      ->capture_default_str();
  command->callback([options]() {
    const IndiLoopParams loop = load_loop(options->loop);
    if (loop.states() != 1) throw UsageError("boundary: the loop must be SISO");
    std::cout << "loop: " << describe_loop(loop) << "\n";
    try {
      std::cout << "lambda_sampled: "
                << config::format_double(sampled_lambda_boundary(loop, options->low, options->high))
                << "\n";
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
  });
}

void register_map(CLI::App& analyze) {
  struct Options {
    LoopOptions loop;
    PlotOptions plot;
    std::string x;
    std::string y;
    std::string out;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      analyze.add_subcommand("map", "stability map over two parameters (seed 000 Figs. 2-4)");
  command->footer(
      "Example: indisim analyze map --x period_s:0.001:0.1:60:log --y K_x:0.1:100:60:log --out "
      "out/map.csv");
  command
      ->add_option("--x", options->x,
                   "AXIS:FIRST:LAST:N[:log], AXIS one of period_s, F, "
                   "K_x, K_u, G_hat_scale, gamma")
      ->required();
  command->add_option("--y", options->y, "AXIS:FIRST:LAST:N[:log]")->required();
  command->add_option("--out", options->out, "CSV file to write")->required();
  add_loop_options(*command, options->loop);
  add_plot_options(*command, options->plot);
  command->callback([options]() {
    const IndiLoopParams loop = load_loop(options->loop);
    const AxisGrid x = parse_axis(options->x);
    const AxisGrid y = parse_axis(options->y);
    if (x.axis == y.axis) throw UsageError("--x and --y must name different axes");
    StabilityMap map;
    try {
      map = evaluate_stability_map(loop, x, y);
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
    write_csv(options->out, [&map](std::ostream& out) { write_stability_map_csv(map, out); });
    std::size_t stable = 0;
    for (const MapCell& cell : map.cells) stable += cell.stable() ? 1 : 0;
    std::cout << "loop: " << describe_loop(loop) << "\n"
              << "csv: " << options->out << "\n"
              << "cells: " << map.cells.size() << ", stable: " << stable << "\n";
    plot(options->plot, options->out, "Stability map: " + describe_loop(loop));
  });
}

void register_margin(CLI::App& analyze) {
  struct Options {
    double lambda = 1.0;
    double beta = 0.0;
    double tau = 0.01;
    std::optional<double> tau_a;
    std::optional<double> k_p;
    std::string G;
    std::string G_hat;
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      analyze.add_subcommand("margin", "seed 003 time-delay margins and mismatch bounds");
  command->footer("Example: indisim analyze margin --lambda 0.8 --tau 0.02 --tau-a 0.05 --k-p 10");
  command->add_option("--lambda", options->lambda, "mismatch Ghat/G (controller.G_hat_scale)")
      ->capture_default_str();
  command->add_option("--beta", options->beta, "plant pole F, 1/s")->capture_default_str();
  command->add_option("--tau", options->tau, "delay = control period, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--tau-a", options->tau_a, "actuator time constant, s")
      ->check(CLI::PositiveNumber);
  command->add_option("--k-p", options->k_p, "outer-loop P gain, 1/s")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--G", options->G, "plant effectiveness matrix, YAML ([[1,0],[0,2]])");
  command->add_option("--G-hat", options->G_hat, "controller effectiveness matrix, YAML");
  command->callback([options]() {
    const Options& o = *options;
    const DelayMargin margin = proposition1_margin(o.lambda, o.beta);
    std::cout << "proposition1: "
              << (margin.kind == DelayMargin::Kind::unstable            ? "unstable (lambda <= 0.5)"
                  : margin.kind == DelayMargin::Kind::delay_independent ? "delay independent"
                                                                        : "delay dependent")
              << "\n";
    if (margin.kind == DelayMargin::Kind::delay_dependent)
      std::cout << "tau_star_s: " << config::format_double(margin.tau_star_s) << "\n";
    // Exact sampled-data counterpart without actuator dynamics: ideal actuator, F = beta.
    IndiLoopParams ideal;
    ideal.actuator = ActuatorModel::ideal;
    ideal.F(0, 0) = o.beta;
    ideal.period_s = o.tau;
    if (o.k_p) ideal.K_x(0) = *o.k_p;
    ideal.G_hat_scale(0) = o.lambda;
    std::cout << "sampled_ideal_K_x: " << config::format_double(ideal.K_x(0)) << "\n"
              << "sampled_ideal_spectral_radius: "
              << config::format_double(indi_spectral_radius(ideal)) << "\n";
    if (o.tau_a) {
      const double r = o.tau / *o.tau_a;
      std::cout << "r: " << config::format_double(r) << "\n";
      if (o.lambda > 0.0)
        std::cout << "actuator_delay_margin_s: "
                  << config::format_double(*o.tau_a * delay_margin_ratio(o.lambda)) << "\n";
      std::cout << "lambda_star: " << config::format_double(exact_open_loop_bound(r)) << "\n"
                << "lambda1_star: " << config::format_double(pade1_open_loop_bound(r)) << "\n"
                << "lambda2_star: " << config::format_double(pade2_open_loop_bound(r)) << "\n";
    }
    if (o.k_p) {
      if (o.tau_a) {
        try {
          std::cout << "lambda_c_star: "
                    << config::format_double(lambda_c_star(o.tau, *o.tau_a, *o.k_p)) << "\n"
                    << "lambda_c_exact: "
                    << config::format_double(lambda_c_exact(o.tau, *o.tau_a, *o.k_p)) << "\n";
        } catch (const std::invalid_argument& error) {
          throw UsageError(error.what());
        }
      }
      // The exact sampled-data bounds (Fig. 1 loop, F = beta) that the co-simulation follows.
      const auto boundary = [](const IndiLoopParams& loop) -> std::string {
        try {
          return config::format_double(sampled_lambda_boundary(loop, 1e-4, 1.0));
        } catch (const std::invalid_argument&) {
          return "none in [1e-4, 1]";
        }
      };
      std::cout << "lambda_sampled_ideal: " << boundary(ideal) << "\n";
      if (o.tau_a) {
        IndiLoopParams first_order = ideal;
        first_order.actuator = ActuatorModel::first_order;
        first_order.K_u(0) = 1.0 / *o.tau_a;
        std::cout << "lambda_sampled_first_order: " << boundary(first_order) << "\n";
      }
    }
    if (o.G.empty() != o.G_hat.empty()) throw UsageError("--G and --G-hat go together");
    if (!o.G.empty()) {
      try {
        const auto read = [](const std::string& text) {
          const YAML::Node node = YAML::Load(text);
          const std::size_t n = node.size();
          Eigen::MatrixXd m(n, n);
          for (std::size_t i = 0; i < n; ++i) {
            if (node[i].size() != n) throw std::invalid_argument("matrix must be square");
            for (std::size_t j = 0; j < n; ++j) m(i, j) = node[i][j].as<double>();
          }
          return m;
        };
        const Eigen::MatrixXd G = read(o.G);
        const Eigen::MatrixXd G_hat = read(o.G_hat);
        std::cout << "mismatch_eigenvalues: " << format_list(mismatch_eigenvalues(G_hat, G)) << "\n"
                  << "proposition2: "
                  << (proposition2_condition(G_hat, G) ? "satisfied" : "violated") << "\n";
      } catch (const std::exception& error) {
        throw UsageError(std::string("--G/--G-hat: ") + error.what());
      }
    }
  });
}

void register_curves(CLI::App& analyze) {
  struct Options {
    PlotOptions plot;
    std::string figure;
    std::string out;
    int points = 101;
    double r_max = 1.0;
    double tau_max = 0.1;
    double tau_a = 0.05;
    std::vector<double> k_ps{1.0, 5.0, 10.0, 20.0};
  };
  auto options = std::make_shared<Options>();
  CLI::App* command =
      analyze.add_subcommand("curves", "seed 003 Fig. 4 (open-loop) or Fig. 5 (closed-loop)");
  command->footer("Example: indisim analyze curves --figure closed-loop --out out/fig5.csv");
  command->add_option("--figure", options->figure, "open-loop or closed-loop")
      ->required()
      ->check(CLI::IsMember({"open-loop", "closed-loop"}));
  command->add_option("--out", options->out, "CSV file to write")->required();
  command->add_option("--points", options->points, "samples along the abscissa")
      ->capture_default_str()
      ->check(CLI::Range(2, 5000));
  command->add_option("--r-max", options->r_max, "open-loop: largest tau/tau_a")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--tau-max", options->tau_max, "closed-loop: largest tau, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--tau-a", options->tau_a, "closed-loop: actuator time constant, s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  command->add_option("--k-p", options->k_ps, "closed-loop: P gains, 1/s")
      ->capture_default_str()
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  add_plot_options(*command, options->plot);
  command->callback([options]() {
    const Options& o = *options;
    const bool open_loop = o.figure == "open-loop";
    const double last = open_loop ? o.r_max : o.tau_max;
    std::vector<double> abscissa;
    // The bounds need r > 0 and tau > 0: start one step in.
    for (int i = 1; i <= o.points; ++i) abscissa.push_back(last * i / o.points);
    CurveTable table;
    try {
      table = open_loop ? open_loop_bound_curves(abscissa)
                        : closed_loop_bound_curves(abscissa, o.tau_a, o.k_ps);
    } catch (const std::invalid_argument& error) {
      throw UsageError(error.what());
    }
    write_csv(o.out, [&table](std::ostream& out) { write_curves_csv(table, out); });
    std::cout << "csv: " << o.out << "\n";
    plot(o.plot, o.out,
         open_loop ? "Open-loop bound on lambda (seed 003 Fig. 4)"
                   : "Closed-loop bound on lambda, tau_a=" + config::format_double(o.tau_a) +
                         " s (seed 003 Fig. 5)");
  });
}

}  // namespace

void register_analyze_commands(CLI::App& app) {
  CLI::App* analyze = app.add_subcommand("analyze", "stability and time-delay-margin analysis");
  analyze->footer("Example: indisim analyze margin --lambda 0.8 --tau 0.02");
  analyze->require_subcommand(1);
  register_closed_loop(*analyze);
  register_map(*analyze);
  register_margin(*analyze);
  register_boundary(*analyze);
  register_curves(*analyze);
}

}  // namespace indisim::analysis
