#include "safepath/vessel/model.hpp"

#include <Eigen/LU>
#include <cmath>
#include <string>

#include "safepath/field/angles.hpp"
#include "safepath/core/text.hpp"
#include "safepath/core/error.hpp"

namespace safepath::vessel {

VesselModel scaled_mariner(double length_m, const MarinerCoefficients& c) {
  if (!std::isfinite(length_m) || length_m <= 0.0)
    throw core::InputError("vessel model", "length_m = " + core::format_number(length_m),
                         "a positive, finite hull length in metres");
  VesselModel v;
  v.length_m = length_m;
  const double L = length_m;
  const double q = 0.5 * v.rho_kg_m3;  // prime-system scale 1/2 rho
  const double L2 = L * L, L3 = L2 * L, L4 = L3 * L, L5 = L4 * L;

  // Froude scaling: speed ~ sqrt(L), rates ~ 1/sqrt(L).
  const double froude = std::sqrt(L / c.full_scale_length_m);
  v.cruise_speed_mps = c.full_scale_speed_mps * froude;
  v.rudder_rate_rad_s = c.full_scale_rudder_rate_rad_s / froude;

  // Mass matrix. The published M is not symmetric (m23 = m xG - Yrdot differs
  // from m32 = m xG - Nvdot); the paper's model needs M = M^T > 0 (so that
  // 1/2 nu^T M nu is the kinetic energy), so the two off-diagonal entries are
  // replaced by their mean.
  v.m11 = q * L3 * (c.m - c.Xudot);
  v.m22 = q * L3 * (c.m - c.Yvdot);
  const double m23 = q * L4 * (c.m * c.xG - c.Yrdot);
  const double m32 = q * L4 * (c.m * c.xG - c.Nvdot);
  v.m23 = 0.5 * (m23 + m32);
  v.m33 = q * L5 * (c.Iz - c.Nrdot);

  // Surge: the source gives only perturbation terms about U0 (the propeller
  // balances resistance there). We use a quadratic resistance X_uu |u| u whose
  // slope at U0 equals the published X_u: 2 X_uu U0 = 1/2 rho L^2 U0 X_u.
  v.X_uu = q * L2 * c.Xu / 2.0;

  // Sway-yaw: the published linear derivatives are total captive-test forces,
  // [Y; N] = 1/2 rho U [L^2 Yv, L^3 Yr; L^3 Nv, L^4 Nr] [v; r], which already
  // contain the rigid-body and added-mass Coriolis/Munk terms. C(nu) is kept
  // explicit (skew-symmetric, from M), so the damping is what remains:
  // D = -(published) - C_linear, with U ~ |u| (small drift).
  v.Dbar(0, 0) = -q * L2 * c.Yv;
  v.Dbar(0, 1) = -q * L3 * c.Yr - v.m11;
  v.Dbar(1, 0) = -q * L3 * c.Nv - (v.m22 - v.m11);
  v.Dbar(1, 1) = -q * L4 * c.Nr - v.m23;

  // Cubic cross-flow terms, with the prime-system speed U = |(u, v)|. They are
  // a polynomial fit to PMM data: with them the sway-yaw damping dissipates
  // energy for drift angles up to ~14 deg (|v/u| < 0.25); beyond that the
  // extrapolated fit would feed energy in. The hardest turn (35 deg rudder)
  // has ~9 deg drift, so the simulator stays where the fit holds.
  v.Y_vvv = q * L2 * c.Yvvv;
  v.Y_vvr = q * L3 * c.Yvvr;
  v.N_vvv = q * L3 * c.Nvvv;
  v.N_vvr = q * L4 * c.Nvvr;

  v.Y_delta = q * L2 * c.Yd;
  v.N_delta = q * L3 * c.Nd;

  // Actuator limits. 35 deg is the IMO turning-test rudder angle (mariner.m
  // allows 40 deg, but the linear rudder lift Yd delta is not credible there).
  v.rudder_max_rad = radians(35.0);
  // Thrust: twice the cruise resistance, enough to hold cruise speed in a
  // hard turn and to recover speed after one.
  v.thrust_max_N = 2.0 * resistance(v, v.cruise_speed_mps);
  return v;
}

VesselModel default_vessel(double length_m) { return scaled_mariner(length_m); }

double resistance(const VesselModel& model, double u) { return -model.X_uu * std::abs(u) * u; }

Eigen::Matrix3d mass_matrix(const VesselModel& m) {
  Eigen::Matrix3d M;
  M << m.m11, 0.0, 0.0, 0.0, m.m22, m.m23, 0.0, m.m23, m.m33;
  return M;
}

Eigen::Matrix3d coriolis_matrix(const VesselModel& m, const Eigen::Vector3d& nu) {
  // Rigid body + added mass Coriolis for a symmetric M (Fossen 2011, eq. 6.43
  // with 6.60 combined): skew-symmetric, so it does no work.
  const double u = nu(0), v = nu(1), r = nu(2);
  const double c13 = -(m.m22 * v + m.m23 * r);
  const double c23 = m.m11 * u;
  Eigen::Matrix3d C;
  C << 0.0, 0.0, c13, 0.0, 0.0, c23, -c13, -c23, 0.0;
  return C;
}

Eigen::Matrix3d damping_matrix(const VesselModel& m, const Eigen::Vector3d& nu) {
  const double u = nu(0), v = nu(1);
  const double au = std::abs(u);
  const double U = std::hypot(u, v);
  // Cubic cross-flow terms divided by U are bounded (|v| <= U); zero at rest.
  const double w = U > 0.0 ? v * v / U : 0.0;
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  D(0, 0) = -m.X_uu * au;
  D.block<2, 2>(1, 1) = au * m.Dbar;
  D(1, 1) -= m.Y_vvv * w;
  D(1, 2) -= m.Y_vvr * w;
  D(2, 1) -= m.N_vvv * w;
  D(2, 2) -= m.N_vvr * w;
  return D;
}

Eigen::Matrix<double, 3, 2> input_matrix(const VesselModel& m, const Eigen::Vector3d& nu) {
  const double U2 = nu(0) * nu(0) + nu(1) * nu(1);
  Eigen::Matrix<double, 3, 2> B;
  B << 1.0, 0.0, 0.0, m.Y_delta * U2, 0.0, m.N_delta * U2;
  return B;
}

Eigen::Vector3d acceleration(const VesselModel& m, const Eigen::Vector3d& nu, double thrust,
                             double delta) {
  const Eigen::Vector2d tau(thrust, delta);
  const Eigen::Vector3d rhs =
      input_matrix(m, nu) * tau - coriolis_matrix(m, nu) * nu - damping_matrix(m, nu) * nu;
  return mass_matrix(m).lu().solve(rhs);
}

double kinetic_energy(const VesselModel& m, const Eigen::Vector3d& nu) {
  return 0.5 * nu.dot(mass_matrix(m) * nu);
}

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;

Vec6 derivative(const VesselModel& m, const Vec6& s, double thrust, double delta) {
  const double psi = s(2);
  const Eigen::Vector3d nu = s.tail<3>();
  const double c = std::cos(psi), sn = std::sin(psi);
  Vec6 d;
  d(0) = c * nu(0) - sn * nu(1);
  d(1) = sn * nu(0) + c * nu(1);
  d(2) = nu(2);
  d.tail<3>() = acceleration(m, nu, thrust, delta);
  return d;
}

}  // namespace

VesselState rk4_step(const VesselModel& m, const VesselState& st, double thrust, double delta,
                     double dt) {
  Vec6 s;
  s << st.x, st.y, st.psi, st.u, st.v, st.r;
  const Vec6 k1 = derivative(m, s, thrust, delta);
  const Vec6 k2 = derivative(m, s + 0.5 * dt * k1, thrust, delta);
  const Vec6 k3 = derivative(m, s + 0.5 * dt * k2, thrust, delta);
  const Vec6 k4 = derivative(m, s + dt * k3, thrust, delta);
  const Vec6 n = s + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return {n(0), n(1), n(2), n(3), n(4), n(5)};
}

}  // namespace safepath::vessel
