#pragma once
// Shortest Dubins curves (Dubins 1957; word formulas as in Shkel & Lumelsky
// 2001): the shortest path of bounded curvature between two poses, a sequence
// of three segments from {L, S, R}. Written here rather than taken from OMPL
// 1.5.2, whose solver aborts on valid queries through absolute-tolerance
// asserts; this one evaluates all six words with wrap and rounding tolerances
// and never aborts.
#include <array>
#include <optional>
#include <vector>

#include "field/field.hpp"
#include "plan/path.hpp"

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
};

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
