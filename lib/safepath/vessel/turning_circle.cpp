#include "safepath/vessel/turning_circle.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "safepath/field/angles.hpp"
#include "safepath/vessel/controller.hpp"

namespace safepath::vessel {

Circle fit_circle(const std::vector<double>& x, const std::vector<double>& y) {
  // x^2 + y^2 + a x + b y + c = 0, linear in (a, b, c). Centred first for conditioning.
  const std::size_t n = x.size();
  if (n < 3 || y.size() != n) throw std::invalid_argument("fit_circle: need >= 3 points");
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) mx += x[i], my += y[i];
  mx /= n, my /= n;
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd rhs(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i] - mx, yi = y[i] - my;
    A(i, 0) = xi, A(i, 1) = yi, A(i, 2) = 1.0;
    rhs(i) = -(xi * xi + yi * yi);
  }
  const Eigen::Vector3d p = A.colPivHouseholderQr().solve(rhs);
  Circle c;
  c.cx = -p(0) / 2.0 + mx;
  c.cy = -p(1) / 2.0 + my;
  c.radius = std::sqrt(p(0) * p(0) / 4.0 + p(1) * p(1) / 4.0 - p(2));
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::hypot(x[i] - c.cx, y[i] - c.cy) - c.radius;
    ss += d * d;
  }
  c.rms = std::sqrt(ss / n);
  return c;
}

TurningCircleResult turning_circle(const VesselModel& m, double dt, double rudder) {
  rudder = rudder == 0.0 ? m.rudder_max_rad : std::clamp(rudder, -m.rudder_max_rad, m.rudder_max_rad);
  constexpr double two_pi = 2.0 * kPi;
  const ControlGains gains = control_gains_for(m);
  VesselState s;
  s.u = m.cruise_speed_mps;
  ActuatorState act{resistance(m, s.u), 0.0};
  // Generous bound: a steady turn takes 2 pi R / U; this is ~50 revolutions' worth at 4 L radius.
  const double t_max = 50.0 * two_pi * 4.0 * m.length_m / m.cruise_speed_mps;
  TurningCircleResult res;
  std::vector<double> xs, ys;
  double speed_sum = 0.0, r_sum = 0.0, drift_sum = 0.0;
  for (double t = 0.0; std::abs(s.psi) < 2.0 * two_pi; t += dt) {
    if (t > t_max) throw std::runtime_error("turning_circle: the turn did not complete two revolutions");
    res.states.push_back(s);
    if (std::abs(s.psi) >= two_pi) {
      xs.push_back(s.x), ys.push_back(s.y);
      speed_sum += std::hypot(s.u, s.v);
      r_sum += s.r;
      drift_sum += std::atan2(s.v, s.u);
    }
    // Speed controller only; the rudder goes to `rudder` at its rate limit.
    const ActuatorState speed = control_step(m, gains, s, act, s.psi, s.r, 0.0, m.cruise_speed_mps, dt);
    const double step = m.rudder_rate_rad_s * dt;
    act.thrust = speed.thrust;
    act.delta += std::clamp(rudder - act.delta, -step, step);
    s = rk4_step(m, s, act.thrust, act.delta, dt);
  }
  const Circle c = fit_circle(xs, ys);
  res.radius_m = c.radius;
  res.center_x_m = c.cx;
  res.center_y_m = c.cy;
  res.fit_rms_m = c.rms;
  const double n = static_cast<double>(xs.size());
  res.steady_speed_mps = speed_sum / n;
  res.steady_yaw_rate_radps = r_sum / n;
  res.steady_drift_rad = drift_sum / n;
  return res;
}

double minimum_turning_radius(const VesselModel& model) { return turning_circle(model).radius_m; }

double dubins_turning_radius(const VesselModel& model) {
  return minimum_turning_radius(model) * kDubinsRadiusMargin;
}

}  // namespace safepath::vessel
