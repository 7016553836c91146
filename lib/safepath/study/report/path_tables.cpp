#include "safepath/study/report/claims_tables.hpp"
#include "safepath/study/report/path_tables.hpp"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/math.hpp"
#include "safepath/core/text.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/path_claims.hpp"
#include "safepath/study/analysis/path_index.hpp"
#include "safepath/study/analysis/path_rows.hpp"
#include "safepath/study/analysis/path_summary.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "safepath/study/report/markdown_table.hpp"
#include "safepath/study/schema/paths.hpp"

namespace safepath::study {

using core::fixed;
using path_index::by_seed;
using path_index::index;
using path_index::Index;
using path_index::spread;

namespace {

// "12.3 ± 0.4" with several seeds, "12.3" with one.
std::string with_sd(double mean, const Spread& s, int n, int decimals = 1) {
  if (!std::isfinite(mean)) return "–";
  return format_mean_sd(MeanSd{mean, s.sd, static_cast<std::size_t>(n)}, decimals);
}

}  // namespace

namespace {

// alpha_summary.csv: Fig. 4's curves, planned paths, mean over scenarios, and for
// each metric the min and max over seeds of that seed's own mean over the same
// scenarios (a seed that missed one of them is left out of the range).
void write_alpha_summary(const std::vector<PathRow>& rows, const Index& ix, const std::string& path) {
  const std::vector<std::string> metrics{"length_m", "mean_c", "max_c", "complexity_gp"};
  std::vector<std::string> header{"planner", "alpha", "alpha_index"};
  header.insert(header.end(), metrics.begin(), metrics.end());
  for (const auto& m : metrics) header.push_back(m + "_min"), header.push_back(m + "_max");
  io::CsvWriter alpha(path, header);
  const auto seeds = by_seed(rows);
  for (const auto& p : ix.planners)
    for (std::size_t i = 0; i < ix.alphas.size(); ++i) {
      const double a = ix.alphas[i];
      std::vector<std::string> scenarios;
      double sum[4] = {0, 0, 0, 0};
      for (const auto& s : ix.scenarios)
        if (const PathRecord* r = ix.get(s, p, a, "planned")) {
          scenarios.push_back(s);
          const double v[4] = {r->length_m, r->mean_c, r->max_c, r->complexity_gp};
          for (int k = 0; k < 4; ++k) sum[k] += v[k];
        }
      if (scenarios.empty()) continue;
      std::vector<double> per_seed[4];
      for (const auto& [seed, rs] : seeds) {
        double seed_sum[4] = {0, 0, 0, 0};
        std::size_t found = 0;
        for (const auto& r : rs)
          if (r.planner == p && r.alpha == a && r.phase == "planned" && r.solved() &&
              std::find(scenarios.begin(), scenarios.end(), r.scenario) != scenarios.end()) {
            const double v[4] = {r.length_m, r.mean_c, r.max_c, r.complexity_gp};
            for (int k = 0; k < 4; ++k) seed_sum[k] += v[k];
            ++found;
          }
        if (found != scenarios.size()) continue;
        for (int k = 0; k < 4; ++k) per_seed[k].push_back(seed_sum[k] / found);
      }
      std::vector<std::string> cells{p, alpha_label(a), std::to_string(i)};
      for (int k = 0; k < 4; ++k) cells.push_back(io::format_number(sum[k] / scenarios.size()));
      for (int k = 0; k < 4; ++k) {
        const Spread s = spread(per_seed[k]);
        cells.push_back(io::format_number(s.min)), cells.push_back(io::format_number(s.max));
      }
      alpha.write_row(cells);
    }
  alpha.commit();
}

}  // namespace

namespace {

// Every executed run arrives, or says why (docs/design.md §4.5): per scenario
// and planner, how the runs ended, and the share arriving with the
// goal-capture manoeuvre and without it (every run it captured is one the
// earlier rule scored missed_goal: up to the miss they are one run).
void write_arrivals(const std::vector<PathRow>& rows, const std::string& path) {
  struct Count {
    int runs = 0, reached = 0, captured = 0, missed = 0, time_limit = 0;
    void add(const std::string& status) {
      ++runs;
      reached += status == "reached", captured += status == "captured";
      missed += status == "missed_goal", time_limit += status == "time_limit";
    }
  };
  std::vector<std::string> scenarios, planners;
  std::map<std::pair<std::string, std::string>, Count> counts;
  Count all;
  for (const PathRow& r : rows) {
    if (r.phase != "executed" || r.status == "not_run") continue;
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end()) scenarios.push_back(r.scenario);
    if (std::find(planners.begin(), planners.end(), r.planner) == planners.end()) planners.push_back(r.planner);
    counts[{r.scenario, r.planner}].add(r.status);
    all.add(r.status);
  }
  const auto pct = [](int k, int n) { return n ? fixed(100.0 * k / n, 1) + " %" : std::string("–"); };
  MarkdownTable table({"scenario", "planner", "runs", "reached", "captured", "missed", "time limit", "arrived",
                       "arrived without the manoeuvre"});
  const auto row = [&](const std::string& s, const std::string& p, const Count& c) {
    table.row({s, p, std::to_string(c.runs), std::to_string(c.reached), std::to_string(c.captured),
               std::to_string(c.missed), std::to_string(c.time_limit), pct(c.reached + c.captured, c.runs),
               pct(c.reached, c.runs)});
  };
  for (const auto& s : scenarios)
    for (const auto& p : planners)
      if (auto it = counts.find({s, p}); it != counts.end()) row(s, plan::planner_title(p), it->second);
  row("all", "all", all);
  std::ostringstream md;
  md << "Executed runs (every α and seed) by how they ended: *reached* while following the path, *captured* after "
        "the goal-capture manoeuvre (the vessel passed the goal outside the 5 m tolerance, ran out until a turn could "
        "bring it round, and homed on the goal; its extra length counts in the executed metrics), *missed* (the "
        "manoeuvre switched off) or out of *time*. *Arrived without the manoeuvre* is the earlier rule's reading: a "
        "run that passed the goal ended there; a run that is out of time after a capture began is counted under "
        "*time limit*, so the manoeuvre's misses are that column.\n\n"
     << table.str();
  core::write_file_atomically(path, md.str());
}

}  // namespace

