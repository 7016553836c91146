#include "safepath/plan/astar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <utility>
#include <vector>

#include "safepath/core/math.hpp"
#include "safepath/core/error.hpp"
#include "safepath/plan/grid_hypot.hpp"
#include "safepath/plan/open_list.hpp"
#include "safepath/plan/path_objective.hpp"

namespace safepath::plan {
namespace {

// A move on one grid, its cells as index offsets from the source, so the
// search adds rather than multiplies.
struct Move {
  int dc, dr;
  // Two cells must be free besides the target (corner cells of a diagonal,
  // crossed cells of a knight move).
  bool extra;
  bool extra_in_cost;        // knight moves integrate over the crossed cells too
  std::ptrdiff_t dv, dw[2];  // the target, the two extra cells
  double length;             // cell size * hypot(dc, dr)
};

std::vector<Move> moves_for(int connectivity, const field::Field& f) {
  const std::ptrdiff_t cols = f.cols();
  std::vector<Move> m;
  // A move by (dc, dr); with `extra`, the cells (ec0, er0) and (ec1, er1) from the source too.
  const auto add = [&](int dc, int dr, bool extra, int ec0, int er0, int ec1, int er1, bool in_cost) {
    m.push_back({dc, dr, extra, in_cost, dr * cols + dc, {er0 * cols + ec0, er1 * cols + ec1},
                 f.cell_size() * std::hypot(dc, dr)});
  };
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (dc == 0 && dr == 0) continue;
      if (dc != 0 && dr != 0)
        add(dc, dr, true, dc, 0, 0, dr, false);
      else
        add(dc, dr, false, 0, 0, 0, 0, false);
    }
  if (connectivity == 16) {
    for (int sc : {-1, 1})
      for (int sr : {-1, 1}) {
        // (2, 1) crosses (1, 0) and (1, 1); (1, 2) crosses (0, 1) and (1, 1).
        add(2 * sc, sr, true, sc, 0, sc, sr, true);
        add(sc, 2 * sr, true, 0, sr, sc, sr, true);
      }
  }
  return m;
}

// The edge cost of `m` from cell u, both ends inside the grid and the target
// free: L * (1 + alpha * mean c) over the move's cells (astar.hpp); infinity
// when a cell beside or crossed by the move is blocked. The cell count is a
// constant in each branch (2, or 4 with a knight move's crossed cells), so
// the division by it compiles to an exact multiplication.
inline double move_cost(const double* c, const std::uint8_t* blocked, std::ptrdiff_t u, const Move& m,
                        const PathObjective& objective) {
  // The extra cells lie between u and its target: inside the grid.
  if (m.extra && (blocked[u + m.dw[0]] || blocked[u + m.dw[1]])) return kInf;
  double csum = c[u] + c[u + m.dv];
  if (!m.extra_in_cost) return objective.grid_move(m.length, csum, 2);
  csum += c[u + m.dw[0]];
  csum += c[u + m.dw[1]];
  return objective.grid_move(m.length, csum, 4);
}

PathObjective check_options(const AStarOptions& options) {
  PathObjective objective(options.alpha);
  if (options.connectivity != 8 && options.connectivity != 16)
    throw core::InputError("A*", "connectivity " + std::to_string(options.connectivity), "8 or 16");
  return objective;
}

}  // namespace

GridSearchResult astar_grid(const CostField& cost, int start_cell, int goal_cell, const AStarOptions& options) {
  return astar_grid(cost, std::vector<int>{start_cell}, std::vector<int>{goal_cell}, options);
}

std::vector<int> endpoint_cells(const CostField& cost, const field::Point& p) {
  const field::Field& f = cost.dilated();
  const int c = f.col_of(p.x), r = f.row_of(p.y);
  // On a cell's lower or left edge (exactly: the lattice coordinates are
  // whole) the point also touches the cell below or to the left.
  const bool on_col_edge = c > 0 && (p.x - f.x0()) / f.cell_size() == c;
  const bool on_row_edge = r > 0 && (p.y - f.y0()) / f.cell_size() == r;
  std::vector<int> cells;
  for (int dr = 0; dr <= (on_row_edge ? 1 : 0); ++dr)
    for (int dc = 0; dc <= (on_col_edge ? 1 : 0); ++dc)
      if (!cost.is_obstacle(c - dc, r - dr)) cells.push_back(static_cast<int>(f.index(c - dc, r - dr)));
  return cells;
}

