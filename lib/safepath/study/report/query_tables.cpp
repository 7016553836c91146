#include "safepath/study/report/query_tables.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/text.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/problem/truth_score.hpp"
#include "safepath/study/analysis/path_queries.hpp"
#include "safepath/study/report/markdown_table.hpp"
#include "safepath/study/schema/paths.hpp"

namespace safepath::study {

namespace {

using core::fixed;

std::string pct(int k, int n) { return n ? fixed(100.0 * k / n, 1) + " %" : std::string("–"); }

std::string baseline_title(const std::string& p) {
  return p == "straight" ? std::string("straight line (no survey)")
         : p == "prior"  ? std::string("prior plan (A*, no data)")
                         : std::string();
}

// The all-queries and hard-queries tables of `rows` (grouped by planner and
// phase), into `md` and `csv`; `title` names a group's planner.
template <class Title>
void outcome_tables(const std::vector<QueryPathRow>& rows, const Title& title, std::ostringstream& md,
                    io::CsvWriter& csv) {
  for (const bool hard_only : {false, true}) {
    MarkdownTable table({"plan", "phase", "n", "safe", "margin", "unsafe", "no plan", "good", "median regret (safe)",
                         "arrived"});
    for (const QueryOutcomes& o : query_outcomes(rows, hard_only)) {
      const bool executed = o.phase == "executed";
      table.row({title(o.planner), o.phase, std::to_string(o.n), pct(o.safe, o.n), pct(o.margin, o.n),
                 pct(o.unsafe, o.n), pct(o.unsolved, o.n), pct(o.good, o.n),
                 std::isnan(o.median_safe_regret) ? std::string("–") : fixed(100 * o.median_safe_regret, 2) + " %",
                 executed ? pct(o.arrived, o.n) : std::string("–")});
      csv.row(hard_only ? "hard" : "all", o.planner, o.phase, o.n, o.safe, o.margin, o.unsafe, o.unsolved, o.good,
              o.arrived, o.median_safe_regret);
    }
    md << "\n### " << (hard_only ? "Hard queries" : "All queries") << "\n\n" << table.str();
  }
}

// Distinct queries and hard ones over every scenario.
std::pair<int, int> totals(const std::vector<QueryHardness>& hardness) {
  int all = 0, hard = 0;
  for (const auto& h : hardness) all += h.queries, hard += h.hard;
  return {all, hard};
}

std::vector<std::string> csv_header() {
  return {"queries", "plan", "phase", "n", "safe", "margin", "unsafe", "unsolved", "good", "arrived",
          "median_safe_relative_regret"};
}

}  // namespace

void write_query_tables(const std::string& queries_csv, const std::string& tables_dir, double alpha) {
  const std::vector<QueryPathRow> rows = read_query_path_rows(queries_csv);
  const auto title = [](const std::string& p) {
    const std::string b = baseline_title(p);
    return b.empty() ? plan::planner_title(p) : b;
  };
  io::CsvWriter csv(tables_dir + "/path_queries.csv", csv_header());
  std::ostringstream md;
  const std::vector<QueryHardness> hardness = query_hardness(rows);
  const auto [all, hard] = totals(hardness);
  md << "Each field's queries (docs/design.md §4.1, Queries) at α = " << alpha_label(alpha)
     << ": every planner's plan on the GP field after the full survey and the vessel's run, beside the straight "
        "line and the plan on the GP before any data, all scored on the truth against the query's oracle (A* on the "
        "dilated truth) in the polyline form of l + α·χ, so a smooth path can undercut the oracle's grid path "
        "(regret < 0). *Good*: safe and within "
     << fixed(100 * problem::kRegretGoal, 0)
     << " % of the oracle. A query is *hard* when its straight line is not good. " << all << " queries of "
     << "the fields, " << hard << " hard; rows count fields × seeds × queries, which are not independent trials "
        "(queries of one field share its GP; fields of one family its kind), so the shares describe, they do not "
        "test.\n";
  outcome_tables(rows, title, md, csv);
  MarkdownTable per({"scenario", "queries", "hard", "hard share"});
  for (const auto& h : hardness) per.row({h.scenario, std::to_string(h.queries), std::to_string(h.hard), pct(h.hard, h.queries)});
  md << "\n### Hard queries per scenario (distinct field and query)\n\n" << per.str();
  csv.commit();
  core::write_file_atomically(tables_dir + "/path_queries.md", md.str());
}

namespace {

// regret_risk.csv, the risk-aware plans against κ (the figure's data, beside
// the queries' CSV): A*'s planned paths after the full survey, per kernel and
// κ (0: the mean), over all queries and the hard ones.
void write_regret_risk(const std::string& path, const std::vector<QueryPathRow>& full) {
  io::CsvWriter risk(path,
                     {"queries", "kernel", "kappa", "n", "safe", "margin", "unsafe", "unsolved", "good",
                      "median_safe_relative_regret"});
  for (const bool hard_only : {false, true}) {
    std::vector<QueryPathRow> planned;
    for (QueryPathRow r : full)
      if (r.turn != 0 && r.phase == "planned") {
        r.planner = r.kernel + "|" + io::format_number(r.kappa);  // one group per kernel and kappa
        planned.push_back(r);
      }
    for (const QueryOutcomes& o : query_outcomes(planned, hard_only)) {
      const std::size_t bar = o.planner.find('|');
      risk.row(hard_only ? "hard" : "all", o.planner.substr(0, bar), o.planner.substr(bar + 1), o.n, o.safe,
               o.margin, o.unsafe, o.unsolved, o.good, o.median_safe_regret);
    }
  }
  risk.commit();
}

// Over the survey: good plans on the hard queries at each checkpoint, per kernel and κ.
std::string good_over_the_survey(const std::vector<QueryPathRow>& rows) {
  std::vector<std::pair<std::string, double>> plans;  // (kernel, kappa) in first appearance, then by kappa
  std::vector<int> turns;
  std::map<std::pair<std::string, int>, std::pair<int, int>> good;  // (plan label, turn) -> (good, n)
  for (const QueryPathRow& r : rows) {
    if (r.turn == 0 || r.phase != "planned" || !r.hard) continue;
    if (std::find(plans.begin(), plans.end(), std::make_pair(r.kernel, r.kappa)) == plans.end())
      plans.emplace_back(r.kernel, r.kappa);
    if (std::find(turns.begin(), turns.end(), r.turn) == turns.end()) turns.push_back(r.turn);
    auto& g = good[{regret_plan_label(r), r.turn}];
    g.first += problem::is_good(r.safety, r.relative_regret), ++g.second;
  }
  std::sort(turns.begin(), turns.end());
  std::vector<std::string> kernel_order;
  for (const auto& p : plans)
    if (std::find(kernel_order.begin(), kernel_order.end(), p.first) == kernel_order.end()) kernel_order.push_back(p.first);
  std::stable_sort(plans.begin(), plans.end(), [&](const auto& a, const auto& b) {
    const auto ia = std::find(kernel_order.begin(), kernel_order.end(), a.first) - kernel_order.begin();
    const auto ib = std::find(kernel_order.begin(), kernel_order.end(), b.first) - kernel_order.begin();
    return ia != ib ? ia < ib : a.second < b.second;
  });
  std::vector<std::string> kernels;
  for (const auto& [kernel, kappa] : plans) {
    QueryPathRow r;
    r.kernel = kernel, r.kappa = kappa;
    kernels.push_back(regret_plan_label(r));
  }
  std::vector<std::string> header{"kernel"};
  for (int t : turns) header.push_back("turn " + std::to_string(t));
  MarkdownTable over(header);
  for (const auto& k : kernels) {
    std::vector<std::string> cells{k};
    for (int t : turns) {
      const auto it = good.find({k, t});
      cells.push_back(it == good.end() ? std::string("–") : pct(it->second.first, it->second.second));
    }
    over.row(cells);
  }
  std::ostringstream md;
  md << "\n### Good plans on the hard queries over the survey (A*'s planned path, each checkpoint)\n\n"
     << (turns.empty() ? std::string("(no hard query)\n") : over.str());
  return md.str();
}

}  // namespace

void write_regret_query_tables(const std::string& queries_csv, const std::string& tables_dir, double alpha) {
  const std::vector<QueryPathRow> rows = read_regret_query_rows(queries_csv);
  const std::vector<QueryPathRow> full = regret_rows_at_full_survey(rows);
  const auto title = [](const std::string& p) {
    const std::string b = baseline_title(p);
    return b.empty() ? "A* on " + p : b;
  };
  io::CsvWriter csv(tables_dir + "/kernel_regret_queries.csv", csv_header());
  std::ostringstream md;
  const auto [all, hard] = totals(query_hardness(full));
  md << "Each field's queries (docs/design.md §4.1, Queries) planned by A* at α = " << alpha_label(alpha)
     << " on every kernel's GP field after the full survey, and the vessel's run, beside the straight line and the "
        "plan on the GP before any data; scored on the truth against the query's oracle as the path study's queries "
        "are. A row *<kernel> μ+κσ* is the risk-aware plan (beyond the paper, docs/design.md §4.4): A* on the "
        "posterior's upper quantile μ + κσ, which avoids a cell once the GP gives it a chance above 1 − Φ(κ) of "
        "exceeding the obstacle threshold; the rows named by the kernel alone plan on the mean, as the paper does. "
        "*Good*: safe and within "
     << fixed(100 * problem::kRegretGoal, 0) << " % of the oracle. " << all << " queries of the fields, " << hard
     << " hard; rows count fields × seeds × queries (not independent trials: the shares describe).\n";
  outcome_tables(full, title, md, csv);
  write_regret_risk((std::filesystem::path(queries_csv).parent_path() / "regret_risk.csv").string(), full);
  md << good_over_the_survey(rows);
  csv.commit();
  core::write_file_atomically(tables_dir + "/kernel_regret_queries.md", md.str());
}

}  // namespace safepath::study
