#include "safepath/plan/astar.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "safepath/core/error.hpp"
#include "safepath/plan/grid_hypot.hpp"
#include "support/plan_fixtures.hpp"

namespace safepath::plan {
namespace {

// The graph, restated independently of astar.cpp: moves, blocked-cell rules
// and the trapezoid edge cost from the header.
struct Edge {
  int to;
  double cost;
  double length;
  double chi;
};

std::vector<std::vector<Edge>> build_graph(const CostField& cf, double alpha, int connectivity) {
  const field::Field& f = cf.dilated();
  const int C = f.cols(), R = f.rows();
  std::vector<std::vector<Edge>> g(f.size());
  auto free = [&](int c, int r) { return c >= 0 && r >= 0 && c < C && r < R && !cf.is_obstacle(c, r); };
  for (int r = 0; r < R; ++r)
    for (int c = 0; c < C; ++c) {
      if (!free(c, r)) continue;
      for (int dr = -2; dr <= 2; ++dr)
        for (int dc = -2; dc <= 2; ++dc) {
          const int adc = std::abs(dc), adr = std::abs(dr);
          const bool king = adc <= 1 && adr <= 1 && (adc + adr) > 0;
          const bool knight = (adc == 2 && adr == 1) || (adc == 1 && adr == 2);
          if (!(king || (knight && connectivity == 16))) continue;
          if (!free(c + dc, r + dr)) continue;
          const double len = f.cell_size() * std::hypot(dc, dr);
          double chi = 0;
          if (king) {
            if (adc == 1 && adr == 1 && (!free(c + dc, r) || !free(c, r + dr))) continue;
            chi = len * (f.at(c, r) + f.at(c + dc, r + dr)) / 2;
          } else {
            // The two cells the segment crosses: half way along the long axis.
            int ac, ar, bc, br;
            if (adc == 2) {
              ac = c + dc / 2, ar = r, bc = c + dc / 2, br = r + dr;
            } else {
              ac = c, ar = r + dr / 2, bc = c + dc, br = r + dr / 2;
            }
            if (!free(ac, ar) || !free(bc, br)) continue;
            chi = len * (f.at(c, r) + f.at(ac, ar) + f.at(bc, br) + f.at(c + dc, r + dr)) / 4;
          }
          g[f.index(c, r)].push_back({static_cast<int>(f.index(c + dc, r + dr)), len + alpha * chi, len, chi});
        }
    }
  return g;
}

// O(V^2) Dijkstra: no heap, no heuristic.
std::vector<double> dijkstra(const std::vector<std::vector<Edge>>& g, int s) {
  std::vector<double> d(g.size(), std::numeric_limits<double>::infinity());
  std::vector<bool> done(g.size(), false);
  d[s] = 0;
  for (;;) {
    int u = -1;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!done[i] && std::isfinite(d[i]) && (u < 0 || d[i] < d[u])) u = static_cast<int>(i);
    if (u < 0) break;
    done[u] = true;
    for (const Edge& e : g[u]) d[e.to] = std::min(d[e.to], d[u] + e.cost);
  }
  return d;
}

// Length, chi and cost of a cell sequence, each step checked to be an edge.
struct Walk {
  double length = 0, chi = 0, cost = 0;
  bool valid = true;
};
Walk walk(const std::vector<std::vector<Edge>>& g, const std::vector<int>& cells) {
  Walk w;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const Edge* found = nullptr;
    for (const Edge& e : g[cells[i - 1]])
      if (e.to == cells[i]) found = &e;
    if (!found) {
      w.valid = false;
      return w;
    }
    w.length += found->length;
    w.chi += found->chi;
    w.cost += found->cost;
  }
  return w;
}