namespace {

// The search's per-cell arrays and open list, kept by each thread from one
// search to the next. Fresh arrays of a grid's size are fresh pages whenever
// malloc has handed the last ones back to the system (it trims the top of its
// heap), and their page faults then cost as much as the search.
struct Scratch {
  std::vector<double> gcost;
  std::vector<std::int32_t> parent;
  std::vector<std::uint8_t> closed, is_goal;
  OpenList open;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}
// Storage for more cells than this (about 19 MB) is not kept.
constexpr std::size_t kKeptCells = std::size_t(1) << 20;
void release_if_large(Scratch& s) {
  if (s.gcost.size() > kKeptCells) s = Scratch{};
}

// std::hypot(dc, dr) of cell offsets, from the table (grids that fit it) or
// from libm, the same bits either way (grid_hypot.hpp).
struct TableHypot {
  const double* table;
  double operator()(int dc, int dr) const {
    return table[static_cast<std::size_t>(std::abs(dc)) * kGridHypotTable + static_cast<std::size_t>(std::abs(dr))];
  }
};
struct LibmHypot {
  double operator()(int dc, int dr) const { return std::hypot(double(dc), double(dr)); }
};

// The search of astar_grid, its arguments checked. Hypot is std::hypot of two
// cell offsets: a type rather than a branch, so the common case's loop calls
// nothing (a call in it alone costs a few per cent).
template <class Hypot>
GridSearchResult search(const CostField& cost, const std::vector<int>& start_cells, const std::vector<int>& goal_cells,
                        int connectivity, const PathObjective& objective, Hypot hypot) {
  const field::Field& f = cost.dilated();
  const int cols = f.cols();
  const int rows = f.rows();
  const double cell = f.cell_size();
  const double* const c = f.values().data();
  const std::uint8_t* const blocked = cost.obstacle_mask().data();
  const std::vector<Move> moves = moves_for(connectivity, f);

  const std::size_t n = f.size();
  Scratch& s = scratch();
  std::vector<std::uint8_t>& is_goal = s.is_goal;
  std::vector<double>& gcost = s.gcost;
  std::vector<std::int32_t>& parent = s.parent;
  std::vector<std::uint8_t>& closed = s.closed;
  OpenList& open = s.open;  // (f = g + h, node), each open node once
  is_goal.assign(n, 0);
  for (int g : goal_cells) is_goal[static_cast<std::size_t>(g)] = 1;
  gcost.assign(n, kInf);
  parent.assign(n, -1);
  closed.assign(n, 0);
  open.reset(n);
  // The goal cells' (col, row), in goal_cells' order, found once: two integer
  // divisions per goal cell and push cost some 8% of the search.
  std::vector<std::pair<int, int>> goal_cr;
  for (int g : goal_cells) goal_cr.emplace_back(g % cols, g / cols);
  // The distance to the nearest goal cell's centre: the least of consistent
  // heuristics is consistent.
  const auto heuristic = [&](int col, int row) {
    double h = kInf;
    for (const auto& [gc, gr] : goal_cr) h = std::min(h, cell * hypot(col - gc, row - gr));
    return h;
  };

  GridSearchResult result;
  for (int st : start_cells) {
    gcost[st] = 0;
    open.push(heuristic(st % cols, st / cols), st);
  }
  std::int32_t g = -1;  // the goal cell reached
  while (!open.empty()) {
    const std::int32_t u = open.top_node();
    open.pop();
    closed[u] = 1;  // the list holds a node once: no pop is stale
    ++result.expanded;
    if (is_goal[u]) {
      g = u;
      break;
    }
    const int uc = u % cols, ur = u / cols;
    const double gu = gcost[u];
    for (const Move& m : moves) {
      const int vc = uc + m.dc, vr = ur + m.dr;
      if (vc < 0 || vr < 0 || vc >= cols || vr >= rows) continue;
      const std::int32_t v = static_cast<std::int32_t>(u + m.dv);
      if (blocked[v] || closed[v]) continue;
      const double edge = move_cost(c, blocked, u, m, objective);
      if (!std::isfinite(edge)) continue;
      const double ng = gu + edge;
      if (ng < gcost[v]) {
        gcost[v] = ng;
        parent[v] = u;
        open.push(ng + heuristic(vc, vr), v);  // or lowers v's f: g fell, h is the same
      }
    }
  }
  if (g >= 0) {
    for (std::int32_t v = g; v != -1; v = parent[v]) result.cells.push_back(v);
    std::reverse(result.cells.begin(), result.cells.end());
    result.cost = gcost[g];
  } else {
    result.cost = kInf;
  }
  release_if_large(s);
  return result;
}

}  // namespace

