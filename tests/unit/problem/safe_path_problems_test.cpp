// The suite's fields are problems a planner can fail and an oracle solves
// (docs/design.md §4.1): every realisation of every family and every real
// field has a path between its default start and goal on the truth, and the
// real fields' straight line crosses an obstacle. They live here, above plan/,
// because they plan on scenario/'s fields.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "safepath/plan/astar.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/scenario/scenario.hpp"

namespace safepath::problem {
namespace {

// The committed real fields, by their recipes in scenarios/real/.
std::vector<std::string> real_field_ids() {
  std::vector<std::string> ids;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SAFEPATH_SCENARIO_DIR) + "/real"))
    if (e.path().extension() == ".json") ids.push_back(e.path().stem().string());
  std::sort(ids.begin(), ids.end());
  return ids;
}

TEST(SafePathProblems, SlowEveryFamilyRealisationHasAPathOnTheTruth) {
  for (const auto& info : scenario::builtin_scenarios())
    for (std::uint64_t r = 1; r <= 6; ++r) {
      const scenario::Scenario s = scenario::load_study_field(std::string(1, info.id), r, SAFEPATH_SCENARIO_DIR);
      EXPECT_TRUE(scenario::is_safe_path_problem(s.truth)) << info.id << " #" << r;
      const plan::CostField cost = plan::cost_field(s.truth);
      const plan::PlanResult result = plan::plan_astar(cost, {s.start.x, s.start.y, s.start.heading},
                                                       {s.goal.x, s.goal.y, s.goal.heading});
      EXPECT_EQ(result.status, plan::PlanStatus::Solved) << info.id << " #" << r << ": A* finds no path on the truth";
    }
}

// Each real field is a safe-path problem (docs/design.md §4.1): obstacles on
// the straight line from start to goal, start and goal well clear of them, and
// a path around (A* on the planners' default 5 m dilation and 0.9 threshold).
TEST(SafePathProblems, EveryRealFieldBlocksTheStraightLineAndHasAPathAround) {
  const std::vector<std::string> ids = real_field_ids();
  ASSERT_EQ(ids.size(), 14u);  // the loop below is not vacuous
  for (const std::string& id : ids) {
    SCOPED_TRACE(id);
    const scenario::Scenario s = scenario::load_scenario(id, SAFEPATH_SCENARIO_DIR);
    const plan::CostField cost(s.truth);
    const auto& mask = cost.obstacle_mask();
    const double share = std::count(mask.begin(), mask.end(), 1) / static_cast<double>(mask.size());
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.40);
    EXPECT_LT(cost.dilated().sample(s.start.x, s.start.y), 0.5);
    EXPECT_LT(cost.dilated().sample(s.goal.x, s.goal.y), 0.5);
    bool blocked = false;
    for (double t = 0; t <= 1; t += 1e-3)
      blocked |= cost.is_blocked(s.start.x + t * (s.goal.x - s.start.x), s.start.y + t * (s.goal.y - s.start.y));
    EXPECT_TRUE(blocked) << "the straight line misses every obstacle";
    const auto result = plan::plan_astar(cost, {s.start.x, s.start.y, s.start.heading},
                                         {s.goal.x, s.goal.y, s.goal.heading});
    EXPECT_EQ(result.status, plan::PlanStatus::Solved);
  }
}

}  // namespace
}  // namespace safepath::problem
