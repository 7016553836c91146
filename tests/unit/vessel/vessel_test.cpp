// Physics and behaviour of the vessel simulator (lib/safepath/vessel/).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "safepath/core/math.hpp"
#include "safepath/core/error.hpp"
#include "safepath/vessel/component_form.hpp"
#include "safepath/vessel/controller.hpp"
#include "safepath/vessel/guidance.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

using namespace safepath;
using namespace safepath::vessel;

namespace {

using safepath::kPi;

// Uniform in [a, b] from an explicit transform of mt19937_64 (platform independent).
double uniform(std::mt19937_64& g, double a, double b) {
  return a + (b - a) * (static_cast<double>(g() >> 11) * 0x1.0p-53);
}

// Straight, arc, straight: the Dubins words the RRT* planner produces,
// sampled every ~1 m. `left` chooses the turn direction.
std::vector<field::Point> straight_arc_straight(double radius, double turn_rad, bool left) {
  std::vector<field::Point> p;
  for (double x = 0.0; x <= 100.0; x += 1.0) p.push_back({20.0 + x, 40.0});
  const double sign = left ? 1.0 : -1.0;
  const double cx = 120.0, cy = 40.0 + sign * radius;
  const int n = static_cast<int>(std::ceil(radius * turn_rad));
  for (int i = 1; i <= n; ++i) {
    const double a = turn_rad * i / n;  // angle turned
    p.push_back({cx + radius * std::sin(a), cy - sign * radius * std::cos(a)});
  }
  const double hx = std::cos(sign * turn_rad), hy = std::sin(sign * turn_rad);
  const field::Point end = p.back();
  for (double s = 1.0; s <= 100.0; s += 1.0) p.push_back({end.x + s * hx, end.y + s * hy});
  return p;
}

}  // namespace

TEST(VesselModel, MassSymmetricPositiveDefiniteAndCoriolisSkew) {
  const VesselModel m = default_vessel();
  const Eigen::Matrix3d M = mass_matrix(m);
  EXPECT_EQ((M - M.transpose()).norm(), 0.0);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(M);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  std::mt19937_64 g(7);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d nu(uniform(g, -2, 2), uniform(g, -1, 1), uniform(g, -0.5, 0.5));
    const Eigen::Matrix3d C = coriolis_matrix(m, nu);
    EXPECT_LT((C + C.transpose()).norm(), 1e-12 * (1.0 + C.norm()));
    // Damping dissipates, nu^T D(nu) nu >= 0, for forward motion with drift
    // |v/u| <= 0.2 and any yaw rate up to |r L / u| = 3 (the cubic PMM fit
    // stops being dissipative beyond ~14 deg of drift; see model.cpp).
    const double u = std::abs(nu(0)) + 0.05;
    const Eigen::Vector3d fwd(u, 0.2 * nu(1) * u, 6.0 * nu(2) * u / m.length_m);
    EXPECT_GE(fwd.dot(damping_matrix(m, fwd) * fwd), 0.0) << fwd.transpose();
  }
}

TEST(VesselModel, FroudeScaling) {
  // Same prime-system numbers at two lengths: speeds scale with sqrt(L),
  // lengths (the turning radius) with L, forces with L^3.
  const VesselModel a = default_vessel(6.0), b = default_vessel(24.0);
  EXPECT_NEAR(b.cruise_speed_mps / a.cruise_speed_mps, 2.0, 1e-12);
  EXPECT_NEAR(b.thrust_max_N / a.thrust_max_N, 64.0, 1e-9);
  EXPECT_NEAR(a.rudder_rate_rad_s / b.rudder_rate_rad_s, 2.0, 1e-12);
  EXPECT_NEAR(minimum_turning_radius(b) / minimum_turning_radius(a), 4.0, 1e-3);
  EXPECT_THROW(default_vessel(0.0), core::InputError);
  EXPECT_THROW(default_vessel(std::nan("")), core::InputError);
}

