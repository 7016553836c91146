// plan: one safe-path planning run on a complexity field (.asc), writing the
// path polyline and one row of path metrics. A thin driver over lib/safepath/plan and
// lib/safepath/metrics; the path study runs the same functions in-process.
#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "safepath/core/math.hpp"
#include "safepath/field/angles.hpp"
#include "safepath/field/esri_ascii.hpp"
#include "safepath/app/cli.hpp"
#include "safepath/field/pose.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/metrics/path_metrics.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path_csv.hpp"
#include "safepath/plan/path_objective.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/vessel/turning_circle.hpp"

using namespace safepath;

namespace {

std::string default_metrics_path(const std::string& out) {
  const std::string ext = ".csv";
  if (out.size() > ext.size() && out.compare(out.size() - ext.size(), ext.size(), ext) == 0)
    return out.substr(0, out.size() - ext.size()) + ".metrics.csv";
  return out + ".metrics.csv";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Plan a safe path over a complexity field (values in [0,1]) with one of the registered planners\n"
      "(grid A*, RRT* or Informed RRT* on Dubins curves, see --planner).\n"
      "Cost g = l + alpha * chi, chi = integral of complexity along the path; every planner searches the\n"
      "complexity dilated by a disc (max within --dilation m) and treat dilated complexity > --threshold\n"
      "as obstacle. Writes the path polyline (x_m,y_m) to --out and one metrics row to --metrics.\n"
      "Exit status: 0 solved, 1 no path found (outputs still written, status column says why),\n"
      "2 bad input (one line on stderr). A metrics cell is nan only where there is no value: the path's\n"
      "numbers when the status is not solved, the *_truth columns without --truth; a solved path whose\n"
      "metrics are not finite is an error (exit 2)."};
  std::string field_path, truth_path, planner = "astar", start_text, goal_text, out = "path.csv", metrics_out;
  double alpha = plan::kHeadlineAlpha, dilation = plan::kDilationRadiusM, threshold = plan::kObstacleThreshold;
  // The flags default to the planners' own defaults; a turning radius of 0
  // asks for the vessel model's.
  plan::PlannerSettings settings;
  settings.turning_radius = 0.0;
  app.add_option("--field", field_path, "Complexity field (.asc) the planner searches (in the suite: the GP prediction)")
      ->required();
  app.add_option("--truth", truth_path, "Optional ground-truth field (.asc, same extent) to score the path on as well");
  std::string planner_help = "One of:";
  for (const auto& n : plan::planner_names()) planner_help += "\n  " + n + ": " + plan::planner_description(n);
  app.add_option("--planner", planner, planner_help)->capture_default_str();
  app.add_option("--alpha", alpha, "Weight of accumulated complexity against length")
      ->capture_default_str()
      ->check(app::non_negative());
  app.add_option("--start", start_text,
                 "Start x,y[,heading_deg] in metres (heading: degrees counter-clockwise from east, Dubins planners only). "
                 "Default: 10 m in from the lower-left corner, heading towards the goal");
  app.add_option("--goal", goal_text,
                 "Goal x,y[,heading_deg]; every planner ends at the position (the Dubins planners on a curve "
                 "arriving with the heading, from a tree state within --range of it once the tree has reached "
                 "--goal-radius). "
                 "Default: 10 m in from the upper-right corner");
  app.add_option("--seed", settings.seed, "Seed of every random choice (sampling planners)")->capture_default_str();
  app.add_option("--iterations", settings.iterations, "Iteration budget of the sampling planners (never a time budget)")
      ->capture_default_str()
      ->check(app::iterations());
  app.add_option("--turning-radius", settings.turning_radius, "Dubins turning radius of the sampling planners, metres (0 = the vessel model's: turning circle + margin)")
      ->capture_default_str()
      ->check(app::metres());
  app.add_option("--goal-radius", settings.goal_radius, "Sampling planners' goal region radius around the goal position, metres")
      ->capture_default_str()
      ->check(app::metres(false));
  app.add_option("--range", settings.range, "Sampling planners' longest extension, metres")->capture_default_str()->check(app::metres(false));
  app.add_option("--rewire-factor", settings.rewire_factor, "Sampling planners' rewire factor (radius mode)")
      ->capture_default_str()
      ->check(app::above_at_most(0, 100));
  app.add_option("--connectivity", settings.connectivity, "A* neighbourhood: 8 or 16")
      ->capture_default_str()
      ->check(app::one_of({"8", "16"}, "A* neighbourhoods"));
  app.add_option("--dilation", dilation, "Dilation radius, metres (max complexity within this disc)")
      ->capture_default_str()
      ->check(app::metres());
  app.add_option("--threshold", threshold, "Obstacle threshold on dilated complexity")
      ->capture_default_str()
      ->check(app::number_in(0, 1));
  app.add_option("--out", out, "Path polyline CSV (x_m,y_m), written atomically")->capture_default_str();
  app.add_option("--metrics", metrics_out, "Metrics CSV (one row); default: --out with .metrics.csv");
  SAFEPATH_CLI_PARSE(app, argc, argv);

