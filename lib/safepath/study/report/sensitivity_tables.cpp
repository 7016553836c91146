#include "safepath/plan/path_objective.hpp"
#include "safepath/study/report/sensitivity_tables.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <tuple>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/containers.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/study/analysis/path_claims.hpp"
#include "safepath/study/analysis/path_rows.hpp"
#include "safepath/study/analysis/path_sensitivity.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/report/markdown_table.hpp"
#include "safepath/study/schema/paths.hpp"
#include "safepath/vessel/simulator.hpp"
#include "safepath/vessel/turning_circle.hpp"

namespace safepath::study {

namespace {

// An executed-vs-planned gap (already in % of planned) as mean ± sd over seeds, "–" without runs.
std::string gap_mean_sd(const MeanSd& m) { return m.n == 0 ? "–" : format_mean_sd(m, 2); }

}  // namespace

namespace {

// What the table shows, at which α the runs planned (as the study was told;
// its default is the headline α, the one P5-P7 are stated at: runs at
// another α leave them untested) and how the claims are judged.
std::string sensitivity_preamble(const std::vector<SensitivitySetting>& settings) {
  std::ostringstream md;
  std::vector<double> seen;
  std::string alphas;
  for (const auto& s : settings)
    if (std::find(seen.begin(), seen.end(), s.alpha) == seen.end()) {
      alphas += (seen.empty() ? "" : ", ") + io::format_number(s.alpha);
      seen.push_back(s.alpha);
    }
  if (seen.empty()) alphas = io::format_number(paper::kHeadlineAlpha);
  md << "Executed minus planned, in % of planned, at α = " << alphas << ": the mean over scenarios for each seed, then mean ± sd "
        "over seeds. ρ is RRT*'s Dubins radius (" << io::format_number(vessel::kDubinsRadiusMargin)
     << " × the hull's measured turning circle); R is the LOS acceptance "
        "distance. Reached: executed runs that crossed the goal line within "
     << io::format_number(vessel::FollowOptions{}.goal_tolerance_m) << " m of the goal. P5–P7 are judged per "
        "setting on the means over seeds"
     << (seen == std::vector<double>{paper::kHeadlineAlpha} || seen.empty()
             ? std::string()
             : " (the paper states them at α = " + io::format_number(paper::kHeadlineAlpha) +
                   ": runs at another α leave them untested)")
     << "; (k/N) counts the seeds on which the claim holds alone.\n\n";
  return md.str();
}

// sensitivity_wide.csv's columns, the figure's input: one row per setting,
// each planner's length and cost gaps as mean and min-max over seeds.
std::vector<std::string> wide_header(const std::vector<std::string>& planners) {
  std::vector<std::string> header{"setting", "tick", "vessel_length_m", "switch_distance_m", "dilation_m"};
  for (const auto& p : planners)
    for (const char* m : {"length", "cost"})
      for (const char* stat : {"mean", "min", "max"}) header.push_back(p + "_" + m + "_gap_pct_" + stat);
  return header;
}

// The settings where P5, the paper's finding, holds.
std::string executed_longer_text(const std::vector<std::string>& settings) {
  std::ostringstream md;
  md << "\nSettings in which executed paths are longer and costlier than planned in most scenario-planner pairs "
        "(P5, the paper's finding): "
     << (settings.empty() ? std::string("none") : "") ;
  for (std::size_t i = 0; i < settings.size(); ++i) md << (i ? "; " : "") << settings[i];
  md << ".\n";
  return md.str();
}

}  // namespace

void write_sensitivity_tables(const std::string& csv, const std::string& data_dir, const std::string& tables_dir) {
  const std::vector<SensitivitySetting> settings = read_sensitivity(csv);
  std::vector<std::string> planners;
  for (const auto& s : settings)
    for (const auto& g : s.gaps) core::append_unique(planners, g.planner);

  io::CsvWriter wide(data_dir + "/sensitivity_wide.csv", wide_header(planners));
  io::CsvWriter table(tables_dir + "/sensitivity.csv",
                      {"vessel_length_m", "switch_distance_m", "dilation_m", "turning_radius_m", "planner", "n_seeds",
                       "length_gap_pct", "length_gap_sd", "cost_gap_pct", "cost_gap_sd", "complexity_gp_gap_pct",
                       "complexity_gp_gap_sd", "complexity_truth_gap_pct", "complexity_truth_gap_sd", "runs",
                       "reached"});
  io::CsvWriter claims_csv(tables_dir + "/sensitivity_claims.csv",
                           {"vessel_length_m", "switch_distance_m", "dilation_m", "claim", "verdict", "n_seeds",
                            "seeds_holding", "margin_mean", "margin_sd", "sign_p", "found"});

  std::ostringstream md;
  md << sensitivity_preamble(settings);
  std::vector<std::string> md_header{"setting", "ρ (m)"};
  for (const char* what : {" length", " cost", " χ truth"})
    for (const auto& p : planners) md_header.push_back(plan::planner_title(p) + what);
  for (const char* last : {"reached", "P5", "P6", "P7"}) md_header.push_back(last);
  MarkdownTable md_table(md_header);

  std::vector<std::string> executed_longer;
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const SensitivitySetting& s = settings[i];
    // The figure's tick: hull / acceptance distance (/ dilation), no commas.
    std::string tick = io::format_number(s.vessel_length_m) + " m/R " + io::format_number(s.switch_distance_m);
    if (s.label.find("dilation") != std::string::npos) tick += "/dil " + io::format_number(s.dilation_m);
    std::vector<std::string> cells{std::to_string(i), tick, io::format_number(s.vessel_length_m),
                                   io::format_number(s.switch_distance_m), io::format_number(s.dilation_m)};
    const auto gap = [&](const std::string& p) -> const SensitivitySetting::Gap* {
      for (const auto& g : s.gaps)
        if (g.planner == p) return &g;
      return nullptr;
    };
    for (const auto& p : planners) {
      const auto* g = gap(p);
      for (double v : {g ? g->length.mean : kNaN, g ? g->length.min : kNaN, g ? g->length.max : kNaN,
                       g ? g->cost.mean : kNaN, g ? g->cost.min : kNaN, g ? g->cost.max : kNaN})
        cells.push_back(io::format_number(v));
      if (g)
        table.row(s.vessel_length_m, s.switch_distance_m, s.dilation_m, s.turning_radius_m, p, g->length.n,
                  g->length.mean, g->length.sd, g->cost.mean, g->cost.sd, g->complexity_gp.mean, g->complexity_gp.sd,
                  g->complexity_truth.mean, g->complexity_truth.sd, g->runs, g->reached);
    }
    wide.write_row(cells);

    std::vector<std::string> md_cells{s.label, io::format_number(std::round(s.turning_radius_m * 10) / 10)};
    for (const char* what : {"length", "cost", "truth"})
      for (const auto& p : planners) {
        const auto* g = gap(p);
        const MeanSd none;
        md_cells.push_back(
            gap_mean_sd(!g ? none : what[0] == 'l' ? g->length : what[0] == 'c' ? g->cost : g->complexity_truth));
      }
    std::size_t runs = 0, reached = 0;
    for (const auto& g : s.gaps) runs += g.runs, reached += g.reached;
    md_cells.push_back(std::to_string(reached) + "/" + std::to_string(runs));
    for (const auto& c : s.claims) {
      md_cells.push_back(c.verdict + (c.n_seeds ? " (" + std::to_string(c.seeds_holding) + "/" +
                                                      std::to_string(c.n_seeds) + ")"
                                                : std::string()));
      claims_csv.row(s.vessel_length_m, s.switch_distance_m, s.dilation_m, c.id, c.verdict, c.n_seeds, c.seeds_holding,
                     c.margin_mean, c.margin_sd, c.sign_p, c.found);
      if (c.id == "P5" && c.verdict == kHoldsAsStated) executed_longer.push_back(s.label);
    }
    md_table.row(md_cells);
  }
  md << md_table.str() << executed_longer_text(executed_longer);
  wide.commit();
  table.commit();
  claims_csv.commit();
  core::write_file_atomically(tables_dir + "/sensitivity.md", md.str());
}

}  // namespace safepath::study