TEST(VesselModel, NoInputDissipatesEnergy) {
  const VesselModel m = default_vessel();
  const double U = m.cruise_speed_mps;
  const std::vector<Eigen::Vector3d> starts{
      {U, 0.0, 0.0}, {U, 0.1 * U, 0.05}, {U, -0.15 * U, 0.08}, {0.5 * U, 0.05, -0.1}, {U, 0.0, -0.2}};
  for (const auto& nu0 : starts) {
    VesselState s;
    s.u = nu0(0), s.v = nu0(1), s.r = nu0(2);
    const double e0 = kinetic_energy(m, s.nu());
    double e = e0;
    for (int k = 0; k < 20000; ++k) {  // 1000 s
      s = rk4_step(m, s, 0.0, 0.0, 0.05);
      const double en = kinetic_energy(m, s.nu());
      ASSERT_LE(en, e * (1.0 + 1e-12)) << "energy rose at step " << k << " from " << nu0.transpose();
      e = en;
    }
    EXPECT_LT(e, 0.02 * e0) << nu0.transpose();
    EXPECT_LT(std::abs(s.u), 0.15 * U);
  }
}

TEST(ComponentForm, MatchesMatrixForm) {
  const VesselModel m = default_vessel();
  std::mt19937_64 g(11);
  for (int i = 0; i < 500; ++i) {
    const double u = uniform(g, 0.05, 2.5), v = uniform(g, -0.6, 0.6), r = uniform(g, -0.4, 0.4);
    const double thrust = uniform(g, 0.0, m.thrust_max_N), delta = uniform(g, -0.6, 0.6);
    const Eigen::Vector3d nu(u, v, r);
    const Eigen::Vector3d a = acceleration(m, nu, thrust, delta);
    const ComponentForm f = component_form(m, nu, delta);
    const double tol = 1e-10 * (1.0 + a.norm());
    EXPECT_NEAR(f.F_u + f.b_u * thrust, a(0), tol);
    EXPECT_NEAR(f.X * r + f.Y * v + f.sway_rest, a(1), tol);
    EXPECT_NEAR(f.F_r + f.b_r * delta, a(2), tol);
    // Moe et al.'s standing assumption: sway is damped, Y(u) < 0 for u > 0.
    EXPECT_LT(f.Y, 0.0);
  }
}

TEST(Guidance, DesiredHeadingRateMatchesFiniteDifference) {
  LosGuidance los({{0, 0}, {100, 30}}, 20.0, 5.0);
  VesselState s;
  s.x = 10, s.y = 12, s.psi = 0.3, s.u = 1.4, s.v = -0.1, s.r = 0.0;
  const LosOutput o = los.update(s);
  const double h = 1e-5;
  VesselState s2 = s;
  const double c = std::cos(s.psi), sn = std::sin(s.psi);
  s2.x += h * (c * s.u - sn * s.v);
  s2.y += h * (sn * s.u + c * s.v);
  const LosOutput o2 = los.update(s2);
  EXPECT_NEAR((o2.psi_d - o.psi_d) / h, o.psi_d_dot, 1e-6);
  // Second derivative: advance the state by h with body accelerations (u_dot, v_dot).
  const double u_dot = 0.03, v_dot = -0.02;
  s.r = 0.05;
  const LosOutput p = los.update(s, u_dot, v_dot);
  VesselState s3 = s;
  s3.x += h * (c * s.u - sn * s.v);
  s3.y += h * (sn * s.u + c * s.v);
  s3.psi += h * s.r;
  s3.u += h * u_dot;
  s3.v += h * v_dot;
  const LosOutput p3 = los.update(s3, u_dot, v_dot);
  EXPECT_NEAR((p3.psi_d_dot - p.psi_d_dot) / h, p.psi_d_ddot, 1e-6);
  EXPECT_GT(std::abs(p.psi_d_ddot), 1e-4);  // the check is not vacuous
  // Left of the segment: positive e and a desired heading turning back right.
  EXPECT_GT(o.cross_track, 0.0);
  EXPECT_LT(o.psi_d, std::atan2(30.0, 100.0));
}

