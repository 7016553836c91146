#pragma once
// The paper's constants, defined once: what the studies run by default and what
// the claims (docs/design.md §4.7) are judged against. The figure numbers are the
// paper's; the § numbers are docs/design.md's.
#include <array>
#include <string>
#include <vector>

#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path_objective.hpp"

namespace safepath::study::paper {

// The six scenarios a–f (Fig. 1; §4.1), in the paper's order.
inline constexpr std::array<const char*, 6> kScenarios{"a", "b", "c", "d", "e", "f"};

// The five kernels of Fig. 2 (RMSE vs turn; §4.3), in the order the paper lists
// them and the tables print them.
inline constexpr std::array<const char*, 5> kKernels{"se", "matern3", "matern5", "nn", "matern_add"};

// The additive Matérn kernel: the paper's winner (claim K1, Fig. 3) and the
// field its planners plan on (§4.4).
inline constexpr const char* kAdditiveKernel = "matern_add";

// The weights α of the cost g = l + α χ (Fig. 4's abscissa, Figs. 5–7 and 14–25; §4.4).
inline constexpr std::array<double, 5> kAlphas{0, 0.25, 0.75, 2, 1000};

// The headline α: the main figures (Figs. 5–7) and claims P2–P7 (§4.7); the
// planners' default (plan/cost_field.hpp).
inline constexpr double kHeadlineAlpha = plan::kHeadlineAlpha;

// The paper's two planners (Figs. 5–7; §4.4), by their registered names (plan/planner.hpp).
inline constexpr const char* kAStar = "astar";
inline constexpr const char* kRrtStar = "rrtstar";

// One of the lists above as the studies' option type.
template <class T, std::size_t N>
std::vector<std::string> names(const std::array<T, N>& list) {
  return {list.begin(), list.end()};
}

}  // namespace safepath::study::paper
