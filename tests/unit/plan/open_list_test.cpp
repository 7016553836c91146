// A*'s open list (plan/open_list.hpp) against the std::priority_queue of
// (f, node) pairs that A* used before it: the same entry on top after every
// push and pop, on random sequences heavy with ties in f (and equal entries),
// signed zeros, infinities and negative values and nodes, at sizes that end
// in a part-filled group of children.
#include "safepath/plan/open_list.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <utility>
#include <vector>

namespace safepath::plan {
namespace {

using Entry = std::pair<double, std::int32_t>;
using Reference = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;

// Pushes and pops at random (pushes more often while `grow`), checking the top
// after each step; counts in `tied` the pops that left an entry of the same f on top.
void run(std::mt19937_64& rng, const std::vector<double>& fs, std::int32_t nodes, int steps, int& tied) {
  OpenList open;
  Reference ref;
  std::uniform_int_distribution<std::size_t> pick_f(0, fs.size() - 1);
  std::uniform_int_distribution<std::int32_t> pick_node(-nodes / 4, nodes);
  std::uniform_int_distribution<int> coin(0, 99);
  for (int step = 0; step < steps; ++step) {
    const bool grow = (step / 500) % 2 == 0;  // phases of growth and shrinkage
    if (ref.empty() || coin(rng) < (grow ? 70 : 35)) {
      const double f = fs[pick_f(rng)];
      const std::int32_t node = pick_node(rng);
      open.push(f, node);
      ref.push({f, node});
    } else {
      const Entry top = ref.top();
      ASSERT_EQ(open.top_node(), top.second) << "step " << step;
      ASSERT_EQ(open.top_f(), top.first) << "step " << step;  // -0 comes back as +0: equal
      ref.pop();
      if (!ref.empty() && ref.top().first == top.first) ++tied;
      open.pop();
    }
    ASSERT_EQ(open.size(), ref.size());
  }
  while (!ref.empty()) {
    ASSERT_EQ(open.top_node(), ref.top().second);
    ref.pop();
    open.pop();
  }
  EXPECT_TRUE(open.empty());
}

TEST(OpenList, PopsInThePriorityQueuesOrderWithManyTies) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> fs = {0.0,  -0.0, 1.0,  1.5,  2.0, 1e300, -1.0, -1e-300, 4.9e-324,
                                  -2.5, inf,  -inf, 3.25, 0.5, 7.0,   1e-3, 100.0,  -7.0};
  std::mt19937_64 rng(7);
  int tied = 0;
  for (std::int32_t nodes : {3, 40, 5000}) run(rng, fs, nodes, 20000, tied);
  EXPECT_GT(tied, 1000);  // the tie-break by node was exercised
}

TEST(OpenList, PopsInThePriorityQueuesOrderOnContinuousValues) {
  // As A* pushes: f rising slowly with noise, most pushes a little above the last pop.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::vector<double> fs;
  for (int i = 0; i < 4000; ++i) fs.push_back(i * 0.01 + std::abs(noise(rng)));
  int tied = 0;
  run(rng, fs, 1 << 20, 50000, tied);
}

TEST(OpenList, EverySizeEmptiesInOrder) {
  // Each size up to a few levels of four children, so every way the last
  // group can be part-filled meets a pop.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> value(0, 9);
  for (int n = 1; n <= 90; ++n) {
    OpenList open;
    Reference ref;
    for (int i = 0; i < n; ++i) {
      const double f = value(rng) * 0.5;
      open.push(f, i % 7);
      ref.push({f, i % 7});
    }
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(open.top_node(), ref.top().second) << "n " << n << " pop " << i;
      ASSERT_EQ(open.top_f(), ref.top().first) << "n " << n << " pop " << i;
      open.pop();
      ref.pop();
    }
    EXPECT_TRUE(open.empty());
  }
}

}  // namespace
}  // namespace safepath::plan