TEST(Guidance, SwitchesWithinSwitchingDistance) {
  LosGuidance los({{0, 0}, {50, 0}, {50, 50}, {0, 50}}, 20.0, 10.0);
  VesselState s;
  s.x = 39.0;
  EXPECT_EQ(los.update(s).segment, 0u);
  s.x = 41.0;  // 9 m left on segment 0
  EXPECT_EQ(los.update(s).segment, 1u);
  s.x = 50.0, s.y = 45.0;  // 5 m left on segment 1: final segment next, never beyond
  const LosOutput o = los.update(s);
  EXPECT_EQ(o.segment, 2u);
  EXPECT_TRUE(o.final_segment);
}

TEST(Guidance, WithZeroAcceptanceSwitchesWhenTheProgressPassesTheSegmentEnd) {
  LosGuidance los({{0, 0}, {50, 0}, {51, 0}, {52, 0}, {52, 40}}, 20.0, 0.0);
  VesselState s;
  s.x = 49.9, s.y = -3.0;  // 0.1 m short of the end, 3 m to the right
  LosOutput o = los.update(s);
  EXPECT_EQ(o.segment, 0u);
  EXPECT_NEAR(o.along_left, 0.1, 1e-12);   // from the projection onto the segment ...
  EXPECT_NEAR(o.cross_track, -3.0, 1e-12); // ... signed, positive to the left
  s.x = 52.5;  // past two 1 m segments in one step, onto the final one
  o = los.update(s);
  EXPECT_EQ(o.segment, 3u);
  EXPECT_TRUE(o.final_segment);
  EXPECT_NEAR(o.cross_track, -0.5, 1e-12);  // 0.5 m east of the northbound leg: to its right
}

TEST(Follow, StraightLineConvergesFromOffset) {
  const VesselModel m = default_vessel();
  FollowOptions opt;
  opt.start_position = field::Point{0.0, 20.0};
  const FollowResult r = follow_path(m, {{0, 0}, {500, 0}}, 0.0, opt);
  EXPECT_EQ(r.status, FollowStatus::Reached);
  double worst_late = 0.0, overshoot = 0.0;
  for (const auto& s : r.trajectory) {
    if (s.state.x > 300.0) worst_late = std::max(worst_late, std::abs(s.state.y));
    overshoot = std::max(overshoot, -s.state.y);
  }
  EXPECT_LT(worst_late, 0.01);
  EXPECT_LT(overshoot, 1.0);  // converges without swinging far across the line
}

// The arrival rule: a run ends where the vessel first comes within the goal
// tolerance, whatever the direction of the path's last few centimetres.
TEST(Follow, AFinalStubAgainstThePathStillArrivesWithoutOvershoot) {
  const VesselModel m = default_vessel();
  const field::Point goal{199.5, 0.5};
  const FollowOptions opt;  // tolerance 5 m
  const FollowResult r = follow_path(m, {{0, 0}, {200, 0}, goal});  // the last 0.71 m point back north-west
  ASSERT_EQ(r.status, FollowStatus::Reached);
  const auto to_goal = [&](const TrajectorySample& s) { return std::hypot(s.state.x - goal.x, s.state.y - goal.y); };
  for (std::size_t i = 0; i + 1 < r.trajectory.size(); ++i) EXPECT_GT(to_goal(r.trajectory[i]), opt.goal_tolerance_m);
  EXPECT_LE(to_goal(r.trajectory.back()), opt.goal_tolerance_m);
  EXPECT_LT(r.trajectory.back().state.x, goal.x);  // it stops short, not past the goal
  // The executed polyline is closed to the goal, so it compares with the planned one.
  EXPECT_EQ(r.executed.back().x, goal.x);
  EXPECT_EQ(r.executed.back().y, goal.y);
  EXPECT_EQ(r.executed.size(), r.trajectory.size() + 1);
  EXPECT_NEAR(r.length_m, 199.5, 0.5);
  EXPECT_DOUBLE_EQ(r.closest_approach_m, to_goal(r.trajectory.back()));
}

