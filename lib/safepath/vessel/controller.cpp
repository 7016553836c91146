#include "safepath/vessel/controller.hpp"

#include <algorithm>
#include <cmath>

namespace safepath::vessel {

ControlGains control_gains_for(const VesselModel& model) {
  const double s = std::sqrt(10.0 / model.length_m);  // 1 / time scale relative to L = 10 m
  const double omega = 0.35 * s;
  ControlGains g;
  g.k_p = omega * omega;
  g.k_d = 2.0 * omega;
  g.k_u = 0.2 * s;
  return g;
}

ActuatorState control_step(const VesselModel& m, const ControlGains& g, const VesselState& s,
                           const ActuatorState& prev, double psi_d, double psi_d_dot, double psi_d_ddot,
                           double speed_d, double dt) {
  const ComponentForm f = component_form(m, s.nu(), prev.delta);
  ActuatorState out;

  const double tau_u = -f.F_u - g.k_u * (s.u - speed_d);
  out.thrust = std::clamp(tau_u / f.b_u, 0.0, m.thrust_max_N);

  const double tau_r = -f.F_r + psi_d_ddot - g.k_d * (s.r - psi_d_dot) - g.k_p * wrap_angle(s.psi - psi_d);
  // With no water flow over the rudder it has no authority: hold it amidships.
  double delta_c = std::abs(f.b_r) > 1e-12 ? tau_r / f.b_r : 0.0;
  delta_c = std::clamp(delta_c, -m.rudder_max_rad, m.rudder_max_rad);
  const double step = m.rudder_rate_rad_s * dt;
  out.delta = prev.delta + std::clamp(delta_c - prev.delta, -step, step);
  return out;
}

}  // namespace safepath::vessel
