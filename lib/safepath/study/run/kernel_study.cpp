#include "safepath/study/report/kernel_tables.hpp"
#include "safepath/study/run/kernel_study.hpp"
#include "safepath/study/run/unit_keys.hpp"

#include <algorithm>
#include <chrono>
#include <memory>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <sstream>

#include "safepath/field/esri_ascii.hpp"
#include "safepath/gp/exact/local_gp.hpp"
#include "safepath/gp/fit/survey_model.hpp"
#include "safepath/gp/parallel.hpp"
#include "safepath/gp/registry.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/progress.hpp"
#include "safepath/core/text.hpp"
#include "safepath/core/unit_runner.hpp"
#include "safepath/core/unit_store.hpp"
#include "safepath/plan/plan_result.hpp"
#include "safepath/scenario/scenario.hpp"
#include "safepath/study/analysis/kernel_ranking.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/plan/risk.hpp"
#include "safepath/study/run/study_fields.hpp"
#include "safepath/study/schema/kernel_regret.hpp"
#include "safepath/study/schema/kernel_rmse.hpp"
#include "safepath/gp/fit/surveyed_gp.hpp"
#include "safepath/study/run/shared_refits.hpp"

namespace safepath::study {

namespace {

using Clock = std::chrono::steady_clock;
using core::seconds_since;

struct Unit {
  const scenario::Scenario* scenario;
  std::string kernel;
  std::uint64_t seed;
  std::string key;  // names the unit's files in the store
  int shard = 0;    // its index among every (scenario, kernel, seed): what a sweep's shard takes
};

std::string hyper_text(const std::vector<std::string>& names, const Eigen::VectorXd& values) {
  std::string s;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    s += (i ? ";" : "") + names[static_cast<std::size_t>(i)] + "=" + io::format_number(values(i));
  return s;
}

// A wall time in the timing CSVs: to 0.1 ms.
std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", s);
  return buf;
}

// One scenario × kernel × seed: the whole survey, a row per recorded turn.
void run_unit(const Unit& u, const KernelStudyConfig& cfg, const core::UnitStore& store, core::Progress& progress,
              const std::shared_ptr<const gp::RefitMemo>& refits) {
  const field::Field& truth = u.scenario->truth;
  gp::SurveyModelOptions options;
  options.inference = cfg.inference;
  options.vecchia = cfg.vecchia;
  options.max_estimation_points = cfg.max_estimation_points;
  // Refits are written for the path study to read, never read here: the
  // timing rows must time them.
  options.refit_memo = {refits, false};
  const FrameMap frame = frame_map(cfg.input_frame, truth);
  options.length_unit_m = frame.unit;
  options.fit.max_factor = cfg.refit_box;
  if (cfg.exact_prediction) options.local_neighbours = 0;
  gp::SurveyedGp run(truth, cfg.survey, u.seed, u.kernel, options);
  auto& sv = run.survey;
  auto& model = run.model;
  const int last = survey::last_turn(cfg.turns, sv.num_legs(), u.scenario->id);
  const std::vector<int> turns = recorded_turns(last, cfg.eval_every);
  const std::set<int> recorded(turns.begin(), turns.end());
  const int snapshot = std::min(cfg.snapshot_turn, last);
  const bool snapshots =
      std::find(cfg.snapshot_kernels.begin(), cfg.snapshot_kernels.end(), u.kernel) != cfg.snapshot_kernels.end();
  // The prediction grid in the GP's frame (the raw frame: the field's own).
  gp::GridGeometry grid = gp::grid_of(truth);
  if (cfg.input_frame != InputFrame::Raw)
    grid = {grid.cols, grid.rows, grid.cell / frame.unit, (grid.x0 - frame.cx) / frame.unit,
            (grid.y0 - frame.cy) / frame.unit};
  const std::string where = u.scenario->id + "/" + u.kernel + "/seed " + std::to_string(u.seed);
  std::set<int> checkpoints;
  std::unique_ptr<RegretScorer> regret;
  if (cfg.regret_enabled) {
    const std::vector<int> c = regret_checkpoints(cfg.regret, last);
    checkpoints.insert(c.begin(), c.end());
    regret = std::make_unique<RegretScorer>(*u.scenario, cfg.regret, u.seed);
  }

  std::ostringstream rows, timing, regret_rows, query_rows;
  if (regret) query_rows << regret->baseline_rows({u.scenario->id, u.kernel, std::to_string(u.seed), "0"});
  while (sv.turns_done() < last) {
    sv.advance();
    const int t = sv.turns_done();
    const bool record = recorded.count(t) > 0, snap = snapshots && t == snapshot, check = checkpoints.count(t) > 0;
    if (!record && !snap && !check && !model.schedule().should_refit(t)) continue;
    survey::Observations obs = sv.observations();
    if (cfg.input_frame != InputFrame::Raw) {
      obs.X.col(0).array() -= frame.cx;
      obs.X.col(1).array() -= frame.cy;
      obs.X /= frame.unit;
    }
    gp::TurnUpdate update;
    try {
      update = model.update(t, obs.X, obs.y);
    } catch (const std::exception& e) {
      throw core::InputError(where, "turn " + std::to_string(t), std::string("a GP that can be fitted (") + e.what() + ")");
    }
    if (!record && !snap && !check) continue;
    const auto t0 = Clock::now();
    const Eigen::VectorXd mean = model.predict_grid_mean(grid);
    const double predict_s = seconds_since(t0);
    field::Field predicted;  // the mean as a field, for the snapshot and the regret study
    if (snap || check) {
      predicted = truth;
      std::copy(mean.data(), mean.data() + mean.size(), predicted.values().begin());
    }
    if (snap) {
      const std::string stem = cfg.out_dir + "/fields/" + u.scenario->id;
      field::write_asc(stem + "_" + u.kernel + "_seed" + std::to_string(u.seed) + "_t" + std::to_string(t) + ".asc",
                       predicted);
      field::write_asc(stem + "_coverage_seed" + std::to_string(u.seed) + "_t" + std::to_string(t) + ".asc",
                       sv.coverage());
    }
    const std::string scenario = u.scenario->id, seed = std::to_string(u.seed), turn = std::to_string(t);
    const std::string rmse = io::format_number(gp::field_rmse(mean, truth));
    if (check) {
      regret_rows << regret->rows({scenario, u.kernel, seed, turn, rmse}, predicted);
      if (regret->has_queries()) {
        // The latent sd for the risk-aware plans (in the GP's frame, as its data).
        Eigen::VectorXd s;
        try {
          s = gp::local_grid_sd(model.regression(), obs.X, obs.y, grid);
        } catch (const std::exception& e) {
          throw core::InputError(where, "turn " + std::to_string(t), std::string("a posterior sd (") + e.what() + ")");
        }
        field::Field sd = truth;
        std::copy(s.data(), s.data() + s.size(), sd.values().begin());
        query_rows << regret->query_rows({scenario, u.kernel, seed, turn}, predicted, sd, t == last);
      }
    }
    if (!record) continue;
    rows << schema::kernel_rmse::schema().line({scenario, u.kernel, seed, turn, std::to_string(obs.size()),
                                                update.refitted ? "1" : "0", rmse, io::format_number(update.nlml),
                                                hyper_text(model.hyper_names(), update.hyper)});
    // Where a refit's time goes: its NLML + gradient evaluations (0 on other turns).
    timing << schema::kernel_rmse_timing::schema().line({scenario, u.kernel, seed, turn, seconds(update.fit_seconds),
                                                         seconds(predict_s),
                                                         std::to_string(update.refitted ? update.fit.evaluations : 0)});
    if (cfg.verbose) progress.note(where + " turn " + std::to_string(t) + "/" + std::to_string(last));
  }
  // Timing and regret first: the unit counts as done once its result rows exist.
  store.save(u.key + "_timing", timing.str());
  if (regret) store.save(u.key + "_regret_queries", query_rows.str());
  if (regret) store.save(u.key + "_regret", regret_rows.str());
  store.save(u.key, rows.str());
}

}  // namespace

