#include "safepath/scenario/generator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "safepath/field/angles.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/seeds.hpp"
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

// A realisation's parameters. Realisation 1 takes the constants the committed
// grids were made with, consuming nothing, so it reproduces them byte for
// byte; realisation r ≥ 2 draws each from its range.
class Draw {
 public:
  Draw(std::uint64_t seed, bool first) : rng_(seeds::parameter_draws(seed)), first_(first) {}
  double pick(double fixed, double lo, double hi) { return first_ ? fixed : rng_.uniform(lo, hi); }
  bool first() const { return first_; }
  int pick_int(int fixed, int lo, int hi) {  // in [lo, hi]
    return first_ ? fixed : std::min(hi, lo + static_cast<int>(rng_.uniform() * (hi - lo + 1)));
  }

 private:
  FeatureRng rng_;
  bool first_;
};

// a) Rock outcrop: an irregular blob whose radius wanders with angle, a hard
//    edge onto a quiet sand plain, and rough texture on the rock. Drawn: the
//    centre, the radius and the rock's level.
ValueFn outcrop(std::uint64_t seed, Extent e, Draw& d) {
  const double cx = d.pick(0.52, 0.38, 0.62) * e.w, cy = d.pick(0.48, 0.38, 0.62) * e.h;
  const double r0 = d.pick(0.24, 0.18, 0.28) * std::min(e.w, e.h);
  const double rock = d.pick(0.55, 0.5, 0.6);
  return [=](double x, double y) {
    const double dx = x - cx, dy = y - cy;
    const double theta = std::atan2(dy, dx);
    // Radius modulated by noise around a circle (periodic in theta).
    const double rim = r0 * (0.75 + 0.5 * fractal_noise(seed, 40 * std::cos(theta) + 100,
                                                          40 * std::sin(theta) + 100, 30, 3));
    const double dist = std::hypot(dx, dy);
    const double sand = 0.08 + 0.07 * fractal_noise(seeds::noise_layer(seed, 1), x, y, 40, 3);
    if (dist > rim) return sand;
    const double rough = fractal_noise(seeds::noise_layer(seed, 2), x, y, 12, 4);
    const double core = smoothstep(rim, 0.35 * rim, dist);  // higher towards the middle
    return clamp01(rock + 0.25 * core + 0.25 * rough);
  };
}

// b) Patchwork mosaic: Voronoi regions, each with its own level, small texture.
//    Drawn: the number of regions (their sites and levels come from the seed).
ValueFn mosaic(std::uint64_t seed, Extent e, Draw& d) {
  struct Site {
    double x, y, level;
  };
  std::vector<Site> sites;
  FeatureRng rng(seed);
  const int count = d.pick_int(18, 12, 24);
  for (int k = 0; k < count; ++k) sites.push_back({rng.uniform(0, e.w), rng.uniform(0, e.h), rng.uniform(0.05, 0.8)});
  return [=](double x, double y) {
    // Jitter the query point so region borders are ragged rather than straight.
    const double jx = x + 8 * (fractal_noise(seeds::noise_layer(seed, 1), x, y, 25, 2) - 0.5);
    const double jy = y + 8 * (fractal_noise(seeds::noise_layer(seed, 2), x, y, 25, 2) - 0.5);
    double best = 1e300, level = 0;
    for (const auto& s : sites) {
      const double dd = (jx - s.x) * (jx - s.x) + (jy - s.y) * (jy - s.y);
      if (dd < best) best = dd, level = s.level;
    }
    return clamp01(level + 0.06 * (fractal_noise(seeds::noise_layer(seed, 3), x, y, 10, 3) - 0.5));
  };
}

