#include "safepath/scenario/generator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "safepath/field/angles.hpp"
#include "safepath/io/error.hpp"
#include "safepath/scenario/noise.hpp"

namespace safepath::scenario {
namespace {


double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }
double smoothstep(double e0, double e1, double x) {
  const double t = clamp01((x - e0) / (e1 - e0));
  return t * t * (3 - 2 * t);
}

using ValueFn = std::function<double(double x, double y)>;

// Field extent in metres, so features scale with the grid.
struct Extent {
  double w, h;
};

// a) Rock outcrop: an irregular blob whose radius wanders with angle, a hard
//    edge onto a quiet sand plain, and rough texture on the rock.
ValueFn outcrop(std::uint64_t seed, Extent e) {
  const double cx = 0.52 * e.w, cy = 0.48 * e.h, r0 = 0.24 * std::min(e.w, e.h);
  return [=](double x, double y) {
    const double dx = x - cx, dy = y - cy;
    const double theta = std::atan2(dy, dx);
    // Radius modulated by noise around a circle (periodic in theta).
    const double rim = r0 * (0.75 + 0.5 * fractal_noise(seed, 40 * std::cos(theta) + 100,
                                                          40 * std::sin(theta) + 100, 30, 3));
    const double d = std::hypot(dx, dy);
    const double sand = 0.08 + 0.07 * fractal_noise(seed + 1, x, y, 40, 3);
    if (d > rim) return sand;
    const double rough = fractal_noise(seed + 2, x, y, 12, 4);
    const double core = smoothstep(rim, 0.35 * rim, d);  // higher towards the middle
    return clamp01(0.55 + 0.25 * core + 0.25 * rough);
  };
}

// b) Patchwork mosaic: Voronoi regions, each with its own level, small texture.
ValueFn mosaic(std::uint64_t seed, Extent e) {
  struct Site {
    double x, y, level;
  };
  std::vector<Site> sites;
  FeatureRng rng(seed);
  for (int k = 0; k < 18; ++k) sites.push_back({rng.uniform(0, e.w), rng.uniform(0, e.h), rng.uniform(0.05, 0.8)});
  return [=](double x, double y) {
    // Jitter the query point so region borders are ragged rather than straight.
    const double jx = x + 8 * (fractal_noise(seed + 1, x, y, 25, 2) - 0.5);
    const double jy = y + 8 * (fractal_noise(seed + 2, x, y, 25, 2) - 0.5);
    double best = 1e300, level = 0;
    for (const auto& s : sites) {
      const double d = (jx - s.x) * (jx - s.x) + (jy - s.y) * (jy - s.y);
      if (d < best) best = d, level = s.level;
    }
    return clamp01(level + 0.06 * (fractal_noise(seed + 3, x, y, 10, 3) - 0.5));
  };
}

// c) Two high-complexity ridges across the start-goal diagonal with a narrow
//    low-complexity channel between them; each ridge has one gap, at opposite
//    ends, so a safe path must weave through.
ValueFn ridges(std::uint64_t seed, Extent e) {
  const double diag = std::hypot(e.w, e.h);
  return [=](double x, double y) {
    // s: along the NW-SE direction (ridge axis), t: along the SW-NE diagonal.
    const double s = ((x - 0.5 * e.w) - (y - 0.5 * e.h)) / std::sqrt(2.0);
    const double t = ((x - 0.5 * e.w) + (y - 0.5 * e.h)) / std::sqrt(2.0);
    const double wobble = 6 * (fractal_noise(seed, s, 0, 40, 2) - 0.5) * 2;
    const double half_channel = 0.035 * diag;  // ~9 m at 256 m
    const double ridge_width = 0.09 * diag;    // ~33 m
    const double d1 = std::abs(t - wobble + half_channel + ridge_width / 2);  // ridge on the start side
    const double d2 = std::abs(t - wobble - half_channel - ridge_width / 2);  // ridge on the goal side
    const double gap1 = std::abs(s - 0.28 * diag) < 0.05 * diag;             // gap near the SE end
    const double gap2 = std::abs(s + 0.28 * diag) < 0.05 * diag;             // gap near the NW end
    double v = 0.12 + 0.1 * fractal_noise(seed + 1, x, y, 30, 3);
    const double texture = 0.06 * fractal_noise(seed + 2, x, y, 8, 3);
    if (d1 < ridge_width / 2 && !gap1) v = std::max(v, 0.88 + texture + 0.06 * smoothstep(ridge_width / 2, 0, d1));
    if (d2 < ridge_width / 2 && !gap2) v = std::max(v, 0.88 + texture + 0.06 * smoothstep(ridge_width / 2, 0, d2));
    return clamp01(v);
  };
}

// d) Mostly smooth, large-scale variation (the case where smooth kernels win).
ValueFn smooth(std::uint64_t seed, Extent e) {
  return [=](double x, double y) {
    // Value noise clusters around 0.5; a tanh stretch spreads it over most of
    // [0,1] without clipping (clipped plateaus would add edges).
    const double broad = fractal_noise(seed, x, y, 0.5 * std::max(e.w, e.h), 3, 0.4);
    const double trend = 0.3 * (x / e.w - 0.5) + 0.15 * (y / e.h - 0.5);
    return clamp01(0.42 + 0.4 * std::tanh(3.5 * (broad - 0.5)) + 0.8 * trend);
  };
}

// e) Boulder field: many small discs of high complexity, denser in one half.
ValueFn boulders(std::uint64_t seed, Extent e) {
  struct Disc {
    double x, y, r, level;
  };
  std::vector<Disc> discs;
  FeatureRng rng(seed);
  const int count = static_cast<int>(260 * e.w * e.h / (256.0 * 256.0));
  while (static_cast<int>(discs.size()) < count) {
    const double x = rng.uniform(0, e.w), y = rng.uniform(0, e.h);
    // Rejection sampling: density rises from west to east.
    if (rng.uniform() > 0.25 + 0.75 * x / e.w) continue;
    discs.push_back({x, y, rng.uniform(1.5, 4.5), rng.uniform(0.6, 0.92)});
  }
  return [=](double x, double y) {
    double v = 0.1 + 0.08 * fractal_noise(seed + 1, x, y, 35, 3);
    for (const auto& d : discs) {
      const double dist = std::hypot(x - d.x, y - d.y);
      if (dist < d.r) v = std::max(v, d.level * (1 - 0.3 * (dist / d.r) * (dist / d.r)));
    }
    return clamp01(v);
  };
}

// f) Anisotropic sand ripples (8 m wavelength, oblique crests) west of a sharp,
//    wavy boundary; a flat, quiet seabed east of it.
ValueFn ripples(std::uint64_t seed, Extent e) {
  const double angle = radians(25), wavelength = 8.0;
  return [=](double x, double y) {
    const double boundary = 0.55 * e.w + 18 * (fractal_noise(seed, 0, y, 60, 2) - 0.5) * 2;
    if (x > boundary) return clamp01(0.12 + 0.08 * fractal_noise(seed + 1, x, y, 30, 3));
    const double phase = 2 * kPi * (x * std::cos(angle) + y * std::sin(angle)) / wavelength;
    const double envelope = 0.6 + 0.4 * fractal_noise(seed + 2, x, y, 50, 2);
    return clamp01(0.45 + 0.3 * envelope * std::sin(phase + 1.5 * fractal_noise(seed + 3, x, y, 40, 2)));
  };
}

}  // namespace