TEST(Follow, ARunThatNeverArrivesEndsAtItsClosestApproach) {
  const VesselModel m = default_vessel();
  FollowOptions opt;
  opt.goal_tolerance_m = 0.25;  // tighter than the vessel can settle after a sharp final turn
  opt.goal_capture = false;     // the rule without the manoeuvre
  const field::Point goal{100, 25};
  const FollowResult r = follow_path(m, {{0, 0}, {100, 0}, goal}, opt);
  ASSERT_EQ(r.status, FollowStatus::MissedGoal);
  double least = 1e9;
  for (const auto& s : r.trajectory) least = std::min(least, std::hypot(s.state.x - goal.x, s.state.y - goal.y));
  const auto& last = r.trajectory.back();
  EXPECT_DOUBLE_EQ(std::hypot(last.state.x - goal.x, last.state.y - goal.y), least);  // the end is the closest
  EXPECT_DOUBLE_EQ(r.closest_approach_m, least);
  EXPECT_GT(r.closest_approach_m, opt.goal_tolerance_m);
  EXPECT_EQ(r.time_s, last.t);
  EXPECT_EQ(r.executed.size(), r.trajectory.size());  // not closed: it never arrived
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) EXPECT_LT(r.trajectory[i - 1].t, r.trajectory[i].t);
}

// The goal-capture manoeuvre: a goal 8 m past a right-angle corner is inside
// the vessel's turn, so it sweeps past; without the manoeuvre the run ends
// missed, with it the vessel runs out, comes round and arrives, and the loop
// counts in the executed length.
TEST(Follow, AVesselThatOvershootsComesRoundAndArrives) {
  const VesselModel m = default_vessel();
  const std::vector<field::Point> path{{0, 0}, {100, 0}, {100, 8}};
  const field::Point goal = path.back();
  FollowOptions off;
  off.goal_capture = false;
  const FollowResult missed = follow_path(m, path, off);
  ASSERT_EQ(missed.status, FollowStatus::MissedGoal);
  ASSERT_GT(missed.closest_approach_m, off.goal_tolerance_m);

  const FollowResult r = follow_path(m, path);
  ASSERT_EQ(r.status, FollowStatus::Captured);
  EXPECT_TRUE(arrived(r.status));
  EXPECT_GE(r.captures, 1);
  EXPECT_LE(r.captures, 2);  // it comes round, not back and forth
  const auto& last = r.trajectory.back().state;
  EXPECT_LE(std::hypot(last.x - goal.x, last.y - goal.y), FollowOptions{}.goal_tolerance_m);
  EXPECT_EQ(r.executed.back().x, goal.x);  // closed to the goal like a direct arrival
  EXPECT_EQ(r.executed.back().y, goal.y);
  // Up to the miss the two runs are the same run.
  for (std::size_t i = 0; i + 1 < missed.trajectory.size(); ++i) {
    EXPECT_EQ(r.trajectory[i].state.x, missed.trajectory[i].state.x) << i;
    EXPECT_EQ(r.trajectory[i].state.y, missed.trajectory[i].state.y) << i;
  }
  // The manoeuvre's length counts: at least a half turn at the turning radius more than the missed run.
  const double radius = dubins_turning_radius(m);
  EXPECT_GT(r.capture_length_m, kPi * radius);
  EXPECT_LT(r.capture_length_m, r.length_m - missed.length_m + 10.0);  // from the last sample before the miss
  EXPECT_GT(r.length_m, missed.length_m + kPi * radius);
  EXPECT_NEAR(r.length_m, field::polyline_length(r.executed), 1e-9);
  // The cross-track error is the path following's up to the miss, not the loop's.
  double loop_max = 0;
  for (const auto& smp : r.trajectory)
    loop_max = std::max(loop_max, distance_to_polyline({smp.state.x, smp.state.y}, path));
  EXPECT_GE(r.max_cross_track_m, missed.max_cross_track_m);
  EXPECT_LT(r.max_cross_track_m, loop_max);
  // Deterministic.
  const FollowResult again = follow_path(m, path);
  EXPECT_EQ(again.length_m, r.length_m);
  EXPECT_EQ(again.time_s, r.time_s);
}