// c) Two high-complexity ridges across the start-goal diagonal with a narrow
//    low-complexity channel between them; each ridge has one gap, at opposite
//    ends, so a safe path must weave through. Drawn: the ridges' orientation
//    (±15° about NW-SE) and offset, the channel's and ridges' widths, the gaps'
//    places and widths, the ridges' level.
ValueFn ridges(std::uint64_t seed, Extent e, Draw& d) {
  const double diag = std::hypot(e.w, e.h);
  const double turn = radians(d.pick(0.0, -15.0, 15.0));
  const double cos_turn = std::cos(turn), sin_turn = std::sin(turn);  // exactly 1 and 0 in realisation 1
  const double offset = d.pick(0.0, -0.06, 0.06) * diag;
  const double half_channel = d.pick(0.035, 0.028, 0.045) * diag;  // ~9 m at 256 m
  const double ridge_width = d.pick(0.09, 0.07, 0.11) * diag;      // ~33 m
  const double gap1_at = d.pick(0.28, 0.15, 0.35) * diag, gap2_at = d.pick(-0.28, -0.35, -0.15) * diag;
  const double gap_half = d.pick(0.05, 0.04, 0.06) * diag;
  const double level = d.pick(0.88, 0.86, 0.9);
  return [=](double x, double y) {
    const double u0 = x - 0.5 * e.w, v0 = y - 0.5 * e.h;
    const double u = u0 * cos_turn - v0 * sin_turn, v = u0 * sin_turn + v0 * cos_turn;
    // s: along the ridge axis (NW-SE before the turn), t: across it (SW-NE).
    const double s = (u - v) / std::sqrt(2.0);
    const double t = (u + v) / std::sqrt(2.0) - offset;
    const double wobble = 6 * (fractal_noise(seed, s, 0, 40, 2) - 0.5) * 2;
    const double d1 = std::abs(t - wobble + half_channel + ridge_width / 2);  // ridge on the start side
    const double d2 = std::abs(t - wobble - half_channel - ridge_width / 2);  // ridge on the goal side
    const double gap1 = std::abs(s - gap1_at) < gap_half;                      // gap near the SE end
    const double gap2 = std::abs(s - gap2_at) < gap_half;                      // gap near the NW end
    double val = 0.12 + 0.1 * fractal_noise(seeds::noise_layer(seed, 1), x, y, 30, 3);
    const double texture = 0.06 * fractal_noise(seeds::noise_layer(seed, 2), x, y, 8, 3);
    if (d1 < ridge_width / 2 && !gap1) val = std::max(val, level + texture + 0.06 * smoothstep(ridge_width / 2, 0, d1));
    if (d2 < ridge_width / 2 && !gap2) val = std::max(val, level + texture + 0.06 * smoothstep(ridge_width / 2, 0, d2));
    return clamp01(val);
  };
}

// d) Mostly smooth, large-scale variation (the case where smooth kernels win).
//    Drawn: the noise's scale and stretch, the trend's direction and strength.
ValueFn smooth(std::uint64_t seed, Extent e, Draw& d) {
  const double scale = d.pick(0.5, 0.35, 0.6) * std::max(e.w, e.h);
  const double stretch = d.pick(3.5, 3.0, 4.0);
  double tx = 0.3, ty = 0.15;  // realisation 1
  if (!d.first()) {
    const double strength = d.pick(0, 0.2, 0.38), direction = d.pick(0, 0, 2 * kPi);
    tx = strength * std::cos(direction), ty = strength * std::sin(direction);
  }
  return [=](double x, double y) {
    // Value noise clusters around 0.5; a tanh stretch spreads it over most of
    // [0,1] without clipping (clipped plateaus would add edges).
    const double broad = fractal_noise(seed, x, y, scale, 3, 0.4);
    const double trend = tx * (x / e.w - 0.5) + ty * (y / e.h - 0.5);
    return clamp01(0.42 + 0.4 * std::tanh(stretch * (broad - 0.5)) + 0.8 * trend);
  };
}

// e) Boulder field: many small discs of high complexity, denser towards one
//    side. Drawn: how many, and towards which side (east in realisation 1).
//    Sub-bin on purpose: radii of 1.5–4.5 m, below what 5 m bins resolve.
ValueFn boulders(std::uint64_t seed, Extent e, Draw& d) {
  struct Disc {
    double x, y, r, level;
  };
  std::vector<Disc> discs;
  FeatureRng rng(seed);
  const int count = static_cast<int>(d.pick(260, 180, 340) * e.w * e.h / (256.0 * 256.0));
  const int side = d.pick_int(0, 0, 3);  // denser towards 0 east, 1 west, 2 north, 3 south
  while (static_cast<int>(discs.size()) < count) {
    const double x = rng.uniform(0, e.w), y = rng.uniform(0, e.h);
    const double towards = side == 0 ? x / e.w : side == 1 ? 1 - x / e.w : side == 2 ? y / e.h : 1 - y / e.h;
    // Rejection sampling: density rises towards that side.
    if (rng.uniform() > 0.25 + 0.75 * towards) continue;
    discs.push_back({x, y, rng.uniform(1.5, 4.5), rng.uniform(0.6, 0.92)});
  }
  return [=](double x, double y) {
    double v = 0.1 + 0.08 * fractal_noise(seeds::noise_layer(seed, 1), x, y, 35, 3);
    for (const auto& disc : discs) {
      const double dist = std::hypot(x - disc.x, y - disc.y);
      if (dist < disc.r) v = std::max(v, disc.level * (1 - 0.3 * (dist / disc.r) * (dist / disc.r)));
    }
    return clamp01(v);
  };
}

