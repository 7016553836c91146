#include "safepath/study/analysis/regret_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

#include "safepath/core/math.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/text.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/study/analysis/kernel_paired.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/report/markdown_table.hpp"
#include "safepath/study/schema/kernel_regret.hpp"

namespace safepath::study {

namespace {

// The headline setting of the tables and figures: the paper's α, A*, the planned path.
constexpr double kAlpha = paper::kHeadlineAlpha;
const char* const kPlanner = paper::kAStar;
const char* const kPhase = "planned";

using core::fixed;
template <class T>
void add_unique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

double mean_of(const std::vector<double>& v) { return mean_sd(v).mean; }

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


// One (scenario, checkpoint, seed) cell: each kernel's RMSE and outcome.
struct Entry {
  double rmse;
  Outcome outcome;
};
using CellKey = std::tuple<std::string, int, std::uint64_t>;
using Cells = std::map<CellKey, std::map<std::string, Entry>>;

Cells cells_of(const std::vector<RegretRow>& rows, double alpha, const std::string& planner, const std::string& phase,
               std::uint64_t seed, NoPlanRank no_plan = kNoPlanRank) {
  Cells cells;
  for (const auto& r : rows)
    if (r.alpha == alpha && r.planner == planner && r.phase == phase && (seed == 0 || r.seed == seed))
      if (const auto o = outcome_of(r, no_plan)) cells[{r.scenario, r.turn, r.seed}][r.kernel] = {r.rmse, *o};
  return cells;
}

// Ranks from 1 (best) of outcomes; equal outcomes share their mean rank.
std::vector<double> outcome_ranks(const std::vector<Outcome>& v) {
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    double better = 0, same = 0;
    for (std::size_t j = 0; j < v.size(); ++j) {
      if (better_outcome(v[j], v[i]))
        ++better;
      else if (j != i && same_outcome(v[j], v[i]))
        ++same;
    }
    r[i] = better + 1 + 0.5 * same;
  }
  return r;
}

// Each kernel's outcome rank in one cell.
std::map<std::string, double> ranks_in(const std::map<std::string, Entry>& kernels) {
  std::vector<Outcome> o;
  for (const auto& [k, e] : kernels) o.push_back(e.outcome);
  const std::vector<double> r = outcome_ranks(o);
  std::map<std::string, double> out;
  std::size_t i = 0;
  for (const auto& [k, e] : kernels) out[k] = r[i++];
  return out;
}

R1Counts count_cells(const Cells& cells) {
  R1Counts c;
  std::vector<double> rhos;
  for (const auto& [key, kernels] : cells) {
    if (kernels.size() < 2) continue;
    const std::pair<const std::string, Entry>* best_rmse = nullptr;
    std::vector<double> x, y;
    const std::map<std::string, double> rank = ranks_in(kernels);
    for (const auto& k : kernels) {
      if (!best_rmse || k.second.rmse < best_rmse->second.rmse) best_rmse = &k;
      x.push_back(k.second.rmse), y.push_back(rank.at(k.first));
    }
    const Outcome& first = kernels.begin()->second.outcome;
    if (std::all_of(kernels.begin(), kernels.end(), [&](const auto& k) { return same_outcome(k.second.outcome, first); })) {
      ++c.undecided;
      continue;
    }
    const Outcome& mine = best_rmse->second.outcome;
    bool beaten = false, tied = false;
    for (const auto& [k, e] : kernels) {
      if (k == best_rmse->first) continue;
      beaten = beaten || better_outcome(e.outcome, mine);
      tied = tied || same_outcome(e.outcome, mine);
    }
    if (beaten)
      ++c.misses;
    else if (tied)
      ++c.ties;
    else
      ++c.hits;
    const double rho = spearman(x, y);
    if (std::isfinite(rho)) rhos.push_back(rho);
  }
  c.mean_rho = mean_of(rhos);
  c.rho_cells = rhos.size();
  return c;
}

Evaluation evaluate_r1(const R1Counts& c, TieRule rule) {
  const std::size_t decided = c.hits + c.ties + c.misses;
  if (decided == 0) return not_tested("needs two kernels whose outcomes differ in one scenario, checkpoint and seed");
  const double f = r1_fraction(c, rule);
  if (!std::isfinite(f)) return not_tested("every decided cell is a tie, which this rule leaves out");
  Evaluation e;
  e.tested = true;
  e.holds = f > 0.5;
  e.margin = f - 0.5;
  e.found = "the lowest-RMSE kernel's plan is the best alone in " + count_of(c.hits, decided) +
            " cells where the kernels' outcomes differ, tied for the best in " + std::to_string(c.ties) +
            ", beaten in " + std::to_string(c.misses) + " (" + std::to_string(c.undecided) +
            " cells with one outcome for all left out); score " + fixed(f, 2) + " with ties " + to_string(rule) +
            "; mean Spearman ρ(RMSE, outcome rank) " + fixed(c.mean_rho, 2);
  return e;
}

}  // namespace


