// The sampling planners' neighbour search (plan/ompl/position_buckets.hpp) against
// brute force, as OMPL tests its structures: the same neighbours at the same
// distances for k-nearest and radius queries, before and after removals,
// under the chord and under a distance that exceeds it (as a Dubins curve
// does), with elements crowded into a few buckets and spread over the field.
#include "safepath/plan/ompl/position_buckets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace safepath::plan {
namespace {

struct Element {
  int id;
  double x, y, heading;
};

// Never below the chord: the chord plus a penalty for turning, like a Dubins curve.
double turning_distance(const Element& a, const Element& b) {
  const double chord = std::hypot(a.x - b.x, a.y - b.y);
  return chord + 3.0 * std::abs(std::remainder(a.heading - b.heading, 2 * M_PI));
}
double chord(const Element& a, const Element& b) { return std::hypot(a.x - b.x, a.y - b.y); }

using Distance = double (*)(const Element&, const Element&);

std::vector<double> brute_k(const std::vector<const Element*>& all, const Element& q, std::size_t k, Distance d) {
  std::vector<double> out;
  for (const Element* e : all) out.push_back(d(*e, q));
  std::sort(out.begin(), out.end());
  out.resize(std::min(k, out.size()));
  return out;
}
std::vector<double> brute_r(const std::vector<const Element*>& all, const Element& q, double r, Distance d) {
  std::vector<double> out;
  for (const Element* e : all)
    if (d(*e, q) <= r) out.push_back(d(*e, q));
  std::sort(out.begin(), out.end());
  return out;
}

class PositionBucketsVsBruteForce : public ::testing::TestWithParam<std::tuple<double, bool>> {};

TEST_P(PositionBucketsVsBruteForce, SameNeighboursAtTheSameDistances) {
  const auto [spread, dubins_like] = GetParam();
  const Distance d = dubins_like ? &turning_distance : &chord;
  const field::Field extent(100, 80, 1.0, -20.0, 10.0);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Element> elements(600);
  for (int i = 0; i < 600; ++i)  // some a little outside the field: they go to the edge buckets
    elements[static_cast<std::size_t>(i)] = {i, -25.0 + (110.0 * spread) * u(rng), 5.0 + (90.0 * spread) * u(rng),
                                             2 * M_PI * u(rng)};
  PositionBuckets<const Element*> buckets([](const Element* const& e) { return field::Point{e->x, e->y}; },
                                          [d](const Element* const& a, const Element* const& b) { return d(*a, *b); },
                                          extent, 7.0);
  std::vector<const Element*> all;
  for (const auto& e : elements) buckets.add(&e), all.push_back(&e);
  const auto check = [&](const char* when) {
    ASSERT_EQ(buckets.size(), all.size()) << when;
    std::vector<const Element*> got;
    for (int q = 0; q < 60; ++q) {
      const Element query{-1, -30.0 + 120.0 * u(rng), 0.0 + 100.0 * u(rng), 2 * M_PI * u(rng)};
      for (std::size_t k : {std::size_t{1}, std::size_t{5}, std::size_t{40}, all.size() + 3}) {
        buckets.nearest_k(&query, k, got);
        std::vector<double> dist;
        for (const Element* e : got) dist.push_back(d(*e, query));
        EXPECT_EQ(dist, brute_k(all, query, k, d)) << when << ", k = " << k;  // sorted, the same distances
      }
      for (double r : {0.0, 3.0, 15.0, 60.0}) {
        buckets.nearest_r(&query, r, got);
        std::vector<double> dist;
        for (const Element* e : got) dist.push_back(d(*e, query));
        EXPECT_EQ(dist, brute_r(all, query, r, d)) << when << ", r = " << r;
      }
    }
  };
  check("all added");
  for (std::size_t i = 0; i < elements.size(); i += 3) {
    EXPECT_TRUE(buckets.remove(&elements[i]));
    all.erase(std::find(all.begin(), all.end(), &elements[i]));
  }
  EXPECT_FALSE(buckets.remove(&elements[0]));  // already gone
  check("a third removed");
  buckets.clear();
  std::vector<const Element*> none;
  buckets.nearest_k(&elements[1], 3, none);
  EXPECT_TRUE(none.empty());
}

// Spread 1: over the field and a little beyond; 0.1: crowded into a corner's few buckets.
INSTANTIATE_TEST_SUITE_P(Spreads, PositionBucketsVsBruteForce,
                         ::testing::Combine(::testing::Values(1.0, 0.1), ::testing::Bool()));

}  // namespace
}  // namespace safepath::plan
