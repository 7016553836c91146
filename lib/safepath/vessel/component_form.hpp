#pragma once
// The vessel in the component form of Moe, Caharija, Pettersen and Schjolberg
// (ACC 2014, "Path following of underactuated marine surface vessels in the
// presence of unknown ocean currents"), the form the heading controller uses:
//   u_dot = F_u(v, r) + tau_u
//   v_dot = X(u) r + Y(u) v + sway_rest
//   r_dot = F_r(u, v, r) + tau_r
// Everything is derived in closed form from the entries of the same M, C(nu),
// D(nu), B(nu) as model.hpp (not typed in separately). Moe et al. assume
// linear damping and a rudder that does not push sideways (a body point chosen
// to decouple them); this model has the Mariner's cubic cross-flow terms and a
// rudder sway force, so those two effects are kept exactly in `sway_rest`
// (they do not enter the heading controller, which only needs F_r and b_r).
#include "safepath/vessel/model.hpp"

namespace safepath::vessel {

struct ComponentForm {
  double F_u = 0.0;        // surge drift term (m/s^2)
  double b_u = 0.0;        // tau_u = b_u * thrust (1/kg)
  double X = 0.0;          // X(u): sway acceleration per unit yaw rate (m/s^2 per rad/s)
  double Y = 0.0;          // Y(u): sway acceleration per unit sway speed (1/s); < 0 for u > 0
  double sway_rest = 0.0;  // cubic cross-flow + rudder sway force contribution (m/s^2)
  double F_r = 0.0;        // yaw drift term (rad/s^2)
  double b_r = 0.0;        // tau_r = b_r * delta (rad/s^2 per rad)
};

// Evaluated at body velocity nu and rudder angle delta (delta only enters sway_rest).
ComponentForm component_form(const VesselModel& model, const Eigen::Vector3d& nu, double delta);

}  // namespace safepath::vessel
