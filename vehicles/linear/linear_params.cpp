#include "vehicles/linear/linear_params.hpp"

#include <algorithm>
#include <string>

#include "vehicles/vehicle_catalogue.hpp"

namespace indisim::vehicles::linear {
namespace {

SignalLayout indexed_signals(const char* base, int count) {
  if (count == 1) return SignalLayout({SignalInfo{base, ""}});
  SignalLayout out;
  for (int i = 1; i <= count; ++i) out.add(SignalInfo{base + std::to_string(i), ""});
  return out;
}

// `base` alone, or `base` followed by digits only.
bool is_indexed(std::string_view name, char base) {
  if (name.empty() || name[0] != base) return false;
  return std::all_of(name.begin() + 1, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

LinearParams load_linear_params(const config::ParamReader& plant) {
  LinearParams p;
  p.F = plant.matrix("F", "state matrix F of ẋ = F x + G u (seed 000 eq. (1)), 1/s", p.F, -1, -1,
                     config::Spec{.unit = "1/s", .min = -1e6, .max = 1e6});
  if (p.F.rows() != p.F.cols()) plant.fail("F", "must be square");
  const int n_x = static_cast<int>(p.F.rows());
  p.G = plant.matrix("G", "control effectiveness matrix G of ẋ = F x + G u (seed 000 eq. (1)), 1/s",
                     Eigen::MatrixXd::Ones(n_x, 1), n_x, -1,
                     config::Spec{.unit = "1/s", .min = -1e6, .max = 1e6});
  const int n_u = static_cast<int>(p.G.cols());
  p.x0 = plant.vector("x0", "initial state x(0)", Eigen::VectorXd::Zero(n_x), n_x,
                      config::Spec{.min = -1e6, .max = 1e6});
  p.u0 = plant.vector("u0", "initial actuator position u(0)", Eigen::VectorXd::Zero(n_u), n_u,
                      config::Spec{.min = -1e6, .max = 1e6});
  const auto actuator = plant.child("actuator");
  p.ideal_actuator =
      actuator.text("model", "actuator model: first-order lag or ideal (the command acts at once)",
                    "first_order", {"first_order", "ideal"}) == "ideal";
  p.K_u = actuator.vector(
      "K_u", "actuator bandwidth K_u of u̇ = K_u (u_cmd − u), scalar or per actuator, 1/s",
      Eigen::VectorXd::Constant(n_u, 13.0), n_u,
      config::Spec{.unit = "1/s", .min = 0.1, .max = 1e6});
  p.x_max = plant.child("envelope")
                .real("x_max", "envelope: largest admissible |x_i|, in the state's unit", p.x_max,
                      config::Spec{.min = 0, .min_open = true});
  return p;
}

SignalLayout state_signals(int n_x) {
  return indexed_signals("x", n_x);
}

SignalLayout actuator_signals(int n_u) {
  return indexed_signals("u", n_u);
}

bool is_state_signal(std::string_view name) {
  return is_indexed(name, 'x');
}

bool is_linear_signal(std::string_view name) {
  return is_indexed(name, 'x') || is_indexed(name, 'u');
}

Vehicle vehicle() {
  return {"linear", is_linear_signal};
}

}  // namespace indisim::vehicles::linear