TEST(AStar, MatchesBruteForceDijkstraOnRandomGrids) {
  int with_obstacles = 0, solved = 0, unreachable = 0;
  for (int connectivity : {8, 16})
    for (double radius : {0.0, 1.0})
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        // Scaled so some cells exceed 0.9 after dilation: obstacles appear.
        const field::Field f = test::random_field(14, 11, seed * 31 + connectivity, 1.0, radius > 0 ? 0.93 : 0.97);
        const CostField cf(f, radius, 0.9);
        std::vector<int> free_cells;
        for (int i = 0; i < static_cast<int>(f.size()); ++i)
          if (!cf.obstacle_mask()[i]) free_cells.push_back(i);
        ASSERT_GE(free_cells.size(), 2u);
        const int s = free_cells.front(), t = free_cells.back();
        if (free_cells.size() < f.size()) ++with_obstacles;
        for (double alpha : {0.0, 0.25, 0.75, 2.0, 1000.0}) {
          const auto g = build_graph(cf, alpha, connectivity);
          const std::vector<double> d = dijkstra(g, s);
          AStarOptions o;
          o.alpha = alpha;
          o.connectivity = connectivity;
          const GridSearchResult a = astar_grid(cf, s, t, o);
          SCOPED_TRACE(::testing::Message() << "conn " << connectivity << " radius " << radius << " seed " << seed
                                            << " alpha " << alpha);
          if (!std::isfinite(d[t])) {
            EXPECT_TRUE(a.cells.empty());
            ++unreachable;
            continue;
          }
          ++solved;
          ASSERT_FALSE(a.cells.empty());
          EXPECT_EQ(a.cells.front(), s);
          EXPECT_EQ(a.cells.back(), t);
          EXPECT_NEAR(a.cost, d[t], 1e-9 * (1 + d[t]));
          // The returned sequence is a path in the graph with exactly that cost.
          const Walk w = walk(g, a.cells);
          ASSERT_TRUE(w.valid);
          EXPECT_NEAR(w.cost, d[t], 1e-9 * (1 + d[t]));
          for (int c : a.cells) EXPECT_FALSE(cf.obstacle_mask()[c]);
        }
      }
  // The fixture must exercise obstacles and mostly solvable instances.
  EXPECT_GT(with_obstacles, 12);
  EXPECT_GT(solved, 80);
  std::printf("instances with obstacles %d, solved %d, unreachable %d\n", with_obstacles, solved, unreachable);
}

TEST(AStar, PathIsUniqueDijkstraPathOnContinuousCosts) {
  // Undilated random values: ties have probability zero for alpha > 0, so the
  // optimal cell sequence itself must match the one Dijkstra's tree gives.
  const field::Field f = test::random_field(12, 12, 77, 1.0, 0.85);
  const CostField cf(f, 0.0, 0.9);
  const int s = 0, t = static_cast<int>(f.size()) - 1;
  for (double alpha : {0.25, 0.75, 2.0, 1000.0}) {
    const auto g = build_graph(cf, alpha, 8);
    const std::vector<double> d = dijkstra(g, s);
    // Walk back from t along edges that are tight in d.
    std::vector<int> back{t};
    while (back.back() != s) {
      const int v = back.back();
      int pred = -1;
      for (int u = 0; u < static_cast<int>(g.size()); ++u)
        for (const Edge& e : g[u])
          if (e.to == v && std::abs(d[u] + e.cost - d[v]) < 1e-9 * (1 + d[v])) pred = u;
      ASSERT_GE(pred, 0);
      back.push_back(pred);
    }
    std::vector<int> expected(back.rbegin(), back.rend());
    AStarOptions o;
    o.alpha = alpha;
    EXPECT_EQ(astar_grid(cf, s, t, o).cells, expected) << "alpha " << alpha;
  }
}

TEST(AStar, LargerAlphaNeverRaisesComplexityNorShortensThePath) {
  const CostField cf(test::block_field(80), 5.0, 0.9);
  const field::Field& f = cf.dilated();
  const int s = static_cast<int>(f.index(8, 8)), t = static_cast<int>(f.index(72, 70));
  double prev_len = 0, prev_chi = std::numeric_limits<double>::infinity();
  for (double alpha : {0.0, 0.25, 0.75, 2.0, 1000.0}) {
    AStarOptions o;
    o.alpha = alpha;
    const GridSearchResult a = astar_grid(cf, s, t, o);
    const Walk w = walk(build_graph(cf, alpha, 8), a.cells);
    ASSERT_TRUE(w.valid);
    EXPECT_LE(w.chi, prev_chi * (1 + 1e-12)) << alpha;
    EXPECT_GE(w.length, prev_len * (1 - 1e-12)) << alpha;
    prev_len = w.length;
    prev_chi = w.chi;
  }
}

TEST(AStar, PlanAvoidsObstaclesAndEndsWhereAsked) {
  const CostField cf(test::block_field(100), 5.0, 0.9);
  const Pose start{10.3, 50.2, 0}, goal{90.7, 49.6, 0};
  for (int connectivity : {8, 16}) {
    AStarOptions o;
    o.alpha = 0.75;
    o.connectivity = connectivity;
    const PlanResult r = plan_astar(cf, start, goal, o);
    ASSERT_EQ(r.status, PlanStatus::Solved);
    EXPECT_DOUBLE_EQ(r.path.front().x, start.x);
    EXPECT_DOUBLE_EQ(r.path.front().y, start.y);
    EXPECT_DOUBLE_EQ(r.path.back().x, goal.x);
    EXPECT_DOUBLE_EQ(r.path.back().y, goal.y);
    // Every point along the polyline (0.1 m steps) is outside obstacles.
    for (std::size_t i = 1; i < r.path.size(); ++i)
      for (int k = 0; k <= 10; ++k) {
        const double x = r.path[i - 1].x + (r.path[i].x - r.path[i - 1].x) * k / 10.0;
        const double y = r.path[i - 1].y + (r.path[i].y - r.path[i - 1].y) * k / 10.0;
        ASSERT_FALSE(cf.is_blocked(x, y)) << x << "," << y;
      }
    EXPECT_GT(r.iterations, 0);
    EXPECT_TRUE(std::isfinite(r.cost));
  }
}