std::vector<RegretRow> read_regret_rows(const std::string& csv) {
  namespace col = schema::kernel_regret;
  const io::SchemaTable t = io::read_schema_csv(csv, col::schema());
  std::vector<RegretRow> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto text = [&](col::Column c) -> const std::string& { return t.text(i, c); };
    RegretRow row;
    row.scenario = text(col::scenario), row.kernel = text(col::kernel), row.planner = text(col::planner);
    row.phase = text(col::phase), row.status = text(col::status), row.safety = text(col::safety);
    try {
      row.seed = std::stoull(text(col::seed));
      row.turn = std::stoi(text(col::turn));
      row.rmse = std::stod(text(col::rmse)), row.alpha = std::stod(text(col::alpha));
      row.cost = std::stod(text(col::cost)), row.regret = std::stod(text(col::regret));
      row.relative_regret = std::stod(text(col::relative_regret)), row.unsafe_m = std::stod(text(col::unsafe_m));
      row.margin_m = std::stod(text(col::margin_m));
      row.relative_regret_undilated = std::stod(text(col::relative_regret_undilated));
    } catch (const std::exception&) {
      throw core::InputError(csv, "line " + std::to_string(t.line(i)), "numbers (or nan) in seed, turn and the metric columns");
    }
    if (!outcome_of(row) && row.safety != "no_oracle")
      throw core::InputError(csv, "line " + std::to_string(t.line(i)) + " safety '" + row.safety + "'",
                           "safe, margin, unsafe, unsolved or no_oracle");
    out.push_back(row);
  }
  return out;
}

std::optional<Outcome> outcome_of(const RegretRow& r, NoPlanRank no_plan) {
  const bool last = no_plan == NoPlanRank::Last;
  if (r.safety == "safe") return Outcome{Tier::Safe, 0, r.relative_regret};
  if (r.safety == "margin") return Outcome{Tier::Margin, 1, r.margin_m};
  if (r.safety == "unsafe") return Outcome{Tier::Unsafe, last ? 2 : 3, r.unsafe_m};
  if (r.safety == "unsolved") return Outcome{Tier::Unsolved, last ? 3 : 2, 0.0};
  return std::nullopt;
}

bool same_outcome(const Outcome& a, const Outcome& b) {
  return a.tier == b.tier && std::abs(a.value - b.value) <= 1e-9 * std::max(1.0, std::abs(b.value));
}

bool better_outcome(const Outcome& a, const Outcome& b) {
  if (a.tier != b.tier) return a.order < b.order;
  return !same_outcome(a, b) && a.value < b.value;
}

std::string to_string(TieRule rule) {
  switch (rule) {
    case TieRule::Half: return "as half a hit";
    case TieRule::Miss: return "as misses";
    case TieRule::Hit: return "as hits";
    case TieRule::LeftOut: return "left out";
  }
  return "?";
}

