#pragma once
// Path following: LOS guidance + heading/speed control + RK4 integration of
// the vessel model, from the first waypoint to the goal (the last waypoint).
#include <optional>
#include <string>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/vessel/controller.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/core/settings.hpp"

namespace safepath::vessel {

struct FollowOptions {
  double lookahead_m = 20.0;        // LOS look-ahead Delta (paper: 20 m)
  double switch_distance_m = 0.0;   // R: advance when the along-track distance left <= R (guidance.hpp)
  double goal_tolerance_m = 5.0;    // reached on first coming this close to the goal (the arrival rule below)
  double dt_s = kMaxStepS;          // RK4 step, in (0, kMaxStepS]
  double sample_interval_s = 0.5;   // trajectory recorded every this many seconds
  double time_limit_s = 0.0;        // 0 = automatic: 60 s + 3 x (path length / cruise speed)
  double cruise_speed_mps = 0.0;    // 0 = the model's cruise speed
  std::optional<ControlGains> gains;             // default: control_gains_for(model)
  std::optional<field::Point> start_position;  // default: the first waypoint
  // The goal-capture manoeuvre (below): a vessel that passes the goal outside
  // the tolerance comes round and tries again. Off: such a run ends at its
  // closest approach (MissedGoal), the rule before the manoeuvre.
  bool goal_capture = true;
  double capture_time_s = 0.0;      // a capture's time from the first miss on (0 = automatic: 60 s + 8 turns of the circle)
};

template <class V, class S>
core::if_settings<S, FollowOptions> describe(V& v, S& c) {
  v.setting("lookahead_m", c.lookahead_m, "LOS look-ahead, m");
  v.setting("switch_distance_m", c.switch_distance_m, "LOS acceptance distance R, m");
  v.setting("goal_tolerance_m", c.goal_tolerance_m, "arrival distance, m");
  v.setting("dt_s", c.dt_s, "RK4 step, s");
  v.setting("sample_interval_s", c.sample_interval_s, "trajectory sample interval, s");
  v.setting("time_limit_s", c.time_limit_s, "0: 60 s + 3 x path length / cruise speed");
  v.setting("cruise_speed_mps", c.cruise_speed_mps, "0: the model's cruise speed");
  v.setting("gains", c.gains, "default: control_gains_for(model)");
  v.place("start_position", c.start_position, "default: the path's first waypoint");
  v.setting("goal_capture", c.goal_capture, "come round after passing the goal");
  v.setting("capture_time_s", c.capture_time_s, "0: 60 s + 8 turns of the circle");
}

// The arrival rule, the same for every planner's path (docs/design.md §4.5):
// Reached: the vessel came within goal_tolerance_m of the goal while
// following the path; the run ends at the first step that does. A vessel that
// passes the goal line (through the goal, normal to the final segment) and
// moves away again without coming that close has missed; an operator would
// come round and try again, and so does the goal-capture manoeuvre:
//   1. run out: hold the heading until the goal lies outside the turning
//      circle on its side by a margin, |goal - centre| >= 2 R (R the Dubins
//      radius, turning_circle.hpp: the minimum radius with its margin), so
//      that a turn at that radius can bring the bow onto the goal;
//   2. home: steer for the goal (pure pursuit, psi_d the bearing to it) until
//      within the tolerance (Captured), or until, having faced it, it passes
//      abeam again, when
//      the manoeuvre starts over at 1.
// MissedGoal: the vessel missed and goal_capture is off. TimeLimit: it did
// not arrive before time_limit_s, or, once a capture began, within
// capture_time_s of the first miss (that budget replaces the following's).
// A run that never arrives ends at its closest approach to the goal. An
// executed path includes its capture manoeuvre, so its length and cost count it.
enum class FollowStatus { Reached, MissedGoal, TimeLimit, Captured };  // in this order: OMPL logs number them
// Reached or Captured: the run ends at the goal.
inline bool arrived(FollowStatus s) { return s == FollowStatus::Reached || s == FollowStatus::Captured; }
std::string to_string(FollowStatus s);

struct TrajectorySample {
  double t = 0.0;  // s
  VesselState state;
  double delta = 0.0;   // rad
  double thrust = 0.0;  // N
};

struct FollowResult {
  // Every sample_interval_s up to the end (arrival, or the closest approach of
  // a run that never arrives), plus the state at the end.
  std::vector<TrajectorySample> trajectory;
  // The samples as a polyline; an arriving run's is closed by the straight line
  // (at most goal_tolerance_m) from the arrival point to the goal, so planned
  // and executed paths both end at the goal and their lengths and costs
  // compare like with like.
  std::vector<field::Point> executed;
  FollowStatus status = FollowStatus::TimeLimit;
  double time_s = 0.0;                       // simulated time at the end
  double closest_approach_m = 0.0;           // least distance to the goal over the run (every step)
  double length_m = 0.0;                     // length of `executed`
  double max_cross_track_m = 0.0;            // max over samples of distance to the planned polyline,
  double mean_cross_track_m = 0.0;           // and their mean (time-uniform), both before any capture
  int captures = 0;                          // capture manoeuvres begun (0: the path alone)
  double capture_length_m = 0.0;             // length of `executed` from the first miss on
};

// Starts at waypoints[0] (or options.start_position) at cruise speed, heading
// along the first segment.
FollowResult follow_path(const VesselModel& model, const std::vector<field::Point>& waypoints,
                         const FollowOptions& options = {});
// Starts at waypoints[0] (or options.start_position) at cruise speed with the given heading (rad, from +x, CCW).
FollowResult follow_path(const VesselModel& model, const std::vector<field::Point>& waypoints,
                         double start_heading_rad, const FollowOptions& options = {});

// Distance from p to the nearest point of a polyline (at least one point).
double distance_to_polyline(const field::Point& p, const std::vector<field::Point>& polyline);

}  // namespace safepath::vessel