// A capture that cannot finish in its time ends at its closest approach, as
// any run that never arrives, and says so.
TEST(Follow, ACaptureOutOfTimeEndsAtTheClosestApproach) {
  const VesselModel m = default_vessel();
  FollowOptions o;
  o.capture_time_s = 2.0;  // far too short to come round
  const FollowResult r = follow_path(m, {{0, 0}, {100, 0}, {100, 8}}, o);
  ASSERT_EQ(r.status, FollowStatus::TimeLimit);
  EXPECT_GE(r.captures, 1);
  const auto& last = r.trajectory.back().state;
  EXPECT_DOUBLE_EQ(std::hypot(last.x - 100, last.y - 8), r.closest_approach_m);
  EXPECT_EQ(r.executed.size(), r.trajectory.size());  // not closed: it never arrived
  FollowOptions bad;
  bad.capture_time_s = -1;
  EXPECT_THROW(follow_path(m, {{0, 0}, {100, 0}}, bad), core::InputError);
}

TEST(TurningCircle, StableUnderHalvedStepAndConsistent) {
  const VesselModel m = default_vessel();
  const TurningCircleResult a = turning_circle(m, 0.05), b = turning_circle(m, 0.025);
  EXPECT_NEAR(a.radius_m, b.radius_m, 1e-4 * a.radius_m);
  // The steady part is a circle, and R = U / |r| for a steady turn.
  EXPECT_LT(a.fit_rms_m, 1e-3 * a.radius_m);
  // The hardest turn stays inside the drift range where the damping dissipates.
  EXPECT_LT(std::abs(a.steady_drift_rad), 0.2);
  EXPECT_NEAR(a.radius_m * std::abs(a.steady_yaw_rate_radps), a.steady_speed_mps, 1e-3 * a.steady_speed_mps);
  // The field needs a Dubins radius of 10-25 m; the planners get R x margin.
  EXPECT_GT(a.radius_m, 10.0);
  EXPECT_LT(dubins_turning_radius(m), 25.0);
  EXPECT_DOUBLE_EQ(dubins_turning_radius(m), a.radius_m * kDubinsRadiusMargin);
  // A smaller rudder angle turns wider.
  EXPECT_GT(turning_circle(m, 0.05, 0.5 * m.rudder_max_rad).radius_m, 1.3 * a.radius_m);
}

TEST(Follow, DubinsLikePathWithinBound) {
  const VesselModel m = default_vessel();
  const double R = dubins_turning_radius(m);
  for (bool left : {true, false}) {
    for (double turn : {0.5 * kPi, kPi}) {
      const auto path = straight_arc_straight(R, turn, left);
      // Handing over 10 m early anticipates the arc: 1.6 m max and 0.4 m
      // mean cross-track error measured; length within 3 %.
      FollowOptions early;
      early.switch_distance_m = 10.0;
      const FollowResult r = follow_path(m, path, early);
      EXPECT_EQ(r.status, FollowStatus::Reached);
      EXPECT_LT(r.max_cross_track_m, 2.5) << "left=" << left << " turn=" << turn;
      EXPECT_LT(r.mean_cross_track_m, 0.5);
      EXPECT_NEAR(r.length_m, field::polyline_length(path), 0.03 * field::polyline_length(path));
      // Switching at each 1 m chord's end (the default) steers along the
      // chord just passed: the heading lags the arc and the vessel swings
      // outside it, so the executed path is longer (measured 6.9-7.7 m off at
      // most, 4-9 % longer), yet within half a turning radius.
      const FollowResult d = follow_path(m, path);
      EXPECT_EQ(d.status, FollowStatus::Reached);
      EXPECT_GT(d.length_m, field::polyline_length(path));
      EXPECT_GT(d.max_cross_track_m, r.max_cross_track_m);
      EXPECT_LT(d.max_cross_track_m, 0.5 * R);
    }
  }
}

// A staircase of 90-degree grid moves (east, north, ...), then a long leg to
// the goal so the run ends on the path.
std::vector<field::Point> staircase(double leg, int steps) {
  std::vector<field::Point> p{{10, 10}};
  for (int i = 0; i < steps; ++i) {
    const auto q = p.back();
    p.push_back(i % 2 == 0 ? field::Point{q.x + leg, q.y} : field::Point{q.x, q.y + leg});
  }
  p.push_back({p.back().x + 100.0, p.back().y});
  return p;
}