// f) Anisotropic sand ripples (oblique crests) west of a sharp, wavy boundary;
//    a flat, quiet seabed east of it. Drawn: the crests' angle, the wavelength
//    and the boundary's place. Sub-bin on purpose: wavelengths of 6–10 m
//    across the crests (8 m in realisation 1, 8.8 m along x), below the 10 m
//    that 5 m bins resolve.
ValueFn ripples(std::uint64_t seed, Extent e, Draw& d) {
  const double angle = radians(d.pick(25.0, 0.0, 60.0)), wavelength = d.pick(8.0, 6.0, 10.0);
  const double boundary_at = d.pick(0.55, 0.4, 0.65);
  return [=](double x, double y) {
    const double boundary = boundary_at * e.w + 18 * (fractal_noise(seed, 0, y, 60, 2) - 0.5) * 2;
    if (x > boundary) return clamp01(0.12 + 0.08 * fractal_noise(seeds::noise_layer(seed, 1), x, y, 30, 3));
    const double phase = 2 * kPi * (x * std::cos(angle) + y * std::sin(angle)) / wavelength;
    const double envelope = 0.6 + 0.4 * fractal_noise(seeds::noise_layer(seed, 2), x, y, 50, 2);
    return clamp01(0.45 + 0.3 * envelope * std::sin(phase + 1.5 * fractal_noise(seeds::noise_layer(seed, 3), x, y, 40, 2)));
  };
}

// g) Scattered rocks: boulders and small outcrops above the obstacle level
//    scattered over a sediment plain, as on a moraine or a field of glacial
//    erratics: safety is at stake almost anywhere, the straight line between
//    two points rarely clears every rock. Each rock is a disc whose rim
//    wanders with angle, rough on top. Drawn: how many rocks and how large.
ValueFn rocks(std::uint64_t seed, Extent e, Draw& d) {
  struct Rock {
    double x, y, r, level;
  };
  std::vector<Rock> rocks;
  FeatureRng rng(seed);
  const double scale = std::min(e.w, e.h) / 256.0;
  const int count = d.pick_int(20, 16, 24);
  const double r_lo = d.pick(6.0, 5.0, 7.0) * scale, r_hi = d.pick(12.0, 11.0, 14.0) * scale;
  for (int k = 0; k < count; ++k)
    rocks.push_back({rng.uniform(0, e.w), rng.uniform(0, e.h), rng.uniform(r_lo, r_hi), rng.uniform(0.96, 1.0)});
  return [=](double x, double y) {
    double v = 0.12 + 0.08 * fractal_noise(seeds::noise_layer(seed, 1), x, y, 30, 3);
    for (std::size_t k = 0; k < rocks.size(); ++k) {
      const Rock& rock = rocks[k];
      const double dx = x - rock.x, dy = y - rock.y, dist = std::hypot(dx, dy);
      if (dist > 1.6 * rock.r) continue;
      const double theta = std::atan2(dy, dx);
      const double rim = rock.r * (0.8 + 0.4 * fractal_noise(seeds::noise_layer(seed, 10 + k), 20 * std::cos(theta) + 50,
                                                               20 * std::sin(theta) + 50, 15, 2));
      // Inside the rim the rock (at least 0.91 with its roughness: above the
      // obstacle level throughout); just outside, a talus apron falling to the plain.
      const double rough = 0.05 * fractal_noise(seeds::noise_layer(seed, 2), x, y, 4, 2);
      if (dist <= rim) v = std::max(v, rock.level - rough);
      else v = std::max(v, 0.55 * smoothstep(1.6 * rock.r, rim, dist) + 0.15);
    }
    return clamp01(v);
  };
}

