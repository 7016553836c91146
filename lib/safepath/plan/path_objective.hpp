#pragma once
// The path cost of the paper, g = l + alpha * chi: length plus alpha times the
// complexity accumulated along the path, chi = integral of c ds. Every planner
// and the path metrics take it from here, so the weight is checked once and
// the formula is written once.
//
// The integral has three discretisations, one per kind of path, kept apart
// because each defines its planner's (or the metrics') published numbers bit
// for bit:
//   grid move (A*):    a move of length L across k cells, chi = L * mean of
//                      the k cell values (cells, not bilinear samples: A*
//                      searches cells);
//   Dubins curve (RRT*, Informed RRT*): trapezoid of bilinear samples at
//                      steps <= spacing along the curve, end samples weighed
//                      one half, summed in one pass;
//   polyline (metrics): per straight segment, trapezoid of bilinear samples
//                      at steps <= spacing, pairwise (one half of each
//                      neighbouring pair), summed per segment.
// The curve and polyline forms are the same rule on different geometry; they
// differ only in the order of the floating-point sums, which is why a planner's
// own cost and the metrics' cost of its returned polyline agree closely (to the
// polyline's chord error) but not to the last bit.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "safepath/field/field.hpp"
#include "safepath/plan/dubins.hpp"

namespace safepath::plan {

// The paper's headline weight of the cost l + alpha * chi (its main figures and
// claims P2-P7): every planner's default alpha, and study::paper's.
inline constexpr double kHeadlineAlpha = 0.75;

// How many equal steps a segment (a straight piece, a Dubins curve) of length
// length_m is cut into so that none is longer than spacing_m: ceil(length /
// spacing), at least one (a zero-length segment is one step of length 0).
// Every discretisation along a path takes its count from here: the integrals
// below, the planners' collision checks (RRT*'s motion validator and segment
// count, polyline_search_cost), sample_dubins, the metrics' length above a
// threshold and the online survey's path points. `slack` is subtracted from
// the ratio before rounding up, so a ratio a rounding error above a whole
// number adds no step; only the online survey's path points use it (1e-9),
// every other caller rounds the bare ratio.
inline long segment_steps(double length_m, double spacing_m, double slack = 0.0) {
  return std::max(1L, static_cast<long>(std::ceil(length_m / spacing_m - slack)));
}

// Throws core::InputError(name, ...) unless alpha is finite and >= 0.
void check_alpha(double alpha, const std::string& name = "alpha");

// Length, accumulated complexity and largest sampled complexity of a polyline
// (see PathObjective::polyline).
struct PolylineIntegral {
  double length_m = 0.0;
  double chi = 0.0;
  double max_c = 0.0;
};

class PathObjective {
 public:
  // Throws core::InputError(name, ...) for alpha < 0 or not finite; `name` is
  // what the caller's user called the weight ("--alpha", "path metrics").
  explicit PathObjective(double alpha, const std::string& name = "alpha") : alpha_(alpha) { check_alpha(alpha, name); }

  double alpha() const { return alpha_; }

  // g = l + alpha * chi.
  double cost(double length_m, double chi) const { return length_m + alpha_ * chi; }

  // A*'s edge: a move of length L whose k cells sum to `c_sum`, chi = L * c_sum / k,
  // in the factored form L * (1 + alpha * c_sum / k) A* has always used.
  double grid_move(double length_m, double c_sum, double cells) const {
    return length_m * (1.0 + alpha_ * c_sum / cells);
  }

  // A Dubins curve's cost on `field`: segment_steps(length, spacing) equal
  // steps, trapezoid with the end samples weighed one half.
  double curve(const DubinsCurve& c, const field::Field& field, double spacing_m) const {
    const double len = c.length();
    if (alpha_ == 0 || len == 0) return len;
    const long steps = segment_steps(len, spacing_m);
    double sum = 0;
    long i = 0;
    c.walk(steps, [&](double x, double y) {
      sum += (i == 0 || i == steps ? 0.5 : 1.0) * field.sample(x, y);
      ++i;
      return true;
    });
    return len + alpha_ * sum * (len / steps);
  }

  // A polyline's l, chi and max c on `field`: each segment split into
  // segment_steps(len, spacing) equal steps (vertices are samples), pairwise
  // trapezoid on Field::sample (edge value held outside the field). Exact
  // for a field linear along the path. The caller checks the points.
  static PolylineIntegral polyline(const std::vector<field::Point>& path, const field::Field& field, double spacing_m);

 private:
  double alpha_;
};

}  // namespace safepath::plan
