#pragma once
// The turning-circle manoeuvre (IMO-style, at the rudder limit): the vessel
// runs straight at cruise speed, the rudder is put hard over (at its rate
// limit) while the speed controller keeps asking for cruise speed, and once
// the turn is steady (after the first full revolution) a circle is fitted
// (algebraic least squares, Kasa) to the positions of the second revolution.
// The planners' Dubins radius is that radius times a margin.
#include <vector>

#include "safepath/vessel/model.hpp"

namespace safepath::vessel {

struct TurningCircleResult {
  double radius_m = 0.0;           // fitted steady turning radius
  double center_x_m = 0.0, center_y_m = 0.0;
  double fit_rms_m = 0.0;          // rms radial residual of the fit
  double steady_speed_mps = 0.0;   // mean total speed |(u, v)| in the fitted part
  double steady_yaw_rate_radps = 0.0;
  double steady_drift_rad = 0.0;   // mean drift angle atan2(v, u)
  std::vector<VesselState> states; // every step, for plotting
};

// Runs the manoeuvre with step dt (s) and rudder command `rudder_rad`
// (0 = the model's rudder limit; larger values are clamped to it). Positive
// rudder turns clockwise (N_delta < 0), negative counter-clockwise.
TurningCircleResult turning_circle(const VesselModel& model, double dt_s = kMaxStepS,
                                   double rudder_rad = 0.0);

// Least-squares circle through points (x, y); returns {cx, cy, radius, rms}.
struct Circle {
  double cx = 0.0, cy = 0.0, radius = 0.0, rms = 0.0;
};
Circle fit_circle(const std::vector<double>& x, const std::vector<double>& y);

// Margin on the measured radius for the planners: 25 %, leaving rudder
// authority for cross-track corrections while on a Dubins arc.
constexpr double kDubinsRadiusMargin = 1.25;

// Minimum turning radius at cruise speed (turning_circle at the rudder limit).
double minimum_turning_radius(const VesselModel& model);
// The radius the Dubins planner uses: minimum_turning_radius x kDubinsRadiusMargin.
double dubins_turning_radius(const VesselModel& model);

}  // namespace safepath::vessel