// h) Wreck field: a few wrecks (long narrow hulls of complexity 1 at random
//    headings) with debris scattered around each and scour on the sediment,
//    as at a wreck site or a debris field: elongated obstacles that a path
//    must go round, not squeeze past. Drawn: the number of wrecks, their
//    lengths and the debris spread.
ValueFn wrecks(std::uint64_t seed, Extent e, Draw& d) {
  struct Wreck {
    double x, y, heading, half_length, half_width;
  };
  struct Debris {
    double x, y, r, level;
  };
  std::vector<Wreck> hulls;
  std::vector<Debris> debris;
  FeatureRng rng(seed);
  const double scale = std::min(e.w, e.h) / 256.0;
  const int count = d.pick_int(4, 3, 5);
  const double length_lo = d.pick(40.0, 35.0, 45.0) * scale, length_hi = d.pick(75.0, 65.0, 85.0) * scale;
  const double spread = d.pick(20.0, 14.0, 26.0) * scale;
  for (int k = 0; k < count; ++k) {
    const Wreck w{rng.uniform(0.12, 0.88) * e.w, rng.uniform(0.12, 0.88) * e.h, rng.uniform(0, kPi),
                  0.5 * rng.uniform(length_lo, length_hi), 0.5 * rng.uniform(6.0, 11.0) * scale};
    hulls.push_back(w);
    for (int j = 0; j < 8; ++j) {
      const double a = rng.uniform(0, 2 * kPi), r = spread * std::sqrt(rng.uniform());
      debris.push_back({w.x + r * std::cos(a), w.y + r * std::sin(a), rng.uniform(2.5, 5.0) * scale,
                        rng.uniform(0.6, 0.98)});
    }
  }
  return [=](double x, double y) {
    double v = 0.15 + 0.1 * fractal_noise(seeds::noise_layer(seed, 1), x, y, 45, 3);
    for (const Wreck& w : hulls) {
      const double c = std::cos(w.heading), s = std::sin(w.heading);
      const double along = (x - w.x) * c + (y - w.y) * s, across = -(x - w.x) * s + (y - w.y) * c;
      // The hull: a rectangle with a pointed bow; around it a scour moat of raised complexity.
      const double bow = std::max(0.0, along - (w.half_length - 2 * w.half_width));
      const double inside = std::abs(across) + 0.5 * bow;
      if (std::abs(along) <= w.half_length && inside <= w.half_width) return 1.0;
      const double out = std::max(std::abs(along) - w.half_length, inside - w.half_width);
      if (out < 8 * scale) v = std::max(v, 0.5 - 0.3 * out / (8 * scale));
    }
    for (const Debris& p : debris) {
      const double dist = std::hypot(x - p.x, y - p.y);
      if (dist < p.r) v = std::max(v, p.level * (1 - 0.25 * (dist / p.r) * (dist / p.r)));
    }
    return clamp01(v);
  };
}

}  // namespace

const std::vector<BuiltinScenario>& builtin_scenarios() {
  static const std::vector<BuiltinScenario> all = {
      {'a', "rock outcrop", "an irregular rock outcrop with a sharp edge on a sand plain", 1001, ""},
      {'b', "patchwork mosaic", "a mosaic of seabed regions, each with its own complexity level", 1002, ""},
      {'c', "ridges and channel", "two high-complexity ridges with a narrow channel between them", 1003, ""},
      {'d', "smooth variation", "mostly smooth, large-scale variation", 1004, ""},
      {'e', "boulder field", "many small boulders, denser towards one side", 1005,
       "boulders of 1.5-4.5 m radius"},
      {'f', "ripples and boundary", "anisotropic sand ripples beside a sharp boundary", 1006,
       "ripples of 6-10 m wavelength (8 m in realisation 1)"},
      {'g', "scattered rocks", "rocks above the obstacle level scattered over a sediment plain", 1007, ""},
      {'h', "wreck field", "wrecks at random headings with debris and scour around them", 1008, ""},
  };
  return all;
}

std::vector<std::string> sub_bin_families() {
  std::vector<std::string> ids;
  for (const auto& s : builtin_scenarios())
    if (!s.sub_bin_features.empty()) ids.push_back(std::string(1, s.id));
  return ids;
}

const BuiltinScenario& builtin_scenario(char id) {
  for (const auto& s : builtin_scenarios())
    if (s.id == id) return s;
  throw core::InputError("scenario", std::string("id '") + id + "'", "one of a, b, c, d, e, f, g, h");
}