namespace {

// paths_summary.csv: each scenario × planner × α × phase, means over seeds.
void write_paths_summary(const std::vector<PathRecord>& means, const std::string& tables_dir) {
  // New columns go at the end, so readers by position keep working.
  io::CsvWriter summary(tables_dir + "/paths_summary.csv",
                        {"scenario", "planner", "alpha", "phase", "n_seeds", "length_m", "complexity_gp",
                         "complexity_truth", "cost", "mean_c", "max_c", "status", "length_m_sd", "complexity_gp_sd",
                         "complexity_truth_sd", "cost_sd"});
  for (const auto& r : means)
    summary.row(r.scenario, r.planner, alpha_label(r.alpha), r.phase, r.n, r.length_m, r.complexity_gp,
                r.complexity_truth, r.cost, r.mean_c, r.max_c, r.status, r.length_spread.sd, r.complexity_gp_spread.sd,
                r.complexity_truth_spread.sd, r.cost_spread.sd);
  summary.commit();
}

// Per α: paths_wide_a<α>.csv for the clustered bar charts and a table of
// paths.md; and planners.csv, the planners' titles for the legends.
void write_alpha_tables(const Index& ix, const std::string& data_dir, const std::string& tables_dir) {
  // Wide tables for the clustered bar charts, one file per alpha: the means,
  // then each series' min and max over seeds for the error bars.
  const std::vector<std::string> metrics{"cost", "complexity_gp", "length_m"};
  // Series: every planner planned, then every planner executed, in the
  // order of paths.csv (the study's --planners order).
  std::vector<std::pair<std::string, std::string>> series;
  for (const char* phase : {"planned", "executed"})
    for (const auto& p : ix.planners) series.emplace_back(p, phase);
  // The planners and their titles, for the figures' legends.
  {
    io::CsvWriter titles(data_dir + "/planners.csv", schema::planners::schema());
    for (const auto& p : ix.planners) titles.row(p, plan::planner_title(p));
    titles.commit();
  }
  auto metric_of = [](const PathRecord& r, const std::string& m) {
    return m == "cost" ? std::make_pair(r.cost, r.cost_spread)
           : m == "complexity_gp" ? std::make_pair(r.complexity_gp, r.complexity_gp_spread)
                                  : std::make_pair(r.length_m, r.length_spread);
  };
  std::ostringstream md;
  md << "Means over seeds, ± the sd over seeds (n − 1) when there are several; χ is the accumulated complexity "
        "∫c ds on the GP field (as the paper) and on the ground truth; cost = length + α·χ_GP; mean c and max c are "
        "means over seeds of each path's mean and largest complexity.\n";
  for (double a : ix.alphas) {
    std::vector<std::string> header{"scenario"};
    for (const auto& m : metrics)
      for (const auto& [p, ph] : series) header.push_back(m + "_" + p + "_" + ph);
    for (const auto& m : metrics)
      for (const auto& [p, ph] : series)
        header.push_back(m + "_" + p + "_" + ph + "_min"), header.push_back(m + "_" + p + "_" + ph + "_max");
    io::CsvWriter wide(data_dir + "/paths_wide_a" + alpha_label(a) + ".csv", header);
    MarkdownTable table(
        {"scenario", "planner", "phase", "cost", "length (m)", "χ GP", "χ truth", "mean c", "max c", "status"});
    for (const auto& s : ix.scenarios) {
      std::vector<std::string> cells{s}, ranges;
      for (const auto& m : metrics)
        for (const auto& [p, ph] : series) {
          const PathRecord* r = ix.get(s, p, a, ph);
          const auto [v, sp] = r ? metric_of(*r, m) : std::make_pair(kNaN, Spread{});
          cells.push_back(io::format_number(v));
          ranges.push_back(io::format_number(sp.min)), ranges.push_back(io::format_number(sp.max));
        }
      cells.insert(cells.end(), ranges.begin(), ranges.end());
      wide.write_row(cells);
      for (const auto& [p, ph] : series) {
        auto it = ix.by_key.find({s, p, a, ph});
        if (it == ix.by_key.end()) continue;
        const PathRecord& r = it->second;
        table.row({s, plan::planner_title(p), ph, with_sd(r.cost, r.cost_spread, r.n),
                   with_sd(r.length_m, r.length_spread, r.n), with_sd(r.complexity_gp, r.complexity_gp_spread, r.n),
                   with_sd(r.complexity_truth, r.complexity_truth_spread, r.n), fixed(r.mean_c, 3), fixed(r.max_c, 3),
                   r.status});
      }
    }
    wide.commit();
    md << "\n### α = " << alpha_label(a) << "\n\n" << table.str();
  }
  core::write_file_atomically(tables_dir + "/paths.md", md.str());
}

}  // namespace

