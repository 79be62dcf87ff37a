#include "vehicles/bebop2/bebop2_params.hpp"

#include "vehicles/vehicle_catalogue.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace indisim::vehicles::bebop2 {
namespace {

const config::Spec kPositive{.min = 0, .min_open = true};

template <std::size_t N>
std::array<double, N> load_array(const config::ParamReader& block, std::string_view key,
                                 std::string_view description,
                                 const std::array<double, N>& fallback, config::Spec spec) {
  const Eigen::VectorXd value =
      block.vector(key, description, Eigen::Map<const Eigen::VectorXd>(fallback.data(), N),
                   static_cast<int>(N), spec);
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = value(static_cast<Eigen::Index>(i));
  return out;
}

Bebop2Motor load_motor(const config::ParamReader& block) {
  Bebop2Motor m;
  m.time_constant_s =
      block.real("time_constant_s", "time constant of the first-order motor dynamics, s",
                 m.time_constant_s, {.unit = "s", .min = 0, .min_open = true});
  m.omega_min = block.real("omega_min_rad_s", "lowest rotor speed, rad/s", m.omega_min,
                           {.unit = "rad/s", .min = 0});
  m.omega_max = block.real("omega_max_rad_s", "highest rotor speed, rad/s", m.omega_max,
                           {.unit = "rad/s", .min = m.omega_min, .min_open = true});
  m.acceleration_max =
      block.real("acceleration_max_rad_s2", "largest rotor acceleration (symmetric), rad/s^2",
                 m.acceleration_max, {.unit = "rad/s^2", .min = 0, .min_open = true});
  return m;
}

Bebop2Aerodynamics load_aero(const config::ParamReader& block) {
  Bebop2Aerodynamics a;
  a.enabled = block.flag(
      "enabled", "adds the aerodynamic forces and moments F_a, M_a of seed 001 eqs. (5)-(6)",
      a.enabled);
  a.model = block.text("model",
                       "aerodynamic model: simple (seed 001 with Sun & de Visser's in-plane forces "
                       "and drag) or sun_de_visser (their identified model)",
                       "simple", {"simple", "sun_de_visser"}) == "sun_de_visser"
                ? Bebop2Aerodynamics::Model::sun_de_visser
                : Bebop2Aerodynamics::Model::simple;
  a.k4 = block.real(
      "k4",
      "rotor in-plane force coefficient along the airflow (Sun & de Visser), N/((m/s)(rad/s))",
      a.k4, {.unit = "N/((m/s)(rad/s))"});
  a.k5 = block.real("k5", "rotor in-plane force coefficient across the airflow, N/((m/s)(rad/s))",
                    a.k5, {.unit = "N/((m/s)(rad/s))"});
  a.k6 = block.real(
      "k6", "rotor hub moment coefficient about the axis across the flow, N m/((m/s)(rad/s))", a.k6,
      {.unit = "N m/((m/s)(rad/s))"});
  a.k7 = block.real("k7",
                    "rotor hub moment coefficient about the axis of the flow, N m/((m/s)(rad/s))",
                    a.k7, {.unit = "N m/((m/s)(rad/s))"});
  a.k2 = load_array(block, "k2", "airframe drag coefficients along x_B [2], dimensionless", a.k2,
                    {.unit = "-"});
  a.k3 = load_array(block, "k3", "airframe drag coefficients along y_B [2], dimensionless", a.k3,
                    {.unit = "-"});
  a.rotational_damping =
      load_array(block, "rotational_damping_N_m_s2",
                 "rotational damping −sign(Ω) k Ω² per axis p q r (simple model), N m s^2",
                 a.rotational_damping, {.unit = "N m s^2", .min = 0});
  a.rotor_radius = block.real("rotor_radius_m", "rotor radius (sun_de_visser model), m",
                              a.rotor_radius, {.unit = "m", .min = 0, .min_open = true});
  a.thrust_polynomial = load_array(block, "thrust_polynomial",
                                   "thrust coefficient C_T over [1, μ, ..., μ a⁴] (16 terms; μ "
                                   "advance ratio, a incidence; sun_de_visser), dimensionless",
                                   a.thrust_polynomial, {.unit = "-"});
  a.torque_polynomial = load_array(block, "torque_polynomial",
                                   "torque coefficient C_Q over the same 16 terms as "
                                   "thrust_polynomial (sun_de_visser), dimensionless",
                                   a.torque_polynomial, {.unit = "-"});
  a.k1 = load_array(block, "k1",
                    "airframe force coefficients along −z_B [2] (sun_de_visser), dimensionless",
                    a.k1, {.unit = "-"});
  a.k8 = load_array(block, "k8",
                    "airframe roll-moment coefficients [6] (sun_de_visser), dimensionless", a.k8,
                    {.unit = "-"});
  a.k9 = load_array(block, "k9",
                    "airframe pitch-moment coefficients [6] (sun_de_visser), dimensionless", a.k9,
                    {.unit = "-"});
  a.k10 = load_array(block, "k10",
                     "airframe yaw-moment coefficients [6] (sun_de_visser), dimensionless", a.k10,
                     {.unit = "-"});
  return a;
}

Bebop2Vehicle load_vehicle(const config::ParamReader& block) {
  Bebop2Vehicle v;
  v.mass = block.real("mass_kg", "vehicle mass m_v (seed 001 Table I), kg", v.mass,
                      {.unit = "kg", .min = 0, .min_open = true});
  v.inertia = block.vector("inertia_kg_m2", "moments of inertia [Ix, Iy, Iz] (Table I), kg m^2",
                           v.inertia, 3, {.unit = "kg m^2", .min = 0, .min_open = true});
  v.rotor_inertia =
      block.real("rotor_inertia_kg_m2", "rotor moment of inertia I_p (Table I), kg m^2",
                 v.rotor_inertia, {.unit = "kg m^2", .min = 0});
  v.thrust_coefficient = block.real(
      "thrust_coefficient_N_s2", "thrust coefficient κ, thrust per (rad/s)² (Table I), N s^2",
      v.thrust_coefficient, {.unit = "N s^2", .min = 0, .min_open = true});
  v.arm = block.real("arm_m", "arm length b (Table I), m", v.arm,
                     {.unit = "m", .min = 0, .min_open = true});
  // Seed 001 after eq. (6): beta in (0, pi/2) for a quadrotor.
  v.arm_angle =
      kDegree *
      block.real("arm_angle_deg", "arm angle β from the body x axis (Table I), deg",
                 v.arm_angle / kDegree,
                 {.unit = "deg", .min = 0, .max = 90, .min_open = true, .max_open = true});
  v.yaw_damping = block.real("yaw_damping_N_m_s", "yaw damping γ (Table I), N m s", v.yaw_damping,
                             {.unit = "N m s", .min = 0});
  v.drag_thrust_ratio =
      block.real("drag_thrust_ratio_m", "rotor drag-torque-to-thrust ratio σ (Table I), m",
                 v.drag_thrust_ratio, {.unit = "m", .min = 0});
  v.gravity = block.real("gravity_m_s2", "gravitational acceleration g, m/s^2", v.gravity,
                         {.unit = "m/s^2", .min = 0, .min_open = true});
  v.air_density = block.real("air_density_kg_m3", "air density ρ, kg/m^3", v.air_density,
                             {.unit = "kg/m^3", .min = 0});
  v.motor = load_motor(block.child("motor"));
  v.aero = load_aero(block.child("aero"));
  return v;
}

Bebop2Faults load_faults(const config::ParamReader& block) {
  Bebop2Faults f;
  const Eigen::VectorXd lost =
      block.vector("rotors_lost", "indices (1 to 4) of the rotors lost at t_s", Eigen::VectorXd(0),
                   -1, {.min = 1, .max = 4});
  for (const double index : lost) {
    if (index != std::floor(index)) block.fail("rotors_lost", "rotor indices are integers 1..4");
    const int rotor = static_cast<int>(index) - 1;
    if (std::find(f.rotors_lost.begin(), f.rotors_lost.end(), rotor) != f.rotors_lost.end()) {
      block.fail("rotors_lost", "rotor " + std::to_string(rotor + 1) + " is listed twice");
    }
    f.rotors_lost.push_back(rotor);
  }
  std::sort(f.rotors_lost.begin(), f.rotors_lost.end());
  if (f.rotors_lost.size() > 2) {
    block.fail("rotors_lost", "at most two rotors can be lost (a quadrotor needs two to fly)");
  }
  f.t_s = block.real("t_s", "time the listed rotors are lost, s", f.t_s, {.unit = "s", .min = 0});
  if (f.rotors_lost.size() == 2 && !f.two_opposing() && f.t_s == 0) {
    block.fail("rotors_lost",
               "two adjacent rotors lost from t = 0: no hover equilibrium holds the thrust axis up "
               "(lose them at faults.t_s > 0 to watch the vehicle fall)");
  }
  f.effectiveness = load_array(
      block, "effectiveness",
      "thrust, torque and in-plane force factor of each rotor [4] after t_s, dimensionless",
      f.effectiveness, {.unit = "-", .min = 0, .max = 1});
  return f;
}

}  // namespace

