// A planner the suite does not ship, added the way a researcher adds one: one
// Planner class and one register_planner call in this file, nothing else
// edited. The straight line from start to goal (NoPath if it is blocked) is
// registered for the test_study executable only; the path study then plans,
// follows, scores and tabulates it beside A*.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "safepath/io/csv.hpp"
#include "safepath/core/text.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/study/run/path_study.hpp"
#include "safepath/study/report/path_tables.hpp"
#include "support/study_fixtures.hpp"
#include "support/temp_dir.hpp"

namespace safepath::study {
namespace {

constexpr const char* kName = "straight_line";

class StraightLine final : public plan::Planner {
 public:
  plan::PlanResult plan(const plan::CostField& cost, const plan::Pose& start, const plan::Pose& goal, double alpha,
                        const plan::PlannerSettings&) const override {
    const plan::PathObjective objective(alpha);
    plan::check_endpoint(cost, start, "start");
    plan::check_endpoint(cost, goal, "goal");
    plan::PlanResult r;
    const double len = std::hypot(goal.x - start.x, goal.y - start.y);
    const long steps = std::max(1L, static_cast<long>(std::ceil(len / 0.25)));
    for (long k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      if (cost.is_blocked(start.x + t * (goal.x - start.x), start.y + t * (goal.y - start.y))) return r;  // NoPath
    }
    r.path = {start.position(), goal.position()};
    const plan::PolylineIntegral p = plan::PathObjective::polyline(r.path, cost.dilated(), 1.0);
    r.cost = objective.cost(p.length_m, p.chi);
    r.status = plan::PlanStatus::Solved;
    return r;
  }
};

const bool registered =
    plan::register_planner(kName, "Line", "straight segment start to goal (test-only)",
                           [] { return std::make_unique<StraightLine>(); });

TEST(ExtraPlanner, IsRegisteredBesideTheSuitesPlanners) {
  ASSERT_TRUE(registered);
  const auto names = plan::planner_names();
  EXPECT_EQ(names.back(), kName);
  EXPECT_EQ(plan::planner_title(kName), "Line");
  EXPECT_NO_THROW(plan::check_planners({"astar", kName}, "--planners"));
}

TEST(ExtraPlanner, RunsThroughThePathStudyAndItsTables) {
  safepath::testing::TempDir dir;
  PathStudyConfig cfg;
  cfg.scenarios = {test::tiny_field(dir)};
  cfg.planners = {"astar", kName};
  cfg.alphas = {0, 2};
  cfg.survey.bin_size_m = 4;
  cfg.sensitivity_vessel_lengths.clear();
  cfg.sensitivity_dilations.clear();
  cfg.out_dir = dir.file("out");
  cfg.jobs = 2;
  // One GP field, planners × alphas plans, and per query (5) the baselines and each planner.
  ASSERT_EQ(run_path_study(cfg), 1 + 2 * 2 + 5 * (1 + 2));
  const io::TextTable t = io::read_text_csv(dir.file("out/paths.csv"));
  int planned = 0, executed = 0;
  for (const auto& row : t.rows) {
    if (row.at(t.column_index("planner")) != kName) continue;
    const std::string phase = row.at(t.column_index("phase"));
    if (phase == "planned") {
      ++planned;
      EXPECT_EQ(row.at(t.column_index("status")), "solved");
      // Scored like every planner: l + alpha chi of its two-point polyline.
      const double l = std::stod(row.at(t.column_index("length_m")));
      const double chi = std::stod(row.at(t.column_index("complexity_gp")));
      const double alpha = std::stod(row.at(t.column_index("alpha")));
      EXPECT_NEAR(std::stod(row.at(t.column_index("cost"))), l + alpha * chi, 1e-6 * (l + alpha * chi));
    } else if (phase == "executed") {
      ++executed;
    }
  }
  EXPECT_EQ(planned, 2);
  EXPECT_EQ(executed, 2);
  const std::string planned_path = dir.file("out/paths/tiny_" + std::string(kName) + "_a2_seed1_planned.csv");
  EXPECT_EQ(io::read_text_csv(planned_path).rows.size(), 2u);

  write_path_tables(dir.file("out/paths.csv"), dir.file("out"), dir.file("tables"));
  const std::string md = safepath::testing::slurp(dir.file("tables/paths.md"));
  EXPECT_NE(md.find("| Line | planned |"), std::string::npos) << "its title in the tables";
  const io::TextTable wide = io::read_text_csv(dir.file("out/paths_wide_a2.csv"));
  EXPECT_NE(std::find(wide.columns.begin(), wide.columns.end(), "cost_" + std::string(kName) + "_executed"),
            wide.columns.end());
  const io::TextTable titles = io::read_text_csv(dir.file("out/planners.csv"));
  ASSERT_EQ(titles.rows.size(), 2u);
  EXPECT_EQ(titles.rows[1], (std::vector<std::string>{kName, "Line"}));
}

}  // namespace
}  // namespace safepath::study
