#include "safepath/plan/dubins.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "safepath/core/math.hpp"
#include "safepath/field/angles.hpp"
#include "safepath/plan/path_objective.hpp"

namespace safepath::plan {
namespace {

constexpr double kTwoPi = 2.0 * kPi;
// Rounding slack on the square-root and arccos arguments: a word whose
// argument is negative only by rounding is the degenerate (p = 0) solution.
constexpr double kSlack = 1e-10;

// The problem in the frame of the line from start to goal, scaled by radius.
struct Normalised {
  double d, alpha, beta, sa, sb, ca, cb, cab;
};

Normalised normalise(const Pose& from, const Pose& to, double rho) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  const double dist = std::hypot(dx, dy);
  Normalised n{};
  n.d = dist / rho;
  const double theta = dist > 0 ? std::atan2(dy, dx) : 0.0;
  n.alpha = wrap_2pi(from.heading - theta);
  n.beta = wrap_2pi(to.heading - theta);
  n.sa = std::sin(n.alpha);
  n.sb = std::sin(n.beta);
  n.ca = std::cos(n.alpha);
  n.cb = std::cos(n.beta);
  n.cab = std::cos(n.alpha - n.beta);
  return n;
}

double safe_sqrt(double v, bool& ok) {
  if (v < -kSlack) {
    ok = false;
    return 0.0;
  }
  return std::sqrt(std::max(0.0, v));
}

bool solve(const Normalised& n, DubinsWord word, std::array<double, 3>& s) {
  const double d = n.d, a = n.alpha, b = n.beta;
  bool ok = true;
  switch (word) {
    case DubinsWord::LSL: {
      // p^2 = 2 + d^2 - 2 cos(a - b) + 2 d (sa - sb) = x^2 + y^2: always solvable.
      const double x = d + n.sa - n.sb, y = n.cb - n.ca;
      const double p = std::hypot(x, y);
      // x = y = 0 only when start and goal poses coincide: no turn needed.
      const double phi = (x == 0 && y == 0) ? a : std::atan2(y, x);
      s = {wrap_2pi(phi - a), p, wrap_2pi(b - phi)};
      return true;
    }
    case DubinsWord::RSR: {
      const double x = d - n.sa + n.sb, y = n.ca - n.cb;
      const double p = std::hypot(x, y);
      const double phi = (x == 0 && y == 0) ? a : std::atan2(y, x);
      s = {wrap_2pi(a - phi), p, wrap_2pi(phi - b)};
      return true;
    }
    case DubinsWord::LSR: {
      const double p = safe_sqrt(-2 + d * d + 2 * n.cab + 2 * d * (n.sa + n.sb), ok);
      if (!ok) return false;
      const double phi = std::atan2(-n.ca - n.cb, d + n.sa + n.sb) - std::atan2(-2.0, p);
      s = {wrap_2pi(phi - a), p, wrap_2pi(phi - b)};
      return true;
    }
    case DubinsWord::RSL: {
      const double p = safe_sqrt(-2 + d * d + 2 * n.cab - 2 * d * (n.sa + n.sb), ok);
      if (!ok) return false;
      const double phi = std::atan2(n.ca + n.cb, d - n.sa - n.sb) - std::atan2(2.0, p);
      s = {wrap_2pi(a - phi), p, wrap_2pi(b - phi)};
      return true;
    }
    case DubinsWord::RLR: {
      const double c = (6 - d * d + 2 * n.cab + 2 * d * (n.sa - n.sb)) / 8;
      if (std::abs(c) > 1 + kSlack) return false;
      const double p = wrap_2pi(kTwoPi - std::acos(std::clamp(c, -1.0, 1.0)));
      const double t = wrap_2pi(a - std::atan2(n.ca - n.cb, d - n.sa + n.sb) + p / 2);
      s = {t, p, wrap_2pi(a - b - t + p)};
      return true;
    }
    case DubinsWord::LRL: {
      const double c = (6 - d * d + 2 * n.cab + 2 * d * (n.sb - n.sa)) / 8;
      if (std::abs(c) > 1 + kSlack) return false;
      const double p = wrap_2pi(kTwoPi - std::acos(std::clamp(c, -1.0, 1.0)));
      const double t = wrap_2pi(-a - std::atan2(n.ca - n.cb, d + n.sa - n.sb) + p / 2);
      s = {t, p, wrap_2pi(b - a - t + p)};
      return true;
    }
  }
  return false;
}

constexpr DubinsWord kWords[6] = {DubinsWord::LSL, DubinsWord::RSR, DubinsWord::LSR,
                                  DubinsWord::RSL, DubinsWord::RLR, DubinsWord::LRL};

// Segment types per word: +1 left, 0 straight, -1 right.
void kinds(DubinsWord w, int k[3]) {
  switch (w) {
    case DubinsWord::LSL: k[0] = 1, k[1] = 0, k[2] = 1; break;
    case DubinsWord::RSR: k[0] = -1, k[1] = 0, k[2] = -1; break;
    case DubinsWord::LSR: k[0] = 1, k[1] = 0, k[2] = -1; break;
    case DubinsWord::RSL: k[0] = -1, k[1] = 0, k[2] = 1; break;
    case DubinsWord::RLR: k[0] = -1, k[1] = 1, k[2] = -1; break;
    case DubinsWord::LRL: k[0] = 1, k[1] = -1, k[2] = 1; break;
  }
}

// Advance a pose (in units of the radius) along one segment of length u.
void advance(double& x, double& y, double& h, int kind, double u) {
  if (kind == 0) {
    x += u * std::cos(h);
    y += u * std::sin(h);
  } else if (kind > 0) {
    x += std::sin(h + u) - std::sin(h);
    y += -std::cos(h + u) + std::cos(h);
    h += u;
  } else {
    x += -std::sin(h - u) + std::sin(h);
    y += std::cos(h - u) - std::cos(h);
    h -= u;
  }
}

}  // namespace