  return app::guarded_main("plan", [&]() -> int {
    plan::check_planners({planner}, "--planner");
    const field::Field complexity = field::read_asc(field_path);
    std::optional<field::Field> truth;
    // An empty --truth (an unset shell variable, say) is not "no truth": its
    // columns would come out nan with no word (found by scripts/cli_fuzz.py).
    if (app.count("--truth") && truth_path.empty()) throw core::InputError("--truth", "''", "a ground-truth field (.asc)");
    if (!truth_path.empty()) {
      truth = field::read_asc(truth_path);
      if (std::abs(truth->x0() - complexity.x0()) > 1e-9 || std::abs(truth->y0() - complexity.y0()) > 1e-9 ||
          std::abs(truth->width() - complexity.width()) > 1e-9 ||
          std::abs(truth->height() - complexity.height()) > 1e-9)
        throw core::InputError("--truth", truth_path + " extent", "the same extent as --field " + field_path);
    }
    const plan::CostField cost = plan::cost_field(complexity, dilation, threshold);

    // The field's default endpoints (the scenarios' too), each replaced by a
    // flag given; a pose without a heading heads from the start to the goal.
    const field::Endpoints defaults = field::default_endpoints(complexity);
    const app::PoseArg s = start_text.empty() ? app::PoseArg{defaults.start.x, defaults.start.y, std::nullopt}
                                              : app::parse_pose(start_text, "--start");
    const app::PoseArg g = goal_text.empty() ? app::PoseArg{defaults.goal.x, defaults.goal.y, std::nullopt}
                                             : app::parse_pose(goal_text, "--goal");
    const double bearing = std::atan2(g.y - s.y, g.x - s.x);
    const plan::Pose start{s.x, s.y, s.heading_deg ? radians(*s.heading_deg) : bearing};
    const plan::Pose goal{g.x, g.y, g.heading_deg ? radians(*g.heading_deg) : bearing};
    plan::check_endpoint(cost, start, "--start");
    plan::check_endpoint(cost, goal, "--goal");

    if (settings.turning_radius == 0.0) settings.turning_radius = vessel::dubins_turning_radius(vessel::default_vessel());
    const plan::PlanResult result = plan::plan_path(planner, cost, start, goal, alpha, settings);

    const bool solved = result.status == plan::PlanStatus::Solved;
    const metrics::PathMetrics m = solved ? metrics::evaluate(result.path, complexity, alpha) : metrics::PathMetrics{};
    metrics::PathMetrics mt;
    if (solved && truth) mt = metrics::evaluate(result.path, *truth, alpha);
    // No NaN or Inf as a result (issue 32): nan marks "no value" only (see --help).
    const auto v = [&](double x, bool ok) {
      if (ok && !std::isfinite(x))
        throw core::InputError("--field", field_path + ": path metrics " + io::format_number(x),
                             "finite metrics of the solved path (planner " + planner + ")");
      return ok ? x : kNaN;
    };
    const bool has_t = solved && truth.has_value();
    io::CsvWriter metrics_csv(metrics_out.empty() ? default_metrics_path(out) : metrics_out,
                              {"planner", "alpha", "seed", "length_m", "complexity", "cost", "mean_c", "max_c",
                               "complexity_truth", "cost_truth", "mean_c_truth", "max_c_truth", "planner_cost",
                               "iterations", "plan_s", "status"});
    metrics_csv.row(planner, alpha, static_cast<unsigned long long>(settings.seed), v(m.length_m, solved),
                    v(m.accumulated_complexity, solved), v(m.cost, solved), v(m.mean_complexity, solved),
                    v(m.max_complexity, solved), v(mt.accumulated_complexity, has_t), v(mt.cost, has_t),
                    v(mt.mean_complexity, has_t), v(mt.max_complexity, has_t), result.cost, result.iterations,
                    result.plan_s, plan::to_string(result.status));
    plan::write_path_csv(out, result.path);
    metrics_csv.commit();
    if (!solved) {
      std::cerr << "plan: " << plan::to_string(result.status) << ": no path from --start to --goal"
                << (result.status == plan::PlanStatus::BudgetExhausted ? " within the iteration budget" : "") << '\n';
      return 1;
    }
    return 0;
  });
}
