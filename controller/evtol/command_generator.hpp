// Command generation of the seed 004 eVTOL controller (Suiçmez & Kutay, "Full envelope nonlinear
// flight controller design for a novel electric VTOL (eVTOL) air taxi", section 3.2.3 and eq.
// (19)): from the pilot's commands to the attitude and body-velocity commands of the linear
// controller of eq. (18), with their rates.
//
// Inputs per step (PilotCommands; all SI, angles in rad): altitude h, body velocities u and v
//   (ground-relative, body axes), a manual body z velocity w, pitch, roll and heading angles,
//   angle of attack and flight-path angle; and the measured flight state (FlightState).
// Output (AttitudeVelocityCommands): phi, theta, psi (rad), w, u (m/s) and their rates.
// Per step, in data-flow order:
//   1. every pilot command passes a second-order filter w^2/(s^2 + 2 zeta w s + w^2) whose rate is
//      limited ("all commands are generated using second-order transfer functions and saturation
//      limits", section 3.2.3), giving the command and its rate;
//   2. hover navigation (eq. (19)): phi_nav = clamp(K_v (v_c - v) + K_v_dot (v_dot_c - v_dot),
//      +-phi_nav_max), faded out linearly over roll_nav_fade (ground speed; the paper: effective
//      until 20 m/s); w_nav = clamp(-(K_h (h_c - h) + K_h_dot (h_dot_c - h_dot)), +-w_nav_max)
//      (the minus sign because w points down and h up), where the held altitude follows the manual
//      vertical speed: h_c = h_ref + integral(-w_manual) dt;
//   3. flight-path commands above fpa_blend (airspeed; the paper: hover altitude hold until 50
//      m/s, combined pitch and body-velocity commands after): with the weight k rising linearly
//      over fpa_blend, theta_fpa = gamma_c + alpha_c and w_fpa = u tan(alpha_c) (the body z
//      velocity of that angle of attack at the measured u);
//   4. coordinated turn (Stevens, Lewis & Johnson, the paper's ref. [46]): psi_dot_turn = g
//      tan(phi_c) / V, integrated, with a weight rising linearly over turn_blend (airspeed; the
//      paper: possible after 20 m/s);
//   5. eq. (19): phi_c = phi_manual + phi_nav, theta_c = theta_manual + k theta_fpa, psi_c =
//      psi_manual + psi_turn, w_c = w_manual + (1 - k) w_nav + k w_fpa, u_c = u_manual; the rates
//      are those of the filtered pilot commands and of the turn integral (the navigation terms
//      contribute none).
// Units of the navigation gains: K_h (1/s), K_h_dot (-), K_v (rad per m/s), K_v_dot (rad per
// m/s^2); the controller's loader reads K_v and K_v_dot in deg as Table 5 gives them (see
// evtol_indi_controller.hpp).
// At the first step every filter starts at rest on its first input.
#pragma once

#include <limits>

namespace indisim::controller::evtol {

/// Second-order command filter with a rate limit (step 1 of the header).
struct CommandFilterParams {
  double natural_frequency = 1;                                 // rad/s
  double damping_ratio = 1;                                     // -
  double rate_limit = std::numeric_limits<double>::infinity();  // unit/s
};

/// A speed band over which a command is faded in or out linearly.
struct SpeedBand {
  double low = 0;   // m/s
  double high = 0;  // m/s
  /// 0 at or below low, 1 at or above high.
  double weight(double speed) const;
};

struct CommandGeneratorParams {
  CommandFilterParams h, u, v, w, theta, phi, psi, alpha, gamma;
  double K_h = 0.5;          // 1/s (Table 5)
  double K_h_dot = 1;        // - (Table 5)
  double K_v = 0;            // rad/(m/s)
  double K_v_dot = 0;        // rad/(m/s^2)
  double phi_nav_max = 0;    // rad
  double w_nav_max = 0;      // m/s
  SpeedBand roll_nav_fade;   // ground speed: phi_nav weight 1 below low, 0 above high
  SpeedBand fpa_blend;       // airspeed: flight-path commands replace the altitude hold
  SpeedBand turn_blend;      // airspeed: coordinated-turn heading rate
  double gravity = 9.80665;  // m/s^2
};

/// The pilot's commands at one step (SI, rad).
struct PilotCommands {
  double h = 0, u = 0, v = 0, w = 0, theta = 0, phi = 0, psi = 0, alpha = 0, gamma = 0;
};

/// The measured state the navigation loops need.
struct FlightState {
  double h = 0;             // m
  double h_dot = 0;         // m/s
  double u = 0;             // m/s, body x, ground-relative
  double v = 0;             // m/s, body y
  double v_dot = 0;         // m/s^2, filtered
  double airspeed = 0;      // m/s
  double ground_speed = 0;  // m/s, horizontal
};

/// One command and its rate.
struct CommandAndRate {
  double value = 0;
  double rate = 0;
};

struct AttitudeVelocityCommands {
  CommandAndRate phi, theta, psi, w, u;
};

class CommandGenerator {
 public:
  /// period_s: the control period (> 0).
  CommandGenerator(const CommandGeneratorParams& params, double period_s);

  AttitudeVelocityCommands update(const PilotCommands& pilot, const FlightState& state);

 private:
  class Filter {
   public:
    explicit Filter(const CommandFilterParams& params) : params_(params) {}
    CommandAndRate update(double input, double period_s);

   private:
    CommandFilterParams params_;
    CommandAndRate state_;
    bool started_ = false;
  };

  CommandGeneratorParams params_;
  double period_s_;
  Filter h_, u_, v_, w_, theta_, phi_, psi_, alpha_, gamma_;
  double held_altitude_offset_ = 0;  // m, integral of -w_manual
  double turn_heading_ = 0;          // rad, integral of the coordinated-turn heading rate
};

}  // namespace indisim::controller::evtol
