#include "safepath/study/report/claims_tables.hpp"
#include "safepath/study/report/kernel_tables.hpp"
#include "safepath/study/report/regret_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/containers.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/core/text.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/study/analysis/kernel_paired.hpp"
#include "safepath/study/analysis/regret_cells.hpp"
#include "safepath/study/analysis/regret_summary.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/report/markdown_table.hpp"
#include "safepath/study/schema/kernel_regret.hpp"

namespace safepath::study {

namespace {

using core::fixed;

double mean_of(const std::vector<double>& v) { return mean_sd(v).mean; }

}  // namespace

namespace {

// The regret study's tables, one method a table, over one kernel_regret.csv.
class RegretTables {
 public:
  RegretTables(const std::string& regret_csv, const std::string& data_dir, const std::string& tables_dir,
               scenario::FieldMode fields);
  void summary_csv() const;
  std::string preamble() const;
  std::string by_turn() const;
  std::string verdict() const;
  std::string enough() const;
  std::string plans() const;
  void comparison() const;

 private:
  // A kernel's standing: first the share of its plans that are safe (a plan
  // that enters an obstacle and a missing plan both count against it, so
  // failing to plan never ranks a kernel above one that plans safely), then
  // its mean outcome rank.
  struct Standing {
    std::string kernel;
    double safe_rate, unsafe_rate, mean_rank, safe_regret, rmse;
  };
  struct Score {
    std::string kernel;
    double safe_rate = kNaN, unsafe_rate = kNaN, margin_rate = kNaN, unsolved_rate = kNaN, mean_rank = kNaN;
    MeanSd rmse, regret, final_regret, unsafe_exec;
    std::size_t plans = 0;
  };
  std::vector<Standing> standings(const std::function<bool(const RegretCellKey&)>& keep) const;
  // Every kernel on both scores over every cell, with the spreads over seeds.
  std::vector<Score> kernel_scores() const;
  static bool is_setting(const RegretRow& r, const char* phase) {
    return r.alpha == kRegretAlpha && r.planner == kRegretPlanner && r.phase == phase;
  }