double Bebop2Vehicle::arm_x() const {
  return arm * std::cos(arm_angle);
}

double Bebop2Vehicle::arm_y() const {
  return arm * std::sin(arm_angle);
}

bool Bebop2Faults::lost(int rotor) const {
  return std::find(rotors_lost.begin(), rotors_lost.end(), rotor) != rotors_lost.end();
}

bool Bebop2Faults::two_opposing() const {
  return rotors_lost.size() == 2 && rotors_lost[1] - rotors_lost[0] == 2;
}

Bebop2Params load_bebop2_params(const config::ParamReader& plant_block) {
  Bebop2Params p;
  p.vehicle = load_vehicle(plant_block);
  p.faults = load_faults(plant_block.child("faults"));
  const config::ParamReader initial = plant_block.child("initial");
  p.initial.position = initial.vector(
      "position_m", "initial position [X, Y, Z] in the earth frame NED (Z < 0: in flight), m",
      p.initial.position, 3, {.unit = "m"});
  if (p.initial.position.z() >= 0) {
    initial.fail("position_m", "the vehicle starts in flight: Z must be negative (NED, up is -Z)");
  }
  p.initial.yaw = kDegree * initial.real("yaw_deg", "initial yaw angle ψ, deg", 0.0,
                                         {.unit = "deg", .min = -180, .max = 180});
  const config::ParamReader envelope = plant_block.child("envelope");
  p.envelope.max_tilt =
      kDegree * envelope.real("max_tilt_deg",
                              "envelope: largest angle of the thrust axis from the vertical, deg",
                              p.envelope.max_tilt / kDegree,
                              {.unit = "deg", .min = 0, .max = 180, .min_open = true});
  p.envelope.max_distance =
      envelope.real("max_distance_m", "envelope: largest distance from the initial position, m",
                    p.envelope.max_distance, {.unit = "m", .min = 0, .min_open = true});
  return p;
}

const SignalLayout& truth_signals() {
  static const SignalLayout layout(
      {{"X", "m"},          {"Y", "m"},          {"Z", "m"},          {"Vx", "m_s"},
       {"Vy", "m_s"},       {"Vz", "m_s"},       {"phi", "rad"},      {"theta", "rad"},
       {"psi", "rad"},      {"p", "rad_s"},      {"q", "rad_s"},      {"r", "rad_s"},
       {"omega1", "rad_s"}, {"omega2", "rad_s"}, {"omega3", "rad_s"}, {"omega4", "rad_s"},
       {"Ax", "m_s2"},      {"Ay", "m_s2"},      {"Az", "m_s2"},      {"V_wind", "m_s"}});
  return layout;
}

const SignalLayout& actuator_signals() {
  static const SignalLayout layout(std::vector<SignalInfo>{
      {"omega1", "rad_s"}, {"omega2", "rad_s"}, {"omega3", "rad_s"}, {"omega4", "rad_s"}});
  return layout;
}

Vehicle vehicle() {
  return {"bebop2", [](std::string_view signal) {
            return in_layouts(signal, truth_signals(), actuator_signals());
          }};
}

}  // namespace indisim::vehicles::bebop2
