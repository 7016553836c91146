#pragma once
// Grid A* on the cells of a CostField (paper §A*): nodes are cell centres,
// moves go to the 8 (optionally 16) neighbours, cost g = l + alpha * chi with
// chi integrated over the dilated complexity, Euclidean heuristic.
#include <vector>

#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/plan/plan_result.hpp"

namespace safepath::plan {

struct AStarOptions {
  double alpha = kHeadlineAlpha;  // weight of accumulated complexity against length (>= 0)
  int connectivity = 8;   // 8 (king moves) or 16 (plus knight moves)
};

// Edge cost of a move between neighbouring cells u -> v of length L metres
// (PathObjective::grid_move, path_objective.hpp):
//   8-connected:  L * (1 + alpha * (c_u + c_v) / 2)     (trapezoid rule)
//   knight move:  L * (1 + alpha * (c_u + c_a + c_b + c_v) / 4)
// where c is the dilated complexity and a, b are the two cells a knight move's
// segment crosses. A diagonal move needs both cells beside it free (no corner
// cutting); a knight move needs a and b free. The heuristic is the Euclidean
// distance between cell centres: admissible and consistent because c >= 0.
//
// Start and goal are metre coordinates. Each belongs to every free cell it
// touches (endpoint_cells: one cell, or two or four on a cell edge or corner),
// and the search runs from any start cell to the first goal cell it reaches.
// The returned polyline starts exactly at start and ends exactly at goal, with
// the centres of the intermediate cells between them; so the last segment
// never doubles back into a cell past the goal (a goal on a corner would
// otherwise be reached through the cell beyond it).
// PlanResult::cost is the grid cost between the first and last cell centres.
// Throws core::InputError for alpha < 0, connectivity not 8 or 16, and a start
// or goal outside the field or inside an obstacle; returns NoPath if the goal
// cell cannot be reached.
PlanResult plan_astar(const CostField& cost, const Pose& start, const Pose& goal, const AStarOptions& options = {});

// The cost A* minimises, for any path of its shape: each vertex mapped to the
// cell containing it, consecutive cells one move apart, summed with the edge
// cost above on `cost`'s dilated field. Of plan_astar's own path it is
// PlanResult::cost; of a path planned on another field it says what that path
// costs in this field's search, where plan_astar's path is optimal. Infinity if
// two consecutive cells are not one move apart or a move is not allowed here
// (an obstacle, a cut corner). The first and last vertices take whichever of
// their endpoint_cells continues the path most cheaply, as the search does.
double astar_path_cost(const CostField& cost, const Path& path, const AStarOptions& options = {});

// The search itself on cell indices (Field::index order): the optimal cell
// sequence from start_cell to goal_cell (empty if unreachable), its cost and
// the number of nodes expanded. Both cells must be free. Used by plan_astar and
// by tests that compare against a brute-force search.
struct GridSearchResult {
  std::vector<int> cells;
  double cost = 0.0;
  long expanded = 0;
};
GridSearchResult astar_grid(const CostField& cost, int start_cell, int goal_cell, const AStarOptions& options);
// The same from any of several start cells (cost 0 each) to the first of
// several goal cells reached. Throws core::InputError if either list is empty.
GridSearchResult astar_grid(const CostField& cost, const std::vector<int>& start_cells,
                            const std::vector<int>& goal_cells, const AStarOptions& options);

// The free cells (Field::index) whose closed square contains p: the cell
// containing it, and on a lower or left edge or corner its neighbours there too.
std::vector<int> endpoint_cells(const CostField& cost, const field::Point& p);

}  // namespace safepath::plan