namespace {

field::Field render(char id, std::uint64_t seed, bool first, int cols, int rows, double cell) {
  const Extent e{cols * cell, rows * cell};
  Draw d(seed, first);
  ValueFn fn;
  switch (id) {
    case 'a': fn = outcrop(seed, e, d); break;
    case 'b': fn = mosaic(seed, e, d); break;
    case 'c': fn = ridges(seed, e, d); break;
    case 'd': fn = smooth(seed, e, d); break;
    case 'e': fn = boulders(seed, e, d); break;
    case 'f': fn = ripples(seed, e, d); break;
    case 'g': fn = rocks(seed, e, d); break;
    default: fn = wrecks(seed, e, d); break;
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

}  // namespace

std::uint64_t realisation_seed(char id, std::uint64_t realisation, int attempt) {
  const std::uint64_t family = builtin_scenario(id).seed;
  if (realisation == 1) return family;
  return seeds::realisation(family, realisation, attempt);
}

bool is_safe_path_problem(const field::Field& f, double inset) {
  // Cells the planners cannot enter: at or above the obstacle level, or
  // within the dilation of one (plan/cost_field.hpp's defaults).
  const int cols = f.cols(), rows = f.rows();
  const int reach = static_cast<int>(std::ceil(field::kDilationRadiusM / f.cell_size()));
  std::vector<char> blocked(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows), 0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      if (f.at(c, r) < field::kObstacleThreshold) continue;
      for (int dr = -reach; dr <= reach; ++dr)
        for (int dc = -reach; dc <= reach; ++dc) {
          const int cc = c + dc, rr = r + dr;
          if (cc < 0 || rr < 0 || cc >= cols || rr >= rows) continue;
          if (std::hypot(dc, dr) * f.cell_size() > field::kDilationRadiusM) continue;
          blocked[static_cast<std::size_t>(rr) * cols + cc] = 1;
        }
    }
  auto cell_of = [&](double x, double y) {
    const int c = std::clamp(static_cast<int>((x - f.x0()) / f.cell_size()), 0, cols - 1);
    const int r = std::clamp(static_cast<int>((y - f.y0()) / f.cell_size()), 0, rows - 1);
    return static_cast<std::size_t>(r) * cols + c;
  };
  const std::size_t start = cell_of(f.x0() + inset, f.y0() + inset);
  const std::size_t goal = cell_of(f.x0() + f.width() - inset, f.y0() + f.height() - inset);
  if (blocked[start] || blocked[goal]) return false;
  // Breadth-first over free cells, 8-connected as the grid planner moves.
  std::vector<std::size_t> queue{start};
  blocked[start] = 2;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int c = static_cast<int>(queue[head] % cols), r = static_cast<int>(queue[head] / cols);
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int cc = c + dc, rr = r + dr;
        if (cc < 0 || rr < 0 || cc >= cols || rr >= rows) continue;
        const std::size_t k = static_cast<std::size_t>(rr) * cols + cc;
        if (blocked[k] != 0) continue;
        if (k == goal) return true;
        blocked[k] = 2;
        queue.push_back(k);
      }
  }
  return false;
}

field::Field generate_realisation(char id, std::uint64_t realisation, int cols, int rows, double cell) {
  builtin_scenario(id);  // unknown ids fail here
  if (realisation < 1)
    throw core::InputError("scenario " + std::string(1, id), "realisation " + std::to_string(realisation),
                         "a realisation >= 1 (study seed k runs on realisation k)");
  if (realisation == 1) return render(id, realisation_seed(id, 1, 0), true, cols, rows, cell);
  // A draw that leaves no safe path, or blocks the start or goal, is drawn
  // again: a family is a family of safe-path problems.
  for (int attempt = 0; attempt < kMaxDrawAttempts; ++attempt) {
    field::Field f = render(id, realisation_seed(id, realisation, attempt), false, cols, rows, cell);
    if (is_safe_path_problem(f)) return f;
  }
  throw core::InputError("scenario " + std::string(1, id), "realisation " + std::to_string(realisation),
                       "a realisation with a safe path within " + std::to_string(kMaxDrawAttempts) + " draws");
}

field::Field generate_scenario(char id, int cols, int rows, double cell) {
  return generate_realisation(id, 1, cols, rows, cell);
}

}  // namespace safepath::scenario
