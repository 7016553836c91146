#include "safepath/plan/astar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "safepath/io/error.hpp"
#include "safepath/plan/path_objective.hpp"

namespace safepath::plan {
namespace {

struct Move {
  int dc, dr;
  // Cells that must be free besides the target (corner cells of a diagonal,
  // crossed cells of a knight move), as offsets from the source.
  int n_extra;
  int ec[2], er[2];
  bool extra_in_cost;  // knight moves integrate over the crossed cells too
};

std::vector<Move> moves_for(int connectivity) {
  std::vector<Move> m;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (dc == 0 && dr == 0) continue;
      if (dc != 0 && dr != 0)
        m.push_back({dc, dr, 2, {dc, 0}, {0, dr}, false});
      else
        m.push_back({dc, dr, 0, {0, 0}, {0, 0}, false});
    }
  if (connectivity == 16) {
    for (int sc : {-1, 1})
      for (int sr : {-1, 1}) {
        // (2, 1) crosses (1, 0) and (1, 1); (1, 2) crosses (0, 1) and (1, 1).
        m.push_back({2 * sc, sr, 2, {sc, sc}, {0, sr}, true});
        m.push_back({sc, 2 * sr, 2, {0, sc}, {sr, sr}, true});
      }
  }
  return m;
}

// The edge cost of `m` from cell (uc, ur), both ends inside the grid and the
// target free: L * (1 + alpha * mean c) over the move's cells (astar.hpp);
// infinity when a cell beside or crossed by the move is blocked.
inline double move_cost(const std::vector<double>& c, const std::vector<std::uint8_t>& blocked, int cols, int uc,
                        int ur, const Move& m, double length, const PathObjective& objective) {
  const std::int32_t u = ur * cols + uc, v = (ur + m.dr) * cols + (uc + m.dc);
  double csum = c[u] + c[v];
  double cnt = 2;
  for (int e = 0; e < m.n_extra; ++e) {
    const std::int32_t w = (ur + m.er[e]) * cols + (uc + m.ec[e]);  // lies between u and v: inside the grid
    if (blocked[w]) return std::numeric_limits<double>::infinity();
    if (m.extra_in_cost) {
      csum += c[w];
      cnt += 1;
    }
  }
  return objective.grid_move(length, csum, cnt);
}

PathObjective check_options(const AStarOptions& options) {
  PathObjective objective(options.alpha);
  if (options.connectivity != 8 && options.connectivity != 16)
    throw io::InputError("A*", "connectivity " + std::to_string(options.connectivity), "8 or 16");
  return objective;
}

}  // namespace

GridSearchResult astar_grid(const CostField& cost, int start_cell, int goal_cell, const AStarOptions& options) {
  const PathObjective objective = check_options(options);
  const field::Field& f = cost.dilated();
  const int cols = f.cols();
  const int rows = f.rows();
  const double cell = f.cell_size();
  const std::vector<double>& c = f.values();
  const std::vector<std::uint8_t>& blocked = cost.obstacle_mask();
  const std::vector<Move> moves = moves_for(options.connectivity);
  std::vector<double> move_len(moves.size());
  for (std::size_t i = 0; i < moves.size(); ++i) move_len[i] = cell * std::hypot(moves[i].dc, moves[i].dr);

  const std::int32_t s = start_cell, g = goal_cell;
  const int gc = g % cols, gr = g / cols;
  const std::size_t n = f.size();
  std::vector<double> gcost(n, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> parent(n, -1);
  std::vector<std::uint8_t> closed(n, 0);
  using Entry = std::pair<double, std::int32_t>;  // (f = g + h, node)
  std::vector<Entry> heap;
  heap.reserve(1024);
  const auto heuristic = [&](int col, int row) { return cell * std::hypot(double(col - gc), double(row - gr)); };

  GridSearchResult result;
  gcost[s] = 0;
  heap.push_back({heuristic(s % cols, s / cols), s});
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), std::greater<>());
    const std::int32_t u = heap.back().second;
    heap.pop_back();
    if (closed[u]) continue;  // stale entry (lazy decrease-key)
    closed[u] = 1;
    ++result.expanded;
    if (u == g) break;
    const int uc = u % cols, ur = u / cols;
    for (std::size_t mi = 0; mi < moves.size(); ++mi) {
      const Move& m = moves[mi];
      const int vc = uc + m.dc, vr = ur + m.dr;
      if (vc < 0 || vr < 0 || vc >= cols || vr >= rows) continue;
      const std::int32_t v = vr * cols + vc;
      if (blocked[v] || closed[v]) continue;
      const double edge = move_cost(c, blocked, cols, uc, ur, m, move_len[mi], objective);
      if (!std::isfinite(edge)) continue;
      const double ng = gcost[u] + edge;
      if (ng < gcost[v]) {
        gcost[v] = ng;
        parent[v] = u;
        heap.push_back({ng + heuristic(vc, vr), v});
        std::push_heap(heap.begin(), heap.end(), std::greater<>());
      }
    }
  }
  if (closed[g]) {
    for (std::int32_t v = g; v != -1; v = parent[v]) result.cells.push_back(v);
    std::reverse(result.cells.begin(), result.cells.end());
    result.cost = gcost[g];
  } else {
    result.cost = std::numeric_limits<double>::infinity();
  }
  return result;
}

double astar_path_cost(const CostField& cost, const Path& path, const AStarOptions& options) {
  const PathObjective objective = check_options(options);
  const field::Field& f = cost.dilated();
  const std::vector<Move> moves = moves_for(options.connectivity);
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int uc = f.col_of(path[i - 1].x), ur = f.row_of(path[i - 1].y);
    const int vc = f.col_of(path[i].x), vr = f.row_of(path[i].y);
    if (uc == vc && ur == vr) continue;
    const auto m = std::find_if(moves.begin(), moves.end(),
                                [&](const Move& mv) { return mv.dc == vc - uc && mv.dr == vr - ur; });
    if (m == moves.end() || cost.is_obstacle(vc, vr) || cost.is_obstacle(uc, ur))
      return std::numeric_limits<double>::infinity();
    total += move_cost(f.values(), cost.obstacle_mask(), f.cols(), uc, ur, *m,
                       f.cell_size() * std::hypot(m->dc, m->dr), objective);
  }
  return total;
}

PlanResult plan_astar(const CostField& cost, const Pose& start, const Pose& goal, const AStarOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  check_options(options);
  check_endpoint(cost, start, "start");
  check_endpoint(cost, goal, "goal");
  const field::Field& f = cost.dilated();
  const int s = static_cast<int>(f.index(f.col_of(start.x), f.row_of(start.y)));
  const int g = static_cast<int>(f.index(f.col_of(goal.x), f.row_of(goal.y)));
  const GridSearchResult grid = astar_grid(cost, s, g, options);

  PlanResult result;
  result.iterations = grid.expanded;
  result.cost = grid.cost;
  if (!grid.cells.empty()) {
    // Exact endpoints replace the first and last cell centres.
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
