#include "safepath/study/regret_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

#include "safepath/io/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/io/error.hpp"
#include "safepath/io/text.hpp"

namespace safepath::study {

namespace {

// The headline setting of the tables and figures: the paper's α, A*, the planned path.
constexpr double kAlpha = 0.75;
const char* const kPlanner = "astar";
const char* const kPhase = "planned";

std::string pct(double v, int decimals = 2) {
  if (!std::isfinite(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f %%", decimals, 100 * v);
  return buf;
}

using io::fixed;
template <class T>
void add_unique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

double mean_of(const std::vector<double>& v) { return mean_sd(v).mean; }

// RMSE and regret of one kernel in one scenario at one checkpoint: one seed's
// values, or the means over seeds.
struct Point {
  double rmse = kNaN, regret = kNaN, relative = kNaN, unsafe = kNaN;
};
using Cell = std::pair<std::string, int>;  // scenario, turn
using Table = std::map<Cell, std::map<std::string, Point>>;

// The rows of one alpha, planner and phase; seed 0 = all seeds, averaged.
Table table_of(const std::vector<RegretRow>& rows, double alpha, const std::string& planner, const std::string& phase,
               std::uint64_t seed) {
  std::map<Cell, std::map<std::string, std::vector<Point>>> acc;
  for (const auto& r : rows)
    if (r.alpha == alpha && r.planner == planner && r.phase == phase && (seed == 0 || r.seed == seed))
      acc[{r.scenario, r.turn}][r.kernel].push_back({r.rmse, r.regret, r.relative_regret, r.unsafe_m});
  Table t;
  for (const auto& [cell, kernels] : acc)
    for (const auto& [kernel, points] : kernels) {
      std::vector<double> rm, rg, rel, un;
      for (const auto& p : points) rm.push_back(p.rmse), rg.push_back(p.regret), rel.push_back(p.relative), un.push_back(p.unsafe);
      t[cell][kernel] = {mean_of(rm), mean_of(rg), mean_of(rel), mean_of(un)};
    }
  return t;
}

// R1 on one table: in how many scenario x checkpoint cells the kernel with the
// lowest RMSE also has the lowest regret (a tie for the lowest counts for it).
// Cells where every kernel's regret is the same (early turns: one straight A*
// path for all) cannot tell and are left out.
Evaluation evaluate_r1(const Table& t) {
  std::size_t match = 0, cells = 0;
  std::vector<double> rhos;
  for (const auto& [cell, kernels] : t) {
    const std::pair<const std::string, Point>* best_rmse = nullptr;
    double best_regret = kNaN;
    std::vector<double> x, y;
    for (const auto& k : kernels) {
      if (!std::isfinite(k.second.rmse) || !std::isfinite(k.second.regret)) continue;
      if (!best_rmse || k.second.rmse < best_rmse->second.rmse) best_rmse = &k;
      if (std::isnan(best_regret) || k.second.regret < best_regret) best_regret = k.second.regret;
      x.push_back(k.second.rmse), y.push_back(k.second.regret);
    }
    if (x.size() < 2) continue;
    const double tol = 1e-9 * std::max(1.0, std::abs(best_regret));
    if (*std::max_element(y.begin(), y.end()) - best_regret <= tol) continue;
    ++cells;
    match += best_rmse->second.regret <= best_regret + tol;
    rhos.push_back(spearman(x, y));
  }
  if (cells == 0) return not_tested("needs two kernels whose paths differ in one scenario and checkpoint");
  Evaluation e;
  e.tested = true;
  const double fraction = static_cast<double>(match) / static_cast<double>(cells);
  e.holds = fraction > 0.5;
  e.margin = fraction - 0.5;
  e.found = "lowest-RMSE kernel also lowest regret in " + count_of(match, cells) +
            " scenario-checkpoint cells where the kernels' regrets differ; mean Spearman ρ(RMSE, regret) across "
            "kernels " + fixed(mean_of(rhos), 2);
  return e;
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j) + 1.0;  // ranks from 1; ties share their mean
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = mean_rank;
    i = j + 1;
  }
  return r;
}

}  // namespace

std::vector<RegretRow> read_regret_rows(const std::string& csv) {
  const io::TextTable t = io::read_text_csv(csv);
  const auto c = [&](const char* name) { return t.column_index(name); };
  const std::size_t cs = c("scenario"), ck = c("kernel"), cseed = c("seed"), ct = c("turn"), crm = c("rmse"),
                    ca = c("alpha"), cp = c("planner"), cph = c("phase"), cst = c("status"), cc = c("cost"),
                    cr = c("regret"), crel = c("relative_regret"), cu = c("unsafe_m"), cpr = c("planner_regret");
  std::vector<RegretRow> out;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    RegretRow row;
    row.scenario = r[cs], row.kernel = r[ck], row.planner = r[cp], row.phase = r[cph], row.status = r[cst];
    try {
      row.seed = std::stoull(r[cseed]);
      row.turn = std::stoi(r[ct]);
      row.rmse = std::stod(r[crm]), row.alpha = std::stod(r[ca]), row.cost = std::stod(r[cc]);
      row.regret = std::stod(r[cr]), row.relative_regret = std::stod(r[crel]), row.unsafe_m = std::stod(r[cu]);
      row.planner_regret = std::stod(r[cpr]);
    } catch (const std::exception&) {
      throw io::InputError(csv, "line " + std::to_string(i + 2), "numbers (or nan) in seed, turn and the metric columns");
    }
    out.push_back(row);
  }
  return out;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return kNaN;
  const std::vector<double> rx = ranks(x), ry = ranks(y);
  const double mx = mean_of(rx), my = mean_of(ry);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    sxy += (rx[i] - mx) * (ry[i] - my), sxx += (rx[i] - mx) * (rx[i] - mx), syy += (ry[i] - my) * (ry[i] - my);
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : kNaN;
}