TEST(AStar, ReportsNoPathWhenTheGoalIsWalledOff) {
  field::Field f(40, 40, 1.0, 0, 0, 0.1);
  for (int r = 0; r < 40; ++r) f.at(20, r) = 1.0;  // a wall across the field
  const CostField cf(f, 2.0, 0.9);
  const PlanResult r = plan_astar(cf, {5, 20, 0}, {35, 20, 0}, {});
  EXPECT_EQ(r.status, PlanStatus::NoPath);
  EXPECT_TRUE(r.path.empty());
  EXPECT_EQ(to_string(r.status), "no_path");
}

TEST(AStar, PathCostOfItsOwnPathIsItsCostAndNoOtherPathIsCheaper) {
  const field::Field truth = test::random_field(30, 30, 11, 1.0, 0.85);  // below the obstacle threshold
  const CostField on_truth(truth, 1.5, 0.9);
  // A "model" of the field: the truth with noise, as a GP would give.
  field::Field model = truth;
  const field::Field noise = test::random_field(30, 30, 12);
  for (std::size_t i = 0; i < model.size(); ++i)
    model.values()[i] = std::clamp(0.6 * model.values()[i] + 0.4 * noise.values()[i], 0.0, 1.0);
  const CostField on_model(model, 1.5, 0.9);
  int compared = 0;
  for (double alpha : {0.0, 0.75, 2.0, 1000.0}) {
    AStarOptions o;
    o.alpha = alpha;
    for (const auto& [start, goal] :
         {std::pair<Pose, Pose>{{1.5, 1.5, 0}, {28.5, 27.5, 0}}, {{1, 1, 0}, {28, 27, 0}}}) {
      if (on_truth.is_blocked(start.x, start.y) || on_truth.is_blocked(goal.x, goal.y)) continue;
      const PlanResult best = plan_astar(on_truth, start, goal, o);
      ASSERT_EQ(best.status, PlanStatus::Solved);
      EXPECT_NEAR(astar_path_cost(on_truth, best.path, o), best.cost, 1e-9 * best.cost) << alpha;
      if (on_model.is_blocked(start.x, start.y) || on_model.is_blocked(goal.x, goal.y)) continue;
      const PlanResult other = plan_astar(on_model, start, goal, o);
      if (other.status != PlanStatus::Solved) continue;
      const double c = astar_path_cost(on_truth, other.path, o);  // inf if it crosses a truth obstacle
      EXPECT_GE(c, best.cost) << alpha;  // exactly: the search's sums, in the same order
      ++compared;
    }
  }
  EXPECT_GT(compared, 0);
  // Not a path of grid moves: two cells apart.
  EXPECT_TRUE(std::isinf(astar_path_cost(on_truth, {{1.5, 1.5}, {3.5, 1.5}})));
}

TEST(AStar, AnEndpointOnACellEdgeOrCornerBelongsToEveryFreeCellItTouches) {
  field::Field f(10, 10, 1.0, 0, 0, 0.1);
  f.at(4, 4) = 1.0;  // an obstacle, undilated
  const CostField cf(f, 0.0, 0.9);
  EXPECT_EQ(endpoint_cells(cf, {2.5, 2.5}).size(), 1u);  // inside one cell
  EXPECT_EQ(endpoint_cells(cf, {2.0, 2.5}).size(), 2u);  // on a vertical edge
  EXPECT_EQ(endpoint_cells(cf, {2.0, 2.0}).size(), 4u);  // on a corner
  EXPECT_EQ(endpoint_cells(cf, {5.0, 5.0}).size(), 3u);  // a corner of the obstacle: its free cells only
  EXPECT_EQ(endpoint_cells(cf, {0.0, 0.0}).size(), 1u);  // the field's own corner
  EXPECT_EQ(endpoint_cells(cf, {10.0, 10.0}).size(), 1u);
}

