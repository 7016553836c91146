#pragma once
// Line-of-sight guidance along a waypoint polyline (Fossen 2011, ch. 10;
// Moe et al. 2014): psi_d = gamma_k + atan2(-e, Delta), gamma_k the bearing of
// the active segment, e the signed cross-track error (positive to the left of
// the segment), Delta the look-ahead distance.
//
// Both e and the along-track progress s come from projecting the vessel onto
// the active segment k (waypoint k to k + 1, length L_k). The switching rule
// is Fossen's along-track form of the acceptance test: segment k is left for
// k + 1 once L_k - s <= R, R the switch (acceptance) distance; several short
// segments can be passed in one step. R = 0 switches exactly when the progress
// passes the segment's end, so the vessel is steered along every segment of
// the planned path; R > 0 hands over early and cuts each corner by up to R.
// The default (simulator.hpp) is R = 0: the planners' waypoints are 1 m
// apart, far closer than any acceptance distance sized to the hull (Fossen
// suggests about two hull lengths), which would skip ahead by R and measure
// the rule, not the vessel.
#include <cstddef>
#include <string>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/vessel/model.hpp"

namespace safepath::vessel {

struct LosOutput {
  double psi_d = 0.0;        // desired heading (rad), continuous along the segment
  double psi_d_dot = 0.0;    // its time derivative along the current motion (rad/s)
  double psi_d_ddot = 0.0;   // second derivative, given the body accelerations (rad/s^2)
  double cross_track = 0.0;  // e (m), positive = vessel left of the segment
  double along_left = 0.0;   // along-track distance left on the active segment (m)
  std::size_t segment = 0;   // active segment k (from waypoint k to k + 1)
  bool final_segment = false;
};

class LosGuidance {
 public:
  // `waypoints` must have at least two points and no zero-length segments
  // (see clean_waypoints); lookahead and switch distance in metres.
  LosGuidance(std::vector<field::Point> waypoints, double lookahead_m, double switch_distance_m);

  // Advances the active segment if due, then evaluates the guidance law.
  // u_dot, v_dot: body accelerations used for psi_d_ddot (the simulator passes
  // those of the previous step: the current ones depend on the rudder that the
  // controller is about to choose).
  LosOutput update(const VesselState& s, double u_dot = 0.0, double v_dot = 0.0);
  std::size_t segment() const { return k_; }

 private:
  LosOutput evaluate(const VesselState& s, double u_dot, double v_dot) const;
  std::vector<field::Point> wp_;
  double lookahead_;
  double switch_;
  std::size_t k_ = 0;
};

// Validates a polyline (finite coordinates, at least two distinct points) and
// drops consecutive duplicates. Throws core::InputError naming `where`.
std::vector<field::Point> clean_waypoints(const std::vector<field::Point>& waypoints,
                                          const std::string& where = "path");

// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace safepath::vessel