const char* to_string(DubinsWord word) {
  switch (word) {
    case DubinsWord::LSL: return "LSL";
    case DubinsWord::RSR: return "RSR";
    case DubinsWord::LSR: return "LSR";
    case DubinsWord::RSL: return "RSL";
    case DubinsWord::RLR: return "RLR";
    case DubinsWord::LRL: return "LRL";
  }
  return "?";
}

double wrap_2pi(double angle) {
  // fmod is exact, so inside (-2 pi, 2 pi) it returns the angle itself: the
  // same bits without the call, a tenth of the Dubins distance that RRT*'s
  // neighbour search spends its time in (issue 44).
  double a = angle > -kTwoPi && angle < kTwoPi ? angle : std::fmod(angle, kTwoPi);
  if (a < 0) a += kTwoPi;
  if (a >= kTwoPi - 1e-10) a = 0.0;
  return a;
}

double wrap_pi(double angle) {
  double a = wrap_2pi(angle);
  if (a > kPi) a -= kTwoPi;
  return a;
}

std::optional<DubinsCurve> dubins_word(const Pose& from, const Pose& to, double turning_radius, DubinsWord word) {
  const Normalised n = normalise(from, to, turning_radius);
  DubinsCurve c;
  c.start = from;
  c.turning_radius = turning_radius;
  c.word = word;
  if (!solve(n, word, c.segment)) return std::nullopt;
  return c;
}

DubinsCurve dubins_shortest(const Pose& from, const Pose& to, double turning_radius) {
  const Normalised n = normalise(from, to, turning_radius);
  DubinsCurve best;
  best.start = from;
  best.turning_radius = turning_radius;
  double best_len = kInf;
  std::array<double, 3> s{};
  for (DubinsWord w : kWords) {
    if (!solve(n, w, s)) continue;
    const double len = s[0] + s[1] + s[2];
    if (len < best_len) {
      best_len = len;
      best.word = w;
      best.segment = s;
    }
  }
  // LSL and RSR always have a solution (their p^2 is a sum of squares), so
  // best is always set.
  return best;
}

Pose DubinsCurve::at(double s) const {
  const double rho = turning_radius;
  double u = std::clamp(s, 0.0, length()) / rho;
  int k[3];
  kinds(word, k);
  double x = 0, y = 0, h = start.heading;
  for (int i = 0; i < 3 && u > 0; ++i) {
    const double step = std::min(u, segment[i]);
    advance(x, y, h, k[i], step);
    u -= step;
  }
  return {start.x + rho * x, start.y + rho * y, wrap_pi(h)};
}

std::vector<field::Point> sample_dubins(const DubinsCurve& curve, double spacing_m) {
  const double len = curve.length();
  const long steps = segment_steps(len, spacing_m);
  std::vector<field::Point> pts;
  pts.reserve(steps + 1);
  curve.walk(steps, [&](double x, double y) {
    pts.push_back({x, y});
    return true;
  });
  return pts;
}

}  // namespace safepath::plan
