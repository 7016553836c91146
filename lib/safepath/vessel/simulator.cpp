#include "safepath/vessel/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "safepath/core/math.hpp"
#include "safepath/core/text.hpp"
#include "safepath/core/error.hpp"
#include "safepath/vessel/guidance.hpp"
#include "safepath/vessel/turning_circle.hpp"

namespace safepath::vessel {

std::string to_string(FollowStatus s) {
  switch (s) {
    case FollowStatus::Reached: return "reached";
    case FollowStatus::MissedGoal: return "missed_goal";
    case FollowStatus::TimeLimit: return "time_limit";
    case FollowStatus::Captured: return "captured";
  }
  return "unknown";
}

double distance_to_polyline(const field::Point& p, const std::vector<field::Point>& line) {
  if (line.size() == 1) return std::hypot(p.x - line[0].x, p.y - line[0].y);
  double best = kInf;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double dx = line[i + 1].x - line[i].x, dy = line[i + 1].y - line[i].y;
    const double l2 = dx * dx + dy * dy;
    double t = l2 > 0.0 ? ((p.x - line[i].x) * dx + (p.y - line[i].y) * dy) / l2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, std::hypot(p.x - line[i].x - t * dx, p.y - line[i].y - t * dy));
  }
  return best;
}

namespace {

void check_options(const FollowOptions& o) {
  const auto bad = [](const std::string& field, double v, const std::string& expected) {
    throw core::InputError("follow options", field + " = " + core::format_number(v), expected);
  };
  if (!(o.lookahead_m > 0.0) || !std::isfinite(o.lookahead_m))
    bad("lookahead_m", o.lookahead_m, "a positive look-ahead distance");
  if (!(o.switch_distance_m >= 0.0) || !std::isfinite(o.switch_distance_m))
    bad("switch_distance_m", o.switch_distance_m, "a non-negative switching distance");
  if (!(o.goal_tolerance_m > 0.0) || !std::isfinite(o.goal_tolerance_m))
    bad("goal_tolerance_m", o.goal_tolerance_m, "a positive goal tolerance");
  if (!(o.dt_s > 0.0 && o.dt_s <= kMaxStepS)) bad("dt_s", o.dt_s, "a time step in (0, " + core::format_number(kMaxStepS) + "] s");
  if (!(o.sample_interval_s >= o.dt_s) || !std::isfinite(o.sample_interval_s))
    bad("sample_interval_s", o.sample_interval_s, "a sample interval >= the time step");
  if (!(o.time_limit_s >= 0.0) || !std::isfinite(o.time_limit_s))
    bad("time_limit_s", o.time_limit_s, "a non-negative time limit (0 = automatic)");
  if (!(o.cruise_speed_mps >= 0.0) || !std::isfinite(o.cruise_speed_mps))
    bad("cruise_speed_mps", o.cruise_speed_mps, "a non-negative speed (0 = the model's)");
  if (!(o.capture_time_s >= 0.0) || !std::isfinite(o.capture_time_s))
    bad("capture_time_s", o.capture_time_s, "a non-negative capture time (0 = automatic)");
}

// Where the vessel is in the arrival rule (simulator.hpp).
enum class Phase { Following, RunOut, Homing };

// Pure pursuit of `goal`: the bearing to it and that bearing's rate along the
// vessel's motion (for the heading controller's feed-forward).
struct Bearing {
  double psi = 0.0, psi_dot = 0.0;
};
Bearing bearing_to(const VesselState& s, const field::Point& goal) {
  const double dx = goal.x - s.x, dy = goal.y - s.y;
  const double xdot = s.u * std::cos(s.psi) - s.v * std::sin(s.psi);
  const double ydot = s.u * std::sin(s.psi) + s.v * std::cos(s.psi);
  const double r2 = std::max(dx * dx + dy * dy, 1e-12);
  return {std::atan2(dy, dx), (dy * xdot - dx * ydot) / r2};
}

// True once the goal lies outside the turning circle on its side by the
// manoeuvre's margin: |goal - centre| >= 2 R.
bool goal_clear_of_turn(const VesselState& s, const field::Point& goal, double radius) {
  const double hx = std::cos(s.psi), hy = std::sin(s.psi);
  const double dx = goal.x - s.x, dy = goal.y - s.y;
  const double side = hx * dy - hy * dx >= 0 ? 1.0 : -1.0;  // goal to the left (+) or right (-)
  const double cx = s.x - side * radius * hy, cy = s.y + side * radius * hx;
  return std::hypot(goal.x - cx, goal.y - cy) >= 2.0 * radius;
}

}  // namespace

