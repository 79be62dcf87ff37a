// An indisim controller plug-in: the discrete INDI law of seed 000 for the single-input
// single-output linear test system (van 't Veld, van Kampen & Chu, "Stability and Robustness
// Analysis and Improvements for Incremental Nonlinear Dynamic Inversion Control", section III).
//
//   ν_k = K_x (x_ref(t_k) − x(t_k))       seed 000 eq. (15), the proportional outer loop
//   u_k = u_0 + Ĝ⁻¹ (ν_k − ẋ_0)           seed 000 eq. (11), the incremental inversion
//
// with the semantics of seed 000 Fig. 1: at the control instant t_k the latest measurements are the
// state x(t_k) and the actuator position u(t_k); ẋ_0 is the backward difference
// (x(t_k) − x(t_k−1))/T; u_k is held until t_k+1. The two dashed unit delays of Fig. 1 (the four
// variants of Fig. 3) are options: actuator_unit_delay takes u_0 = u(t_k−1), derivative_unit_delay
// takes ẋ_0 = (x(t_k−1) − x(t_k−2))/T. At the first step x(t_−1) = x(t_−2) = x(t_0) and
// u(t_−1) = u(t_0).
//
// Everything a plug-in has is in the four parts below: a parameter struct, its loader (reads and
// checks the keys of the controller block), the checks against the run, the controller itself, and
// one INDISIM_CONTROLLER_PLUGIN line that exports them. The code sits in an anonymous namespace:
// only the registration leaves the library.
#include <indisim/controller/plugin.hpp>

#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>

namespace {

using indisim::config::ParamReader;
using indisim::config::Spec;
using indisim::controller::Controller;
using indisim::controller::ControllerContext;
using indisim::controller::ControllerDescriptor;
using indisim::controller::ControllerInput;

// 1. The parameters, with their defaults (seed 000 Fig. 2: K_x = 7 1/s).
struct Params {
  double K_x = 7.0;          // 1/s, outer-loop gain
  double G_hat = 1.0;        // 1/s, the controller's own estimate Ĝ of the control effectiveness
  double G_hat_scale = 1.0;  // multiplies Ĝ (seed 003's λ; seed 000's γ = G/(G+ΔG) is its inverse)
  bool actuator_unit_delay = false;
  bool derivative_unit_delay = false;
};

// 2. The loader: every key of the block, with unit and range. A key of the block that no loader
// reads is an error naming its path, so a typo never passes silently.
Params load(const ParamReader& block) {
  Params p;
  p.K_x = block.real("K_x", "outer-loop gain K_x of ν = K_x (x_ref − x) (seed 000 eq. (15)), 1/s",
                     p.K_x, Spec{.unit = "1/s", .min = -1e6, .max = 1e6});
  p.G_hat = block.real(
      "G_hat", "the controller's own control-effectiveness estimate Ĝ (seed 000 eq. (11)), 1/s",
      p.G_hat, Spec{.unit = "1/s", .min = -1e9, .max = 1e9});
  p.G_hat_scale = block.real(
      "G_hat_scale", "multiplies Ĝ (seed 003's λ; seed 000's γ is its inverse), dimensionless",
      p.G_hat_scale, Spec{.min = -1e6, .max = 1e6});
  if (std::fabs(p.G_hat * p.G_hat_scale) < 1e-4) {
    block.fail("G_hat", "G_hat * G_hat_scale must be at least 1e-4 in magnitude (it is inverted)");
  }
  p.actuator_unit_delay =
      block.flag("actuator_unit_delay",
                 "u_0 = u(t_k−1) instead of u(t_k): the dashed unit delay of seed 000 Fig. 1",
                 p.actuator_unit_delay);
  p.derivative_unit_delay =
      block.flag("derivative_unit_delay",
                 "ẋ_0 = (x(t_k−1) − x(t_k−2))/T instead of (x(t_k) − x(t_k−1))/T (seed 000 Fig. 3)",
                 p.derivative_unit_delay);
  return p;
}

// 3. The checks against the run: this law flies one state x with one actuator u, and needs both
// measured. Thrown before anything starts; the message is reported with the block's path.
void validate(const Params&, const ControllerContext& context) {
  if (context.actuators.size() != 1 || context.actuators[0].name != "u" ||
      !context.measured.find("x") || !context.measured.find("u")) {
    throw std::invalid_argument(
        "seed000_indi flies one state x with one actuator u, both measured");
  }
}

// 4. The controller. step() runs once per control instant and must not allocate.
class Seed000Indi final : public Controller {
 public:
  Seed000Indi(const Params& params, const ControllerContext& context)
      : params_(params),
        period_s_(indisim::ns_to_seconds(context.period)),
        x_index_(*context.measured.find("x")),
        u_index_(*context.measured.find("u")),
        reference_index_(context.references.find("x")),
        inverse_G_hat_(1.0 / (params.G_hat_scale * params.G_hat)) {}

  void step(const ControllerInput& input, std::span<double> command) override {
    const double x = input.measured[x_index_];
    const double u = input.measured[u_index_];
    if (!started_) {  // no past yet: x(t_−1) = x(t_−2) = x(t_0), u(t_−1) = u(t_0)
      x_1_ = x_2_ = x;
      u_1_ = u;
      started_ = true;
    }
    // Without a reference for x, x_ref = x: no feedback.
    const double x_ref = reference_index_ ? input.reference[*reference_index_] : x;
    const double nu = params_.K_x * (x_ref - x);  // seed 000 eq. (15)
    const double x_dot_0 =
        params_.derivative_unit_delay ? (x_1_ - x_2_) / period_s_ : (x - x_1_) / period_s_;
    const double u_0 = params_.actuator_unit_delay ? u_1_ : u;
    command[0] = u_0 + inverse_G_hat_ * (nu - x_dot_0);  // seed 000 eq. (11)
    x_2_ = x_1_;
    x_1_ = x;
    u_1_ = u;
  }

 private:
  Params params_;
  double period_s_;                             // s, the control period T
  std::size_t x_index_, u_index_;               // in the measurement frame
  std::optional<std::size_t> reference_index_;  // of x among the references
  double inverse_G_hat_;                        // Ĝ⁻¹, computed once
  bool started_ = false;
  double x_1_ = 0, x_2_ = 0, u_1_ = 0;  // x(t_k−1), x(t_k−2), u(t_k−1)
};

}  // namespace

// The registration: the type's name, the plant.model it controls (indisim refuses it on another
// vehicle), its loader, its checks and its factory.
INDISIM_CONTROLLER_PLUGIN(ControllerDescriptor<Params>{
    .type = "seed000_indi",
    .plant_model = "linear",
    .load = load,
    .validate = validate,
    .make = [](const Params& params, const ControllerContext& context)
        -> std::unique_ptr<Controller> { return std::make_unique<Seed000Indi>(params, context); }});