const std::vector<BuiltinScenario>& builtin_scenarios() {
  static const std::vector<BuiltinScenario> all = {
      {'a', "rock outcrop", "an irregular rock outcrop with a sharp edge on a sand plain", 1001},
      {'b', "patchwork mosaic", "a mosaic of seabed regions, each with its own complexity level", 1002},
      {'c', "ridges and channel", "two high-complexity ridges with a narrow channel between them", 1003},
      {'d', "smooth variation", "mostly smooth, large-scale variation", 1004},
      {'e', "boulder field", "many small boulders, denser towards the east", 1005},
      {'f', "ripples and boundary", "anisotropic sand ripples beside a sharp boundary", 1006},
  };
  return all;
}

const BuiltinScenario& builtin_scenario(char id) {
  for (const auto& s : builtin_scenarios())
    if (s.id == id) return s;
  throw io::InputError("scenario", std::string("id '") + id + "'", "one of a, b, c, d, e, f");
}

field::Field generate_scenario(char id, int cols, int rows, double cell) {
  const BuiltinScenario& info = builtin_scenario(id);
  const Extent e{cols * cell, rows * cell};
  ValueFn fn;
  switch (id) {
    case 'a': fn = outcrop(info.seed, e); break;
    case 'b': fn = mosaic(info.seed, e); break;
    case 'c': fn = ridges(info.seed, e); break;
    case 'd': fn = smooth(info.seed, e); break;
    case 'e': fn = boulders(info.seed, e); break;
    default: fn = ripples(info.seed, e); break;
  }
  field::Field f(cols, rows, cell);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const field::Point p = f.cell_center(c, r);
      // Round to the .asc file's six decimals so file and memory agree.
      f.at(c, r) = std::round(clamp01(fn(p.x, p.y)) * 1e6) / 1e6;
    }
  return f;
}

}  // namespace safepath::scenario