FollowResult follow_path(const VesselModel& model, const std::vector<field::Point>& waypoints,
                         const FollowOptions& options) {
  const std::vector<field::Point> wp = clean_waypoints(waypoints);
  return follow_path(model, wp, std::atan2(wp[1].y - wp[0].y, wp[1].x - wp[0].x), options);
}

FollowResult follow_path(const VesselModel& model, const std::vector<field::Point>& waypoints,
                         double start_heading_rad, const FollowOptions& o) {
  check_options(o);
  if (!std::isfinite(start_heading_rad))
    throw core::InputError("follow", "start heading", "a finite angle in radians");
  const std::vector<field::Point> wp = clean_waypoints(waypoints);
  const double speed_d = o.cruise_speed_mps > 0.0 ? o.cruise_speed_mps : model.cruise_speed_mps;
  const ControlGains gains = o.gains.value_or(control_gains_for(model));
  const double time_limit =
      o.time_limit_s > 0.0 ? o.time_limit_s : 60.0 + 3.0 * field::polyline_length(wp) / speed_d;
  const long sample_every = std::max(1L, std::lround(o.sample_interval_s / o.dt_s));
  // Time of step k; when 1/dt is a whole number, k / (1/dt) prints cleanly (615.3, not 615.30000000000007).
  const double per_second = std::round(1.0 / o.dt_s);
  const bool whole = std::abs(per_second * o.dt_s - 1.0) < 1e-12;
  const auto time_of = [&](long k) {
    return whole ? static_cast<double>(k) / per_second : static_cast<double>(k) * o.dt_s;
  };

  LosGuidance los(wp, o.lookahead_m, o.switch_distance_m);
  VesselState s;
  const field::Point start = o.start_position.value_or(wp.front());
  if (!std::isfinite(start.x) || !std::isfinite(start.y))
    throw core::InputError("follow options", "start_position", "finite x and y coordinates");
  s.x = start.x;
  s.y = start.y;
  s.psi = start_heading_rad;
  s.u = speed_d;
  ActuatorState act;
  act.thrust = std::min(resistance(model, speed_d), model.thrust_max_N);  // steady at the start

  FollowResult res;
  const auto record = [&](long step) {
    res.trajectory.push_back({time_of(step), s, act.delta, act.thrust});
  };
  const field::Point goal = wp.back();
  // The closest approach so far (checked every step, not only at samples).
  double closest = kInf;
  TrajectorySample at_closest;
  long closest_step = 0;
  long step = 0;
  Phase phase = Phase::Following;
  double limit = time_limit, capture_radius = 0.0, psi_hold = 0.0, last_to_goal = kInf;
  bool faced_goal = false;  // homing: the bow has pointed ahead of the goal's abeam since the run-out
  // Samples recorded before the first capture (all, without one): the
  // cross-track error measures the path following, not the manoeuvre.
  std::size_t following_samples = std::numeric_limits<std::size_t>::max();
  for (;;) {
    // Accelerations under the actuator settings of the previous step (for psi_d_ddot).
    const Eigen::Vector3d nu_dot = acceleration(model, s.nu(), act.thrust, act.delta);
    const double to_goal = std::hypot(s.x - goal.x, s.y - goal.y);
    const double t = time_of(step);
    const bool approaching = to_goal <= closest;
    if (approaching) {
      closest = to_goal;
      at_closest = {t, s, act.delta, act.thrust};
      closest_step = step;
    }
    double psi_d = 0.0, psi_d_dot = 0.0, psi_d_ddot = 0.0;
    bool missed = false;
    if (phase == Phase::Following) {
      const LosOutput g = los.update(s, nu_dot(0), nu_dot(1));
      psi_d = g.psi_d, psi_d_dot = g.psi_d_dot, psi_d_ddot = g.psi_d_ddot;
      missed = g.final_segment && g.along_left <= 0.0 && !approaching;  // past the goal line and moving away
    } else if (phase == Phase::Homing) {
      // Passing abeam (the goal, once ahead, falls behind the bow) while moving away: it missed again.
      const double ahead = (goal.x - s.x) * std::cos(s.psi) + (goal.y - s.y) * std::sin(s.psi);
      faced_goal = faced_goal || ahead > 0.0;
      missed = faced_goal && ahead < 0.0 && to_goal > last_to_goal;
    }
    last_to_goal = to_goal;
    if (to_goal <= o.goal_tolerance_m) {
      res.status = phase == Phase::Following ? FollowStatus::Reached : FollowStatus::Captured;
      break;
    }
    if (missed && !o.goal_capture) {
      res.status = FollowStatus::MissedGoal;
      break;
    }
    if (t >= limit) {
      res.status = FollowStatus::TimeLimit;
      break;
    }
    if (missed) {
      if (res.captures == 0) {
        capture_radius = dubins_turning_radius(model);
        limit = t + (o.capture_time_s > 0.0 ? o.capture_time_s : 60.0 + 8.0 * 2.0 * kPi * capture_radius / speed_d);
        following_samples = res.trajectory.size();
      }
      ++res.captures;
      phase = Phase::RunOut;
      psi_hold = s.psi;
      faced_goal = false;
    }
    if (phase == Phase::RunOut && goal_clear_of_turn(s, goal, capture_radius)) phase = Phase::Homing;
    if (phase == Phase::RunOut) {
      psi_d = psi_hold;
    } else if (phase == Phase::Homing) {
      const Bearing b = bearing_to(s, goal);
      psi_d = b.psi, psi_d_dot = b.psi_dot;
    }
    if (step % sample_every == 0) record(step);
    act = control_step(model, gains, s, act, psi_d, psi_d_dot, psi_d_ddot, speed_d, o.dt_s);
    s = rk4_step(model, s, act.thrust, act.delta, o.dt_s);
    ++step;
  }
  // The run ends at the arrival step, or else at the closest approach: samples
  // after it are dropped and its state is the last one.
  while (!res.trajectory.empty() && res.trajectory.back().t >= at_closest.t) res.trajectory.pop_back();
  res.trajectory.push_back(at_closest);
  res.time_s = time_of(closest_step);
  res.closest_approach_m = closest;
  res.executed.reserve(res.trajectory.size() + 1);
  double sum = 0.0;
  std::size_t following = 0;
  for (const auto& smp : res.trajectory) {
    const field::Point p{smp.state.x, smp.state.y};
    if (res.executed.size() < following_samples) {
      const double d = distance_to_polyline(p, wp);
      res.max_cross_track_m = std::max(res.max_cross_track_m, d);
      sum += d;
      ++following;
    }
    res.executed.push_back(p);
  }
  res.mean_cross_track_m = sum / static_cast<double>(std::max<std::size_t>(following, 1));
  if (arrived(res.status) && closest > 0.0) res.executed.push_back(goal);
  res.length_m = field::polyline_length(res.executed);
  if (res.captures > 0 && following_samples < res.executed.size())
    res.capture_length_m =
        res.length_m - field::polyline_length({res.executed.begin(), res.executed.begin() + following_samples});
  return res;
}

}  // namespace safepath::vessel
