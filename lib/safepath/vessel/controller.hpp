#pragma once
// Heading and speed control, then allocation to the actuators.
// Heading: the feedback-linearising controller of Moe et al. (ACC 2014) on the
// component form r_dot = F_r + tau_r:
//   tau_r = -F_r + psi_dd_d - k_d (r - psi_d_dot) - k_p wrap(psi - psi_d),
// which imposes e_dd + k_d e_d + k_p e = 0 on the heading error while the rudder
// is unsaturated. psi_d_dot is the exact LOS derivative along the current
// motion (guidance.cpp); psi_dd_d needs the vessel's acceleration, which
// depends on the rudder being chosen (an algebraic loop), so it is evaluated
// with the accelerations of the previous step (one step, 0.05 s, of lag).
// Speed: tau_u = -F_u - k_u (u - u_d), holding the cruise speed.
// Allocation: thrust = tau_u / b_u, rudder = tau_r / b_r (b_r from B through
// M^-1), then saturation of thrust and rudder angle and the rudder-rate limit.
#include "safepath/vessel/component_form.hpp"
#include "safepath/vessel/guidance.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/core/settings.hpp"

namespace safepath::vessel {

// Gains scale with the vessel's time unit sqrt(L/g) (Froude): the defaults are
// given for L = 10 m and scaled by control_gains_for(model).
struct ControlGains {
  double k_p = 0.0;  // heading error (1/s^2)
  double k_d = 0.0;  // yaw-rate error (1/s)
  double k_u = 0.0;  // surge speed error (1/s)
};

template <class V, class S>
core::if_settings<S, ControlGains> describe(V& v, S& c) {
  v.setting("k_p", c.k_p, "heading error gain, 1/s^2");
  v.setting("k_d", c.k_d, "yaw-rate error gain, 1/s");
  v.setting("k_u", c.k_u, "surge speed error gain, 1/s");
}

// Critically damped heading loop with natural frequency omega_n = 0.35 rad/s
// at L = 10 m (k_p = omega_n^2, k_d = 2 omega_n), k_u = 0.2 1/s; all scaled by sqrt(10 m / L).
ControlGains control_gains_for(const VesselModel& model);

struct ActuatorState {
  double thrust = 0.0;  // N
  double delta = 0.0;   // rad (positive gives a negative yaw moment: N_delta < 0)
};

// Computes the commands for one control step and applies saturation and the
// rudder-rate limit over dt to the previous actuator state.
ActuatorState control_step(const VesselModel& model, const ControlGains& gains, const VesselState& s,
                           const ActuatorState& previous, double psi_d, double psi_d_dot, double psi_d_ddot,
                           double speed_d, double dt);

}  // namespace safepath::vessel
