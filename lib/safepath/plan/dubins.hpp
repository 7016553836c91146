#pragma once
// Shortest Dubins curves (Dubins 1957; word formulas as in Shkel & Lumelsky
// 2001): the shortest path of bounded curvature between two poses, a sequence
// of three segments from {L, S, R}. Written here rather than taken from OMPL
// 1.5.2, whose solver aborts on valid queries through absolute-tolerance
// asserts; this one evaluates all six words with wrap and rounding tolerances
// and never aborts.
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/plan/path.hpp"

namespace safepath::plan {

enum class DubinsWord { LSL, RSR, LSR, RSL, RLR, LRL };
const char* to_string(DubinsWord word);

struct DubinsCurve {
  Pose start;
  double turning_radius = 1.0;
  DubinsWord word = DubinsWord::LSL;
  // Segment lengths in units of the turning radius: arc angles (radians) for
  // L/R, distance / radius for S. All >= 0.
  std::array<double, 3> segment{{0.0, 0.0, 0.0}};

  double length() const { return turning_radius * (segment[0] + segment[1] + segment[2]); }
  // Pose after travelling s metres along the curve (clamped to [0, length]);
  // heading wrapped to (-pi, pi].
  Pose at(double s) const;

  // Visits the points at s = i * length / steps, i = 0..steps (steps >= 1),
  // in order, as visit(x, y); stops early when visit returns false (and then
  // returns false). Same points as at(), but arcs are walked by a rotation
  // recurrence, so the planner's cost integral and collision checks need a
  // few trig calls per curve instead of several per sample.
  template <class Visit>
  bool walk(long steps, Visit&& visit) const;
};

template <class Visit>
bool DubinsCurve::walk(long steps, Visit&& visit) const {
  static constexpr int kKinds[6][3] = {{1, 0, 1}, {-1, 0, -1}, {1, 0, -1}, {-1, 0, 1}, {-1, 1, -1}, {1, -1, 1}};
  const int* kind = kKinds[static_cast<int>(word)];
  const double rho = turning_radius;
  const double len = length();
  const double h = len / static_cast<double>(steps);
  double x = start.x, y = start.y, hd = start.heading;  // pose at the segment's start
  double seg_start = 0;
  long i = 0;
  for (int j = 0; j < 3; ++j) {
    const double seg_len = rho * segment[j];
    // The last segment takes every remaining sample, the end point included.
    const double seg_end = j == 2 ? len + 1.0 : seg_start + seg_len;
    if (kind[j] == 0) {
      const double c = std::cos(hd), s = std::sin(hd);
      for (; i <= steps && i * h < seg_end; ++i) {
        const double d = i * h - seg_start;
        if (!visit(x + d * c, y + d * s)) return false;
      }
      x += seg_len * c;
      y += seg_len * s;
    } else {
      const double sign = kind[j];
      const double cx = x - sign * rho * std::sin(hd), cy = y + sign * rho * std::cos(hd);  // circle centre
      if (i <= steps && i * h < seg_end) {
        const double phi = hd + sign * (i * h - seg_start) / rho;
        double cs = std::cos(phi), sn = std::sin(phi);
        const double cd = std::cos(sign * h / rho), sd = std::sin(sign * h / rho);
        for (; i <= steps && i * h < seg_end; ++i) {
          if (!visit(cx + sign * rho * sn, cy - sign * rho * cs)) return false;
          const double next = cs * cd - sn * sd;
          sn = sn * cd + cs * sd;
          cs = next;
        }
      }
      hd += sign * segment[j];
      x = cx + sign * rho * std::sin(hd);
      y = cy - sign * rho * std::cos(hd);
    }
    seg_start += seg_len;
  }
  return true;
}

// The shortest of the feasible words. turning_radius > 0 (checked by callers;
// a non-positive radius gives a zero-length, meaningless curve).
DubinsCurve dubins_shortest(const Pose& from, const Pose& to, double turning_radius);

// One word, or nothing if it has no solution for this pair.
std::optional<DubinsCurve> dubins_word(const Pose& from, const Pose& to, double turning_radius, DubinsWord word);

// Points along the curve at most `spacing_m` apart, both ends included.
std::vector<field::Point> sample_dubins(const DubinsCurve& curve, double spacing_m);

// Wrap an angle to [0, 2pi), snapping values within 1e-10 of 2pi to 0 so that
// rounding never turns "no turn" into a full loop.
double wrap_2pi(double angle);
// Wrap an angle to (-pi, pi].
double wrap_pi(double angle);

}  // namespace safepath::plan