TEST(AStar, APathToACornerGoalNeverDoublesBackAtEitherEnd) {
  // Start and goal on cell corners, as the scenarios' (10, 10) and (246, 246):
  // the cell containing the goal lies beyond it for a path from the south-west.
  const field::Field f = test::random_field(40, 40, 21, 1.0, 0.8);
  const CostField cf(f, 1.0, 0.9);
  for (const auto& [start, goal] : {std::pair<Pose, Pose>{{3, 3, 0}, {36, 36, 0}}, {{36, 3, 0}, {3, 30, 0}},
                                    {{20, 20, 0}, {5, 5, 0}}}) {
    for (double alpha : {0.0, 0.75, 1000.0}) {
      AStarOptions o;
      o.alpha = alpha;
      const PlanResult r = plan_astar(cf, start, goal, o);
      ASSERT_EQ(r.status, PlanStatus::Solved);
      ASSERT_GE(r.path.size(), 3u);
      const auto dot = [](field::Point a, field::Point b, field::Point c, field::Point d) {
        return (b.x - a.x) * (d.x - c.x) + (b.y - a.y) * (d.y - c.y);
      };
      const std::size_t n = r.path.size();
      if (n >= 4) {
        // The stub into the goal runs with the last move, as the first leg with the second move.
        EXPECT_GT(dot(r.path[n - 3], r.path[n - 2], r.path[n - 2], r.path[n - 1]), 0.0) << alpha;
        EXPECT_GT(dot(r.path[0], r.path[1], r.path[1], r.path[2]), 0.0) << alpha;
      }
      // No interior vertex's cell touches the goal: the search stops at the first that does.
      for (std::size_t i = 1; i + 1 < n; ++i)
        EXPECT_GT(std::max(std::abs(r.path[i].x - goal.x), std::abs(r.path[i].y - goal.y)), 0.5 + 1e-12) << i;
      // The cost is the search's, and astar_path_cost gives it back bit for bit.
      EXPECT_EQ(astar_path_cost(cf, r.path, o), r.cost);
      // Any of the touched cells may start and end the path: never dearer than the containing cells alone.
      const auto single = astar_grid(cf, static_cast<int>(f.index(f.col_of(start.x), f.row_of(start.y))),
                                     static_cast<int>(f.index(f.col_of(goal.x), f.row_of(goal.y))), o);
      EXPECT_LE(r.cost, single.cost);
    }
  }
}

TEST(AStar, AGridWiderThanTheHypotTableSearchesAsItsCrop) {
  // A* reads the heuristic's hypot from a table for grids of up to
  // kGridHypotTable cells a side and from libm beyond. A grid one cell too wide
  // for it, its extra columns all obstacle, has the same moves as its crop to
  // that width, the same offsets to the goal and the same order of cell
  // indices, so both searches must expand and return the same cells, bit for bit.
  const int w = kGridHypotTable, rows = 24;
  const field::Field crop = test::random_field(w, rows, 5, 1.0, 0.85);
  field::Field wide(w + 1, rows, 1.0, 0, 0, 1.0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < w; ++c) wide.at(c, r) = crop.at(c, r);
  const CostField on_crop(crop, 0.0, 0.9), on_wide(wide, 0.0, 0.9);
  const auto to_wide = [&](int cell) { return cell / w * (w + 1) + cell % w; };
  for (int connectivity : {8, 16})
    for (double alpha : {0.0, 0.75, 1000.0})
      for (const auto& [s, t] : {std::pair<int, int>{0, rows * w - 6}, {w - 1, (rows - 3) * w + 2}}) {
        AStarOptions o;
        o.alpha = alpha;
        o.connectivity = connectivity;
        const GridSearchResult a = astar_grid(on_crop, s, t, o);
        const GridSearchResult b = astar_grid(on_wide, to_wide(s), to_wide(t), o);
        SCOPED_TRACE(::testing::Message() << "conn " << connectivity << " alpha " << alpha << " from " << s);
        ASSERT_FALSE(a.cells.empty());
        EXPECT_EQ(a.cost, b.cost);
        EXPECT_EQ(a.expanded, b.expanded);
        std::vector<int> mapped;
        for (int cell : a.cells) mapped.push_back(to_wide(cell));
        EXPECT_EQ(mapped, b.cells);
      }
}

TEST(AStar, RejectsBadRequests) {
  const CostField cf(test::block_field(100), 5.0, 0.9);
  AStarOptions o;
  EXPECT_THROW(plan_astar(cf, {-1, 50, 0}, {90, 50, 0}, o), core::InputError);
  EXPECT_THROW(plan_astar(cf, {10, 50, 0}, {90, 100.5, 0}, o), core::InputError);
  EXPECT_THROW(plan_astar(cf, {50, 50, 0}, {90, 50, 0}, o), core::InputError);  // in the block
  EXPECT_THROW(plan_astar(cf, {10, 50, 0}, {std::nan(""), 50, 0}, o), core::InputError);
  try {
    plan_astar(cf, {10, 50, 0}, {50, 50, 0}, o);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("goal:", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("obstacle"), std::string::npos) << e.what();
  }
  o.alpha = -0.1;
  EXPECT_THROW(plan_astar(cf, {10, 50, 0}, {90, 50, 0}, o), core::InputError);
  o.alpha = 1;
  o.connectivity = 4;
  EXPECT_THROW(plan_astar(cf, {10, 50, 0}, {90, 50, 0}, o), core::InputError);
}

}  // namespace
}  // namespace safepath::plan