double r1_fraction(const R1Counts& c, TieRule rule) {
  const double h = static_cast<double>(c.hits), t = static_cast<double>(c.ties), m = static_cast<double>(c.misses);
  const double n = h + t + m;
  switch (rule) {
    case TieRule::Half: return n > 0 ? (h + 0.5 * t) / n : kNaN;
    case TieRule::Miss: return n > 0 ? h / n : kNaN;
    case TieRule::Hit: return n > 0 ? (h + t) / n : kNaN;
    case TieRule::LeftOut: return h + m > 0 ? h / (h + m) : kNaN;
  }
  return kNaN;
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

std::string to_string(const R1Reading& reading) {
  return "ties " + to_string(reading.ties) +
         (reading.no_plan == NoPlanRank::Last ? ", no plan last" : ", no plan above unsafe plans");
}

R1Counts count_r1(const std::vector<RegretRow>& rows, double alpha, const std::string& planner,
                  const std::string& phase, std::uint64_t seed, NoPlanRank no_plan) {
  return count_cells(cells_of(rows, alpha, planner, phase, seed, no_plan));
}

ClaimCheck check_lowest_rmse_lowest_regret(const std::vector<RegretRow>& rows, double alpha,
                                           const std::string& planner, const std::string& phase,
                                           const R1Reading& reading) {
  const TieRule rule = reading.ties;
  const Claim claim{"R1",
                    "(not a claim of the paper; its method) the kernel with the lowest RMSE gives the safest, then "
                    "lowest-regret path: picking a kernel by RMSE picks the safest path (α = " +
                        io::format_number(alpha) + ", " + planner + ", " + phase + ")",
                    "score − 0.5, the score being the fraction of decided scenario × checkpoint × seed cells where the "
                    "lowest-RMSE kernel's outcome is the best, ties " + to_string(rule)};
  std::set<std::uint64_t> seeds;
  for (const auto& r : rows) seeds.insert(r.seed);
  std::vector<Evaluation> per_seed;
  for (auto s : seeds) per_seed.push_back(evaluate_r1(count_r1(rows, alpha, planner, phase, s, reading.no_plan), rule));
  return judge(claim, evaluate_r1(count_r1(rows, alpha, planner, phase, 0, reading.no_plan), rule), per_seed);
}

std::vector<FieldOutcome> regret_field_outcomes(const std::vector<RegretRow>& rows, double alpha,
                                                const std::string& planner, const std::string& phase,
                                                scenario::FieldMode fields, const R1Reading& reading) {
  std::vector<FieldOutcome> out;
  for (const auto& [field, field_rows] : rows_by_field(rows, fields)) {
    const Evaluation e = evaluate_r1(count_r1(field_rows, alpha, planner, phase, 0, reading.no_plan), reading.ties);
    // A field where every kernel ties tests nothing: counted as untested, not dropped.
    out.push_back({"R1", field_rows.front().scenario, field, e.tested ? FieldRole::Claimed : FieldRole::Untested,
                   e.tested && e.holds});
  }
  return out;
}

std::vector<R1Reading> r1_readings() {
  std::vector<R1Reading> out;
  for (TieRule rule : {TieRule::Half, TieRule::Miss, TieRule::Hit, TieRule::LeftOut}) out.push_back({rule, kNoPlanRank});
  out.push_back({kR1TieRule, NoPlanRank::AboveUnsafe});
  return out;
}

void write_regret_tables(const std::string& regret_csv, const std::string& data_dir, const std::string& tables_dir,
                         scenario::FieldMode fields) {
  const std::vector<RegretRow> rows = read_regret_rows(regret_csv);
  std::vector<std::string> scenarios, kernels;
  std::vector<int> turns;
  std::set<std::uint64_t> seeds;
  for (const auto& r : rows) add_unique(scenarios, r.scenario), add_unique(kernels, r.kernel), add_unique(turns, r.turn),
                             seeds.insert(r.seed);
  std::sort(turns.begin(), turns.end());
  const auto is_setting = [](const RegretRow& r, const char* phase) {
    return r.alpha == kAlpha && r.planner == kPlanner && r.phase == phase;
  };

  // The figures' input: per scenario, kernel, alpha, turn, planner and phase over seeds.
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

  const Cells cells = cells_of(rows, kAlpha, kPlanner, kPhase, 0);
  const std::string n_seeds = std::to_string(seeds.size()) + " seed" + (seeds.size() == 1 ? "" : "s");
  std::ostringstream md;
  md << "Safety first. Every plan is scored on the ground truth with the objective its planner minimised, on the "
        "dilated truth with the same obstacle threshold (A\\*: its grid cost; the sampling planners and executed "
        "paths: the polyline form of l + α·χ). Regret = C − C\\*, C\\* the cost of the path the same planner plans "
        "on the truth; relative regret = (C − C\\*)/C\\*. A\\*'s oracle is optimal in its own cost, so A\\*'s "
        "regret is never negative. A plan is **unsafe** if it crosses a truth cell above the threshold (reported as a "
        "rate and in metres, never as a cost), **margin** if it crosses none but enters the dilated truth's "
        "obstacles, which the oracle keeps out of (infinite cost), and **unsolved** without a plan. Kernels are "
        "compared cell by cell (scenario × checkpoint × seed): safe plans by regret, then margin plans, then unsafe "
        "plans, then no plan (a kernel that fails to plan ranks last); equal outcomes tie. A\\*, α = " + io::format_number(kAlpha) + ", planned "
        "paths unless stated; "
     << n_seeds << ". The earlier measure (cost on the undilated truth, which a path through an obstacle can undercut) "
        "is kept in kernel_regret.csv as `*_undilated` only.\n\n";

  // 1. Rankings per checkpoint.
  md << "### Kernels ranked safety first, beside their RMSE, per checkpoint\n\n"
        "Per turn, over scenarios and seeds: the share of safe plans (a plan through an obstacle and a missing plan "
        "both count against it), then the mean outcome rank (1 = the best of the kernels in a cell; ties share their "
        "mean rank), with the unsafe rate and the mean relative regret of the safe plans; beside the ranking by mean "
        "RMSE. ρ is Spearman's rank correlation between RMSE and outcome rank across kernels within "
        "a cell, averaged over the cells where both vary (+1: the RMSE order is the outcome order).\n\n";
  MarkdownTable by_turn({"turn",
                         "safety first, then regret (best first): kernel safe % / unsafe % / mean rank / regret of safe plans",
                         "by RMSE (lowest first)", "ρ"});
  // A kernel's standing: first the share of its plans that are safe (a plan
  // that enters an obstacle and a missing plan both count against it, so
  // failing to plan never ranks a kernel above one that plans safely), then
  // its mean outcome rank.
  struct Standing {
    std::string kernel;
    double safe_rate, unsafe_rate, mean_rank, safe_regret, rmse;
  };
  const auto standings = [&](const std::function<bool(const CellKey&)>& keep) {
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
  };
  for (int t : turns) {
    std::vector<Standing> st = standings([&](const CellKey& k) { return std::get<1>(k) == t; });
    Cells at_turn;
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
  const R1Counts all = count_r1(rows, kAlpha, kPlanner, kPhase, 0);
  // The earlier measure's rho, for comparison only: undilated-truth regret, unsolved plans dropped.
  std::vector<double> old_rhos;
  {
    std::map<CellKey, std::pair<std::vector<double>, std::vector<double>>> xy;
    for (const auto& r : rows)
      if (is_setting(r, kPhase) && std::isfinite(r.relative_regret_undilated))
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

  // 2. The verdict, under every tie rule.
  const ClaimCheck r1 = check_lowest_rmse_lowest_regret(rows, kAlpha, kPlanner, kPhase);
  write_claims(tables_dir, "regret_claims", {r1});
  write_field_verdicts(tables_dir, "regret_fields", regret_field_outcomes(rows, kAlpha, kPlanner, kPhase, fields),
                       scenario::sub_bin_families());
  {
    std::vector<ReadingVerdict> readings, over_fields;
    for (const R1Reading& reading : r1_readings()) {
      const bool headline = reading.ties == kR1TieRule && reading.no_plan == kNoPlanRank;
      const ClaimCheck c = headline ? r1 : check_lowest_rmse_lowest_regret(rows, kAlpha, kPlanner, kPhase, reading);
      readings.push_back({"R1", to_string(reading), headline, c.verdict, c.found});
      over_fields.push_back(field_reading("R1", to_string(reading), headline,
                                          regret_field_outcomes(rows, kAlpha, kPlanner, kPhase, fields, reading)));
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

  // 3. How much survey is enough.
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
  // Plans by safety: the counts behind the rates.
  std::map<std::string, std::map<std::string, int>> by_safety;  // kernel -> safety -> plans
  std::map<std::string, std::map<std::string, int>> unplanned;  // kernel -> status -> rows
  std::size_t planned_rows = 0;
  for (const auto& r : rows)
    if (r.phase == kPhase) {
      ++planned_rows;
      if (r.status != "solved") ++unplanned[r.kernel][r.status];
      if (is_setting(r, kPhase)) ++by_safety[r.kernel][r.safety];
    }
  md << "\n### Plans by safety (A\\*, α = " << io::format_number(kAlpha) << ", planned; every scenario, seed and checkpoint)\n\n";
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
  core::write_file_atomically(tables_dir + "/kernel_regret.md", md.str());

  // 4. The comparison page: every kernel on both scores, with seed spreads.
  struct Score {
    std::string kernel;
    double safe_rate = kNaN, unsafe_rate = kNaN, margin_rate = kNaN, unsolved_rate = kNaN, mean_rank = kNaN;
    MeanSd rmse, regret, final_regret, unsafe_exec;
    std::size_t plans = 0;
  };
  std::vector<Score> scores;
  const std::vector<Standing> overall = standings([](const CellKey&) { return true; });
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
          const Entry& e = ks.at(st.kernel);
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
  std::vector<Score> by_rmse = scores;
  std::sort(by_rmse.begin(), by_rmse.end(), [](const Score& a, const Score& b) { return a.rmse.mean < b.rmse.mean; });
  std::ostringstream cmp;
  cmp << "# Kernels compared on model error and on path safety\n\n"
      << "Scenarios " << scenarios.size() << ", seeds " << seeds.size() << ", checkpoints";
  for (int t : turns) cmp << " " << t;
  cmp << ". A\\*, α = " << io::format_number(kAlpha) << ", planned paths, scored on the truth safety first (kernel_regret.md says how). Kernels are "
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
  cmp << write_paired_comparison(regret_csv, rows, {kAlpha, kPlanner, kPhase}, data_dir, tables_dir, fields);
  core::write_file_atomically(tables_dir + "/kernel_compare.md", cmp.str());
}

}  // namespace safepath::study