int first_turn_staying_below(const std::vector<int>& turns, const std::vector<double>& values, double limit) {
  int first = -1;
  for (std::size_t i = turns.size(); i-- > 0;) {
    if (!(values[i] < limit)) break;
    first = turns[i];
  }
  return first;
}

ClaimCheck check_lowest_rmse_lowest_regret(const std::vector<RegretRow>& rows, double alpha,
                                           const std::string& planner, const std::string& phase) {
  const Claim claim{"R1",
                    "(not a claim of the paper; its method) the kernel with the lowest RMSE gives the lowest regret: "
                    "picking a kernel by RMSE picks the safest path (α = " + io::format_number(alpha) + ", " +
                        planner + ", " + phase + ")",
                    "fraction of scenario-checkpoint cells where the lowest-RMSE kernel has the lowest regret − 0.5"};
  std::set<std::uint64_t> seeds;
  for (const auto& r : rows) seeds.insert(r.seed);
  std::vector<Evaluation> per_seed;
  for (auto s : seeds) per_seed.push_back(evaluate_r1(table_of(rows, alpha, planner, phase, s)));
  return judge(claim, evaluate_r1(table_of(rows, alpha, planner, phase, 0)), per_seed);
}

void write_regret_tables(const std::string& regret_csv, const std::string& data_dir, const std::string& tables_dir) {
  const std::vector<RegretRow> rows = read_regret_rows(regret_csv);
  std::vector<std::string> scenarios, kernels;
  std::vector<int> turns;
  std::set<std::uint64_t> seeds;
  for (const auto& r : rows) add_unique(scenarios, r.scenario), add_unique(kernels, r.kernel), add_unique(turns, r.turn),
                             seeds.insert(r.seed);
  std::sort(turns.begin(), turns.end());

  // The figures' input: mean, min and max over seeds per scenario, kernel, alpha, turn, planner, phase.
  {
    using Key = std::tuple<std::string, std::string, double, int, std::string, std::string>;
    std::vector<Key> order;
    std::map<Key, std::vector<const RegretRow*>> groups;
    for (const auto& r : rows) {
      const Key k{r.scenario, r.kernel, r.alpha, r.turn, r.planner, r.phase};
      if (!groups.count(k)) order.push_back(k);
      groups[k].push_back(&r);
    }
    io::CsvWriter out(data_dir + "/kernel_regret_summary.csv",
                      {"scenario", "kernel", "alpha", "turn", "planner", "phase", "n_seeds", "rmse_mean",
                       "relative_regret_mean", "relative_regret_min", "relative_regret_max", "unsafe_m_mean",
                       "unsafe_m_min", "unsafe_m_max"});
    for (const auto& k : order) {
      std::vector<double> rm, rel, un;
      for (const RegretRow* r : groups[k]) rm.push_back(r->rmse), rel.push_back(r->relative_regret), un.push_back(r->unsafe_m);
      const MeanSd m = mean_sd(rel);
      const MeanSd u = mean_sd(un);
      out.row(std::get<0>(k), std::get<1>(k), io::format_number(std::get<2>(k)), std::get<3>(k), std::get<4>(k),
              std::get<5>(k), m.n, mean_of(rm), m.mean, m.min, m.max, u.mean, u.min, u.max);
    }
    out.commit();
  }

  const Table means = table_of(rows, kAlpha, kPlanner, kPhase, 0);
  std::ostringstream md;
  md << "Regret = C − C\\*: C is the cost l + α·χ on the ground truth of the path planned on the kernel's GP field "
        "at that survey turn, C\\* that of the path the same planner plans on the truth itself (same dilation and "
        "obstacle threshold). Relative regret = (C − C\\*)/C\\*. A\\*, α = 0.75, planned paths unless stated; means "
        "over "
     << seeds.size() << " seed" << (seeds.size() == 1 ? "" : "s") << ". C is scored on the undilated truth, as every "
        "path in this suite, while the oracle minimised its objective on the dilated truth and never enters an "
        "obstacle: a path planned on a GP that has not yet seen an obstacle can cross it and cost *less* than the "
        "oracle's (negative regret), which is why the unsafe metres (metres inside truth cells above the obstacle "
        "threshold) stand beside it. `planner_regret` in kernel_regret.csv scores with A\\*'s own objective on the "
        "dilated truth, where A\\*'s oracle is optimal: never negative, infinite for a path through an obstacle.\n\n";

  // 1. Rankings per checkpoint.
  md << "### Kernels ranked by regret, beside their RMSE, per checkpoint\n\n"
        "Mean over scenarios of each kernel's relative regret and RMSE at the turn; ρ is Spearman's rank correlation "
        "between RMSE and regret across kernels within a scenario, averaged over scenarios (+1: the RMSE order is "
        "the regret order).\n\n| turn | by regret (lowest first) | by RMSE (lowest first) | ρ |\n|---|---|---|---|\n";
  std::vector<double> all_rho;
  for (int t : turns) {
    std::vector<std::pair<double, std::string>> by_regret, by_rmse;
    std::vector<double> rhos;
    for (const auto& k : kernels) {
      std::vector<double> rel, rm;
      for (const auto& s : scenarios) {
        auto it = means.find({s, t});
        if (it == means.end() || !it->second.count(k)) continue;
        rel.push_back(it->second.at(k).relative), rm.push_back(it->second.at(k).rmse);
      }
      if (rel.empty()) continue;
      by_regret.push_back({mean_of(rel), k}), by_rmse.push_back({mean_of(rm), k});
    }
    for (const auto& s : scenarios) {
      auto it = means.find({s, t});
      if (it == means.end()) continue;
      std::vector<double> x, y;
      for (const auto& [k, p] : it->second)
        if (std::isfinite(p.rmse) && std::isfinite(p.regret)) x.push_back(p.rmse), y.push_back(p.regret);
      const double rho = spearman(x, y);
      if (std::isfinite(rho)) rhos.push_back(rho), all_rho.push_back(rho);
    }
    std::sort(by_regret.begin(), by_regret.end());
    std::sort(by_rmse.begin(), by_rmse.end());
    md << "| " << t << " |";
    for (std::size_t i = 0; i < by_regret.size(); ++i)
      md << (i ? " <" : "") << " " << by_regret[i].second << " " << pct(by_regret[i].first, 1);
    md << " |";
    for (std::size_t i = 0; i < by_rmse.size(); ++i)
      md << (i ? " <" : "") << " " << by_rmse[i].second << " " << fixed(by_rmse[i].first, 4);
    md << " | " << fixed(mean_of(rhos), 2) << " |\n";
  }
  md << "\nOver every scenario and checkpoint: mean ρ = " << fixed(mean_of(all_rho), 2) << " (" << all_rho.size()
     << " scenario-checkpoint cells).\n\n";

  // 2. The verdict.
  const ClaimCheck r1 = check_lowest_rmse_lowest_regret(rows, kAlpha, kPlanner, kPhase);
  write_claims(tables_dir, "regret_claims", {r1});
  md << "### Does the lowest-RMSE kernel give the lowest regret?\n\n**" << r1.verdict << "** on the means over "
     << seeds.size() << " seed" << (seeds.size() == 1 ? "" : "s") << ": " << r1.found << ". Seed by seed it holds on "
     << count_of(r1.seeds_holding, r1.n_seeds) << " seeds"
     << (std::isfinite(r1.sign_p) ? " (one-sided sign test p = " + fixed(r1.sign_p, 3) + ")" : "") << ".\n\n";

  // 3. How much survey is enough.
  md << "### How much survey is enough\n\nThe first checkpoint after which, at every later checkpoint, the planned "
        "path crosses no ground-truth obstacle (mean unsafe metres 0) and the mean relative regret stays within ±5 % "
        "/ ±1 % (– never). A path through an obstacle can cost less than the oracle's, which keeps its distance, so a "
        "small regret alone is not enough.\n\n| scenario |";
  for (const auto& k : kernels) md << " " << k << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < kernels.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& s : scenarios) {
    md << "| " << s << " |";
    for (const auto& k : kernels) {
      std::vector<int> ts;
      std::vector<double> rel;
      for (int t : turns) {
        auto it = means.find({s, t});
        if (it == means.end() || !it->second.count(k)) continue;
        const Point& p = it->second.at(k);
        ts.push_back(t), rel.push_back(p.unsafe > 0 ? kNaN : std::abs(p.relative));
      }
      const auto show = [](int t) { return t < 0 ? std::string("–") : std::to_string(t); };
      md << " " << show(first_turn_staying_below(ts, rel, 0.05)) << " / " << show(first_turn_staying_below(ts, rel, 0.01))
         << " |";
    }
    md << "\n";
  }
  // Checkpoints without a plan leave gaps in the curves: say which and why.
  std::map<std::string, std::map<std::string, int>> unplanned;  // kernel -> status -> rows
  std::size_t planned_rows = 0;
  for (const auto& r : rows)
    if (r.phase == kPhase) {
      ++planned_rows;
      if (r.status != "solved") ++unplanned[r.kernel][r.status];
    }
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
  io::write_file_atomically(tables_dir + "/kernel_regret.md", md.str());

  // 4. The comparison page: every kernel on both scores, with seed spreads.
  struct Score {
    std::string kernel;
    MeanSd rmse, regret, final_regret, unsafe;
    std::size_t solved = 0, plans = 0;  // A* at α = 0.75, all scenarios, seeds and checkpoints
  };
  std::vector<Score> scores;
  for (const auto& k : kernels) {
    std::vector<double> rm, rel, fin, un;
    for (auto seed : seeds) {
      const Table t = table_of(rows, kAlpha, kPlanner, kPhase, seed), e = table_of(rows, kAlpha, kPlanner, "executed", seed);
      std::vector<double> a, b, c, d;
      for (const auto& [cell, ks] : t)
        if (ks.count(k)) {
          a.push_back(ks.at(k).rmse), b.push_back(ks.at(k).relative);
          if (cell.second == turns.back()) c.push_back(ks.at(k).relative);
        }
      for (const auto& [cell, ks] : e)
        if (ks.count(k)) d.push_back(ks.at(k).unsafe);
      rm.push_back(mean_of(a)), rel.push_back(mean_of(b)), fin.push_back(mean_of(c)), un.push_back(mean_of(d));
    }
    Score sc{k, mean_sd(rm), mean_sd(rel), mean_sd(fin), mean_sd(un)};
    for (const auto& r : rows)
      if (r.kernel == k && r.alpha == kAlpha && r.planner == kPlanner && r.phase == kPhase)
        ++sc.plans, sc.solved += r.status == "solved";
    scores.push_back(sc);
  }
  std::vector<Score> by_rmse = scores;
  std::sort(scores.begin(), scores.end(), [](const Score& a, const Score& b) { return a.regret.mean < b.regret.mean; });
  std::sort(by_rmse.begin(), by_rmse.end(), [](const Score& a, const Score& b) { return a.rmse.mean < b.rmse.mean; });
  std::ostringstream cmp;
  cmp << "# Kernels compared on model error and on path safety\n\n"
      << "Scenarios " << scenarios.size() << ", seeds " << seeds.size() << ", checkpoints";
  for (int t : turns) cmp << " " << t;
  cmp << ". RMSE and relative regret (A\\*, α = 0.75, planned) are means over scenarios and checkpoints for each "
         "seed, then mean ± sd over seeds; unsafe metres are those the vessel drove through truth obstacles when "
         "following the plan. Checkpoints without a plan (see *solved*) are left out of the means, so a kernel "
         "whose field blocks the start or goal early is scored on its later turns only.\n\n| rank by regret | kernel "
         "| relative regret | at the last turn | RMSE | rank by RMSE | unsafe m (executed) | solved |\n"
         "|---|---|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const Score& s = scores[i];
    const auto rank_rmse = std::find_if(by_rmse.begin(), by_rmse.end(), [&](const Score& x) { return x.kernel == s.kernel; }) -
                           by_rmse.begin() + 1;
    const auto pct_sd = [](const MeanSd& m) {
      MeanSd p{100 * m.mean, 100 * m.sd, m.n};
      return format_mean_sd(p, 2) + " %";
    };
    cmp << "| " << i + 1 << " | " << s.kernel << " | " << pct_sd(s.regret) << " | " << pct_sd(s.final_regret) << " | "
        << format_mean_sd(s.rmse, 4) << " | " << rank_rmse << " | " << format_mean_sd(s.unsafe, 2) << " | "
        << s.solved << "/" << s.plans << " |\n";
  }
  cmp << "\n" << r1.verdict << ": " << r1.found << " (seeds: " << count_of(r1.seeds_holding, r1.n_seeds) << ").\n";
  io::write_file_atomically(tables_dir + "/kernel_compare.md", cmp.str());
}

}  // namespace safepath::study
