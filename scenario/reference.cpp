#include "scenario/reference.hpp"

#include <cmath>
#include <numbers>
#include <set>

#include "common/names.hpp"

namespace indisim::scenario {
namespace {

ReferenceShape load_shape(const config::ParamReader& block) {
  ReferenceShape s;
  const std::string kind =
      block.text("type", "shape of the reference signal", "step",
                 {"constant", "step", "doublet", "multistep_3211", "smooth_doublet", "setpoints"});
  // Keys of the other shapes are ignored with a warning (an error with --set), like any variant's
  // keys.
  static const std::set<std::string> kShapeKeys = {
      "value",          "initial", "t_step_s", "t_start_s",      "half_width_s",
      "amplitude",      "unit_s",  "repeats",  "gap_s",          "rise_s",
      "alternate_sign", "times_s", "values",   "time_constant_s"};
  block.context().tolerate(block.path(), kShapeKeys, block.key_path("type") + " " + kind);
  const config::Spec time{.unit = "s", .min = 0};
  const config::Spec positive_time{.unit = "s", .min = 0, .min_open = true};
  if (kind == "constant") {
    s.kind = ReferenceShape::Kind::constant;
    s.value = block.real("value", "value of the constant reference, in the signal's unit", 0.0);
  } else if (kind == "step") {
    s.kind = ReferenceShape::Kind::step;
    s.initial =
        block.real("initial", "value of the step before t_step_s, in the signal's unit", 0.0);
    s.value = block.real("value", "value of the step from t_step_s on, in the signal's unit", 1.0);
    s.t_start_s = block.real("t_step_s", "time of the step, s", 0.0, time);
  } else if (kind == "doublet" || kind == "smooth_doublet") {
    s.kind =
        kind == "doublet" ? ReferenceShape::Kind::doublet : ReferenceShape::Kind::smooth_doublet;
    s.t_start_s = block.real("t_start_s", "start time t₀ of the manoeuvre, s", 1.0, time);
    s.half_width_s =
        block.real("half_width_s", "duration w of each half of the doublet, s", 1.0, positive_time);
    s.amplitude =
        block.real("amplitude", "amplitude A of the manoeuvre, in the signal's unit", 1.0);
    if (s.kind == ReferenceShape::Kind::smooth_doublet) {
      s.rise_s = block.real("rise_s", "duration of the cosine-ramp edges of the smooth doublet, s",
                            0.2, positive_time);
      if (2 * s.rise_s > s.half_width_s)
        block.fail("rise_s", "must be at most half of half_width_s");
    }
    s.repeats = static_cast<int>(block.integer("repeats", "number of times the manoeuvre is flown",
                                               1, config::Spec{.min = 1, .max = 1000}));
    s.gap_s = block.real("gap_s", "pause between repeats of the manoeuvre, s", 0.0, time);
    s.alternate_sign = block.flag("alternate_sign",
                                  "each repeat flies the manoeuvre with the opposite sign", false);
  } else if (kind == "setpoints") {
    s.kind = ReferenceShape::Kind::setpoints;
    s.initial =
        block.real("initial", "value before the first set point, in the signal's unit", 0.0);
    const Eigen::VectorXd times =
        block.vector("times_s", "set-point times t_j, ascending, s", Eigen::VectorXd(0), -1, time);
    const Eigen::VectorXd values =
        block.vector("values", "set-point values v_j (as many as times_s), in the signal's unit",
                     Eigen::VectorXd(0), -1);
    if (times.size() == 0) block.fail("times_s", "a list of set-point times is required");
    if (values.size() != times.size()) block.fail("values", "needs one value per entry of times_s");
    for (Eigen::Index j = 1; j < times.size(); ++j) {
      if (!(times[j] > times[j - 1])) block.fail("times_s", "times must increase");
    }
    s.times_s.assign(times.data(), times.data() + times.size());
    s.values.assign(values.data(), values.data() + values.size());
    s.time_constant_s = block.real(
        "time_constant_s",
        "time constant τ of the first-order filter that smooths the set points (0: none), s", 0.0,
        time);
  } else {
    s.kind = ReferenceShape::Kind::multistep_3211;
    s.t_start_s = block.real("t_start_s", "start time t₀ of the manoeuvre, s", 1.0, time);
    s.unit_s = block.real("unit_s", "time unit Δt of the 3-2-1-1 multistep, s", 1.0, positive_time);
    s.amplitude =
        block.real("amplitude", "amplitude A of the manoeuvre, in the signal's unit", 1.0);
    s.repeats = static_cast<int>(block.integer("repeats", "number of times the manoeuvre is flown",
                                               1, config::Spec{.min = 1, .max = 1000}));
    s.gap_s = block.real("gap_s", "pause between repeats of the manoeuvre, s", 0.0, time);
  }
  s.relative_to_initial = block.flag(
      "relative_to_initial", "adds the signal's trimmed value at t = 0 to the reference", false);
  return s;
}

// A cosine ramp from 0 to 1 over [0, rise].
double smooth_edge(double t, double rise) {
  if (t <= 0) return 0;
  if (t >= rise) return 1;
  return 0.5 - 0.5 * std::cos(std::numbers::pi * t / rise);
}

}  // namespace

double ReferenceShape::value_at(double t) const {
  switch (kind) {
    case Kind::constant:
      return value;
    case Kind::step:
      return t >= t_start_s ? value : initial;
    case Kind::doublet:
    case Kind::smooth_doublet: {
      const double cycle = 2 * half_width_s + gap_s;
      const double elapsed = t - t_start_s;
      if (elapsed < 0 || elapsed >= repeats * cycle) return 0;
      const double index = std::floor(elapsed / cycle);
      const double local = elapsed - index * cycle;
      const double sign = alternate_sign && std::fmod(index, 2.0) == 1.0 ? -1.0 : 1.0;
      const double w = half_width_s;
      if (kind == Kind::doublet) {
        if (local >= 2 * w) return 0;
        return sign * (local < w ? amplitude : -amplitude);
      }
      // Up edge at 0, down-through-zero edge centred at w, up edge back to zero at 2w.
      return sign * amplitude *
             (smooth_edge(local, rise_s) - 2 * smooth_edge(local - w + rise_s, 2 * rise_s) +
              smooth_edge(local - 2 * w + rise_s, rise_s));
    }
    case Kind::multistep_3211: {
      const double period = 7 * unit_s + gap_s;
      const double local = t - t_start_s;
      if (local < 0 || local >= repeats * period) return 0;
      const double in_cycle = std::fmod(local, period) / unit_s;
      if (in_cycle < 3) return amplitude;
      if (in_cycle < 5) return -amplitude;
      if (in_cycle < 6) return amplitude;
      if (in_cycle < 7) return -amplitude;
      return 0;
    }
    case Kind::setpoints: {
      double out = initial;
      double previous = initial;
      for (std::size_t j = 0; j < times_s.size() && t >= times_s[j]; ++j) {
        const double response =
            time_constant_s > 0 ? 1.0 - std::exp(-(t - times_s[j]) / time_constant_s) : 1.0;
        out += (values[j] - previous) * response;
        previous = values[j];
      }
      return out;
    }
  }
  return 0;
}

ReferenceGenerator::ReferenceGenerator(const config::ParamReader& block, const SignalLayout& truth,
                                       std::span<const double> initial_truth) {
  static const std::vector<std::string> kSingleFormKeys = {"signal",
                                                           "type",
                                                           "value",
                                                           "initial",
                                                           "t_step_s",
                                                           "t_start_s",
                                                           "half_width_s",
                                                           "amplitude",
                                                           "unit_s",
                                                           "repeats",
                                                           "gap_s",
                                                           "rise_s",
                                                           "relative_to_initial",
                                                           "alternate_sign",
                                                           "times_s",
                                                           "values",
                                                           "time_constant_s"};
  bool single = block.keys().empty();
  for (const auto& key : block.keys()) {
    for (const auto& single_key : kSingleFormKeys) single = single || key == single_key;
  }
  auto add = [&](const std::string& name, const config::ParamReader& shape_block,
                 const std::string& key_for_errors) {
    const auto index = truth.find(name);
    if (!index)
      shape_block.fail(key_for_errors, "'" + name + "' is not a truth signal of this model" +
                                           suggestion(name, truth.names()));
    signals_.add(truth[*index]);
    shapes_.push_back(load_shape(shape_block));
    offsets_.push_back(shapes_.back().relative_to_initial ? initial_truth[*index] : 0.0);
  };
  if (single) {
    const std::string name =
        block.text("signal", "the truth signal this reference is for (single-signal form)",
                   truth.size() ? truth[0].name : "x");
    add(name, block, "signal");
    return;
  }
  for (const auto& name : block.keys()) add(name, block.child(name), "type");
}

void ReferenceGenerator::evaluate(Nanoseconds t, std::span<double> out) const {
  const double t_s = ns_to_seconds(t);
  for (std::size_t i = 0; i < shapes_.size(); ++i) out[i] = offsets_[i] + shapes_[i].value_at(t_s);
}

}  // namespace indisim::scenario