FrameMap frame_map(InputFrame frame, const field::Field& f) {
  if (frame == InputFrame::Raw) return {};
  const double w = f.cols() * f.cell_size(), h = f.rows() * f.cell_size();
  return {f.x0() + 0.5 * w, f.y0() + 0.5 * h, 0.5 * std::max(w, h)};
}

InputFrame parse_input_frame(const std::string& text, const std::string& flag) {
  if (text == "raw") return InputFrame::Raw;
  if (text == "centred") return InputFrame::Centred;
  throw core::InputError(flag, "'" + text + "'", "raw or centred");
}

double parse_refit_box(const std::string& text, const std::string& flag) {
  if (text == "none") return 0.0;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno != 0 || !std::isfinite(v) || !(v > 1.0))
    throw core::InputError(flag, "'" + text + "'", "a factor > 1 (new in [old/f, f*old]; 3 = the paper's) or none");
  return v;
}

std::vector<int> recorded_turns(int last_turn, int eval_every) {
  std::vector<int> turns;
  for (int t = 1; t <= last_turn; ++t)
    if (t == 1 || t == last_turn || t % std::max(1, eval_every) == 0) turns.push_back(t);
  return turns;
}

namespace {

// The study's units in their fixed order (the order of the CSVs and of shards).
struct StudyUnits {
  std::vector<std::vector<scenario::Scenario>> fields;  // [scenario][seed] (study_fields.hpp)
  std::vector<Unit> units;  // point into fields
};

// The config with every kernel by its file-safe name (gp/registry.hpp): they
// become CSV cells and file names. Bad specs fail before any work.
KernelStudyConfig with_kernel_names(const KernelStudyConfig& config, std::vector<gp::KernelInfo>& kernels) {
  KernelStudyConfig cfg = config;
  if (cfg.kernels.empty()) throw core::InputError("--kernels", "kernel list", "at least one kernel");
  if (cfg.seeds.empty()) throw core::InputError("--seeds", "seed list", "at least one seed");
  if (cfg.scenarios.empty()) throw core::InputError("--scenarios", "scenario list", "at least one scenario");
  for (auto& k : cfg.kernels) {
    kernels.push_back(gp::kernel_info(k, "--kernels"));
    k = kernels.back().name;
  }
  for (auto& k : cfg.snapshot_kernels) k = gp::kernel_info(k, "--snapshot-kernels").name;
  return cfg;
}

// Expects a config from with_kernel_names.
StudyUnits prepare(const KernelStudyConfig& cfg) {
  StudyUnits prepared;
  // A shard loads only the scenarios of its own units (a sweep of one unit per
  // process would otherwise read every grid in every process); the others stay
  // empty and their units are never run or assembled here.
  const std::size_t per_scenario = cfg.kernels.size() * cfg.seeds.size();
  core::check_shard_count(cfg.sweep, cfg.scenarios.size() * per_scenario);
  std::size_t first_loaded = cfg.scenarios.size();
  prepared.fields = load_study_fields(cfg.scenarios, cfg.seeds, cfg.scenario_dir, [&](std::size_t si) {
    bool needed = !cfg.sweep.sharded();
    for (std::size_t j = 0; j < per_scenario && !needed; ++j) needed = cfg.sweep.runs(static_cast<int>(si * per_scenario + j));
    if (needed) first_loaded = std::min(first_loaded, si);
    return needed;
  }, cfg.fields, cfg.regret_enabled);
  {
    survey::LawnmowerSurvey probe(prepared.fields[first_loaded].front().truth, cfg.survey);  // settings fail early too
    // --turns beyond any loaded scenario's survey fails here, before a unit runs.
    // (A scenario's realisations share its extent, so its first stands for all; a
    // scenario this shard does not run is not loaded.)
    for (const auto& by_seed : prepared.fields)
      if (!by_seed.empty() && by_seed.front().truth.size() > 0) {
        const int last = survey::last_turn(
            cfg.turns, survey::LawnmowerSurvey(by_seed.front().truth, cfg.survey).num_legs(), by_seed.front().id);
        if (cfg.snapshot_turn_given && cfg.snapshot_turn > last)
          throw core::InputError("--snapshot-turn", std::to_string(cfg.snapshot_turn),
                               "at most " + std::to_string(last) + ", the run's last turn over scenario " +
                                   by_seed.front().id);
      }
    if (cfg.regret_enabled) {
      const int last = survey::last_turn(cfg.turns, probe.num_legs(), prepared.fields[first_loaded].front().id);
      regret_checkpoints(cfg.regret, last);
      plan::check_planners(cfg.regret.planners, "--regret-planners");
      for (double a : cfg.regret.alphas) plan::check_alpha(a, "--regret-alphas");
      plan::check_kappa(cfg.regret.kappa, "--regret-kappa");
      plan::check_kappas(cfg.regret.kappa_sensitivity, "--regret-kappa-sensitivity");
    }
  }

  for (std::size_t si = 0; si < prepared.fields.size(); ++si) {
    const auto& by_seed = prepared.fields[si];
    std::vector<std::string> hashes;  // once per grid: it reads every cell
    for (const auto& s : by_seed) hashes.push_back(s.truth.content_hash());
    for (std::size_t ki = 0; ki < cfg.kernels.size(); ++ki)
      for (std::size_t j = 0; j < cfg.seeds.size(); ++j) {
        const scenario::Scenario& s = by_seed[j];
        // A fixed field runs once; a family however it was named (its id, once loaded) every seed.
        if (!scenario::study_runs_seed(s.id.empty() ? cfg.scenarios[si] : s.id, j, cfg.fields)) continue;
        const std::string& k = cfg.kernels[ki];
        prepared.units.push_back({&s, k, cfg.seeds[j], s.id + "_" + k + "_seed" + std::to_string(cfg.seeds[j]) + "_" + hashes[j],
                                  static_cast<int>(si * per_scenario + ki * cfg.seeds.size() + j)});
      }
  }
  return prepared;
}

// Every file a unit saves: its RMSE rows, their timings and its regret rows.
std::vector<std::string> unit_files(const KernelStudyConfig& cfg, const std::vector<Unit>& units) {
  std::vector<std::string> files;
  for (const auto& u : units) {
    files.push_back(u.key);
    files.push_back(u.key + "_timing");
    if (cfg.regret_enabled) files.push_back(u.key + "_regret"), files.push_back(u.key + "_regret_queries");
  }
  return files;
}

}  // namespace

