#include "study/path_study.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "field/esri_ascii.hpp"
#include "gp/gp_model.hpp"
#include "gp/parallel.hpp"
#include "gp/registry.hpp"
#include "io/csv.hpp"
#include "io/error.hpp"
#include "io/progress.hpp"
#include "io/unit_store.hpp"
#include "metrics/path_metrics.hpp"
#include "plan/astar.hpp"
#include "plan/cost_field.hpp"
#include "plan/path_csv.hpp"
#include "plan/rrtstar.hpp"
#include "scenario/scenario.hpp"
#include "study/surveyed_gp.hpp"
#include "vessel/model.hpp"
#include "vessel/simulator.hpp"
#include "vessel/turning_circle.hpp"

namespace safepath::study {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

const char* kPathsHeader =
    "scenario,planner,alpha,seed,phase,length_m,complexity_gp,complexity_truth,cost,mean_c,max_c,status";
const char* kTimingHeader = "scenario,planner,alpha,seed,plan_s,follow_s";

std::string settings_key(const PathStudyConfig& c, double turning_radius) {
  const auto& s = c.survey;
  std::ostringstream k;
  // v3: the GP behind the planned field moved to LAPACK and a vectorised
  // gradient (older units differ in the last bits of its hyperparameters).
  k << "paths v3 kernel=" << c.kernel << " rrt_iterations=" << c.rrt_iterations << " radius=" << turning_radius
    << " vessel=" << c.vessel_length_m << " lane=" << s.lane_spacing_m << " first=" << s.first_leg_offset_m
    << " range=" << s.min_range_m << ":" << s.max_range_m << " ping=" << s.ping_spacing_m
    << " across=" << s.sample_spacing_m << " noise=" << s.noise_fraction << " bin=" << s.bin_size_m;
  return k.str();
}

struct FieldUnit {
  const scenario::Scenario* scenario;
  std::uint64_t seed;
  std::string path;  // the GP field's .asc
  std::string key;
};

// The GP prediction after the whole survey, hyperparameters re-estimated on
// the kernel study's schedule; clamped to [0,1] (a complexity, and A*'s
// heuristic needs c >= 0).
void build_gp_field(const FieldUnit& u, const PathStudyConfig& cfg, const io::UnitStore& store) {
  const field::Field& truth = u.scenario->truth;
  SurveyedGp run(truth, cfg.survey, u.seed, cfg.kernel);
  auto& sv = run.survey;
  auto& model = run.model;
  gp::TurnUpdate update;
  while (sv.advance()) {
    const int t = sv.turns_done();
    if (!sv.finished() && !model.schedule().should_refit(t)) continue;
    const survey::Observations obs = sv.observations();
    update = model.update(t, obs.X, obs.y);
  }
  const Eigen::VectorXd mean = model.predict_grid_mean(grid_of(truth));
  field::Field predicted = truth;
  for (std::size_t i = 0; i < predicted.size(); ++i)
    predicted.values()[i] = std::clamp(mean(static_cast<Eigen::Index>(i)), 0.0, 1.0);
  field::write_asc(u.path, predicted);
  store.save(u.key, u.scenario->id + "," + std::to_string(u.seed) + "," + io::format_number(update.nlml) + "\n");
}

struct PlanUnit {
  const FieldUnit* field;
  std::string planner;
  double alpha;
  std::string key;
};

std::string metrics_cells(const std::vector<field::Point>& path, const field::Field& gp, const field::Field& truth,
                          double alpha) {
  const metrics::PathMetrics m = metrics::evaluate(path, gp, alpha);
  const metrics::PathMetrics t = metrics::evaluate(path, truth, alpha);
  std::ostringstream s;
  s << io::format_number(m.length_m) << "," << io::format_number(m.accumulated_complexity) << ","
    << io::format_number(t.accumulated_complexity) << "," << io::format_number(m.cost) << ","
    << io::format_number(m.mean_complexity) << "," << io::format_number(m.max_complexity);
  return s.str();
}

void run_plan_unit(const PlanUnit& u, const PathStudyConfig& cfg, const vessel::VesselModel& vessel,
                   double turning_radius, const io::UnitStore& store) {
  const scenario::Scenario& sc = *u.field->scenario;
  const field::Field gp_field = field::read_asc(u.field->path);
  const plan::CostField cost = plan::cost_field(gp_field);
  const plan::Pose start{sc.start.x, sc.start.y, sc.start.heading_rad};
  const plan::Pose goal{sc.goal.x, sc.goal.y, sc.goal.heading_rad};
  const std::string where = sc.id + "/" + u.planner + "/alpha " + alpha_label(u.alpha);
  plan::PlanResult planned;
  try {
    if (u.planner == "astar") {
      plan::AStarOptions o;
      o.alpha = u.alpha;
      planned = plan::plan_astar(cost, start, goal, o);
    } else {
      plan::RrtStarOptions o;
      o.alpha = u.alpha;
      o.turning_radius = turning_radius;
      o.iterations = cfg.rrt_iterations;
      o.seed = u.field->seed;
      planned = plan::plan_rrtstar(cost, start, goal, o);
    }
  } catch (const io::InputError& e) {
    // The GP field can turn a start or goal into an obstacle: say which run.
    throw io::InputError(where + " (" + u.field->path + ")", "planning", e.what());
  }
  const std::string prefix = sc.id + "," + u.planner + "," + alpha_label(u.alpha) + "," + std::to_string(u.field->seed);
  const std::string stem = cfg.out_dir + "/paths/" + sc.id + "_" + u.planner + "_a" + alpha_label(u.alpha) + "_seed" +
                           std::to_string(u.field->seed);
  std::ostringstream rows;
  const std::string none = "nan,nan,nan,nan,nan,nan";
  double follow_s = 0;
  if (planned.status != plan::PlanStatus::Solved) {
    rows << prefix << ",planned," << none << "," << plan::to_string(planned.status) << "\n";
    rows << prefix << ",executed," << none << ",not_run\n";
  } else {
    plan::write_path_csv(stem + "_planned.csv", planned.path);
    const auto t0 = Clock::now();
    const vessel::FollowResult executed = vessel::follow_path(vessel, planned.path, start.heading);
    follow_s = seconds_since(t0);
    plan::write_path_csv(stem + "_executed.csv", executed.executed);
    rows << prefix << ",planned," << metrics_cells(planned.path, gp_field, sc.truth, u.alpha) << ",solved\n";
    rows << prefix << ",executed," << metrics_cells(executed.executed, gp_field, sc.truth, u.alpha) << ","
         << vessel::to_string(executed.status) << "\n";
  }
  char timing[64];
  std::snprintf(timing, sizeof timing, ",%.4f,%.4f\n", planned.plan_s, follow_s);
  store.save(u.key + "_timing", prefix + timing);
  store.save(u.key, rows.str());
}

}  // namespace