void write_path_tables(const std::string& paths_csv, const std::string& data_dir, const std::string& tables_dir,
                       scenario::FieldMode fields) {
  const std::vector<PathRow> rows = read_path_rows(paths_csv);
  const std::vector<PathRecord> means = path_means(rows);
  const Index ix = index(means);

  write_paths_summary(means, tables_dir);
  write_alpha_summary(rows, ix, data_dir + "/alpha_summary.csv");

  write_alpha_tables(ix, data_dir, tables_dir);
  write_arrivals(rows, tables_dir + "/path_arrivals.md");

  write_claims(tables_dir, "path_claims", check_path_claims(rows));
  // P1 and P2 speak of the mean trade-off curve (paper Fig. 4), which the claims table judges; per field they are
  // the suite's stricter rule on each field's own curve.
  const std::string per_field = "the suite's reading: the mean curve's claim applied to each field's own curve";
  write_field_verdicts(tables_dir, "path_fields", path_field_outcomes(rows, fields), scenario::sub_bin_families(),
                       {{"P1", per_field}, {"P2", per_field}});
  // Each executed run again without the goal-capture manoeuvre, beside paths.csv (the path study writes both).
  const std::string no_capture_csv = (std::filesystem::path(paths_csv).parent_path() / "paths_no_capture.csv").string();
  std::vector<PathRow> no_capture;
  const bool have_no_capture = std::filesystem::exists(no_capture_csv);
  if (have_no_capture) no_capture = read_path_rows(no_capture_csv);
  write_robustness(tables_dir, "path", path_robustness(rows, have_no_capture ? &no_capture : nullptr));
  write_field_readings(tables_dir, "path_fields_readings",
                       path_field_readings(rows, have_no_capture ? &no_capture : nullptr, fields));
}

}  // namespace safepath::study
