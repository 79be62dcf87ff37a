#include "vehicles/evtol/evtol_params.hpp"

#include <string>

#include "vehicles/vehicle_catalogue.hpp"

namespace indisim::vehicles::evtol {
namespace {

using config::ParamReader;
using config::Spec;

double angle_deg(const ParamReader& block, std::string_view key, std::string_view description,
                 double fallback_rad, Spec spec) {
  return block.real(key, description, fallback_rad / kDegree, spec) * kDegree;
}

AlphaPolynomial polynomial(const ParamReader& block, std::string_view key,
                           std::string_view description, const AlphaPolynomial& fallback) {
  const Eigen::VectorXd value =
      block.vector(key, description, Eigen::Vector3d(fallback[0], fallback[1], fallback[2]), 3);
  return {value[0], value[1], value[2]};
}

void load_forward(const ParamReader& block, ForwardAero& aero) {
  aero.CD0 = block.real("CD0",
                        "drag coefficient C_D0 of C_D = CD0 + CD_M M + CD_alpha2 α² + CD_M2 M² "
                        "(seed 004 Fig. 3), dimensionless",
                        aero.CD0);
  aero.CD_M = block.real(
      "CD_M", "drag coefficient term CD_M per Mach number (Fig. 3), dimensionless", aero.CD_M);
  aero.CD_M2 = block.real(
      "CD_M2", "drag coefficient term CD_M2 per Mach number squared (Fig. 3), dimensionless",
      aero.CD_M2);
  aero.CD_alpha2 = block.real("CD_alpha2_per_deg2",
                              "drag coefficient term CD_alpha2 per α² (α in deg, Fig. 3), 1/deg^2",
                              aero.CD_alpha2, Spec{"1/deg^2"});
  aero.CL = polynomial(
      block, "CL",
      "lift coefficient C_L: [c0, c1, c2] of c0 + c1 α + c2 α², α in deg (seed 004 Fig. 3)",
      aero.CL);
  aero.CL_q = polynomial(
      block, "CL_q",
      "lift derivative C_L,q: [c0, c1, c2] of c0 + c1 α + c2 α², α in deg (seed 004 Fig. 3)",
      aero.CL_q);
  aero.Cm = polynomial(block, "Cm",
                       "pitching-moment coefficient C_m: [c0, c1, c2] of c0 + c1 α + c2 α², α in "
                       "deg (seed 004 Fig. 3)",
                       aero.Cm);
  aero.Cm_q = polynomial(block, "Cm_q",
                         "pitching-moment derivative C_m,q: [c0, c1, c2] of c0 + c1 α + c2 α², α "
                         "in deg (seed 004 Fig. 3)",
                         aero.Cm_q);
  aero.CY_beta = polynomial(block, "CY_beta",
                            "side-force derivative C_Y,β (per deg): [c0, c1, c2] of c0 + c1 α + c2 "
                            "α², α in deg (seed 004 Fig. 3)",
                            aero.CY_beta);
  aero.CY_p = polynomial(
      block, "CY_p",
      "side-force derivative C_Y,p: [c0, c1, c2] of c0 + c1 α + c2 α², α in deg (seed 004 Fig. 3)",
      aero.CY_p);
  aero.Cl_beta = polynomial(block, "Cl_beta",
                            "rolling-moment derivative C_l,β (per deg): [c0, c1, c2] of c0 + c1 α "
                            "+ c2 α², α in deg (seed 004 Fig. 3)",
                            aero.Cl_beta);
  aero.Cl_p = polynomial(block, "Cl_p",
                         "rolling-moment derivative C_l,p: [c0, c1, c2] of c0 + c1 α + c2 α², α in "
                         "deg (seed 004 Fig. 3)",
                         aero.Cl_p);
  aero.Cl_r = polynomial(block, "Cl_r",
                         "rolling-moment derivative C_l,r: [c0, c1, c2] of c0 + c1 α + c2 α², α in "
                         "deg (seed 004 Fig. 3)",
                         aero.Cl_r);
  aero.Cn_beta = polynomial(block, "Cn_beta",
                            "yawing-moment derivative C_n,β (per deg): [c0, c1, c2] of c0 + c1 α + "
                            "c2 α², α in deg (seed 004 Fig. 3)",
                            aero.Cn_beta);
  aero.Cn_p = polynomial(block, "Cn_p",
                         "yawing-moment derivative C_n,p: [c0, c1, c2] of c0 + c1 α + c2 α², α in "
                         "deg (seed 004 Fig. 3)",
                         aero.Cn_p);
  aero.Cn_r = polynomial(block, "Cn_r",
                         "yawing-moment derivative C_n,r: [c0, c1, c2] of c0 + c1 α + c2 α², α in "
                         "deg (seed 004 Fig. 3)",
                         aero.Cn_r);
}

void load_section(const ParamReader& block, EdfSection& section) {
  const std::int64_t direction = block.integer("turn_direction",
                                               "turn direction td of this section's fans: +1 "
                                               "counter-clockwise, −1 clockwise (seed 004 Table 3)",
                                               section.turn_direction, Spec{"", -1, 1});
  if (direction == 0) block.fail("turn_direction", "must be +1 (CCW) or -1 (CW)");
  section.turn_direction = static_cast<int>(direction);
  section.position.x() =
      block.real("x_m", "mean lever arm of this section from the c.g., body x (forward), m",
                 section.position.x(), Spec{"m"});
  section.position.y() =
      block.real("y_m", "mean lever arm of this section from the c.g., body y (right), m",
                 section.position.y(), Spec{"m"});
  section.position.z() =
      block.real("z_m", "mean lever arm of this section from the c.g., body z (down), m",
                 section.position.z(), Spec{"m"});
  section.thrust_max =
      block.real("thrust_max_N", "largest total thrust of this section (Table 4), N",
                 section.thrust_max, config::positive("N"));
  section.tilt_min =
      angle_deg(block, "tilt_min_deg", "lowest tilt angle of this section (Table 4), deg",
                section.tilt_min, Spec{"deg", -180, 180});
  section.tilt_max =
      angle_deg(block, "tilt_max_deg", "highest tilt angle of this section (Table 4), deg",
                section.tilt_max, Spec{"deg", -180, 180});
  if (section.tilt_max <= section.tilt_min)
    block.fail("tilt_max_deg", "must be above tilt_min_deg");
}

void load_actuator(const ParamReader& block, SecondOrderActuator& actuator, bool rate_limited) {
  actuator.natural_frequency = block.real(
      "natural_frequency_rad_s",
      "natural frequency ω of this second-order actuator ω²/(s² + 2ζωs + ω²) (Table 4), rad/s",
      actuator.natural_frequency, config::positive("rad/s"));
  actuator.damping_ratio =
      block.real("damping_ratio", "damping ratio ζ of this second-order actuator, dimensionless",
                 actuator.damping_ratio, config::positive(""));
  if (rate_limited) {
    actuator.rate_limit =
        angle_deg(block, "rate_limit_deg_s", "rate limit of the tilt actuators (Table 4), deg/s",
                  actuator.rate_limit, config::positive("deg/s"));
  }
}

}  // namespace

Eigen::Vector3d hover_drag_areas(const EvtolGeometry& geometry) {
  const double height = geometry.fuselage_height;
  const double side = geometry.fuselage_length * height;
  return {std::numbers::pi * height * height / 4.0, side, side + geometry.wing_area};
}

EvtolParams load_evtol_params(const config::ParamReader& plant_block) {
  EvtolParams params;
  const ParamReader mass = plant_block.child("mass");
  params.mass.mass = mass.real("mass_kg", "maximum take-off mass m (seed 004 Table 1), kg",
                               params.mass.mass, config::positive("kg"));
  params.mass.Ixx = mass.real("Ixx_kgm2", "roll moment of inertia Ix (Table 1), kg m^2",
                              params.mass.Ixx, config::positive("kg m^2"));
  params.mass.Iyy = mass.real("Iyy_kgm2", "pitch moment of inertia Iy (Table 1), kg m^2",
                              params.mass.Iyy, config::positive("kg m^2"));
  params.mass.Izz = mass.real("Izz_kgm2", "yaw moment of inertia Iz (Table 1), kg m^2",
                              params.mass.Izz, config::positive("kg m^2"));
  params.gravity = plant_block.real("gravity_m_s2", "gravitational acceleration g, m/s^2",
                                    params.gravity, config::positive("m/s^2"));

  const ParamReader geometry = plant_block.child("geometry");
  EvtolGeometry& g = params.geometry;
  g.span =
      geometry.real("span_m", "reference span b_ref (Table 1), m", g.span, config::positive("m"));
  g.chord = geometry.real("chord_m", "mean aerodynamic chord (Table 1), m", g.chord,
                          config::positive("m"));
  g.wing_area = geometry.real("wing_area_m2", "wing reference area S (Table 1), m^2", g.wing_area,
                              config::positive("m^2"));
  g.fuselage_length = geometry.real("fuselage_length_m",
                                    "fuselage length l_fus of the hover drag areas of eq. (3), m",
                                    g.fuselage_length, config::positive("m"));
  g.fuselage_height = geometry.real("fuselage_height_m",
                                    "fuselage height h_fus of the hover drag areas of eq. (3), m",
                                    g.fuselage_height, config::positive("m"));

  const ParamReader aero = plant_block.child("aero");
  load_forward(aero.child("forward"), params.forward);
  const ParamReader hover = aero.child("hover");
  params.hover.Cd_x =
      hover.real("Cd_x", "hover drag coefficient C_d,x (eq. (4), circular cylinder), dimensionless",
                 params.hover.Cd_x, Spec{"", 0});
  params.hover.Cd_y =
      hover.real("Cd_y", "hover drag coefficient C_d,y (eq. (4), plate), dimensionless",
                 params.hover.Cd_y, Spec{"", 0});
  params.hover.Cd_z =
      hover.real("Cd_z", "hover drag coefficient C_d,z (eq. (4), plate), dimensionless",
                 params.hover.Cd_z, Spec{"", 0});
  const ParamReader blend = aero.child("blend");
  params.blend.u_start = blend.real(
      "u_start_m_s",
      "body x velocity where the blend of eq. (5) starts to fade in the forward-flight model, m/s",
      params.blend.u_start, Spec{"m/s", 0});
  params.blend.u_end = blend.real(
      "u_end_m_s", "body x velocity where the forward-flight model is fully active (eq. (5)), m/s",
      params.blend.u_end, config::positive("m/s"));
  if (params.blend.u_end <= params.blend.u_start)
    blend.fail("u_end_m_s", "must be above u_start_m_s");

  params.CQ = plant_block.child("propulsion")
                  .real("CQ_m", "EDF torque per thrust C_Q of Q = C_Q T (Table 1, eq. (6)), m",
                        params.CQ, Spec{"m", 0});
  const ParamReader sections = plant_block.child("sections");
  for (int i = 0; i < kSectionCount; ++i) {
    load_section(sections.child(kSectionNames[i]), params.sections[i]);
  }

  const ParamReader actuators = plant_block.child("actuators");
  load_actuator(actuators.child("thrust"), params.thrust_actuator, false);
  load_actuator(actuators.child("tilt"), params.tilt_actuator, true);

  params.trim_altitude =
      plant_block.child("trim").real("altitude_m", "altitude of the initial trim, m",
                                     params.trim_altitude, Spec{"m", -1000, 11000});

  const ParamReader envelope = plant_block.child("envelope");
  EvtolEnvelope& e = params.envelope;
  e.phi_max = angle_deg(envelope, "phi_max_deg", "envelope: largest |bank angle phi|, deg",
                        e.phi_max, Spec{"deg", 0, 180, true});
  e.theta_max = angle_deg(envelope, "theta_max_deg", "envelope: largest |pitch angle theta|, deg",
                          e.theta_max, Spec{"deg", 0, 90, true, true});
  e.h_min = envelope.real(
      "h_min_m",
      "envelope: lowest altitude (no ground model: below it the run counts as crashed), m", e.h_min,
      Spec{"m"});
  e.V_max = envelope.real("V_max_m_s", "envelope: highest airspeed, m/s", e.V_max,
                          config::positive("m/s"));
  return params;
}

const SignalLayout& actuator_signals() {
  static const SignalLayout layout = [] {
    SignalLayout out;
    for (const char* name : kSectionNames) out.add({std::string("T_") + name, "N"});
    for (const char* name : kSectionNames) out.add({std::string("tilt_") + name, "rad"});
    return out;
  }();
  return layout;
}

const SignalLayout& truth_signals() {
  static const SignalLayout layout = [] {
    SignalLayout out({{"p", "rad_s"},    {"q", "rad_s"},    {"r", "rad_s"},  {"phi", "rad"},
                      {"theta", "rad"},  {"psi", "rad"},    {"V", "m_s"},    {"alpha", "rad"},
                      {"beta", "rad"},   {"Ax", "m_s2"},    {"Ay", "m_s2"},  {"Az", "m_s2"},
                      {"X", "m"},        {"Y", "m"},        {"Z", "m"},      {"Vx", "m_s"},
                      {"Vy", "m_s"},     {"Vz", "m_s"},     {"h", "m"},      {"u_body", "m_s"},
                      {"v_body", "m_s"}, {"w_body", "m_s"}, {"gamma", "rad"}});
    for (const auto& signal : actuator_signals()) out.add(signal);
    out.add({"n_saturated", ""});
    return out;
  }();
  return layout;
}

Vehicle vehicle() {
  return {"evtol", [](std::string_view signal) {
            return in_layouts(signal, truth_signals(), actuator_signals());
          }};
}

}  // namespace indisim::vehicles::evtol
