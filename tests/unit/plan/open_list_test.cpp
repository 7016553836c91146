// A*'s open list (plan/open_list.hpp) against what A* used before it: a
// std::priority_queue of (f, node) pairs that takes a second entry for a node
// whose f falls and skips stale entries when popped. After every push, lowering
// and pop the same node and f must be on top, on random sequences heavy with
// ties in f, equal re-pushes, signed zeros, infinities and negative values, at
// sizes that end in a part-filled group of children.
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

// The lazy queue: best[node] is the node's f while it is in, NaN when out.
struct Reference {
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> q;
  std::vector<double> best;
  std::size_t size = 0;

  explicit Reference(std::int32_t nodes) : best(static_cast<std::size_t>(nodes), std::nan("")) {}
  bool in(std::int32_t node) const { return !std::isnan(best[static_cast<std::size_t>(node)]); }
  void push(double f, std::int32_t node) {
    size += !in(node);
    best[static_cast<std::size_t>(node)] = f;
    q.push({f, node});
  }
  // Drops stale entries: an entry is live while its node is in with its f.
  const Entry& top() {
    while (!(q.top().first == best[static_cast<std::size_t>(q.top().second)])) q.pop();
    return q.top();
  }
  void pop() {
    best[static_cast<std::size_t>(top().second)] = std::nan("");
    q.pop();
    --size;
  }
};

// Random pushes, lowerings (a node in the list pushed again with an f not
// above its own) and pops, pushing more in some phases and popping more in
// others, each followed by a check of the top.
void run(std::mt19937_64& rng, const std::vector<double>& fs, std::int32_t nodes, int steps, int& lowered, int& tied) {
  OpenList open(static_cast<std::size_t>(nodes));
  Reference ref(nodes);
  std::uniform_int_distribution<std::size_t> pick_f(0, fs.size() - 1);
  std::uniform_int_distribution<std::int32_t> pick_node(0, nodes - 1);
  std::uniform_int_distribution<int> coin(0, 99);
  for (int step = 0; step < steps; ++step) {
    const bool grow = (step / 500) % 2 == 0;
    if (ref.size == 0 || coin(rng) < (grow ? 70 : 35)) {
      const double f = fs[pick_f(rng)];
      const std::int32_t node = pick_node(rng);
      if (ref.in(node)) {
        if (f > ref.best[static_cast<std::size_t>(node)]) continue;  // not allowed
        ++lowered;
      }
      open.push(f, node);
      ref.push(f, node);
    } else {
      const Entry top = ref.top();
      ASSERT_EQ(open.top_node(), top.second) << "step " << step;
      ASSERT_EQ(open.top_f(), top.first) << "step " << step;  // -0 comes back as +0: equal
      ref.pop();
      open.pop();
      if (ref.size > 0 && ref.top().first == top.first) ++tied;
    }
    ASSERT_EQ(open.size(), ref.size) << "step " << step;
  }
  while (ref.size > 0) {
    ASSERT_EQ(open.top_node(), ref.top().second);
    ref.pop();
    open.pop();
  }
  EXPECT_TRUE(open.empty());
}

TEST(OpenList, PopsAsTheLazyPriorityQueueWithManyTies) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> fs = {0.0,  -0.0, 1.0,  1.5,  2.0, 1e300, -1.0, -1e-300, 4.9e-324,
                                  -2.5, inf,  -inf, 3.25, 0.5, 7.0,   1e-3, 100.0,  -7.0};
  std::mt19937_64 rng(7);
  int lowered = 0, tied = 0;
  for (std::int32_t nodes : {3, 40, 5000}) run(rng, fs, nodes, 20000, lowered, tied);
  EXPECT_GT(lowered, 1000);  // lowering in place was exercised
  EXPECT_GT(tied, 1000);     // and the tie-break by node
}

TEST(OpenList, PopsAsTheLazyPriorityQueueOnContinuousValues) {
  // As A* pushes: f rising slowly with noise, nodes reached again and again.
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 3.0);
  std::vector<double> fs;
  for (int i = 0; i < 4000; ++i) fs.push_back(i * 0.01 + std::abs(noise(rng)));
  int lowered = 0, tied = 0;
  run(rng, fs, 3000, 50000, lowered, tied);
  EXPECT_GT(lowered, 1000);
}

TEST(OpenList, EverySizeEmptiesInOrder) {
  // Each size up to a few levels of four children, so every way the last
  // group can be part-filled meets a pop.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> value(0, 9);
  for (int n = 1; n <= 90; ++n) {
    OpenList open(static_cast<std::size_t>(n));
    Reference ref(n);
    for (int i = 0; i < n; ++i) {
      const double f = value(rng) * 0.5;
      open.push(f, i);
      ref.push(f, i);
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

TEST(OpenList, ResetForgetsTheEntriesLeft) {
  // A* resets one list per thread for each search, often with entries left.
  OpenList open(10);
  for (int i = 0; i < 10; ++i) open.push(10.0 - i, i);
  open.pop();
  open.pop();
  for (std::size_t nodes : {10, 6}) {
    open.reset(nodes);
    EXPECT_TRUE(open.empty());
    Reference ref(static_cast<std::int32_t>(nodes));
    for (int i = 0; i < static_cast<int>(nodes); ++i) {
      open.push(1.0 + i % 3, i);  // a node left in before is new now, not lowered
      ref.push(1.0 + i % 3, i);
    }
    ASSERT_EQ(open.size(), nodes);
    while (ref.size > 0) {
      ASSERT_EQ(open.top_node(), ref.top().second);
      open.pop();
      ref.pop();
    }
    EXPECT_TRUE(open.empty());
  }
}

}  // namespace
}  // namespace safepath::plan