TEST(Follow, ZigZagGridPathExecutedLonger) {
  const VesselModel m = default_vessel();
  // Legs longer than the turning diameter: every corner costs an overshoot
  // and a swing back, so the executed path is longer than the planned one.
  const auto coarse = staircase(40.0, 8);
  const FollowResult r = follow_path(m, coarse);
  EXPECT_EQ(r.status, FollowStatus::Reached);
  EXPECT_GT(r.length_m, 1.01 * field::polyline_length(coarse));
  EXPECT_GT(r.max_cross_track_m, minimum_turning_radius(m) / 2.0);
  // Steps far below the turning radius (an A* staircase of 2 m cells): a
  // 10 m acceptance distance skips them and the vessel runs near the mean
  // line, shorter than planned; switching at each step's end (the default)
  // makes it answer every step, and it is not shorter.
  const auto fine = staircase(2.0, 60);
  FollowOptions early;
  early.switch_distance_m = 10.0;
  const FollowResult f = follow_path(m, fine, early);
  EXPECT_EQ(f.status, FollowStatus::Reached);
  EXPECT_LT(f.length_m, 0.95 * field::polyline_length(fine));
  EXPECT_LT(f.max_cross_track_m, minimum_turning_radius(m) / 2.0);
  const FollowResult g = follow_path(m, fine);
  EXPECT_EQ(g.status, FollowStatus::Reached);
  EXPECT_GT(g.length_m, field::polyline_length(fine));
  // And the coarse staircase is cut shorter by an early hand-over too.
  EXPECT_LT(follow_path(m, coarse, early).length_m, r.length_m);
}

TEST(Follow, TimeLimitEndsTheRun) {
  const VesselModel m = default_vessel();
  FollowOptions opt;
  opt.time_limit_s = 10.0;
  const FollowResult r = follow_path(m, {{0, 0}, {300, 0}}, opt);
  EXPECT_EQ(r.status, FollowStatus::TimeLimit);
  EXPECT_DOUBLE_EQ(r.time_s, 10.0);
  EXPECT_DOUBLE_EQ(r.trajectory.back().t, 10.0);
  EXPECT_EQ(r.trajectory.size(), 21u);  // t = 0, 0.5, ..., 10
  EXPECT_NEAR(r.length_m, 10.0 * m.cruise_speed_mps, 1e-6);
}

TEST(Follow, BadInputIsAnError) {
  const VesselModel m = default_vessel();
  EXPECT_THROW(follow_path(m, {}), core::InputError);
  EXPECT_THROW(follow_path(m, {{1, 1}}), core::InputError);
  EXPECT_THROW(follow_path(m, {{1, 1}, {1, 1}}), core::InputError);  // one distinct point
  EXPECT_THROW(follow_path(m, {{0, 0}, {std::nan(""), 1}}), core::InputError);
  EXPECT_THROW(follow_path(m, {{0, 0}, {10, 0}}, std::nan("")), core::InputError);
  FollowOptions opt;
  opt.dt_s = 0.1;  // above the 0.05 s bound
  EXPECT_THROW(follow_path(m, {{0, 0}, {10, 0}}, opt), core::InputError);
}

TEST(Follow, ActuatorLimitsRespected) {
  const VesselModel m = default_vessel();
  FollowOptions opt;
  opt.sample_interval_s = opt.dt_s;  // every step
  const FollowResult r = follow_path(m, {{10, 10}, {100, 10}, {100, 60}, {10, 20}}, opt);
  double max_delta = 0.0;
  for (std::size_t i = 0; i < r.trajectory.size(); ++i) {
    const auto& s = r.trajectory[i];
    max_delta = std::max(max_delta, std::abs(s.delta));
    EXPECT_LE(std::abs(s.delta), m.rudder_max_rad + 1e-12);
    EXPECT_GE(s.thrust, 0.0);
    EXPECT_LE(s.thrust, m.thrust_max_N);
    if (i > 0) {
      EXPECT_LE(std::abs(s.delta - r.trajectory[i - 1].delta), m.rudder_rate_rad_s * opt.dt_s + 1e-12);
    }
  }
  EXPECT_NEAR(max_delta, m.rudder_max_rad, 1e-9);  // the sharp corners need the full rudder
}

