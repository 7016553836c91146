#include "safepath/plan/path_objective.hpp"
#include "safepath/study/analysis/path_claims.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <tuple>

#include "safepath/core/math.hpp"
#include "safepath/core/text.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/plan/planner.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/study/analysis/path_index.hpp"
#include "safepath/study/analysis/path_summary.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/schema/paths.hpp"

namespace safepath::study {

using core::fixed;
using core::join;
using path_index::by_seed;
using path_index::index;
using path_index::Index;

namespace {

// P1–P7 each evaluate one data set: the means over seeds or one seed's rows.
// Each margin is positive exactly where the main part holds; all are
// dimensionless (relative differences, fractions, or P2's normalised distance).

const double kPaperAlpha = paper::kHeadlineAlpha;
// How the claims' measures name it ("α = 0.75"); the paper's own claim texts quote its words.
const std::string kAtAlpha = "α = " + io::format_number(kPaperAlpha);
const std::vector<std::string> kScenarios = paper::names(paper::kScenarios);

// Planned mean length and χ_GP over the scenarios this planner solved at every α
// (the same scenarios at every α, so a run it missed does not bend the curve).
struct Curve {
  std::vector<double> length, chi;
  std::size_t scenarios = 0;
};
Curve mean_curve(const Index& ix, const std::string& planner) {
  std::vector<std::string> common;
  for (const auto& s : ix.scenarios) {
    bool all = true;
    for (double a : ix.alphas) all = all && ix.get(s, planner, a, "planned");
    if (all) common.push_back(s);
  }
  Curve c;
  c.scenarios = common.size();
  if (common.empty()) return c;
  for (double a : ix.alphas) {
    double l = 0, x = 0;
    for (const auto& s : common) {
      const PathRecord* r = ix.get(s, planner, a, "planned");
      l += r->length_m, x += r->complexity_gp;
    }
    c.length.push_back(l / common.size()), c.chi.push_back(x / common.size());
  }
  return c;
}

// P1: Fig. 4's curves (means over scenarios), per planner, monotone within
// `slack` (1 %). Margin: smallest over planners and successive α of
// min(1 + slack − χ/χ_prev, l/l_prev − (1 − slack)). Per scenario-planner pair only in the finding.
Evaluation alpha_trade_off_is_monotone(const Index& ix, double slack = kP1Slack) {
  if (ix.alphas.size() < 2) return not_tested("needs several α");
  const double up = 1 + slack, down = 1 - slack;
  Evaluation e;
  e.margin = kInf;
  std::vector<std::string> monotone, not_monotone;
  for (const auto& p : ix.planners) {
    const Curve c = mean_curve(ix, p);
    if (c.scenarios == 0) continue;
    double m = kInf;
    for (std::size_t i = 1; i < c.length.size(); ++i)
      m = std::min({m, up - c.chi[i] / c.chi[i - 1], c.length[i] / c.length[i - 1] - down});
    (m > 0 ? monotone : not_monotone).push_back(plan::planner_title(p));
    e.margin = std::min(e.margin, m);
  }
  if (monotone.empty() && not_monotone.empty()) return not_tested("needs a planner solved at every α");
  std::size_t ok = 0, n = 0;
  std::vector<std::string> broken;
  for (const auto& s : ix.scenarios)
    for (const auto& p : ix.planners) {
      bool mono = true, any = false;
      const PathRecord* prev = nullptr;
      for (double a : ix.alphas) {
        const PathRecord* r = ix.get(s, p, a, "planned");
        if (!r) continue;
        any = true;
        if (prev && (r->complexity_gp > prev->complexity_gp * up || r->length_m < prev->length_m * down)) mono = false;
        prev = r;
      }
      if (!any) continue;
      ++n;
      if (mono) ++ok;
      else broken.push_back(s + " " + plan::planner_title(p));
    }
  e.tested = true;
  e.holds = not_monotone.empty();
  e.found = "mean over scenarios monotone (within " + percent_label(slack) + ") for " + join(monotone) +
            (not_monotone.empty() ? "" : ", not for " + join(not_monotone)) + "; per scenario-planner pair " +
            count_of(ok, n) + (broken.empty() ? "" : ", not for: " + join(broken));
  return e;
}

// P2: the knee of the mean (length, χ) curve: the α farthest from the chord, normalised axes.
// Margin: smallest over planners of that distance at α = 0.75 minus the largest at any other α.
Evaluation knee_is_at_headline_alpha(const Index& ix) {
  if (!ix.has_alpha(kPaperAlpha) || ix.alphas.size() < 3) return not_tested("needs " + kAtAlpha + " and at least 3 α");
  const auto i075 = static_cast<std::size_t>(std::find(ix.alphas.begin(), ix.alphas.end(), kPaperAlpha) - ix.alphas.begin());
  Evaluation e;
  e.margin = kInf;
  std::vector<std::string> knees;
  for (const auto& p : ix.planners) {
    const Curve c = mean_curve(ix, p);
    if (c.scenarios == 0) continue;
    const double l0 = c.length.front(), l1 = c.length.back(), x0 = c.chi.front(), x1 = c.chi.back();
    std::vector<double> d;
    for (std::size_t i = 0; i < c.length.size(); ++i) {
      const double u = (l1 != l0) ? (c.length[i] - l0) / (l1 - l0) : 0, w = (x1 != x0) ? (c.chi[i] - x0) / (x1 - x0) : 0;
      d.push_back(std::abs(u - w) / std::sqrt(2.0));  // distance to the chord from (0,0) to (1,1)
    }
    const auto knee = static_cast<std::size_t>(std::max_element(d.begin(), d.end()) - d.begin());
    knees.push_back(std::string(plan::planner_title(p)) + ": α = " + alpha_label(ix.alphas[knee]));
    double other = -kInf;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (i != i075) other = std::max(other, d[i]);
    e.margin = std::min(e.margin, d[i075] - other);
  }
  if (knees.empty()) return not_tested("needs a planner solved at every α");
  e.tested = true;
  e.holds = e.margin > 0;
  e.found = "knee (farthest from the chord of mean length vs mean χ) at " + join(knees);
  return e;
}

bool planners_at_headline_alpha(const Index& ix) {
  return ix.has_alpha(kPaperAlpha) && ix.has_planner(paper::kAStar) && ix.has_planner(paper::kRrtStar);
}

// P3: planned length at α = 0.75, RRT* above A* in c–f; exceptions a and b.
// Margin: smallest over c–f of (RRT* length − A*'s) / A*'s.
Evaluation rrtstar_longer_in_c_to_f(const Index& ix) {
  if (!planners_at_headline_alpha(ix)) return not_tested("needs A*, RRT* and " + kAtAlpha);
  std::vector<std::string> longer;
  std::map<std::string, double> excess;  // (RRT* − A*) / A*
  for (const auto& s : kScenarios) {
    auto* a = ix.get(s, paper::kAStar, kPaperAlpha, "planned");
    auto* r = ix.get(s, paper::kRrtStar, kPaperAlpha, "planned");
    if (!a || !r) return not_tested("needs solved A* and RRT* paths in scenarios a–f");
    excess[s] = (r->length_m - a->length_m) / a->length_m;
    if (excess[s] > 0) longer.push_back(s);
  }
  Evaluation e;
  e.tested = true;
  e.margin = std::min({excess["c"], excess["d"], excess["e"], excess["f"]});
  e.holds = e.margin > 0;
  e.exception_as_stated = excess["a"] <= 0 && excess["b"] <= 0;
  e.found = "RRT* longer than A* (planned, " + kAtAlpha + ") in " + join(longer) + " (" + count_of(longer.size(), kScenarios.size()) + ")";
  return e;
}

// P4: planned cost in c at α = 0.75; "clearly" read as at least `clearly` (5 %) lower.
// Margin: ((1 − clearly) · RRT* cost − A* cost) / RRT* cost.
Evaluation astar_clearly_cheaper_in_c(const Index& ix, double clearly = kP4Clearly) {
  if (!planners_at_headline_alpha(ix)) return not_tested("needs A*, RRT* and " + kAtAlpha);
  auto* a = ix.get("c", paper::kAStar, kPaperAlpha, "planned");
  auto* r = ix.get("c", paper::kRrtStar, kPaperAlpha, "planned");
  if (!a || !r) return not_tested("needs solved A* and RRT* paths in scenario c");
  Evaluation e;
  e.tested = true;
  e.margin = ((1 - clearly) * r->cost - a->cost) / r->cost;
  e.holds = e.margin > 0;
  const double below = (r->cost - a->cost) / r->cost;
  e.found = "in c A* cost " + fixed(a->cost, 1) + ", RRT* " + fixed(r->cost, 1) + ": A* " + fixed(100 * std::abs(below), 1) +
            (below >= 0 ? " % below" : " % above") + " RRT* (clearly: at least " + percent_label(clearly) + " below)";
  return e;
}

// Executed against planned at α = 0.75, over the scenario-planner pairs with both;
// "longer", "costlier" and "χ rises" count a pair when the executed value
// exceeds the planned one by more than the fraction `gap` (kExecutedGap: any excess).
struct ExecutedGaps {
  std::size_t pairs = 0, longer_costlier = 0, chi_up = 0;
  std::map<std::string, MeanSd> cost_gap, chi_change;  // per planner: |Δg|/g_plan, Δχ/χ_plan
};
ExecutedGaps executed_gaps(const Index& ix, double gap = kExecutedGap) {
  const double above = 1 + gap;
  ExecutedGaps g;
  std::map<std::string, std::vector<double>> cost, chi;
  for (const auto& s : ix.scenarios)
    for (const auto& p : ix.planners) {
      auto* pl = ix.get(s, p, kPaperAlpha, "planned");
      auto* ex = ix.get(s, p, kPaperAlpha, "executed");
      if (!pl || !ex) continue;
      ++g.pairs;
      g.longer_costlier += ex->length_m > pl->length_m * above && ex->cost > pl->cost * above;
      g.chi_up += ex->complexity_gp > pl->complexity_gp * above;
      cost[p].push_back(std::abs(ex->cost - pl->cost) / pl->cost);
      chi[p].push_back((ex->complexity_gp - pl->complexity_gp) / std::max(pl->complexity_gp, 1e-9));
    }
  for (const auto& [p, v] : cost) g.cost_gap[p] = mean_sd(v);
  for (const auto& [p, v] : chi) g.chi_change[p] = mean_sd(v);
  return g;
}

double fraction(std::size_t k, std::size_t n) { return static_cast<double>(k) / static_cast<double>(n); }

// " by more than 0.5 %" in a finding, nothing at the headline's any excess.
std::string by_more_than(double gap) { return gap > 0 ? " by more than " + percent_label(gap) : ""; }

// P5. Margin: fraction of pairs whose executed path is both longer and costlier, − 0.5.
Evaluation executed_longer_and_costlier(const Index& ix, double gap = kExecutedGap) {
  if (!ix.has_alpha(kPaperAlpha)) return not_tested("needs " + kAtAlpha);
  const ExecutedGaps g = executed_gaps(ix, gap);
  if (g.pairs == 0) return not_tested("needs planned and executed paths at " + kAtAlpha);
  Evaluation e;
  e.tested = true;
  e.margin = fraction(g.longer_costlier, g.pairs) - 0.5;
  e.holds = e.margin > 0;
  e.found = "executed both longer and costlier" + by_more_than(gap) + " for " + count_of(g.longer_costlier, g.pairs) +
            " scenario-planner pairs";
  return e;
}

bool both_planners(const ExecutedGaps& g) { return g.cost_gap.count(paper::kAStar) && g.cost_gap.count(paper::kRrtStar); }

// P6. Margin: A*'s mean |g_exec − g_plan|/g_plan − RRT*'s.
Evaluation rrtstar_executes_closer_to_plan(const Index& ix) {
  if (!ix.has_alpha(kPaperAlpha)) return not_tested("needs " + kAtAlpha);
  const ExecutedGaps g = executed_gaps(ix);
  if (!both_planners(g)) return not_tested("needs planned and executed paths of both planners at " + kAtAlpha);
  const double ga = g.cost_gap.at(paper::kAStar).mean, gr = g.cost_gap.at(paper::kRrtStar).mean;
  Evaluation e;
  e.tested = true;
  e.margin = ga - gr;
  e.holds = e.margin > 0;
  e.found = "mean absolute executed-vs-planned cost difference: A* " + fixed(100 * ga, 2) + " %, RRT* " + fixed(100 * gr, 2) + " %";
  return e;
}

// P7: χ rises (by more than `gap`) in most pairs, and its mean relative rise is
// larger for A*. Margin: the smaller of (fraction of pairs whose executed χ
// exceeds planned − 0.5) and (A*'s mean relative χ rise − RRT*'s), both
// fractions, so that it is positive exactly where both parts hold.
Evaluation executed_complexity_rises_most_for_astar(const Index& ix, double gap = kExecutedGap) {
  if (!ix.has_alpha(kPaperAlpha)) return not_tested("needs " + kAtAlpha);
  const ExecutedGaps g = executed_gaps(ix, gap);
  if (!both_planners(g)) return not_tested("needs planned and executed paths of both planners at " + kAtAlpha);
  const double ca = g.chi_change.at(paper::kAStar).mean, cr = g.chi_change.at(paper::kRrtStar).mean;
  Evaluation e;
  e.tested = true;
  e.margin = std::min(fraction(g.chi_up, g.pairs) - 0.5, ca - cr);
  e.holds = e.margin > 0;
  e.found = "executed χ above planned" + by_more_than(gap) + " for " + count_of(g.chi_up, g.pairs) +
            " pairs; mean change A* " + fixed(100 * ca, 2) +
            " %, RRT* " + fixed(100 * cr, 2) + " %";
  return e;
}

struct PathClaim {
  Claim claim;
  Evaluation (*evaluate)(const Index&);
};

const std::vector<PathClaim>& path_claims() {
  static const std::vector<PathClaim> claims{
      {{"P1", "as α grows, accumulated complexity falls and length rises (Fig. 4: means over scenarios)",
        "smallest over planners and successive α of min(" + io::format_number(1 + kP1Slack) + " − χ/χ_prev, l/l_prev − " +
            io::format_number(1 - kP1Slack) + ") on the mean planned curve (positive: monotone within " +
            percent_label(kP1Slack) + ")"},
       [](const Index& ix) { return alpha_trade_off_is_monotone(ix); }},
      {{"P2", "α = 0.75 lies near the knee of that trade-off",
        "smallest over planners of the distance of " + kAtAlpha + " from the chord (normalised mean length vs mean χ) "
        "minus the largest distance of any other α"},
       knee_is_at_headline_alpha},
      {{"P3",
        "RRT* paths are longer than A* paths in scenarios c–f; \"four of the scenarios\" (conclusion) implies not "
        "in a and b (exceptions: a, b)",
        "smallest over c–f of (RRT* planned length − A*'s) / A*'s at " + kAtAlpha},
       rrtstar_longer_in_c_to_f},
      {{"P4", "in scenario c, A* has clearly lower cost than RRT* (α = 0.75)",
        "(" + io::format_number(1 - kP4Clearly) + " · RRT* planned cost − A*'s) / RRT*'s in c at " + kAtAlpha + " (clearly: at least " +
            percent_label(kP4Clearly) + " lower)"},
       [](const Index& ix) { return astar_clearly_cheaper_in_c(ix); }},
      {{"P5", "executed paths are longer and costlier than planned ones in most scenarios",
        "fraction of scenario-planner pairs at " + kAtAlpha + " whose executed path is both longer and costlier than "
        "planned, − 0.5"},
       [](const Index& ix) { return executed_longer_and_costlier(ix); }},
      {{"P6", "the planned-vs-executed difference is smaller for RRT* than for A*",
        "A*'s mean |g_exec − g_plan| / g_plan − RRT*'s at " + kAtAlpha},
       rrtstar_executes_closer_to_plan},
      {{"P7", "executed accumulated complexity exceeds planned, most for A*",
        "the smaller of (fraction of pairs at " + kAtAlpha + " whose executed χ exceeds planned − 0.5) and (A*'s mean "
        "(χ_exec − χ_plan) / χ_plan − RRT*'s)"},
       [](const Index& ix) { return executed_complexity_rises_most_for_astar(ix); }},
  };
  return claims;
}

// The named claims, each judged on the means over seeds and on every seed alone.
std::vector<ClaimCheck> judge_path_claims(const std::vector<PathRow>& rows, const std::vector<std::string>& ids) {
  const Index means = index(path_means(rows));
  std::vector<Index> seeds;
  for (const auto& [seed, rs] : by_seed(rows)) seeds.push_back(index(path_means(rs)));
  std::vector<ClaimCheck> out;
  for (const auto& pc : path_claims()) {
    if (std::find(ids.begin(), ids.end(), pc.claim.id) == ids.end()) continue;
    std::vector<Evaluation> on_seeds;
    for (const auto& ix : seeds) on_seeds.push_back(pc.evaluate(ix));
    out.push_back(judge(pc.claim, pc.evaluate(means), on_seeds));
  }
  return out;
}

}  // namespace

std::vector<ClaimCheck> check_path_claims(const std::vector<PathRow>& rows) {
  return judge_path_claims(rows, {"P1", "P2", "P3", "P4", "P5", "P6", "P7"});
}

std::vector<FieldOutcome> path_field_outcomes(const std::vector<PathRow>& rows, scenario::FieldMode fields) {
  std::vector<FieldOutcome> out;
  for (const auto& [field, field_rows] : rows_by_field(rows, fields)) {
    const Index ix = index(path_means(field_rows));  // one scenario: this field
    const std::string& sc = ix.scenarios.front();
    auto add = [&](const char* claim, FieldRole role, const Evaluation& e) {
      if (e.tested) out.push_back({claim, sc, field, role, e.holds});
    };
    add("P1", FieldRole::Claimed, alpha_trade_off_is_monotone(ix));
    add("P2", FieldRole::Claimed, knee_is_at_headline_alpha(ix));
    // P3 names the families: longer in c-f, not in a and b; of other fields it says nothing.
    if (scenario::is_family(sc) && planners_at_headline_alpha(ix)) {
      auto* a = ix.get(sc, paper::kAStar, kPaperAlpha, "planned");
      auto* r = ix.get(sc, paper::kRrtStar, kPaperAlpha, "planned");
      if (a && r) {
        Evaluation e;
        e.tested = true;
        e.holds = r->length_m > a->length_m;
        add("P3", sc == "a" || sc == "b" ? FieldRole::Exception : FieldRole::Claimed, e);
      }
    }
    if (sc == "c") add("P4", FieldRole::Claimed, astar_clearly_cheaper_in_c(ix));  // P4 speaks of c alone
    add("P5", FieldRole::Claimed, executed_longer_and_costlier(ix));
    add("P6", FieldRole::Claimed, rrtstar_executes_closer_to_plan(ix));
    add("P7", FieldRole::Claimed, executed_complexity_rises_most_for_astar(ix));
  }
  return out;
}

std::vector<ClaimCheck> check_executed_claims(const std::vector<PathRow>& rows) {
  return judge_path_claims(rows, {"P5", "P6", "P7"});
}

namespace {

// The readings each threshold is judged under besides the headline (which is
// among them): the alternatives are listed in docs/design.md §4.7.
const double kP1Slacks[] = {0.0, kP1Slack, 0.02};
const double kP4Clearlies[] = {0.0, kP4Clearly, 0.10};
const double kExecutedGaps[] = {kExecutedGap, 0.005, 0.01};

struct PathReading {
  std::string claim, reading;
  bool headline;
  std::function<Evaluation(const Index&)> evaluate;
};

std::vector<PathReading> path_readings() {
  std::vector<PathReading> out;
  for (double s : kP1Slacks)
    out.push_back({"P1", "slack " + percent_label(s), s == kP1Slack, [s](const Index& ix) { return alpha_trade_off_is_monotone(ix, s); }});
  for (double c : kP4Clearlies)
    out.push_back({"P4", "A* cost < " + io::format_number(1 - c) + " × RRT*'s", c == kP4Clearly,
                   [c](const Index& ix) { return astar_clearly_cheaper_in_c(ix, c); }});
  for (double g : kExecutedGaps)
    out.push_back({"P5", "gap > " + percent_label(g), g == kExecutedGap, [g](const Index& ix) { return executed_longer_and_costlier(ix, g); }});
  for (double g : kExecutedGaps)
    out.push_back({"P7", "gap > " + percent_label(g), g == kExecutedGap, [g](const Index& ix) { return executed_complexity_rises_most_for_astar(ix, g); }});
  return out;
}

}  // namespace

std::vector<ReadingVerdict> path_field_readings(const std::vector<PathRow>& rows, const std::vector<PathRow>* no_capture,
                                                scenario::FieldMode fields) {
  const auto by_field = rows_by_field(rows, fields);
  // Every field's outcome of `claim` by `evaluate` on its Index (P4: c's fields alone, as path_field_outcomes).
  const auto outcomes = [&](const std::string& claim, const std::function<Evaluation(const Index&)>& evaluate,
                            bool without_capture) {
    std::vector<FieldOutcome> out;
    for (const auto& [field, field_rows] : by_field) {
      const Index ix = index(path_means(without_capture ? with_executed(field_rows, *no_capture) : field_rows));
      const std::string& sc = ix.scenarios.front();
      if (claim == "P4" && sc != "c") continue;
      const Evaluation e = evaluate(ix);
      if (e.tested) out.push_back({claim, sc, field, FieldRole::Claimed, e.holds});
    }
    return out;
  };
  std::vector<ReadingVerdict> out;
  for (const auto& r : path_readings()) out.push_back(field_reading(r.claim, r.reading, r.headline, outcomes(r.claim, r.evaluate, false)));
  if (no_capture) {
    const std::string without = "without the goal-capture manoeuvre";
    out.push_back(field_reading("P5", without, false, outcomes("P5", [](const Index& ix) { return executed_longer_and_costlier(ix); }, true)));
    out.push_back(field_reading("P6", "as stated", true, outcomes("P6", rrtstar_executes_closer_to_plan, false)));
    out.push_back(field_reading("P6", without, false, outcomes("P6", rrtstar_executes_closer_to_plan, true)));
    out.push_back(field_reading("P7", without, false, outcomes("P7", [](const Index& ix) { return executed_complexity_rises_most_for_astar(ix); }, true)));
  }
  std::stable_sort(out.begin(), out.end(), [](const ReadingVerdict& a, const ReadingVerdict& b) { return a.claim < b.claim; });
  return out;
}

std::vector<PathRow> with_executed(const std::vector<PathRow>& rows, const std::vector<PathRow>& executed) {
  std::map<std::tuple<std::string, std::string, double, std::uint64_t>, const PathRow*> by_run;
  for (const PathRow& r : executed)
    if (r.phase == "executed") by_run[{r.scenario, r.planner, r.alpha, r.seed}] = &r;
  std::vector<PathRow> out = rows;
  for (PathRow& r : out)
    if (r.phase == "executed")
      if (const auto it = by_run.find({r.scenario, r.planner, r.alpha, r.seed}); it != by_run.end()) r = *it->second;
  return out;
}

std::vector<ReadingVerdict> path_robustness(const std::vector<PathRow>& rows, const std::vector<PathRow>* no_capture) {
  const Index means = index(path_means(rows));
  std::vector<ReadingVerdict> out;
  const auto add = [&](const std::string& claim, const std::string& reading, bool headline, const Evaluation& e) {
    out.push_back({claim, reading, headline, verdict_of(e), e.found});
  };
  for (const auto& r : path_readings()) add(r.claim, r.reading, r.headline, r.evaluate(means));
  if (no_capture) {
    // The vessel's goal-capture manoeuvre lengthens a run that passed the goal:
    // the executed claims read on the runs as they were before it, ending at
    // their closest approach.
    const Index before = index(path_means(with_executed(rows, *no_capture)));
    const std::string without = "without the goal-capture manoeuvre";
    add("P5", without, false, executed_longer_and_costlier(before));
    add("P6", "as stated", true, rrtstar_executes_closer_to_plan(means));
    add("P6", without, false, rrtstar_executes_closer_to_plan(before));
    add("P7", without, false, executed_complexity_rises_most_for_astar(before));
  }
  // A claim's readings in one run of rows (verdict_robustness.hpp).
  std::stable_sort(out.begin(), out.end(), [](const ReadingVerdict& a, const ReadingVerdict& b) { return a.claim < b.claim; });
  return out;
}

}  // namespace safepath::study
