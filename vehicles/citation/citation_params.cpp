#include "vehicles/citation/citation_params.hpp"

#include "vehicles/vehicle_catalogue.hpp"

namespace indisim::vehicles::citation {
namespace {

using config::ParamReader;
using config::Spec;

constexpr Spec kPositive(const char* unit) {
  return Spec{unit, 0, std::numeric_limits<double>::infinity(), true};
}
constexpr Spec kAny(const char* unit) {
  return Spec{unit};
}

/// An angle given in degrees in the file, returned in radians.
double angle_deg(const ParamReader& block, std::string_view key, std::string_view description,
                 double fallback_rad, Spec spec) {
  return block.real(key, description, fallback_rad / kDegree, spec) * kDegree;
}

void load_geometry(const ParamReader& block, CitationGeometry& geometry) {
  geometry.wing_area =
      block.real("wing_area_m2", "wing area S, m^2", geometry.wing_area, kPositive("m^2"));
  geometry.span = block.real("span_m", "wing span b, m", geometry.span, kPositive("m"));
  geometry.chord =
      block.real("chord_m", "mean aerodynamic chord c, m", geometry.chord, kPositive("m"));
}

void load_mass(const ParamReader& block, CitationMassProperties& mass) {
  mass.mass = block.real("mass_kg", "aircraft mass m, kg", mass.mass, kPositive("kg"));
  mass.Ixx = block.real("Ixx_kgm2", "roll moment of inertia Ixx (body axes), kg m^2", mass.Ixx,
                        kPositive("kg m^2"));
  mass.Iyy =
      block.real("Iyy_kgm2", "pitch moment of inertia Iyy, kg m^2", mass.Iyy, kPositive("kg m^2"));
  mass.Izz =
      block.real("Izz_kgm2", "yaw moment of inertia Izz, kg m^2", mass.Izz, kPositive("kg m^2"));
  mass.Ixz =
      block.real("Ixz_kgm2", "product of inertia Ixz = ∫ x z dm, kg m^2", mass.Ixz, kAny("kg m^2"));
  // The tensor must be positive definite, otherwise the rotational dynamics have no meaning.
  if (mass.Ixx * mass.Izz - mass.Ixz * mass.Ixz <= 0) {
    block.fail("Ixz_kgm2", "inertia tensor is not positive definite (Ixz^2 >= Ixx Izz)");
  }
}

void load_aero(const ParamReader& block, CitationAeroDerivatives& aero) {
  const Spec per_rad = kAny("1/rad");
  const Spec none = kAny("");
  aero.alpha0 =
      block.real("alpha0_rad", "reference angle of attack alpha0 of the aerodynamic model, rad",
                 aero.alpha0, Spec{"rad", -0.5, 0.5});
  aero.delta_e0 = block.real("delta_e0_rad",
                             "reference elevator deflection delta_e0 of the aerodynamic model, rad",
                             aero.delta_e0, Spec{"rad", -0.5, 0.5});
  aero.CL0 = block.real(
      "CL0", "lift coefficient CL0 at the reference point (alpha0, delta_e0), dimensionless",
      aero.CL0, none);
  aero.CL_alpha = block.real("CL_alpha", "lift coefficient derivative CL_alpha (∂CL/∂α), 1/rad",
                             aero.CL_alpha, per_rad);
  aero.CL_alpha_dot =
      block.real("CL_alpha_dot", "lift coefficient derivative CL_alpha_dot (∂CL/∂α̇c/V), 1/rad",
                 aero.CL_alpha_dot, per_rad);
  aero.CL_q =
      block.real("CL_q", "lift coefficient derivative CL_q (∂CL/∂qc/V), 1/rad", aero.CL_q, per_rad);
  aero.CL_delta_e =
      block.real("CL_delta_e", "lift coefficient derivative CL_delta_e (∂CL/∂δ_e), 1/rad",
                 aero.CL_delta_e, per_rad);
  aero.CD0 = block.real(
      "CD0", "drag coefficient CD0 at the reference point (alpha0, delta_e0), dimensionless",
      aero.CD0, Spec{"", 0});
  aero.CD_alpha = block.real("CD_alpha", "drag coefficient derivative CD_alpha (∂CD/∂α), 1/rad",
                             aero.CD_alpha, per_rad);
  aero.CD_delta_e =
      block.real("CD_delta_e", "drag coefficient derivative CD_delta_e (∂CD/∂δ_e), 1/rad",
                 aero.CD_delta_e, per_rad);
  aero.Cm0 = block.real(
      "Cm0",
      "pitching-moment coefficient Cm0 at the reference point (alpha0, delta_e0), dimensionless",
      aero.Cm0, none);
  aero.Cm_alpha =
      block.real("Cm_alpha", "pitching-moment coefficient derivative Cm_alpha (∂Cm/∂α), 1/rad",
                 aero.Cm_alpha, per_rad);
  aero.Cm_alpha_dot = block.real(
      "Cm_alpha_dot", "pitching-moment coefficient derivative Cm_alpha_dot (∂Cm/∂α̇c/V), 1/rad",
      aero.Cm_alpha_dot, per_rad);
  aero.Cm_q = block.real("Cm_q", "pitching-moment coefficient derivative Cm_q (∂Cm/∂qc/V), 1/rad",
                         aero.Cm_q, per_rad);
  aero.Cm_delta_e = block.real(
      "Cm_delta_e", "pitching-moment coefficient derivative Cm_delta_e (∂Cm/∂δ_e), 1/rad",
      aero.Cm_delta_e, per_rad);
  aero.CY_beta = block.real("CY_beta", "side-force coefficient derivative CY_beta (∂CY/∂β), 1/rad",
                            aero.CY_beta, per_rad);
  aero.CY_p = block.real("CY_p", "side-force coefficient derivative CY_p (∂CY/∂pb/2V), 1/rad",
                         aero.CY_p, per_rad);
  aero.CY_r = block.real("CY_r", "side-force coefficient derivative CY_r (∂CY/∂rb/2V), 1/rad",
                         aero.CY_r, per_rad);
  aero.CY_delta_a =
      block.real("CY_delta_a", "side-force coefficient derivative CY_delta_a (∂CY/∂δ_a), 1/rad",
                 aero.CY_delta_a, per_rad);
  aero.CY_delta_r =
      block.real("CY_delta_r", "side-force coefficient derivative CY_delta_r (∂CY/∂δ_r), 1/rad",
                 aero.CY_delta_r, per_rad);
  aero.Cl_beta =
      block.real("Cl_beta", "rolling-moment coefficient derivative Cl_beta (∂Cl/∂β), 1/rad",
                 aero.Cl_beta, per_rad);
  aero.Cl_p = block.real("Cl_p", "rolling-moment coefficient derivative Cl_p (∂Cl/∂pb/2V), 1/rad",
                         aero.Cl_p, per_rad);
  aero.Cl_r = block.real("Cl_r", "rolling-moment coefficient derivative Cl_r (∂Cl/∂rb/2V), 1/rad",
                         aero.Cl_r, per_rad);
  aero.Cl_delta_a =
      block.real("Cl_delta_a", "rolling-moment coefficient derivative Cl_delta_a (∂Cl/∂δ_a), 1/rad",
                 aero.Cl_delta_a, per_rad);
  aero.Cl_delta_r =
      block.real("Cl_delta_r", "rolling-moment coefficient derivative Cl_delta_r (∂Cl/∂δ_r), 1/rad",
                 aero.Cl_delta_r, per_rad);
  aero.Cn_beta =
      block.real("Cn_beta", "yawing-moment coefficient derivative Cn_beta (∂Cn/∂β), 1/rad",
                 aero.Cn_beta, per_rad);
  aero.Cn_p = block.real("Cn_p", "yawing-moment coefficient derivative Cn_p (∂Cn/∂pb/2V), 1/rad",
                         aero.Cn_p, per_rad);
  aero.Cn_r = block.real("Cn_r", "yawing-moment coefficient derivative Cn_r (∂Cn/∂rb/2V), 1/rad",
                         aero.Cn_r, per_rad);
  aero.Cn_delta_a =
      block.real("Cn_delta_a", "yawing-moment coefficient derivative Cn_delta_a (∂Cn/∂δ_a), 1/rad",
                 aero.Cn_delta_a, per_rad);
  aero.Cn_delta_r =
      block.real("Cn_delta_r", "yawing-moment coefficient derivative Cn_delta_r (∂Cn/∂δ_r), 1/rad",
                 aero.Cn_delta_r, per_rad);
}

void load_surface(const ParamReader& block, SurfaceLimits& surface) {
  surface.min = angle_deg(block, "min_deg", "lower deflection limit of this control surface, deg",
                          surface.min, Spec{"deg", -90, 0});
  surface.max = angle_deg(block, "max_deg", "upper deflection limit of this control surface, deg",
                          surface.max, Spec{"deg", 0, 90});
  surface.rate_max = angle_deg(block, "rate_deg_s",
                               "deflection rate limit of this control surface (symmetric), deg/s",
                               surface.rate_max, Spec{"deg/s", 0, 1000, true});
}

void load_actuators(const ParamReader& block, CitationActuators& actuators) {
  actuators.ideal =
      block.text("model",
                 "surface actuators: first-order lag 1/(s/bandwidth + 1) or ideal (the command, "
                 "clipped to the travel)",
                 actuators.ideal ? "ideal" : "first_order", {"first_order", "ideal"}) == "ideal";
  actuators.bandwidth =
      block.real("bandwidth_rad_s",
                 "bandwidth of the first-order surface actuators (seed 000 section III), rad/s",
                 actuators.bandwidth, kPositive("rad/s"));
  load_surface(block.child("delta_a"), actuators.delta_a);
  load_surface(block.child("delta_e"), actuators.delta_e);
  load_surface(block.child("delta_r"), actuators.delta_r);
}

void load_thrust(const ParamReader& block, CitationThrust& thrust) {
  thrust.time_constant =
      block.real("time_constant_s", "time constant of the engine's first-order thrust lag, s",
                 thrust.time_constant, kPositive("s"));
  thrust.min = block.real("min_N", "lowest thrust, N", thrust.min, Spec{"N", 0});
  thrust.max = block.real("max_N", "highest thrust, N", thrust.max, kPositive("N"));
  if (thrust.max <= thrust.min) block.fail("max_N", "must be above min_N");
  thrust.speed_kp = block.real("speed_kp_N_per_m_s",
                               "proportional gain kp of the airspeed-hold thrust loop, N/(m/s)",
                               thrust.speed_kp, Spec{"N/(m/s)", 0});
  thrust.speed_ki =
      block.real("speed_ki_N_per_m", "integral gain ki of the airspeed-hold thrust loop, N/m",
                 thrust.speed_ki, Spec{"N/m", 0});
}

void load_atmosphere(const ParamReader& block, IsaConstants& atmosphere) {
  atmosphere.rho0 = block.real("rho0_kg_m3", "ISA sea-level air density rho0, kg/m^3",
                               atmosphere.rho0, kPositive("kg/m^3"));
  atmosphere.T0 =
      block.real("T0_K", "ISA sea-level temperature T0, K", atmosphere.T0, kPositive("K"));
  atmosphere.lapse = block.real("lapse_K_m", "ISA troposphere temperature lapse rate, K/m",
                                atmosphere.lapse, Spec{"K/m", -0.02, 0, false, true});
  atmosphere.R = block.real("R_J_kgK", "specific gas constant of air R, J/(kg K)", atmosphere.R,
                            kPositive("J/(kg K)"));
  atmosphere.g0 = block.real("g0_m_s2", "gravitational acceleration g0, m/s^2", atmosphere.g0,
                             kPositive("m/s^2"));
}

void load_trim(const ParamReader& block, CitationTrimCondition& trim) {
  trim.airspeed = block.real("V_m_s", "true airspeed of the initial trim, m/s", trim.airspeed,
                             Spec{"m/s", 30, 250});
  trim.altitude = block.real("altitude_m", "altitude of the initial trim, m", trim.altitude,
                             Spec{"m", 0, 11000});
  trim.in_wind = block.flag("in_wind",
                            "trim relative to the air mass (true) or in still air, so that the "
                            "wind at t = 0 acts as a step (false)",
                            trim.in_wind);
}

void load_envelope(const ParamReader& block, CitationEnvelope& envelope) {
  envelope.alpha_min = angle_deg(block, "alpha_min_deg", "envelope: lowest angle of attack, deg",
                                 envelope.alpha_min, Spec{"deg", -90, 0});
  envelope.alpha_max = angle_deg(block, "alpha_max_deg", "envelope: highest angle of attack, deg",
                                 envelope.alpha_max, Spec{"deg", 0, 90});
  envelope.V_min =
      block.real("V_min_m_s", "envelope: lowest airspeed, m/s", envelope.V_min, Spec{"m/s", 0});
  envelope.V_max =
      block.real("V_max_m_s", "envelope: highest airspeed, m/s", envelope.V_max, kPositive("m/s"));
  if (envelope.V_max <= envelope.V_min) block.fail("V_max_m_s", "must be above V_min_m_s");
  envelope.h_min = block.real("h_min_m", "envelope: lowest altitude, m", envelope.h_min, kAny("m"));
  envelope.phi_max = angle_deg(block, "phi_max_deg", "envelope: largest |bank angle phi|, deg",
                               envelope.phi_max, Spec{"deg", 0, 180, true});
  envelope.theta_max =
      angle_deg(block, "theta_max_deg", "envelope: largest |pitch angle theta|, deg",
                envelope.theta_max, Spec{"deg", 0, 90, true});
}

}  // namespace

CitationParams citation_phlab_defaults() {
  // Sources and the conversion from Cit_par's body-fixed stability-axis CX/CZ derivatives to the
  // lift/drag form are documented value by value in config/vehicles/citation_phlab.yaml.
  CitationParams params;
  params.aero_set = "citation_phlab";
  params.geometry = CitationGeometry{30.00, 15.911, 2.0569};
  // Cit_par radii of gyration (KX2 0.019, KY2 1.3925, KZ2 0.042, KXZ 0.002) at the DASMAT mass,
  // rounded to 0.1 kg m^2 as in the vehicle file.
  params.mass = CitationMassProperties{4500, 21645.2, 26511.5, 47847.2, 2278.4};
  CitationAeroDerivatives& aero = params.aero;
  aero.alpha0 = 0.07504;
  aero.delta_e0 = 0;
  aero.CL0 = 0.4460;
  aero.CD0 = 0.0321;
  aero.CL_alpha = 5.7113;
  aero.CL_alpha_dot = 0.00350;
  aero.CL_q = 5.66290;
  aero.CL_delta_e = 0.69612;
  aero.CD_alpha = 0.240;
  aero.CD_delta_e = 0.03728;
  aero.Cm0 = 0;
  aero.Cm_alpha = -0.5626;
  aero.Cm_alpha_dot = 0.17800;
  aero.Cm_q = -8.79415;
  aero.Cm_delta_e = -1.1642;
  aero.CY_beta = -0.7500, aero.CY_p = -0.0304, aero.CY_r = 0.8495;
  aero.CY_delta_a = -0.0400, aero.CY_delta_r = 0.2300;
  aero.Cl_beta = -0.10260, aero.Cl_p = -0.71085, aero.Cl_r = 0.23760;
  aero.Cl_delta_a = -0.23088, aero.Cl_delta_r = 0.03440;
  aero.Cn_beta = 0.1348, aero.Cn_p = -0.0602, aero.Cn_r = -0.2061;
  aero.Cn_delta_a = -0.0120, aero.Cn_delta_r = -0.0939;
  return params;
}

Eigen::Matrix3d inertia_matrix(const CitationMassProperties& mass) {
  Eigen::Matrix3d inertia;
  inertia << mass.Ixx, 0, -mass.Ixz, 0, mass.Iyy, 0, -mass.Ixz, 0, mass.Izz;
  return inertia;
}

CitationParams load_citation_params(const config::ParamReader& plant_block) {
  const std::string aero_set = plant_block.text(
      "aero_set", "the default data set: DASMAT Citation 500 or the PH-LAB Citation II (Cit_par)",
      "citation500", {"citation500", "citation_phlab"});
  CitationParams params =
      aero_set == "citation_phlab" ? citation_phlab_defaults() : CitationParams{};
  load_geometry(plant_block.child("geometry"), params.geometry);
  load_mass(plant_block.child("mass"), params.mass);
  load_aero(plant_block.child("aero"), params.aero);
  load_actuators(plant_block.child("actuators"), params.actuators);
  load_thrust(plant_block.child("thrust"), params.thrust);
  load_atmosphere(plant_block.child("atmosphere"), params.atmosphere);
  load_trim(plant_block.child("trim"), params.trim);
  load_envelope(plant_block.child("envelope"), params.envelope);
  return params;
}

const SignalLayout& truth_signals() {
  static const SignalLayout layout(
      {{"p", "rad_s"},     {"q", "rad_s"},     {"r", "rad_s"},  {"phi", "rad"},
       {"theta", "rad"},   {"psi", "rad"},     {"V", "m_s"},    {"alpha", "rad"},
       {"beta", "rad"},    {"Ax", "m_s2"},     {"Ay", "m_s2"},  {"Az", "m_s2"},
       {"ny", "g"},        {"X", "m"},         {"Y", "m"},      {"Z", "m"},
       {"Vx", "m_s"},      {"Vy", "m_s"},      {"Vz", "m_s"},   {"delta_a", "rad"},
       {"delta_e", "rad"}, {"delta_r", "rad"}, {"thrust", "N"}, {"h", "m"}});
  return layout;
}

const SignalLayout& actuator_signals() {
  static const SignalLayout layout({{"delta_a", "rad"}, {"delta_e", "rad"}, {"delta_r", "rad"}});
  return layout;
}

Vehicle vehicle() {
  return {"citation", [](std::string_view signal) {
            return in_layouts(signal, truth_signals(), actuator_signals());
          }};
}

}  // namespace indisim::vehicles::citation