std::string alpha_label(double alpha) { return io::format_number(alpha); }

int run_path_study(const PathStudyConfig& cfg) {
  if (cfg.scenarios.empty()) throw io::InputError("--scenarios", "scenario list", "at least one scenario");
  if (cfg.seeds.empty()) throw io::InputError("--seeds", "seed list", "at least one seed");
  if (cfg.alphas.empty()) throw io::InputError("--alphas", "alpha list", "at least one alpha");
  for (double a : cfg.alphas) plan::check_alpha(a, "--alphas");
  for (const auto& p : cfg.planners)
    if (p != "astar" && p != "rrtstar") throw io::InputError("--planners", "'" + p + "'", "astar or rrtstar");
  if (cfg.rrt_iterations == 0) throw io::InputError("--iterations", "RRT* budget", "at least 1 iteration");
  gp::make_kernel(cfg.kernel);
  std::vector<scenario::Scenario> scenarios;
  for (const auto& spec : cfg.scenarios) scenarios.push_back(scenario::load_scenario(spec));

  const vessel::VesselModel vessel = vessel::default_vessel(cfg.vessel_length_m);
  const double turning_radius = vessel::dubins_turning_radius(vessel);
  std::cerr << "path_study: Dubins turning radius " << turning_radius << " m (vessel turning circle + margin)\n";
  const io::UnitStore store(cfg.out_dir + "/units/paths", settings_key(cfg, turning_radius));
  const int hw = std::max(1u, std::thread::hardware_concurrency());
  gp::set_threads(std::max(1, hw / std::max(1, cfg.jobs)));

  // Stage 1: one GP field per scenario and seed.
  std::vector<FieldUnit> fields;
  for (const auto& s : scenarios)
    for (auto seed : cfg.seeds) {
      const std::string name = s.id + "_" + cfg.kernel + "_seed" + std::to_string(seed);
      fields.push_back({&s, seed, cfg.out_dir + "/fields/" + name + "_final.asc",
                        "field_" + name + "_" + s.truth.content_hash()});
    }
  int computed = 0;
  std::mutex count_mutex;
  {
    io::Progress progress("path_study GP fields", static_cast<int>(fields.size()));
    io::parallel_for(static_cast<int>(fields.size()), cfg.jobs, [&](int i) {
      const FieldUnit& u = fields[static_cast<std::size_t>(i)];
      const std::string what = u.scenario->id + "/" + cfg.kernel + "/seed " + std::to_string(u.seed);
      if (store.done(u.key)) return progress.skipped(what);
      build_gp_field(u, cfg, store);
      std::lock_guard<std::mutex> lock(count_mutex);
      ++computed;
      progress.finished(what);
    });
  }
  gp::set_threads(0);

  // Stage 2: every planner and alpha on every field, then the vessel.
  std::vector<PlanUnit> units;
  for (const auto& f : fields)
    for (const auto& p : cfg.planners)
      for (double a : cfg.alphas)
        units.push_back({&f, p, a, "plan_" + f.key.substr(6) + "_" + p + "_a" + alpha_label(a)});
  io::Progress progress("path_study plans", static_cast<int>(units.size()));
  io::parallel_for(static_cast<int>(units.size()), cfg.jobs, [&](int i) {
    const PlanUnit& u = units[static_cast<std::size_t>(i)];
    const std::string what = u.field->scenario->id + "/" + u.planner + "/alpha " + alpha_label(u.alpha) + "/seed " +
                             std::to_string(u.field->seed);
    if (store.done(u.key)) return progress.skipped(what);
    run_plan_unit(u, cfg, vessel, turning_radius, store);
    std::lock_guard<std::mutex> lock(count_mutex);
    ++computed;
    progress.finished(what);
  });

  std::vector<std::string> keys, timing_keys;
  for (const auto& u : units) keys.push_back(u.key), timing_keys.push_back(u.key + "_timing");
  store.assemble(cfg.out_dir + "/paths.csv", kPathsHeader, keys);
  store.assemble(cfg.out_dir + "/paths_timing.csv", kTimingHeader, timing_keys);
  return computed;
}

}  // namespace safepath::study