  std::string regret_csv, data_dir, tables_dir;
  scenario::FieldMode fields;
  std::vector<RegretRow> rows;
  std::vector<std::string> scenarios, kernels;
  std::vector<int> turns;
  std::set<std::uint64_t> seeds;
  RegretCells cells;
  std::string n_seeds;
  R1Counts all;   // R1's counts over every cell
  ClaimCheck r1;  // the headline verdict
};

RegretTables::RegretTables(const std::string& regret_csv, const std::string& data_dir, const std::string& tables_dir,
                           scenario::FieldMode fields)
    : regret_csv(regret_csv), data_dir(data_dir), tables_dir(tables_dir), fields(fields),
      rows(read_regret_rows(regret_csv)) {
  for (const auto& r : rows) core::append_unique(scenarios, r.scenario), core::append_unique(kernels, r.kernel), core::append_unique(turns, r.turn),
                             seeds.insert(r.seed);
  std::sort(turns.begin(), turns.end());
  cells = cells_of(rows, kRegretAlpha, kRegretPlanner, kRegretPhase, 0);
  n_seeds = std::to_string(seeds.size()) + " seed" + (seeds.size() == 1 ? "" : "s");
  all = count_r1(rows, kRegretAlpha, kRegretPlanner, kRegretPhase, 0);
  r1 = check_lowest_rmse_lowest_regret(rows, kRegretAlpha, kRegretPlanner, kRegretPhase);
}

std::vector<RegretTables::Standing> RegretTables::standings(const std::function<bool(const RegretCellKey&)>& keep) const {
  std::map<std::string, std::vector<double>> rank, regret, rmse;
  struct Count {
    std::size_t safe = 0, unsafe = 0, plans = 0;
  };
  std::map<std::string, Count> count;
  for (const auto& [key, ks] : cells) {
    if (!keep(key)) continue;
    const auto r = ranks_in(ks);
    for (const auto& [k, e] : ks) {
      rank[k].push_back(r.at(k)), rmse[k].push_back(e.rmse);
      Count& c = count[k];
      c.safe += e.outcome.tier == Tier::Safe, c.unsafe += e.outcome.tier == Tier::Unsafe, ++c.plans;
      if (e.outcome.tier == Tier::Safe) regret[k].push_back(e.outcome.value);
    }
  }
  std::vector<Standing> out;
  for (const auto& k : kernels)
    if (count.count(k)) {
      const Count& c = count[k];
      const double n = static_cast<double>(c.plans);
      out.push_back({k, static_cast<double>(c.safe) / n, static_cast<double>(c.unsafe) / n, mean_of(rank[k]),
                     mean_of(regret[k]), mean_of(rmse[k])});
    }
  std::sort(out.begin(), out.end(), [](const Standing& a, const Standing& b) {
    return std::make_tuple(-a.safe_rate, a.mean_rank, a.kernel) < std::make_tuple(-b.safe_rate, b.mean_rank, b.kernel);
  });
  return out;
}

std::vector<RegretTables::Score> RegretTables::kernel_scores() const {
  std::vector<Score> scores;
  const std::vector<Standing> overall = standings([](const RegretCellKey&) { return true; });
  for (const auto& st : overall) {
    Score sc;
    sc.kernel = st.kernel, sc.safe_rate = st.safe_rate, sc.unsafe_rate = st.unsafe_rate, sc.mean_rank = st.mean_rank;
    std::size_t margin = 0, unsolved = 0;
    for (const auto& [key, ks] : cells)
      if (ks.count(st.kernel)) ++sc.plans, margin += ks.at(st.kernel).outcome.tier == Tier::Margin,
                                            unsolved += ks.at(st.kernel).outcome.tier == Tier::Unsolved;
    sc.margin_rate = sc.plans ? static_cast<double>(margin) / static_cast<double>(sc.plans) : kNaN;
    sc.unsolved_rate = sc.plans ? static_cast<double>(unsolved) / static_cast<double>(sc.plans) : kNaN;
    std::vector<double> rm, rel, fin, un;
    for (auto seed : seeds) {
      std::vector<double> a, b, c, d;
      for (const auto& [key, ks] : cells)
        if (std::get<2>(key) == seed && ks.count(st.kernel)) {
          const RegretEntry& e = ks.at(st.kernel);
          a.push_back(e.rmse);
          if (e.outcome.tier == Tier::Safe) {
            b.push_back(e.outcome.value);
            if (std::get<1>(key) == turns.back()) c.push_back(e.outcome.value);
          }
        }
      for (const auto& r : rows)
        if (r.seed == seed && r.kernel == st.kernel && is_setting(r, "executed") && std::isfinite(r.unsafe_m))
          d.push_back(r.unsafe_m);
      rm.push_back(mean_of(a)), rel.push_back(mean_of(b)), fin.push_back(mean_of(c)), un.push_back(mean_of(d));
    }
    sc.rmse = mean_sd(rm), sc.regret = mean_sd(rel), sc.final_regret = mean_sd(fin), sc.unsafe_exec = mean_sd(un);
    scores.push_back(sc);
  }
  return scores;
}

// The figures' input: per scenario, kernel, alpha, turn, planner and phase over seeds.
void RegretTables::summary_csv() const {
  using Key = std::tuple<std::string, std::string, double, int, std::string, std::string>;
  std::vector<Key> order;
  std::map<Key, std::vector<const RegretRow*>> groups;
  for (const auto& r : rows) {
    const Key k{r.scenario, r.kernel, r.alpha, r.turn, r.planner, r.phase};
    if (!groups.count(k)) order.push_back(k);
    groups[k].push_back(&r);
  }
  io::CsvWriter out(data_dir + "/kernel_regret_summary.csv",
                    {"scenario", "kernel", "alpha", "turn", "planner", "phase", "n_seeds", "n_plans_safe",
                     "rmse_mean", "regret_mean", "regret_min", "regret_max", "unsafe_rate", "unsolved_rate",
                     "unsafe_m_mean", "unsafe_m_min", "unsafe_m_max", "relative_regret_undilated_mean"});
  for (const auto& k : order) {
    std::vector<double> rm, rel, un, old;
    std::size_t n = 0, unsafe = 0, unsolved = 0;
    for (const RegretRow* r : groups[k]) {
      if (r->safety == "no_oracle") continue;
      ++n;
      rm.push_back(r->rmse), old.push_back(r->relative_regret_undilated);
      if (r->safety == "safe") rel.push_back(r->relative_regret);
      if (r->safety == "unsafe") ++unsafe;
      if (r->safety == "unsolved") ++unsolved;
      if (r->safety != "unsolved") un.push_back(r->unsafe_m);
    }
    const MeanSd m = mean_sd(rel), u = mean_sd(un);
    const double rate = n ? 1.0 / static_cast<double>(n) : kNaN;
    out.row(std::get<0>(k), std::get<1>(k), io::format_number(std::get<2>(k)), std::get<3>(k), std::get<4>(k),
            std::get<5>(k), n, rel.size(), mean_of(rm), m.mean, m.min, m.max, static_cast<double>(unsafe) * rate,
            static_cast<double>(unsolved) * rate, u.mean, u.min, u.max, mean_of(old));
  }
  out.commit();
}

// How plans are scored, and the setting of the tables.
std::string RegretTables::preamble() const {
  std::ostringstream md;
  md << "Safety first. Every plan is scored on the ground truth with the objective its planner minimised, on the "
        "dilated truth with the same obstacle threshold (A\\*: its grid cost; the sampling planners and executed "
        "paths: the polyline form of l + α·χ). Regret = C − C\\*, C\\* the cost of the path the same planner plans "
        "on the truth; relative regret = (C − C\\*)/C\\*. A\\*'s oracle is optimal in its own cost, so A\\*'s "
        "regret is never negative. A plan is **unsafe** if it crosses a truth cell above the threshold (reported as a "
        "rate and in metres, never as a cost), **margin** if it crosses none but enters the dilated truth's "
        "obstacles, which the oracle keeps out of (infinite cost), and **unsolved** without a plan. Kernels are "
        "compared cell by cell (scenario × checkpoint × seed): safe plans by regret, then margin plans, then unsafe "
        "plans, then no plan (a kernel that fails to plan ranks last); equal outcomes tie. A\\*, α = " + io::format_number(kRegretAlpha) + ", planned "
        "paths unless stated; "
     << n_seeds << ". The earlier measure (cost on the undilated truth, which a path through an obstacle can undercut) "
        "is kept in kernel_regret.csv as `*_undilated` only.\n\n";
  return md.str();
}

// 1. Rankings per checkpoint.
std::string RegretTables::by_turn() const {
  std::ostringstream md;
  md << "### Kernels ranked safety first, beside their RMSE, per checkpoint\n\n"
        "Per turn, over scenarios and seeds: the share of safe plans (a plan through an obstacle and a missing plan "
        "both count against it), then the mean outcome rank (1 = the best of the kernels in a cell; ties share their "
        "mean rank), with the unsafe rate and the mean relative regret of the safe plans; beside the ranking by mean "
        "RMSE. ρ is Spearman's rank correlation between RMSE and outcome rank across kernels within "
        "a cell, averaged over the cells where both vary (+1: the RMSE order is the outcome order).\n\n";
  MarkdownTable by_turn({"turn",
                         "safety first, then regret (best first): kernel safe % / unsafe % / mean rank / regret of safe plans",
                         "by RMSE (lowest first)", "ρ"});
  for (int t : turns) {
    std::vector<Standing> st = standings([&](const RegretCellKey& k) { return std::get<1>(k) == t; });
    RegretCells at_turn;
    for (const auto& [key, ks] : cells)
      if (std::get<1>(key) == t) at_turn[key] = ks;
    const R1Counts c = count_cells(at_turn);
    std::string by_outcome, by_rmse;
    for (std::size_t i = 0; i < st.size(); ++i)
      by_outcome += (i ? ", " : "") + st[i].kernel + " " + as_percent(st[i].safe_rate, 0) + " / " +
                    as_percent(st[i].unsafe_rate, 0) + " / " + fixed(st[i].mean_rank, 2) + " / " +
                    as_percent(st[i].safe_regret, 1);
    std::sort(st.begin(), st.end(), [](const Standing& a, const Standing& b) { return a.rmse < b.rmse; });
    for (std::size_t i = 0; i < st.size(); ++i) by_rmse += (i ? " < " : "") + st[i].kernel + " " + fixed(st[i].rmse, 4);
    by_turn.row({std::to_string(t), by_outcome, by_rmse, fixed(c.mean_rho, 2)});
  }
  md << by_turn.str();
  // The earlier measure's rho, for comparison only: undilated-truth regret, unsolved plans dropped.
  std::vector<double> old_rhos;
  {
    std::map<RegretCellKey, std::pair<std::vector<double>, std::vector<double>>> xy;
    for (const auto& r : rows)
      if (is_setting(r, kRegretPhase) && std::isfinite(r.relative_regret_undilated))
        xy[{r.scenario, r.turn, r.seed}].first.push_back(r.rmse),
            xy[{r.scenario, r.turn, r.seed}].second.push_back(r.relative_regret_undilated);
    for (const auto& [k, v] : xy) {
      const double rho = spearman(v.first, v.second);
      if (std::isfinite(rho)) old_rhos.push_back(rho);
    }
  }
  md << "\nOver every scenario, checkpoint and seed: mean ρ = " << fixed(all.mean_rho, 2) << " (" << all.rho_cells
     << " cells). On the earlier measure (undilated-truth regret, unsolved plans dropped, paths through obstacles "
        "allowed to score below the oracle), ρ = "
     << fixed(mean_of(old_rhos), 2) << " (" << old_rhos.size() << " cells).\n\n";
  return md.str();
}

// 2. The verdict, under every tie rule (and its claims and readings files).
std::string RegretTables::verdict() const {
  std::ostringstream md;
  write_claims(tables_dir, "regret_claims", {r1});
  write_field_verdicts(tables_dir, "regret_fields", regret_field_outcomes(rows, kRegretAlpha, kRegretPlanner, kRegretPhase, fields),
                       scenario::sub_bin_families());
  {
    std::vector<ReadingVerdict> readings, over_fields;
    for (const R1Reading& reading : r1_readings()) {
      const bool headline = reading.ties == kR1TieRule && reading.no_plan == kNoPlanRank;
      const ClaimCheck c = headline ? r1 : check_lowest_rmse_lowest_regret(rows, kRegretAlpha, kRegretPlanner, kRegretPhase, reading);
      readings.push_back({"R1", to_string(reading), headline, c.verdict, c.found});
      over_fields.push_back(field_reading("R1", to_string(reading), headline,
                                          regret_field_outcomes(rows, kRegretAlpha, kRegretPlanner, kRegretPhase, fields, reading)));
    }
    write_robustness(tables_dir, "regret", readings);
    write_field_readings(tables_dir, "regret_fields_readings", over_fields);
  }
  md << "### Does the lowest-RMSE kernel give the safest, lowest-regret path?\n\n**" << r1.verdict
     << "** over the cells of all " << n_seeds << ": " << r1.found << ". Seed by seed it holds on "
     << count_of(r1.seeds_holding, r1.n_seeds) << " seeds"
     << (std::isfinite(r1.sign_p) ? " (one-sided sign test p = " + fixed(r1.sign_p, 3) + ")" : "")
     << ". With ties as misses the score is " << fixed(r1_fraction(all, TieRule::Miss), 2) << ", as hits "
     << fixed(r1_fraction(all, TieRule::Hit), 2) << ", left out " << fixed(r1_fraction(all, TieRule::LeftOut), 2)
     << " (the verdict robustness table lists each).\n\n";
  return md.str();
}

// 3. How much survey is enough.
std::string RegretTables::enough() const {
  std::ostringstream md;
  md << "### How much survey is enough\n\nThe first checkpoint after which, at every later checkpoint, every seed's "
        "planned path is safe (crosses no truth obstacle and keeps out of the dilated truth's) and the mean relative "
        "regret stays under 5 % / 1 % (– never).\n\n";
  std::vector<std::string> enough_header{"scenario"};
  enough_header.insert(enough_header.end(), kernels.begin(), kernels.end());
  MarkdownTable enough(enough_header);
  for (const auto& s : scenarios) {
    std::vector<std::string> cells_of_row{s};
    for (const auto& k : kernels) {
      std::vector<int> ts;
      std::vector<double> rel;
      for (int t : turns) {
        std::vector<double> v;
        bool all_safe = true, any = false;
        for (const auto& [key, ks] : cells)
          if (std::get<0>(key) == s && std::get<1>(key) == t && ks.count(k)) {
            any = true;
            const Outcome& o = ks.at(k).outcome;
            all_safe = all_safe && o.tier == Tier::Safe;
            if (o.tier == Tier::Safe) v.push_back(o.value);
          }
        if (!any) continue;
        ts.push_back(t), rel.push_back(all_safe ? mean_of(v) : kNaN);
      }
      const auto show = [](int t) { return t < 0 ? std::string("–") : std::to_string(t); };
      cells_of_row.push_back(show(first_turn_staying_below(ts, rel, 0.05)) + " / " +
                             show(first_turn_staying_below(ts, rel, 0.01)));
    }
    enough.row(cells_of_row);
  }
  md << enough.str();
  return md.str();
}

// Plans by safety: the counts behind the rates.
std::string RegretTables::plans() const {
  std::ostringstream md;
  std::map<std::string, std::map<std::string, int>> by_safety;  // kernel -> safety -> plans
  std::map<std::string, std::map<std::string, int>> unplanned;  // kernel -> status -> rows
  std::size_t planned_rows = 0;
  for (const auto& r : rows)
    if (r.phase == kRegretPhase) {
      ++planned_rows;
      if (r.status != "solved") ++unplanned[r.kernel][r.status];
      if (is_setting(r, kRegretPhase)) ++by_safety[r.kernel][r.safety];
    }
  md << "\n### Plans by safety (A\\*, α = " << io::format_number(kRegretAlpha) << ", planned; every scenario, seed and checkpoint)\n\n";
  MarkdownTable plans({"kernel", "safe", "margin", "unsolved", "unsafe", "no oracle"});
  for (const auto& k : kernels) {
    auto& m = by_safety[k];
    plans.row({k, std::to_string(m["safe"]), std::to_string(m["margin"]), std::to_string(m["unsolved"]),
               std::to_string(m["unsafe"]), std::to_string(m["no_oracle"])});
  }
  md << plans.str();
  md << "\n### Checkpoints without a plan\n\n";
  if (unplanned.empty()) {
    md << "Every one of the " << planned_rows << " plans (all α) was solved.\n";
  } else {
    md << "Of " << planned_rows << " plans (every α, scenario, seed and checkpoint), these were not solved "
          "(`endpoint_blocked`: the GP field put the start or goal inside an obstacle; `no_path`: the GP field walls "
          "the goal off; `no_oracle`: the truth does):\n\n";
    for (const auto& [k, statuses] : unplanned) {
      md << "- " << k << ":";
      for (const auto& [st, n] : statuses) md << " " << st << " " << n;
      md << "\n";
    }
  }
  return md.str();
}

// 4. The comparison page: every kernel on both scores, with seed spreads (kernel_compare.md).
void RegretTables::comparison() const {
  const std::vector<Score> scores = kernel_scores();
  std::vector<Score> by_rmse = scores;
  std::sort(by_rmse.begin(), by_rmse.end(), [](const Score& a, const Score& b) { return a.rmse.mean < b.rmse.mean; });
  std::ostringstream cmp;
  cmp << "# Kernels compared on model error and on path safety\n\n"
      << "Scenarios " << scenarios.size() << ", seeds " << seeds.size() << ", checkpoints";
  for (int t : turns) cmp << " " << t;
  cmp << ". A\\*, α = " << io::format_number(kRegretAlpha) << ", planned paths, scored on the truth safety first (kernel_regret.md says how). Kernels are "
         "ranked by the share of their plans that are safe (a plan through a truth obstacle, one into the dilated "
         "truth's and a missing plan all count against it, so failing to plan never ranks a kernel above one that "
         "plans safely), then by the mean outcome rank over every scenario × checkpoint × seed cell (1 = best; "
         "ties share their rank). Relative regret is over safe plans only: a mean per seed, then mean ± sd over "
         "seeds. Unsafe metres are those the vessel drove through truth obstacles when following the plan.\n\n";
  MarkdownTable ranking({"rank", "kernel", "safe plans", "unsafe plans", "margin plans", "no plan", "mean outcome rank",
                         "relative regret (safe plans)", "at the last turn", "RMSE", "rank by RMSE",
                         "unsafe m (executed)"});
  const auto pct_sd = [](const MeanSd& m) {
    MeanSd p{100 * m.mean, 100 * m.sd, m.n};
    return format_mean_sd(p, 2) + " %";
  };
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const Score& s = scores[i];
    const auto rank_rmse = std::find_if(by_rmse.begin(), by_rmse.end(), [&](const Score& x) { return x.kernel == s.kernel; }) -
                           by_rmse.begin() + 1;
    ranking.row({std::to_string(i + 1), s.kernel, as_percent(s.safe_rate, 1), as_percent(s.unsafe_rate, 1),
                 as_percent(s.margin_rate, 1), as_percent(s.unsolved_rate, 1), fixed(s.mean_rank, 2),
                 pct_sd(s.regret), pct_sd(s.final_regret), format_mean_sd(s.rmse, 4), std::to_string(rank_rmse),
                 format_mean_sd(s.unsafe_exec, 2)});
  }
  cmp << ranking.str();
  cmp << "\n" << r1.verdict << ": " << r1.found << " (seeds: " << count_of(r1.seeds_holding, r1.n_seeds) << ").\n";
  // Under --fields fixed a family's seeds are one field (averaged), so no
  // field is paired more than once in either mode.
  cmp << write_paired_comparison(regret_csv, rows, {kRegretAlpha, kRegretPlanner, kRegretPhase}, data_dir, tables_dir, fields);
  core::write_file_atomically(tables_dir + "/kernel_compare.md", cmp.str());
}

}  // namespace

void write_regret_tables(const std::string& regret_csv, const std::string& data_dir, const std::string& tables_dir,
                         scenario::FieldMode fields) {
  const RegretTables t(regret_csv, data_dir, tables_dir, fields);
  t.summary_csv();
  core::write_file_atomically(tables_dir + "/kernel_regret.md",
                              t.preamble() + t.by_turn() + t.verdict() + t.enough() + t.plans());
  t.comparison();
}

}  // namespace safepath::study
