#include "safepath/study/analysis/regret_summary.hpp"
#include "safepath/study/analysis/regret_cells.hpp"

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
#include "safepath/study/schema/kernel_regret.hpp"

namespace safepath::study {

namespace {

using core::fixed;

double mean_of(const std::vector<double>& v) { return mean_sd(v).mean; }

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

RegretCells cells_of(const std::vector<RegretRow>& rows, double alpha, const std::string& planner,
                     const std::string& phase, std::uint64_t seed, NoPlanRank no_plan) {
  RegretCells cells;
  for (const auto& r : rows)
    if (r.alpha == alpha && r.planner == planner && r.phase == phase && (seed == 0 || r.seed == seed))
      if (const auto o = outcome_of(r, no_plan)) cells[{r.scenario, r.turn, r.seed}][r.kernel] = {r.rmse, *o};
  return cells;
}

std::map<std::string, double> ranks_in(const std::map<std::string, RegretEntry>& kernels) {
  std::vector<Outcome> o;
  for (const auto& [k, e] : kernels) o.push_back(e.outcome);
  const std::vector<double> r = outcome_ranks(o);
  std::map<std::string, double> out;
  std::size_t i = 0;
  for (const auto& [k, e] : kernels) out[k] = r[i++];
  return out;
}

R1Counts count_cells(const RegretCells& cells) {
  R1Counts c;
  std::vector<double> rhos;
  for (const auto& [key, kernels] : cells) {
    if (kernels.size() < 2) continue;
    const std::pair<const std::string, RegretEntry>* best_rmse = nullptr;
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

}  // namespace safepath::study
