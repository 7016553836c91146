#pragma once
// Deterministic inputs shared by the GP timings: uniform points on the 256 m
// field with a step-plus-wave target (the oracle's set A shape), the same
// target on the 5 m bin lattice (as binned survey data sit), and the 256 x 256
// grid of 1 m cells the study predicts.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <string>

#include "safepath/gp/exact/grid_prediction.hpp"

namespace safepath::timing {

struct Data {
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
};

inline double target(double x, double y, double u) {
  return 0.6 * (x > 128.0) + 0.2 * (1.0 + std::sin(y / 15.0)) + 0.05 * (u - 0.5);
}

inline Data uniform_data(Eigen::Index n, std::uint64_t seed = 2024) {
  std::mt19937_64 rng(seed);
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Data d{Eigen::MatrixXd(n, 2), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    d.X(i, 0) = 256.0 * u();
    d.X(i, 1) = 256.0 * u();
    d.y[i] = target(d.X(i, 0), d.X(i, 1), u());
  }
  return d;
}

// n distinct centres of 5 m bins (51 x 51 = 2601 at most), a seeded random
// choice, so the lattice fast path applies as it does for survey data.
inline Data lattice_data(Eigen::Index n, std::uint64_t seed = 2024) {
  constexpr int side = 51;
  std::mt19937_64 rng(seed);
  std::vector<int> cells(side * side);
  for (int i = 0; i < side * side; ++i) cells[static_cast<std::size_t>(i)] = i;
  for (std::size_t i = cells.size(); i > 1; --i)
    std::swap(cells[i - 1], cells[static_cast<std::size_t>((static_cast<unsigned __int128>(rng()) * i) >> 64)]);
  n = std::min<Eigen::Index>(n, side * side);
  Data d{Eigen::MatrixXd(n, 2), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    const int c = cells[static_cast<std::size_t>(i)];
    d.X(i, 0) = 2.5 + 5.0 * (c % side);
    d.X(i, 1) = 2.5 + 5.0 * (c / side);
    d.y[i] = target(d.X(i, 0), d.X(i, 1), static_cast<double>(rng() >> 11) * 0x1.0p-53);
  }
  return d;
}

inline gp::GridGeometry study_grid() { return gp::GridGeometry{256, 256, 1.0, 0.0, 0.0}; }

}  // namespace safepath::timing

#include "safepath/scenario/generator.hpp"
#include "safepath/survey/lawnmower.hpp"

namespace safepath::timing {

// Scenario b (the paper's Fig. 2 scenario) surveyed for `turns` legs with the
// default survey settings; built once per process and turn count.
inline const survey::LawnmowerSurvey& survey_after(int turns) {
  static const field::Field truth = scenario::generate_scenario('b');
  static std::map<int, survey::LawnmowerSurvey> cache;
  auto it = cache.find(turns);
  if (it == cache.end()) {
    survey::LawnmowerSurvey sv(truth, survey::SurveyConfig{});
    sv.advance_to(turns);
    it = cache.emplace(turns, std::move(sv)).first;
  }
  return it->second;
}

}  // namespace safepath::timing
