#include "safepath/vessel/guidance.hpp"

#include <cmath>
#include <string>

#include "safepath/field/angles.hpp"
#include "safepath/core/error.hpp"

namespace safepath::vessel {

double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

std::vector<field::Point> clean_waypoints(const std::vector<field::Point>& waypoints,
                                          const std::string& where) {
  std::vector<field::Point> out;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const auto& p = waypoints[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      throw core::InputError(where, "point " + std::to_string(i + 1), "finite x and y coordinates");
    if (!out.empty() && std::hypot(p.x - out.back().x, p.y - out.back().y) < 1e-9) continue;
    out.push_back(p);
  }
  if (out.size() < 2)
    throw core::InputError(where, "waypoints",
                         "at least two distinct points (got " + std::to_string(out.size()) + ")");
  return out;
}

LosGuidance::LosGuidance(std::vector<field::Point> waypoints, double lookahead_m,
                         double switch_distance_m)
    : wp_(clean_waypoints(waypoints)), lookahead_(lookahead_m), switch_(switch_distance_m) {}

LosOutput LosGuidance::evaluate(const VesselState& s, double u_dot, double v_dot) const {
  const field::Point a = wp_[k_], b = wp_[k_ + 1];
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  const double gamma = std::atan2(dy, dx);
  const double c = dx / len, sn = dy / len;
  const double px = s.x - a.x, py = s.y - a.y;
  LosOutput o;
  o.segment = k_;
  o.final_segment = k_ + 2 == wp_.size();
  o.along_left = len - (px * c + py * sn);
  o.cross_track = -px * sn + py * c;
  // Desired heading relative to the vessel's heading, kept within pi of it so
  // the heading error is the short way round.
  const double psi_los = gamma + std::atan2(-o.cross_track, lookahead_);
  o.psi_d = s.psi + wrap_angle(psi_los - s.psi);
  // e_dot from the kinematics; d/dt atan2(-e, Delta) = -Delta e_dot / (Delta^2 + e^2).
  const double cp = std::cos(s.psi), sp = std::sin(s.psi);
  const double xdot = cp * s.u - sp * s.v, ydot = sp * s.u + cp * s.v;
  const double e_dot = -xdot * sn + ydot * c;
  const double q = lookahead_ * lookahead_ + o.cross_track * o.cross_track;
  o.psi_d_dot = -lookahead_ * e_dot / q;
  // Inertial acceleration R(psi) [u_dot - r v; v_dot + r u], then
  // psi_d_ddot = -Delta e_ddot / q + 2 Delta e e_dot^2 / q^2.
  const double ax_b = u_dot - s.r * s.v, ay_b = v_dot + s.r * s.u;
  const double xddot = cp * ax_b - sp * ay_b, yddot = sp * ax_b + cp * ay_b;
  const double e_ddot = -xddot * sn + yddot * c;
  o.psi_d_ddot = -lookahead_ * e_ddot / q + 2.0 * lookahead_ * o.cross_track * e_dot * e_dot / (q * q);
  return o;
}

LosOutput LosGuidance::update(const VesselState& s, double u_dot, double v_dot) {
  LosOutput o = evaluate(s, u_dot, v_dot);
  while (!o.final_segment && o.along_left <= switch_) {
    ++k_;
    o = evaluate(s, u_dot, v_dot);
  }
  return o;
}

}  // namespace safepath::vessel
