#pragma once
// Small deterministic fields for the planner tests.
#include <cmath>
#include <cstdint>
#include <random>

#include "safepath/field/field.hpp"

namespace safepath::plan::test {

// Values uniform in [0, 1) (explicit transform of mt19937_64 output).
inline field::Field random_field(int cols, int rows, std::uint64_t seed, double cell = 1.0, double scale = 1.0) {
  std::mt19937_64 rng(seed);
  field::Field f(cols, rows, cell);
  for (double& v : f.values()) v = scale * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return f;
}

// A sand plain (0.1) with a smooth bump and a sharp block of 0.95 across the
// middle, open at the top and bottom: the planners must go around it.
inline field::Field block_field(int n = 100) {
  field::Field f(n, n, 1.0, 0.0, 0.0, 0.1);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const field::Point p = f.cell_center(c, r);
      double v = 0.1 + 0.5 * std::exp(-((p.x - 30) * (p.x - 30) + (p.y - 65) * (p.y - 65)) / (2 * 12.0 * 12.0));
      if (p.x > 45 && p.x < 55 && p.y > 25 && p.y < 75) v = 0.95;
      f.at(c, r) = v;
    }
  return f;
}

// An open plain (0.1) with one smooth bump (peak 0.7) at (50, 50): the
// shortest path from west to east crosses it, a complexity-averse one does not.
inline field::Field bump_field(int n = 100) {
  field::Field f(n, n, 1.0);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const field::Point p = f.cell_center(c, r);
      f.at(c, r) = 0.1 + 0.6 * std::exp(-((p.x - 50) * (p.x - 50) + (p.y - 50) * (p.y - 50)) / (2 * 10.0 * 10.0));
    }
  return f;
}

}  // namespace safepath::plan::test
