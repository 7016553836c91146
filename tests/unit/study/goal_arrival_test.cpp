// Goal arrival, the same rule for every planner: a run ends where the vessel
// first comes within the goal tolerance, or else at its closest approach, so
// no executed path includes an overshoot.
//   - The final approaches of the reference run's A* paths in b and e before
//     A*'s endpoints touched every cell (a 0.71 m stub back north-west at the
//     corner goal (246, 246)) are followed to the goal: the vessel passes within
//     1.4 m, and the goal-line rule had scored both `missed_goal`.
//   - Every planner's path on the truth of b and e ends where the vessel first
//     comes within the tolerance (directly, or after the goal-capture
//     manoeuvre) or at its closest approach, and its status says which.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

namespace safepath {
namespace {

using vessel::FollowResult;
using vessel::FollowStatus;

// The along-track position of p past `goal` in the direction `heading`.
double past(const field::Point& p, const field::Point& goal, double heading) {
  return (p.x - goal.x) * std::cos(heading) + (p.y - goal.y) * std::sin(heading);
}

void expect_no_overshoot(const FollowResult& r, const field::Point& goal, double tolerance, const std::string& what) {
  double least = 1e300;
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const auto& s = r.trajectory[i].state;
    const double d = std::hypot(s.x - goal.x, s.y - goal.y);
    least = std::min(least, d);
    if (i + 1 < r.trajectory.size()) {
      EXPECT_GT(d, tolerance) << what << ": sample " << i << " arrived before the end";
    }
  }
  const auto& end = r.trajectory.back().state;
  EXPECT_EQ(std::hypot(end.x - goal.x, end.y - goal.y), least) << what << ": the end is the closest sample";
  EXPECT_EQ(vessel::arrived(r.status), r.closest_approach_m <= tolerance) << what;
  if (vessel::arrived(r.status)) {
    EXPECT_EQ(r.executed.back().x, goal.x) << what;
    EXPECT_EQ(r.executed.back().y, goal.y) << what;
  }
}

// A diagonal staircase of cell centres from (x, y) to (x + n, y + n).
std::vector<field::Point> diagonal(double x, double y, int n) {
  std::vector<field::Point> p;
  for (int k = 0; k <= n; ++k) p.push_back({x + k, y + k});
  return p;
}

TEST(GoalArrival, TheReferenceRunsAStarApproachesInBAndEReachTheGoal) {
  const vessel::VesselModel vessel = vessel::default_vessel(6.0);
  const field::Point goal{246, 246};
  // b: north-east on the diagonal, one cell north, the stub.
  std::vector<field::Point> b = diagonal(185.5, 183.5, 61);  // to (246.5, 244.5)
  b.push_back({246.5, 245.5});
  b.push_back(goal);
  // e: the diagonal to (246.5, 239.5), six cells north, the stub.
  std::vector<field::Point> e = diagonal(186.5, 179.5, 60);
  for (int k = 1; k <= 6; ++k) e.push_back({246.5, 239.5 + k});
  e.push_back(goal);
  const vessel::FollowOptions fo;
  for (const auto& [id, path] : {std::pair<const char*, std::vector<field::Point>>{"b", b}, {"e", e}}) {
    const FollowResult r = vessel::follow_path(vessel, path, std::atan2(1.0, 1.0), fo);
    EXPECT_EQ(r.status, FollowStatus::Reached) << id << ", closest approach " << r.closest_approach_m << " m";
    expect_no_overshoot(r, goal, fo.goal_tolerance_m, id);
    for (const auto& s : r.trajectory) EXPECT_LT(past({s.state.x, s.state.y}, goal, std::atan2(1.0, 1.0)), 0.0) << id;
  }
}

TEST(GoalArrival, EveryPlannersRunOnTheTruthOfBAndEEndsWithoutOvershoot) {
  const vessel::VesselModel vessel = vessel::default_vessel(6.0);
  plan::PlannerSettings settings;
  settings.turning_radius = vessel::dubins_turning_radius(vessel);
  settings.iterations = 1500;
  int reached = 0;
  for (const char* id : {"b", "e"}) {
    const scenario::Scenario sc = scenario::load_scenario(id, SAFEPATH_SCENARIO_DIR);
    const plan::CostField cost = plan::cost_field(sc.truth);
    const plan::Pose start = sc.start, goal = sc.goal;
    for (const char* planner : {"astar", "rrtstar"}) {
      const plan::PlanResult p = plan::plan_path(planner, cost, start, goal, 0.75, settings);
      ASSERT_EQ(p.status, plan::PlanStatus::Solved) << id << " " << planner;
      const vessel::FollowOptions fo;
      const FollowResult r = vessel::follow_path(vessel, p.path, start.heading, fo);
      expect_no_overshoot(r, goal.position(), fo.goal_tolerance_m, std::string(id) + " " + planner);
      reached += r.status == FollowStatus::Reached;
    }
  }
  EXPECT_GE(reached, 3);  // e's A* path on the truth turns north 7 m before the goal: the vessel swings 5.04 m wide
}

}  // namespace
}  // namespace safepath
