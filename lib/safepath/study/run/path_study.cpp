#include "safepath/study/run/path_study.hpp"
#include "safepath/study/run/unit_keys.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/parallel.hpp"
#include "safepath/core/progress.hpp"
#include "safepath/core/text.hpp"
#include "safepath/core/unit_runner.hpp"
#include "safepath/core/unit_store.hpp"
#include "safepath/metrics/path_metrics.hpp"
#include "safepath/plan/cost_field.hpp"
#include "safepath/plan/path_csv.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/study/report/ompl_benchmark_log.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/problem/queries.hpp"
#include "safepath/problem/truth_score.hpp"
#include "safepath/study/run/study_fields.hpp"
#include "safepath/gp/fit/surveyed_gp.hpp"
#include "safepath/study/run/shared_refits.hpp"
#include "safepath/study/schema/paths.hpp"
#include "safepath/vessel/model.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

namespace safepath::study {

namespace {

using Clock = std::chrono::steady_clock;
using core::seconds_since;

// A hull and the Dubins radius measured for it.
struct Vessel {
  double length_m;
  vessel::VesselModel model;
  double turning_radius;
};

struct FieldUnit {
  const scenario::Scenario* scenario;
  std::uint64_t seed;
  std::string path;  // the GP field's .asc
  std::string key;
  int shard = 0;     // its index among every (scenario, seed): what a sweep's shard takes
};

// The GP prediction after the whole survey, hyperparameters re-estimated on
// the kernel study's schedule, as the planners take it (plan::complexity_from_mean).
void build_gp_field(const FieldUnit& u, const PathStudyConfig& cfg, const core::UnitStore& store,
                    const std::shared_ptr<const gp::RefitMemo>& refits) {
  const field::Field& truth = u.scenario->truth;
  gp::SurveyModelOptions options;
  options.refit_memo = {refits, true};  // the kernel study's refits of this kernel, if it ran into out_dir
  gp::SurveyedGp run(truth, cfg.survey, u.seed, cfg.kernel, options);
  auto& sv = run.survey;
  auto& model = run.model;
  gp::TurnUpdate update;
  while (sv.advance()) {
    const int t = sv.turns_done();
    if (!sv.finished() && !model.schedule().should_refit(t)) continue;
    const survey::Observations obs = sv.observations();
    update = model.update(t, obs.X, obs.y);
  }
  const Eigen::VectorXd mean = model.predict_grid_mean(gp::grid_of(truth));
  field::Field predicted = truth;
  for (std::size_t i = 0; i < predicted.size(); ++i) predicted.values()[i] = mean(static_cast<Eigen::Index>(i));
  field::write_asc(u.path, plan::complexity_from_mean(predicted));
  store.save(u.key, u.scenario->id + "," + std::to_string(u.seed) + "," + io::format_number(update.nlml) + "\n");
}

// One plan on one field (planner, alpha, hull, dilation), followed by the
// vessel once per acceptance distance. `main` units are the study proper
// (paths.csv, polylines, timing); every (switch distance) listed in
// `sensitivity_switches` also gives a row of paths_sensitivity.csv.
struct PlanUnit {
  const FieldUnit* field;
  std::string planner;
  double alpha;
  const Vessel* vessel;
  double dilation_m;
  bool main;
  std::vector<double> sensitivity_switches;
  std::string key;
};

// A main unit's own key marks it done (its sensitivity rows are saved
// before it); a sensitivity-only unit's rows are its key.
std::string sensitivity_key(const PlanUnit& u) { return u.main ? u.key + "_sens" : u.key; }

using Cells = std::vector<std::string>;

// The parts' cells in turn: a row from its prefix, phase and metrics.
Cells cat(std::initializer_list<Cells> parts) {
  Cells out;
  for (const Cells& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// A path's metric cells, length_m .. max_c (study/schema/paths.hpp).
Cells metrics_cells(const std::vector<field::Point>& path, const field::Field& gp, const field::Field& truth,
                    double alpha) {
  const metrics::PathMetrics m = metrics::evaluate(path, gp, alpha);
  const metrics::PathMetrics t = metrics::evaluate(path, truth, alpha);
  return {io::format_number(m.length_m), io::format_number(m.accumulated_complexity),
          io::format_number(t.accumulated_complexity), io::format_number(m.cost), io::format_number(m.mean_complexity),
          io::format_number(m.max_complexity)};
}

// The GP fields of stage 1 as read back from their files, each parsed once by
// the process: every plan on a field (planners x alphas x sensitivity
// settings, 15 to 25 of them) would otherwise parse the same 256 x 256 text
// grid again, a tenth of a plan's time. The file is still what a plan reads,
// so a resumed run's plans see exactly what a fresh run's do.
class FieldFiles {
 public:
  std::shared_ptr<const field::Field> read(const std::string& path) {
    const std::lock_guard<std::mutex> lock(mutex_);
    auto& slot = fields_[path];
    if (!slot) slot = std::make_shared<const field::Field>(field::read_asc(path));
    return slot;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const field::Field>> fields_;
};

void run_plan_unit(const PlanUnit& u, const PathStudyConfig& cfg, const core::UnitStore& store, FieldFiles& files) {
  const scenario::Scenario& sc = *u.field->scenario;
  const std::shared_ptr<const field::Field> gp_file = files.read(u.field->path);
  const field::Field& gp_field = *gp_file;
  const plan::CostField cost = plan::cost_field(gp_field, u.dilation_m);
  const plan::Pose start = sc.start, goal = sc.goal;
  const std::string where = sc.id + "/" + u.planner + "/alpha " + alpha_label(u.alpha);
  plan::PlanResult planned;
  try {
    planned = plan::plan_path(u.planner, cost, start, goal, u.alpha,
                        {u.vessel->turning_radius, cfg.rrt_iterations, u.field->seed});
  } catch (const core::InputError& e) {
    // The GP field can turn a start or goal into an obstacle: say which run.
    throw core::InputError(where + " (" + u.field->path + ")", "planning", e.what());
  }
  const bool solved = planned.status == plan::PlanStatus::Solved;
  const Cells none(6, "nan");
  const Cells planned_cells = solved ? cat({metrics_cells(planned.path, gp_field, sc.truth, u.alpha), {"solved"}})
                                     : cat({none, {plan::to_string(planned.status)}});
  const auto follow = [&](double switch_distance, double& seconds) {
    vessel::FollowOptions o;
    o.switch_distance_m = switch_distance;
    const auto t0 = Clock::now();
    vessel::FollowResult r = vessel::follow_path(u.vessel->model, planned.path, start.heading, o);
    seconds = seconds_since(t0);
    return r;
  };
  const Cells prefix{sc.id, u.planner, alpha_label(u.alpha), std::to_string(u.field->seed)};
  const auto executed_cells = [&](const vessel::FollowResult& e) {
    return cat({metrics_cells(e.executed, gp_field, sc.truth, u.alpha), {vessel::to_string(e.status)}});
  };
  // The study's own run; the sensitivity row with the same acceptance distance reuses it.
  std::optional<vessel::FollowResult> main_run;
  double follow_s = 0;
  if (u.main && solved) main_run = follow(cfg.switch_distance_m, follow_s);

  const io::CsvSchema& sensitivity_csv = schema::paths_sensitivity::schema();
  std::ostringstream sens;
  for (double r : u.sensitivity_switches) {
    const Cells setting = cat({prefix, {io::format_number(u.vessel->length_m), io::format_number(r),
                                              io::format_number(u.dilation_m), io::format_number(u.vessel->turning_radius)}});
    sens << sensitivity_csv.line(cat({setting, {"planned"}, planned_cells}));
    if (!solved) {
      sens << sensitivity_csv.line(cat({setting, {"executed"}, none, {"not_run"}}));
      continue;
    }
    double seconds = 0;
    sens << sensitivity_csv.line(cat(
        {setting, {"executed"}, executed_cells(main_run && r == cfg.switch_distance_m ? *main_run : follow(r, seconds))}));
  }
  if (!u.sensitivity_switches.empty()) store.save(sensitivity_key(u), sens.str());
  if (!u.main) return;

  const std::string stem = cfg.out_dir + "/paths/" + sc.id + "_" + u.planner + "_a" + alpha_label(u.alpha) + "_seed" +
                           std::to_string(u.field->seed);
  const io::CsvSchema& paths_csv = schema::paths::schema();
  std::ostringstream rows;
  rows << paths_csv.line(cat({prefix, {"planned"}, planned_cells}));
  // The run without the goal-capture manoeuvre (paths_no_capture.csv, for the
  // claims' reading without it): the main run itself where it began none.
  std::string no_capture = paths_csv.line(cat({prefix, {"executed"}, none, {"not_run"}}));
  if (solved && main_run->captures == 0) no_capture = paths_csv.line(cat({prefix, {"executed"}, executed_cells(*main_run)}));
  if (solved && main_run->captures > 0) {
    vessel::FollowOptions o;
    o.switch_distance_m = cfg.switch_distance_m;
    o.goal_capture = false;
    no_capture = paths_csv.line(
        cat({prefix, {"executed"}, executed_cells(vessel::follow_path(u.vessel->model, planned.path, start.heading, o))}));
  }
  store.save(u.key + "_no_capture", no_capture);
  if (!solved) {
    rows << paths_csv.line(cat({prefix, {"executed"}, none, {"not_run"}}));
  } else {
    plan::write_path_csv(stem + "_planned.csv", planned.path);
    plan::write_path_csv(stem + "_executed.csv", main_run->executed);
    rows << paths_csv.line(cat({prefix, {"executed"}, executed_cells(*main_run)}));
  }
  char plan_s[32], follow_text[32];  // to 0.1 ms
  std::snprintf(plan_s, sizeof plan_s, "%.4f", planned.plan_s);
  std::snprintf(follow_text, sizeof follow_text, "%.4f", follow_s);
  store.save(u.key + "_timing", schema::paths_timing::schema().line(cat({prefix, {plan_s, follow_text}})));
  store.save(u.key, rows.str());
}

// One query of one field: every planner's plan on the GP field and the
// vessel's run (`planner` set), or the two baselines (`planner` empty), each
// scored on the truth against the query's oracle.
struct QueryUnit {
  const FieldUnit* field;
  const problem::RatedQuery* query;
  std::string planner;  // empty: the straight and prior baselines
  std::string key;
};

void run_query_unit(const QueryUnit& u, const PathStudyConfig& cfg, const Vessel& vessel,
                    const plan::CostField& truth_cost, const core::UnitStore& store, FieldFiles& files) {
  const scenario::Scenario& sc = *u.field->scenario;
  const problem::Query& q = u.query->query;
  const double alpha = cfg.queries_alpha;
  const double oracle = u.query->difficulty.oracle_cost;
  const Cells prefix{sc.id, problem::field_name(sc), std::to_string(u.field->seed), std::to_string(q.index),
                     u.query->difficulty.hard() ? "1" : "0"};
  const io::CsvSchema& schema = schema::paths_queries::schema();
  std::ostringstream rows;
  const auto row = [&](const std::string& planner, const std::string& phase, const std::string& status,
                       const plan::Path* path) {
    std::string safety = "unsolved";
    double length = kNaN, cost = kNaN, unsafe = kNaN, margin = kNaN;
    if (path) {
      const problem::PolylineScore score = problem::score_polyline(*path, sc.truth, truth_cost, alpha);
      length = score.length_m, cost = score.cost;
      safety = score.truth.safety, unsafe = score.truth.unsafe_m, margin = score.truth.margin_m;
    }
    rows << schema.line(cat({prefix,
                             {planner, phase, status, safety, io::format_number(length), io::format_number(cost),
                              io::format_number(oracle), io::format_number((cost - oracle) / oracle),
                              io::format_number(unsafe), io::format_number(margin)}}));
  };
  const plan::PlannerSettings settings{vessel.turning_radius, cfg.rrt_iterations, u.field->seed};
  if (u.planner.empty()) {
    const plan::Path straight{q.start.position(), q.goal.position()};
    row("straight", "planned", "solved", &straight);
    const plan::PlanResult p = problem::prior_plan(sc.truth, q.start, q.goal, alpha, cfg.dilation_m);
    row("prior", "planned", plan::to_string(p.status), p.status == plan::PlanStatus::Solved ? &p.path : nullptr);
    store.save(u.key, rows.str());
    return;
  }
  const std::shared_ptr<const field::Field> gp_file = files.read(u.field->path);
  const plan::CostField cost = plan::cost_field(*gp_file, cfg.dilation_m);
  plan::PlanResult planned;
  std::string status;
  try {
    planned = plan::plan_path(u.planner, cost, q.start, q.goal, alpha, settings);
    status = plan::to_string(planned.status);
  } catch (const core::InputError&) {
    status = "endpoint_blocked";  // the GP field puts the start or goal in an obstacle: no plan
  }
  const bool solved = status == "solved";
  row(u.planner, "planned", status, solved ? &planned.path : nullptr);
  if (!solved) {
    row(u.planner, "executed", "not_run", nullptr);
  } else {
    vessel::FollowOptions o;
    o.switch_distance_m = cfg.switch_distance_m;
    const vessel::FollowResult e = vessel::follow_path(vessel.model, planned.path, q.start.heading, o);
    row(u.planner, "executed", vessel::to_string(e.status), &e.executed);
  }
  store.save(u.key, rows.str());
}

bool contains(const std::vector<double>& v, double x) { return std::find(v.begin(), v.end(), x) != v.end(); }

}  // namespace

namespace {

// Every flag checked before any work (and before a unit list is printed).
void check_config(const PathStudyConfig& cfg) {
  if (cfg.scenarios.empty()) throw core::InputError("--scenarios", "scenario list", "at least one scenario");
  if (cfg.seeds.empty()) throw core::InputError("--seeds", "seed list", "at least one seed");
  if (cfg.alphas.empty()) throw core::InputError("--alphas", "alpha list", "at least one alpha");
  for (double a : cfg.alphas) plan::check_alpha(a, "--alphas");
  plan::check_planners(cfg.planners, "--planners");
  if (cfg.rrt_iterations == 0) throw core::InputError("--iterations", "RRT* budget", "at least 1 iteration");
  const auto check_each = [](const std::vector<double>& v, const char* flag, bool zero_ok) {
    for (double x : v)
      if (!std::isfinite(x) || x < 0 || (!zero_ok && x == 0))
        throw core::InputError(flag, "'" + io::format_number(x) + "'", zero_ok ? "metres >= 0" : "metres > 0");
  };
  check_each({cfg.vessel_length_m}, "--vessel-length", false);
  check_each({cfg.switch_distance_m}, "--switch-distance", true);
  check_each({cfg.dilation_m}, "--dilation", true);
  check_each(cfg.sensitivity_vessel_lengths, "--sensitivity-lengths", false);
  check_each(cfg.sensitivity_switch_distances, "--sensitivity-switches", true);
  check_each(cfg.sensitivity_dilations, "--sensitivity-dilations", true);
  if (!cfg.sensitivity_vessel_lengths.empty() && cfg.sensitivity_switch_distances.empty())
    throw core::InputError("--sensitivity-switches", "switch distance list", "at least one distance when hull lengths are given");
  plan::check_alpha(cfg.sensitivity_alpha, "--sensitivity-alpha");
  gp::make_kernel(cfg.kernel);
  core::check_shard_count(cfg.sweep, cfg.scenarios.size() * cfg.seeds.size());
}

// The fields, [scenario][seed] (study_fields.hpp); a shard loads only those of
// its own units (one unit per scenario and seed), the others stay empty and
// are never run here.
std::vector<std::vector<scenario::Scenario>> load_fields(const PathStudyConfig& cfg) {
  return load_study_fields(cfg.scenarios, cfg.seeds, cfg.scenario_dir, [&](std::size_t si) {
    bool needed = !cfg.sweep.sharded();
    for (std::size_t j = 0; j < cfg.seeds.size() && !needed; ++j)
      needed = cfg.sweep.runs(static_cast<int>(si * cfg.seeds.size() + j));
    return needed;
  }, cfg.fields, true);
}

// The id that says whether a scenario is a family: the loaded one (a family
// named by its .json is still a family), else, where this shard did not load
// it, the command line's.
const std::string& study_id(const scenario::Scenario& s, const std::string& spec) { return s.id.empty() ? spec : s.id; }

std::string field_name(const scenario::Scenario& s, const std::string& kernel, std::uint64_t seed) {
  return s.id + "_" + kernel + "_seed" + std::to_string(seed);
}
std::string field_key(const scenario::Scenario& s, const std::string& kernel, std::uint64_t seed) {
  return "field_" + field_name(s, kernel, seed) + "_" + s.truth.content_hash();
}

}  // namespace

std::vector<std::string> path_study_units(const PathStudyConfig& cfg) {
  check_config(cfg);
  std::vector<std::string> keys;
  const auto fields = load_fields(cfg);
  for (std::size_t si = 0; si < fields.size(); ++si)
    for (std::size_t j = 0; j < cfg.seeds.size(); ++j)
      if (scenario::study_runs_seed(study_id(fields[si][j], cfg.scenarios[si]), j, cfg.fields))
        keys.push_back(field_key(fields[si][j], cfg.kernel, cfg.seeds[j]));
  return keys;
}

int run_path_study(const PathStudyConfig& cfg) {
  check_config(cfg);
  const std::vector<std::vector<scenario::Scenario>> study_fields = load_fields(cfg);

  // Every hull the study drives, the main one first; each gets the Dubins
  // radius of its own measured turning circle.
  std::vector<double> lengths{cfg.vessel_length_m};
  for (double l : cfg.sensitivity_vessel_lengths)
    if (!contains(lengths, l)) lengths.push_back(l);
  std::vector<Vessel> vessels;
  for (double l : lengths) {
    const vessel::VesselModel m = vessel::default_vessel(l);
    vessels.push_back({l, m, vessel::dubins_turning_radius(m)});
  }
  const double turning_radius = vessels.front().turning_radius;
  std::cerr << "path_study: Dubins turning radius " << turning_radius << " m (vessel turning circle + margin)\n";
  const core::UnitStore store(cfg.out_dir + "/units/paths", path_units_key(cfg, turning_radius));
  gp::share_cores(cfg.jobs, cfg.gp_threads);

  // Stage 1: one GP field per scenario and seed (the sweep's unit: a shard
  // runs field i and every plan on it).
  std::vector<FieldUnit> fields;
  for (std::size_t si = 0; si < study_fields.size(); ++si)
    for (std::size_t j = 0; j < cfg.seeds.size(); ++j) {
      const scenario::Scenario& s = study_fields[si][j];
      if (!scenario::study_runs_seed(study_id(s, cfg.scenarios[si]), j, cfg.fields)) continue;  // a fixed field runs once
      const std::uint64_t seed = cfg.seeds[j];
      fields.push_back({&s, seed, cfg.out_dir + "/fields/" + field_name(s, cfg.kernel, seed) + "_final.asc",
                        field_key(s, cfg.kernel, seed), static_cast<int>(si * cfg.seeds.size() + j)});
    }
  // The queries of every field (problem/queries.hpp), drawn or read and each
  // checked on the truth here, before any unit runs.
  // Each field's truth as the query rows are scored on it, dilated once.
  std::vector<std::vector<problem::RatedQuery>> queries(fields.size());
  std::vector<std::optional<plan::CostField>> truth_costs(fields.size());
  if (cfg.queries > 0)
    core::parallel_for(static_cast<int>(fields.size()), cfg.jobs, [&](int i) {
      const scenario::Scenario& s = *fields[static_cast<std::size_t>(i)].scenario;
      if (s.truth.size() == 0) return;  // a shard's other fields: not loaded
      const std::vector<problem::RatedQuery> drawn = problem::field_queries(s);
      const std::size_t n = std::min(drawn.size(), static_cast<std::size_t>(cfg.queries));
      auto& mine = queries[static_cast<std::size_t>(i)];
      mine.assign(drawn.begin(), drawn.begin() + static_cast<std::ptrdiff_t>(n));
      // Rated at the study's alpha, on the truth the rows are scored on.
      const plan::CostField& truth_cost = truth_costs[static_cast<std::size_t>(i)].emplace(plan::cost_field(s.truth));
      for (problem::RatedQuery& q : mine) q.difficulty = problem::rate_query(s, truth_cost, q.query, cfg.queries_alpha);
    });
  const auto refits = std::make_shared<const gp::RefitMemo>(refit_memo_dir(cfg.out_dir));
  std::vector<const FieldUnit*> my_fields;
  for (const FieldUnit& f : fields)
    if (cfg.sweep.runs(f.shard)) my_fields.push_back(&f);
  const auto field_unit = [&](int i) -> const FieldUnit& { return *my_fields[static_cast<std::size_t>(i)]; };
  int computed = core::run_units(
      {"path_study GP fields", static_cast<int>(my_fields.size()), cfg.jobs,
       [&](int i) { return field_unit(i).scenario->id + "/" + cfg.kernel + "/seed " + std::to_string(field_unit(i).seed); },
       [&](int i) { return store.done(field_unit(i).key); },
       [&](int i, core::Progress&) { build_gp_field(field_unit(i), cfg, store, refits); }});
  gp::set_threads(0);

  // Stage 2: every planner and alpha on every field, then the vessel; then
  // the sensitivity settings at sensitivity_alpha.
  const bool sensitivity = !cfg.sensitivity_vessel_lengths.empty() || !cfg.sensitivity_dilations.empty();
  std::vector<PlanUnit> units;
  for (const auto& f : fields)
    for (const auto& p : cfg.planners) {
      const std::string stem = "plan_" + f.key.substr(6) + "_" + p + "_a";
      for (double a : cfg.alphas) {
        PlanUnit u{&f, p, a, &vessels.front(), cfg.dilation_m, true, {}, stem + alpha_label(a)};
        if (sensitivity && a == cfg.sensitivity_alpha && contains(cfg.sensitivity_vessel_lengths, cfg.vessel_length_m))
          u.sensitivity_switches = cfg.sensitivity_switch_distances;
        units.push_back(u);
      }
      if (!sensitivity) continue;
      const double a = cfg.sensitivity_alpha;
      for (const Vessel& v : vessels)
        if ((v.length_m != cfg.vessel_length_m || !contains(cfg.alphas, a)) &&
            contains(cfg.sensitivity_vessel_lengths, v.length_m))
          units.push_back({&f, p, a, &v, cfg.dilation_m, false, cfg.sensitivity_switch_distances,
                           stem + alpha_label(a) + "_L" + io::format_number(v.length_m)});
      for (double d : cfg.sensitivity_dilations)
        if (d != cfg.dilation_m)
          units.push_back({&f, p, a, &vessels.front(), d, false, {cfg.switch_distance_m},
                           stem + alpha_label(a) + "_dilation" + io::format_number(d)});
    }
  std::vector<std::string> keys, timing_keys, no_capture_keys, sensitivity_keys, every_file;
  for (const auto& f : fields) every_file.push_back(f.key);
  for (const auto& u : units) {
    if (u.main) {
      keys.push_back(u.key), timing_keys.push_back(u.key + "_timing"), no_capture_keys.push_back(u.key + "_no_capture");
      every_file.push_back(u.key + "_no_capture");
    }
    if (!u.sensitivity_switches.empty()) sensitivity_keys.push_back(sensitivity_key(u));
    every_file.push_back(u.key);
  }
  if (cfg.sweep.merge_only) core::require_units(store, every_file);
  std::vector<const PlanUnit*> mine;  // the plans on this process's fields
  for (const auto& u : units)
    if (cfg.sweep.runs(u.field->shard)) mine.push_back(&u);
  const auto plan_unit = [&](int i) -> const PlanUnit& { return *mine[static_cast<std::size_t>(i)]; };
  FieldFiles field_files;
  computed += core::run_units({"path_study plans", static_cast<int>(mine.size()), cfg.jobs,
                             [&](int i) {
                               const PlanUnit& u = plan_unit(i);
                               std::string what = u.field->scenario->id + "/" + u.planner + "/alpha " +
                                                  alpha_label(u.alpha) + "/seed " + std::to_string(u.field->seed);
                               if (!u.main)
                                 what += " (sensitivity: " + io::format_number(u.vessel->length_m) +
                                         " m hull, dilation " + io::format_number(u.dilation_m) + " m)";
                               return what;
                             },
                             [&](int i) {
                               const PlanUnit& u = plan_unit(i);
                               return store.done(u.key) && (!u.main || store.done(u.key + "_no_capture"));
                             },
                             [&](int i, core::Progress&) { run_plan_unit(plan_unit(i), cfg, store, field_files); }});

  // Stage 3: the queries at queries_alpha: the baselines and every planner.
  std::vector<std::string> query_keys;
  if (cfg.queries > 0) {
    std::vector<QueryUnit> query_units;
    for (std::size_t i = 0; i < fields.size(); ++i)
      for (const problem::RatedQuery& q : queries[i]) {
        const std::string stem = "query_" + fields[i].key.substr(6) + "_q" + std::to_string(q.query.index) + "_";
        query_units.push_back({&fields[i], &q, "", stem + "baselines"});
        for (const auto& p : cfg.planners) query_units.push_back({&fields[i], &q, p, stem + p});
      }
    std::vector<const QueryUnit*> my_queries;
    for (const auto& u : query_units) {
      query_keys.push_back(u.key);
      if (cfg.sweep.runs(u.field->shard)) my_queries.push_back(&u);
    }
    if (cfg.sweep.merge_only) core::require_units(store, query_keys);
    const auto query_unit = [&](int i) -> const QueryUnit& { return *my_queries[static_cast<std::size_t>(i)]; };
    computed += core::run_units(
        {"path_study queries", static_cast<int>(my_queries.size()), cfg.jobs,
         [&](int i) {
           const QueryUnit& u = query_unit(i);
           return u.field->scenario->id + "/query " + std::to_string(u.query->query.index) + "/" +
                  (u.planner.empty() ? std::string("baselines") : u.planner) + "/seed " + std::to_string(u.field->seed);
         },
         [&](int i) { return store.done(query_unit(i).key); },
         [&](int i, core::Progress&) {
           const QueryUnit& u = query_unit(i);
           run_query_unit(u, cfg, vessels.front(), *truth_costs[static_cast<std::size_t>(u.field - fields.data())],
                          store, field_files);
         }});
  }

  if (!cfg.sweep.assembles()) return computed;
  store.assemble(cfg.out_dir + "/paths.csv", schema::paths::schema().header(), keys);
  if (cfg.queries > 0)
    store.assemble(cfg.out_dir + "/paths_queries.csv", schema::paths_queries::schema().header(), query_keys);
  store.assemble(cfg.out_dir + "/paths_timing.csv", schema::paths_timing::schema().header(), timing_keys);
  store.assemble(cfg.out_dir + "/paths_no_capture.csv", schema::paths::schema().header(), no_capture_keys);
  write_ompl_benchmark_logs(cfg.out_dir + "/paths.csv", cfg.out_dir + "/paths_timing.csv", cfg.out_dir + "/ompl");
  if (!sensitivity_keys.empty())
    store.assemble(cfg.out_dir + "/paths_sensitivity.csv", schema::paths_sensitivity::schema().header(),
                   sensitivity_keys);
  return computed;
}

}  // namespace safepath::study
