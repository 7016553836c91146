#pragma once
// safepath: internal
// The regret study's cells, shared by its analysis (regret_summary.cpp) and
// its tables (report/regret_tables.cpp): each kernel's RMSE and outcome in one
// scenario × checkpoint × seed, and how a cell's outcomes rank.
#include <cstdint>
#include <map>
#include <string>
#include <tuple>

#include "safepath/plan/path_objective.hpp"
#include "safepath/study/analysis/regret_summary.hpp"
#include "safepath/study/paper.hpp"

namespace safepath::study {

// The headline setting of the tables and figures: the paper's α, A*, the planned path.
inline constexpr double kRegretAlpha = paper::kHeadlineAlpha;
inline const char* const kRegretPlanner = paper::kAStar;
inline const char* const kRegretPhase = "planned";

struct RegretEntry {
  double rmse;
  Outcome outcome;
};
using RegretCellKey = std::tuple<std::string, int, std::uint64_t>;  // scenario, checkpoint, seed
using RegretCells = std::map<RegretCellKey, std::map<std::string, RegretEntry>>;

// The cells of the rows at one setting (seed 0: every seed).
RegretCells cells_of(const std::vector<RegretRow>& rows, double alpha, const std::string& planner,
                     const std::string& phase, std::uint64_t seed, NoPlanRank no_plan = kNoPlanRank);

// Each kernel's outcome rank in one cell (1 best; equal outcomes share their mean rank).
std::map<std::string, double> ranks_in(const std::map<std::string, RegretEntry>& kernels);

// R1's counts over the cells.
R1Counts count_cells(const RegretCells& cells);

}  // namespace safepath::study
