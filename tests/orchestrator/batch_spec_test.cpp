// Batch files: run index order, run seeds, distributions and the validation of bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <string>

#include "common/config.hpp"
#include "common/random.hpp"
#include "orchestrator/batch/batch_spec.hpp"

namespace indisim::batch {
namespace {

const std::filesystem::path kStudies = std::filesystem::path(INDISIM_CONFIG_DIR) / "studies";

BatchSpec parse(const std::string& body) {
  return parse_batch("base: ../scenarios/linear_siso.yaml\n" + body, kStudies);
}

std::string value_of(const RunPoint& point, const std::string& key) {
  for (const auto& [k, v] : point.varied) {
    if (k == key) return v;
  }
  return "<absent>";
}

std::string error_path(const std::string& body) {
  try {
    parse(body);
  } catch (const config::ConfigError& error) {
    return error.key_path();
  }
  return "<no error>";
}

// The run index is row-major over the sweep (first key slowest) with the Monte Carlo sample
// fastest.
TEST(BatchSpec, RunIndexIsRowMajorOverTheSweepWithTheSampleFastest) {
  const auto spec = parse(
      "sweep: { controller.K_x: [3, 7], plant.F: [0, 2, 4] }\n"
      "monte_carlo: { samples: 2, vary: { plant.G: { normal: [1.0, 0.1] } } }\n");
  ASSERT_EQ(spec.run_count(), 12u);
  EXPECT_EQ(spec.varied_keys(), (std::vector<std::string>{"controller.K_x", "plant.F", "plant.G"}));
  const std::vector<std::pair<std::string, std::string>> expected{
      {"3", "0"}, {"3", "0"}, {"3", "2"}, {"3", "2"}, {"3", "4"}, {"3", "4"},
      {"7", "0"}, {"7", "0"}, {"7", "2"}, {"7", "2"}, {"7", "4"}, {"7", "4"}};
  for (std::uint64_t i = 0; i < 12; ++i) {
    const auto point = spec.point(i);
    EXPECT_EQ(value_of(point, "controller.K_x"), expected[i].first) << "run " << i;
    EXPECT_EQ(value_of(point, "plant.F"), expected[i].second) << "run " << i;
    EXPECT_EQ(point.sweep_point, i / 2);
  }
  // The two samples of one sweep point draw different values (their seeds differ).
  EXPECT_NE(value_of(spec.point(0), "plant.G"), value_of(spec.point(1), "plant.G"));
}

// The run seed is mix64(mix64(batch seed) ^ index) >> 12: distinct per index, inside the scenario's
// seed range.
TEST(BatchSpec, RunSeedIsTheDocumentedHashOfBatchSeedAndIndex) {
  const auto spec = parse("seed: 42\nmonte_carlo: { samples: 1000 }\n");
  std::set<std::uint64_t> seen;
  for (std::uint64_t i = 0; i < 1000; ++i) {
    const std::uint64_t seed = spec.point(i).seed;
    EXPECT_EQ(seed, mix64(mix64(42) ^ i) >> 12);
    EXPECT_LT(seed, 9'000'000'000'000'000ull);
    seen.insert(seed);
  }
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_NE(run_seed(1, 0), run_seed(2, 0));
}

// Overrides apply `set`, then the sweep, then Monte Carlo; the command line repeats them with the
// seed.
TEST(BatchSpec, CommandLineRepeatsEveryOverrideAndTheSeed) {
  const auto spec = parse("set: { duration_s: 2 }\nsweep: { plant.F: [[[0, 1], [-2, -3]]] }\n");
  const auto point = spec.point(0);
  EXPECT_EQ(point.overrides,
            (std::vector<std::string>{"duration_s=2", "plant.F=[[0, 1], [-2, -3]]"}));
  const std::string line = run_command_line(spec, point);
  EXPECT_EQ(line, "indisim run " + spec.base.string() +
                      " --set duration_s=2 --set 'plant.F=[[0, 1], [-2, -3]]' --seed " +
                      std::to_string(point.seed));
}

// Each distribution has the moments its parameters define (tolerance: 5 standard errors over 4000
// runs).
TEST(BatchSpec, DistributionsHaveTheMomentsTheirParametersDefine) {
  const auto spec = parse(
      "monte_carlo:\n  samples: 4000\n  vary:\n"
      "    a: { uniform: [2.0, 4.0] }\n    b: { normal: [1.0, 0.5] }\n"
      "    c: { lognormal: [0.0, 0.25] }\n    d: { choice: [x, y, z, w] }\n");
  const double n = 4000;
  double sum_a = 0, min_a = 1e9, max_a = -1e9, sum_b = 0, sum_b2 = 0, sum_ln_c = 0;
  std::map<std::string, int> d_count;
  for (std::uint64_t i = 0; i < 4000; ++i) {
    const auto point = spec.point(i);
    const double a = std::stod(value_of(point, "a")), b = std::stod(value_of(point, "b"));
    const double c = std::stod(value_of(point, "c"));
    sum_a += a;
    min_a = std::min(min_a, a);
    max_a = std::max(max_a, a);
    sum_b += b;
    sum_b2 += b * b;
    sum_ln_c += std::log(c);
    ++d_count[value_of(point, "d")];
  }
  EXPECT_GE(min_a, 2.0);
  EXPECT_LE(max_a, 4.0);
  EXPECT_NEAR(sum_a / n, 3.0, 5 * (2.0 / std::sqrt(12.0)) / std::sqrt(n));
  EXPECT_NEAR(sum_b / n, 1.0, 5 * 0.5 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum_b2 / n - (sum_b / n) * (sum_b / n)), 0.5, 5 * 0.5 / std::sqrt(2 * n));
  EXPECT_NEAR(sum_ln_c / n, 0.0, 5 * 0.25 / std::sqrt(n));
  ASSERT_EQ(d_count.size(), 4u);
  for (const auto& [value, count] : d_count)
    EXPECT_NEAR(count, 1000, 5 * std::sqrt(4000 * 0.25 * 0.75)) << value;
}

// Standard normal density and distribution function, for the closed-form moments below.
double phi(double x) {
  return std::exp(-0.5 * x * x) / std::sqrt(2 * std::numbers::pi);
}
double Phi(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

// truncated_normal: [mean, std, lo, hi] draws stay inside [lo, hi] and have the mean and standard
// deviation of the normal truncated to that interval (Johnson, Kotz & Balakrishnan, Continuous
// Univariate Distributions vol. 1, sec. 10.1): with a = (lo - mean)/std, b = (hi - mean)/std and
// Z = Phi(b) - Phi(a), E = mean + std (phi(a) - phi(b))/Z and
// Var = std^2 [1 + (a phi(a) - b phi(b))/Z - ((phi(a) - phi(b))/Z)^2]. The tolerances are five
// standard errors of N samples (the truncated law's kurtosis is below the normal's 3, so the
// standard deviation's error is below std_t/sqrt(2N)).
TEST(BatchSpec, TruncatedNormalHasTheClosedFormTruncatedMoments) {
  const double mean = 1.0, std_dev = 0.5, lo = 0.6, hi = 2.5;
  const std::uint64_t n = 20000;
  const auto spec = parse(
      "monte_carlo:\n  samples: 20000\n  vary:\n    plant.G: { truncated_normal: [1.0, 0.5, "
      "0.6, 2.5] }\n");
  double sum = 0, sum2 = 0, least = 1e9, most = -1e9;
  for (std::uint64_t i = 0; i < n; ++i) {
    const double x = std::stod(value_of(spec.point(i), "plant.G"));
    sum += x;
    sum2 += x * x;
    least = std::min(least, x);
    most = std::max(most, x);
  }
  const double a = (lo - mean) / std_dev, b = (hi - mean) / std_dev, z = Phi(b) - Phi(a);
  const double shift = (phi(a) - phi(b)) / z;
  const double expected_mean = mean + std_dev * shift;
  const double expected_std =
      std_dev * std::sqrt(1 + (a * phi(a) - b * phi(b)) / z - shift * shift);
  const double sample_mean = sum / static_cast<double>(n);
  const double sample_std = std::sqrt(sum2 / static_cast<double>(n) - sample_mean * sample_mean);
  EXPECT_GE(least, lo);
  EXPECT_LE(most, hi);
  const double root_n = std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(sample_mean, expected_mean, 5 * expected_std / root_n);
  EXPECT_NEAR(sample_std, expected_std, 5 * expected_std / (std::sqrt(2.0) * root_n));
  // The truncation matters at this tolerance: the untruncated moments would fail the checks.
  EXPECT_GT(std::abs(expected_mean - mean), 10 * expected_std / root_n);
  EXPECT_GT(std::abs(expected_std - std_dev), 10 * expected_std / root_n);
}

// A run's draws depend on its seed alone, so re-expanding the batch (a resume) gives the same
// values.
TEST(BatchSpec, DrawsAreAPureFunctionOfTheRunSeed) {
  const std::string body =
      "monte_carlo: { samples: 5, vary: { plant.G: { uniform: [0.5, 1.5] } } }\n";
  const auto first = parse(body), second = parse(body);
  for (std::uint64_t i = 0; i < 5; ++i) EXPECT_EQ(first.point(i).varied, second.point(i).varied);
  const auto other_seed = parse("seed: 2\n" + body);
  EXPECT_NE(first.point(0).varied, other_seed.point(0).varied);
}

// A misspelt distribution gets the distribution it resembles and the list of all five.
TEST(BatchSpec, MisspeltDistributionGetsASuggestion) {
  try {
    parse("monte_carlo: { vary: { plant.G: { nromal: [1, 2] } } }\n");
    ADD_FAILURE() << "accepted";
  } catch (const config::ConfigError& error) {
    EXPECT_NE(std::string(error.what())
                  .find("did you mean 'normal'? Valid: uniform, normal, "
                        "lognormal, truncated_normal, choice"),
              std::string::npos)
        << error.what();
  }
}

// Bad batch files are rejected with the key path of the problem.
TEST(BatchSpec, BadFilesNameTheKeyPath) {
  EXPECT_EQ(error_path("bogus: 1\n"), "bogus");
  EXPECT_EQ(error_path("sweep: { plant.F: [] }\n"), "sweep.plant.F");
  EXPECT_EQ(error_path("sweep: { plant.F: 3 }\n"), "sweep.plant.F");
  EXPECT_EQ(error_path("monte_carlo: { samples: 0 }\n"), "monte_carlo.samples");
  EXPECT_EQ(error_path("monte_carlo: { vary: { plant.G: { uniform: [2, 1] } } }\n"),
            "monte_carlo.vary.plant.G.uniform");
  EXPECT_EQ(error_path("monte_carlo: { vary: { plant.G: { normal: [1, 0] } } }\n"),
            "monte_carlo.vary.plant.G.normal[1]");
  EXPECT_EQ(error_path("monte_carlo: { vary: { plant.G: { lognormal: [0, -1] } } }\n"),
            "monte_carlo.vary.plant.G.lognormal[1]");
  EXPECT_EQ(error_path("monte_carlo: { vary: { plant.G: { normal: [1] } } }\n"),
            "monte_carlo.vary.plant.G.normal");
  EXPECT_EQ(error_path("monte_carlo: { vary: { plant.G: { choice: [] } } }\n"),
            "monte_carlo.vary.plant.G.choice");
  EXPECT_EQ(error_path("monte_carlo: { vary: { plant.G: { poisson: [1, 2] } } }\n"),
            "monte_carlo.vary.plant.G.poisson");
  EXPECT_EQ(
      error_path("monte_carlo: { vary: { plant.G: { truncated_normal: [1, 0.1, 2, 1] } } }\n"),
      "monte_carlo.vary.plant.G.truncated_normal");
  EXPECT_EQ(error_path("monte_carlo: { vary: { plant.G: { truncated_normal: [1, 0, 0, 2] } } }\n"),
            "monte_carlo.vary.plant.G.truncated_normal[1]");
  EXPECT_EQ(error_path("monte_carlo: { vary: { plant.G: { truncated_normal: [1, 0.1, 0] } } }\n"),
            "monte_carlo.vary.plant.G.truncated_normal");
  // [5, 6] is 40 to 50 standard deviations above the mean: too little probability to draw from.
  EXPECT_EQ(
      error_path("monte_carlo: { vary: { plant.G: { truncated_normal: [1, 0.1, 5, 6] } } }\n"),
      "monte_carlo.vary.plant.G.truncated_normal");
  EXPECT_EQ(error_path("seed: -1\n"), "seed");
  EXPECT_EQ(error_path("set: { plant.F: 1 }\nsweep: { plant.F: [1, 2] }\n"), "plant.F");
  EXPECT_THROW(parse_batch("base: no_such_file.yaml\n", kStudies), config::ConfigError);
  // A name longer than NAME_MAX (255 bytes on Linux) cannot even be looked up.
  EXPECT_THROW(parse_batch("base: " + std::string(300, 'b') + ".yaml\n", kStudies),
               config::ConfigError);
}

// More than 1e9 runs is refused naming the key that crossed the bound, also where the product of
// the axes (1000^7 = 1e21) would wrap around a 64-bit count.
TEST(BatchSpec, MoreThanABillionRunsIsRejected) {
  std::string axis = "[0";
  for (int i = 1; i < 1000; ++i) axis += "," + std::to_string(i);
  axis += "]";
  std::string sweep = "sweep: {";
  for (const char* key : {"a", "b", "c", "d", "e", "f", "g"})
    sweep += std::string(key) + ": " + axis + (key[0] == 'g' ? "}\n" : ", ");
  EXPECT_EQ(error_path(sweep), "sweep.d");
  EXPECT_EQ(error_path("sweep: { a: " + axis + " }\nmonte_carlo: { samples: 2000000 }\n"),
            "monte_carlo.samples");
  EXPECT_EQ(parse("sweep: { a: " + axis + " }\nmonte_carlo: { samples: 1000000 }\n").run_count(),
            1000000000u);
}

}  // namespace
}  // namespace indisim::batch
