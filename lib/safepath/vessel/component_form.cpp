#include "safepath/vessel/component_form.hpp"

#include <cmath>

namespace safepath::vessel {

ComponentForm component_form(const VesselModel& m, const Eigen::Vector3d& nu, double delta) {
  const double u = nu(0), v = nu(1), r = nu(2);
  const double au = std::abs(u);
  const double U = std::hypot(u, v);
  const double U2 = U * U;
  const double w = U > 0.0 ? v * v / U : 0.0;

  // Inverse of the sway-yaw block [m22 m23; m23 m33].
  const double det = m.m22 * m.m33 - m.m23 * m.m23;
  const double i22 = m.m33 / det, i23 = -m.m23 / det, i33 = m.m22 / det;

  ComponentForm f;
  // Surge row of -C nu - D nu: (m22 v + m23 r) r + X_uu |u| u.
  f.F_u = ((m.m22 * v + m.m23 * r) * r + m.X_uu * au * u) / m.m11;
  f.b_u = 1.0 / m.m11;

  // Sway-yaw rows of -C nu - D nu that are linear in (v, r) at fixed u:
  //   sway: -m11 u r - |u| (Dbar00 v + Dbar01 r)
  //   yaw:  -(m22 - m11) u v - m23 u r - |u| (Dbar10 v + Dbar11 r)
  const double a_sv = -au * m.Dbar(0, 0);
  const double a_sr = -m.m11 * u - au * m.Dbar(0, 1);
  const double a_yv = -(m.m22 - m.m11) * u - au * m.Dbar(1, 0);
  const double a_yr = -m.m23 * u - au * m.Dbar(1, 1);
  // The rest: cubic cross-flow forces and the rudder forces.
  const double n_s = (m.Y_vvv * v + m.Y_vvr * r) * w;
  const double n_y = (m.N_vvv * v + m.N_vvr * r) * w;
  const double rud_s = m.Y_delta * U2, rud_y = m.N_delta * U2;

  f.Y = i22 * a_sv + i23 * a_yv;
  f.X = i22 * a_sr + i23 * a_yr;
  f.sway_rest = i22 * (n_s + rud_s * delta) + i23 * (n_y + rud_y * delta);
  f.F_r = i23 * (a_sv * v + a_sr * r + n_s) + i33 * (a_yv * v + a_yr * r + n_y);
  f.b_r = i23 * rud_s + i33 * rud_y;
  return f;
}

}  // namespace safepath::vessel