std::vector<std::string> kernel_study_units(const KernelStudyConfig& config) {
  std::vector<gp::KernelInfo> kernels;
  std::vector<std::string> keys;
  for (const auto& u : prepare(with_kernel_names(config, kernels)).units) keys.push_back(u.key);
  return keys;
}

int run_kernel_study(const KernelStudyConfig& config) {
  std::vector<gp::KernelInfo> kernels;
  const KernelStudyConfig cfg = with_kernel_names(config, kernels);
  const StudyUnits prepared = prepare(cfg);
  const std::vector<Unit>& units = prepared.units;
  const core::UnitStore store(cfg.out_dir + "/units/kernel_rmse", kernel_units_key(cfg));
  if (cfg.sweep.merge_only) core::require_units(store, unit_files(cfg, units));

  // Units in parallel; each GP then gets its share of the cores.
  gp::share_cores(cfg.jobs, cfg.gp_threads);
  // Only the exact GP's fits are shared (the path study runs no other).
  const auto refits = cfg.inference == gp::InferenceMethod::Exact
                          ? std::make_shared<const gp::RefitMemo>(refit_memo_dir(cfg.out_dir))
                          : nullptr;
  std::vector<const Unit*> mine;  // the units this process computes (all, a shard's, or none)
  for (const Unit& u : units)
    if (cfg.sweep.runs(u.shard)) mine.push_back(&u);
  const auto unit = [&](int i) -> const Unit& { return *mine[static_cast<std::size_t>(i)]; };
  const int computed = core::run_units(
      {"kernel_rmse", static_cast<int>(mine.size()), cfg.jobs,
       [&](int i) { return unit(i).scenario->id + "/" + unit(i).kernel + "/seed " + std::to_string(unit(i).seed); },
       [&](int i) { return store.done(unit(i).key); },
       [&](int i, core::Progress& progress) { run_unit(unit(i), cfg, store, progress, refits); }});
  gp::set_threads(0);
  if (!cfg.sweep.assembles()) return computed;

  std::vector<std::string> keys, timing_keys, regret_keys, query_keys;
  for (const auto& u : units)
    keys.push_back(u.key), timing_keys.push_back(u.key + "_timing"), regret_keys.push_back(u.key + "_regret"),
        query_keys.push_back(u.key + "_regret_queries");
  store.assemble(cfg.out_dir + "/kernel_rmse.csv", schema::kernel_rmse::schema().header(), keys);
  store.assemble(cfg.out_dir + "/kernel_rmse_timing.csv", schema::kernel_rmse_timing::schema().header(), timing_keys);
  if (cfg.regret_enabled)
    store.assemble(cfg.out_dir + "/kernel_regret.csv", schema::kernel_regret::schema().header(), regret_keys);
  if (cfg.regret_enabled && cfg.regret.queries > 0)
    store.assemble(cfg.out_dir + "/kernel_regret_queries.csv", schema::kernel_regret_queries::schema().header(),
                   query_keys);
  write_kernel_summary(cfg.out_dir + "/kernel_rmse.csv", cfg.out_dir + "/kernel_rmse_summary.csv");
  // The figures' legend text (kernels.def labels; scripts/plot_rmse.gp reads it).
  io::CsvWriter labels(cfg.out_dir + "/kernel_labels.csv", {"kernel", "label"});
  for (const auto& k : kernels) labels.row(k.name, k.label);
  labels.commit();
  return computed;
}

}  // namespace safepath::study