GridSearchResult astar_grid(const CostField& cost, const std::vector<int>& start_cells,
                            const std::vector<int>& goal_cells, const AStarOptions& options) {
  const PathObjective objective = check_options(options);
  if (start_cells.empty() || goal_cells.empty())
    throw core::InputError("A*", "endpoint cells", "at least one free start and one free goal cell");
  const field::Field& f = cost.dilated();
  // No offset between two cells of such a grid falls outside the table.
  if (f.cols() <= kGridHypotTable && f.rows() <= kGridHypotTable)
    return search(cost, start_cells, goal_cells, options.connectivity, objective, TableHypot{grid_hypot_table()});
  return search(cost, start_cells, goal_cells, options.connectivity, objective, LibmHypot{});
}

double astar_path_cost(const CostField& cost, const Path& path, const AStarOptions& options) {
  const PathObjective objective = check_options(options);
  if (path.size() < 2) return 0.0;
  const field::Field& f = cost.dilated();
  const int cols = f.cols();
  const std::vector<Move> moves = moves_for(options.connectivity, f);
  // The edge cost of one move between cells u and v (0 if the same cell).
  const auto move = [&](int u, int v) {
    if (u == v) return 0.0;
    const int uc = u % cols, ur = u / cols, vc = v % cols, vr = v / cols;
    const auto m = std::find_if(moves.begin(), moves.end(),
                                [&](const Move& mv) { return mv.dc == vc - uc && mv.dr == vr - ur; });
    if (m == moves.end() || cost.is_obstacle(vc, vr) || cost.is_obstacle(uc, ur)) return kInf;
    return move_cost(f.values().data(), cost.obstacle_mask().data(), u, *m, objective);
  };
  // Interior vertices lie in their cells; each endpoint takes whichever of
  // the free cells it touches continues the path most cheaply, as the search
  // may start and end in any of them (endpoint_cells).
  std::vector<int> interior;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const int c = static_cast<int>(f.index(f.col_of(path[i].x), f.row_of(path[i].y)));
    if (interior.empty() || interior.back() != c) interior.push_back(c);
  }
  const std::vector<int> starts = endpoint_cells(cost, path.front()), goals = endpoint_cells(cost, path.back());
  const auto cheapest = [&](const std::vector<int>& from, const std::vector<int>& to) {
    double b = kInf;
    for (int u : from)
      for (int v : to) b = std::min(b, move(u, v));
    return b;
  };
  if (interior.empty()) return cheapest(starts, goals);
  double total = cheapest(starts, {interior.front()});
  for (std::size_t i = 1; i < interior.size(); ++i) total += move(interior[i - 1], interior[i]);
  return total + cheapest({interior.back()}, goals);
}

PlanResult plan_astar(const CostField& cost, const Pose& start, const Pose& goal, const AStarOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  check_options(options);
  check_endpoint(cost, start, "start");
  check_endpoint(cost, goal, "goal");
  const field::Field& f = cost.dilated();
  const GridSearchResult grid =
      astar_grid(cost, endpoint_cells(cost, start.position()), endpoint_cells(cost, goal.position()), options);

  PlanResult result;
  result.iterations = grid.expanded;
  result.cost = grid.cost;
  if (!grid.cells.empty()) {
    // Exact endpoints replace the first and last cell centres. Each endpoint
    // touches its cell, and the search stops at the first cell touching the
    // goal, so the last segment runs with the last move (never back against it).
    result.path.push_back(start.position());
    for (std::size_t i = 1; i + 1 < grid.cells.size(); ++i)
      result.path.push_back(f.cell_center(grid.cells[i] % f.cols(), grid.cells[i] / f.cols()));
    result.path.push_back(goal.position());
    result.status = PlanStatus::Solved;
  } else {
    result.status = PlanStatus::NoPath;
  }
  result.plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace safepath::plan
