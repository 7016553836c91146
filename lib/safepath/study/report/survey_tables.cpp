#include "safepath/study/report/survey_tables.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include "safepath/core/atomic_file.hpp"
#include "safepath/core/containers.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/math.hpp"
#include "safepath/core/text.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/online/strategy.hpp"
#include "safepath/plan/risk.hpp"
#include "safepath/problem/truth_score.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/study/analysis/claims.hpp"
#include "safepath/study/analysis/field_verdicts.hpp"
#include "safepath/study/analysis/path_queries.hpp"
#include "safepath/study/analysis/stats.hpp"
#include "safepath/study/analysis/survey_summary.hpp"
#include "safepath/study/report/markdown_table.hpp"
#include "safepath/study/schema/survey_study.hpp"

namespace safepath::study {

namespace {

// One unit's legs.
struct Trace {
  std::string kernel, strategy, field, scenario;
  std::vector<SurveyRow> rows;
};

// Where a strategy ended up on one field, under one reading of the rule.
struct Outcome {
  const SurveyRow* row = nullptr;  // the stop (or, without one, the trace's last row)
  bool stopped = false;
  bool meets_goal() const { return stopped && row && good_plan(*row) && row->fraction <= kDistanceGoal + 1e-12; }
};

bool strategy_stops(const std::string& name) {
  if (name == schema::survey_study::kStraight) return false;  // no survey: its one row is its outcome
  for (const auto& n : online::strategy_names())
    if (n == name) return online::strategy_info(n).stops;
  return true;
}

Outcome outcome_of(const std::vector<SurveyRow>& rows, bool stops, const StopReading& reading) {
  Outcome o;
  if (rows.empty()) return o;
  if (!stops) return {&rows.back(), true};
  const int i = stop_index(rows, reading);
  if (i >= 0) return {&rows[static_cast<std::size_t>(i)], true};
  return {&rows.back(), false};
}

// k of n as a whole percentage ("–" for none), computed as 100·k/n: not as_percent(k/n), whose
// rounding can differ at a half.
std::string percent_of(std::size_t k, std::size_t n) { return n ? core::fixed(100.0 * k / n, 0) + " %" : "–"; }

// The study's traces by kernel, then strategy (as they appear), then field.
struct Study {
  std::vector<std::string> kernels, strategies, fields;
  std::map<std::string, std::string> scenario_of;  // field -> scenario
  std::map<std::string, Trace> traces;             // kernel|strategy|field
  const Trace* trace(const std::string& k, const std::string& s, const std::string& f) const {
    const auto it = traces.find(k + "|" + s + "|" + f);
    return it == traces.end() ? nullptr : &it->second;
  }
};

Study study_of(const std::vector<SurveyRow>& rows) {
  Study s;
  for (const auto& r : rows) {
    core::append_unique(s.kernels, r.kernel), core::append_unique(s.strategies, r.strategy), core::append_unique(s.fields, r.field);
    s.scenario_of[r.field] = r.scenario;
    Trace& t = s.traces[r.kernel + "|" + r.strategy + "|" + r.field];
    t.kernel = r.kernel, t.strategy = r.strategy, t.field = r.field, t.scenario = r.scenario;
    t.rows.push_back(r);
  }
  // The lawnmower's legs under the rule, unless lawnmower_stop was flown on its own.
  if (std::find(s.strategies.begin(), s.strategies.end(), "lawnmower") != s.strategies.end())
    core::append_unique(s.strategies, std::string("lawnmower_stop"));
  return s;
}

// The fields whose query is hard: the straight baseline's plan is not good there
// (problem/queries.hpp). Empty when the study ran without the baseline.
std::vector<std::string> hard_fields(const Study& s) {
  std::vector<std::string> out;
  for (const auto& f : s.fields)
    for (const auto& k : s.kernels)
      if (const Trace* t = s.trace(k, schema::survey_study::kStraight, f); t && !t->rows.empty()) {
        if (!good_plan(t->rows.front())) out.push_back(f);
        break;
      }
  return out;
}

// The trace a table row reads: lawnmower_stop's own, or the lawnmower's.
const Trace* trace_for(const Study& s, const std::string& k, const std::string& strategy, const std::string& f) {
  if (const Trace* t = s.trace(k, strategy, f)) return t;
  return strategy == "lawnmower_stop" ? s.trace(k, "lawnmower", f) : nullptr;
}

Outcome outcome(const Study& s, const std::string& k, const std::string& strategy, const std::string& f,
                const StopReading& reading) {
  const Trace* t = trace_for(s, k, strategy, f);
  return t ? outcome_of(t->rows, strategy_stops(strategy), reading) : Outcome{};
}

std::string rule_text(const StopReading& r) {
  std::ostringstream o;
  o << "ε = " << io::format_number(r.rule.epsilon) << ", δ = " << io::format_number(r.rule.delta);
  if (r.rule.sensed > 0) o << ", corridor sensed ≥ " << core::fixed(100 * r.rule.sensed, 0) << " %";
  else o << ", corridor not asked";
  if (r.persistence > 1) o << ", held " << r.persistence << " legs";
  if (r.centre_line) o << ", centre line only";
  return o.str();
}

}  // namespace

// The risk-aware plans of survey_risk.csv (plan/risk.hpp) beside the plan on
// the mean (kappa 0), per kernel, strategy, plan and kappa, over all fields
// and the hard ones; "" when the study wrote none.
std::string risk_tables(const std::string& csv, const std::vector<std::string>& hard) {
  if (!std::ifstream(csv).good()) return "";
  namespace col = schema::survey_risk;
  const io::SchemaTable t = io::read_schema_csv(csv, col::schema());
  if (t.size() == 0) return "";
  // The lawnmower's stop is lawnmower_stop's, unless lawnmower_stop was flown on its own.
  bool own_lawnmower_stop = false;
  for (std::size_t i = 0; i < t.size(); ++i) own_lawnmower_stop |= t.text(i, col::strategy) == "lawnmower_stop";
  // One group per kernel, strategy, plan and kappa, as query_outcomes counts a planner's rows.
  struct Group {
    std::string kernel, strategy, plan;
    double kappa = 0;
  };
  std::vector<Group> groups;
  std::vector<QueryPathRow> rows;
  for (std::size_t i = 0; i < t.size(); ++i) {
    Group g{t.text(i, col::kernel), t.text(i, col::strategy), t.text(i, col::plan), t.number(i, col::kappa)};
    if (g.strategy == "lawnmower" && g.plan == "stop") {
      if (own_lawnmower_stop) continue;
      g.strategy = "lawnmower_stop";
    }
    const auto same = [&](const Group& x) {
      return x.kernel == g.kernel && x.strategy == g.strategy && x.plan == g.plan && x.kappa == g.kappa;
    };
    auto at = std::find_if(groups.begin(), groups.end(), same);
    if (at == groups.end()) at = groups.insert(groups.end(), g);
    QueryPathRow r;
    r.planner = std::to_string(at - groups.begin());
    r.safety = t.text(i, col::safety), r.relative_regret = t.number(i, col::relative_regret);
    r.hard = std::find(hard.begin(), hard.end(), t.text(i, col::field)) != hard.end();
    rows.push_back(r);
  }
  std::ostringstream md;
  md << "\n### Risk-aware plans (beyond the paper)\n\n"
        "A* on the posterior's upper quantile μ + κσ (docs/design.md §4.4, Risk-aware plans) at the headline stop "
        "and after the last leg, beside κ = 0, the plan on the mean that the tables above score. A cell is avoided "
        "once the GP gives it a chance above 1 − Φ(κ) of exceeding the obstacle threshold. `lawnmower_stop` is the "
        "lawnmower's trace at the rule's first hold; `lawnmower` at `final` is the full survey. Fields are not "
        "independent trials (§4.11): the shares describe.\n";
  for (const bool hard_only : {false, true}) {
    std::vector<QueryOutcomes> outcomes = query_outcomes(rows, hard_only);
    if (outcomes.empty()) continue;
    const auto group = [&](const QueryOutcomes& o) -> const Group& { return groups[std::stoul(o.planner)]; };
    std::stable_sort(outcomes.begin(), outcomes.end(), [&](const QueryOutcomes& a, const QueryOutcomes& b) {
      const Group &x = group(a), &y = group(b);
      return std::tie(x.kernel, x.strategy, x.plan, x.kappa) < std::tie(y.kernel, y.strategy, y.plan, y.kappa);
    });
    MarkdownTable table({"kernel", "strategy", "plan", "κ", "fields", "safe", "margin", "unsafe", "no plan", "good",
                         "median regret (safe)"});
    for (const QueryOutcomes& o : outcomes) {
      const Group& g = group(o);
      const auto n = static_cast<std::size_t>(o.n);
      table.row({g.kernel, g.strategy, g.plan, g.kappa == 0 ? std::string("0 (mean)") : plan::kappa_label(g.kappa),
                 std::to_string(o.n), percent_of(o.safe, n), percent_of(o.margin, n), percent_of(o.unsafe, n),
                 percent_of(o.unsolved, n), percent_of(o.good, n), as_percent(o.median_safe_regret, 2)});
    }
    md << "\n" << (hard_only ? "Over the " + std::to_string(hard.size()) + " fields whose query is hard:"
                              : std::string("Over all fields:"))
       << "\n\n" << table.str();
  }
  return md.str();
}

namespace {

// The survey study's tables, one method a table, over the traces of one run.
class SurveyTables {
 public:
  SurveyTables(const std::string& out_dir, const std::string& tables_dir, const SurveySummaryOptions& options)
      : out_dir(out_dir), tables_dir(tables_dir), options(options),
        s(study_of(read_survey_rows(out_dir + "/survey_study.csv"))), headline{options.rule, 1, false},
        hard(hard_fields(s)) {}
  std::string preamble() const;
  std::string stops() const;
  std::string goal() const;
  std::string paired() const;
  std::string calibration_tables() const;
  std::string rule_sensitivity() const;
  std::string per_scenario() const;
  void cost() const;
  void curves() const;
  void saved() const;
  const std::vector<std::string>& hard_queries() const { return hard; }

 private:
  struct Pair {
    std::string strategy, against, other;  // `other`: the trace compared with
    enum { EqualDistance, OwnStop, Last } at;
  };
  std::vector<Pair> comparison_pairs() const;
  bool is_hard(const std::string& f) const { return std::find(hard.begin(), hard.end(), f) != hard.end(); }

  const std::string out_dir, tables_dir;
  const SurveySummaryOptions options;
  const Study s;
  const StopReading headline;
  const std::vector<std::string> hard;  // the fields whose query is hard
};

// The rule and the goal the tables read, and the number of fields.
std::string SurveyTables::preamble() const {
  std::ostringstream md;
  md << "Stopping rule (headline): the plan's posterior probability of entering an obstacle within the dilation "
        "radius below ε and its relative cost spread below δ ("
     << rule_text(headline) << "). A *good* plan is safe on the truth and within "
     << core::fixed(100 * kRegretGoal, 0) << " % of the oracle's cost. Distances are shares of the full lawnmower's survey "
     << "distance on the same field (its legs and transits). " << s.fields.size() << " fields.\n\n";
  return md.str();
}

// Where each strategy stops (and survey_fields.csv: every field's outcome).
std::string SurveyTables::stops() const {
  std::ostringstream md;
  md << "### Where each strategy stops\n\n"
     << "Per strategy over the fields: how many stopped (the rule held within the budget), the survey distance at the "
        "stop (median and quartiles), and the plan there on the truth. `lawnmower` is the full survey; "
        "`lawnmower_stop` flies its legs under the rule.\n\n";
  io::CsvWriter fields_csv(tables_dir + "/survey_fields.csv",
                           {"kernel", "strategy", "scenario", "field", "stopped", "legs", "fraction_of_lawnmower",
                            "safety", "relative_regret", "unsafe_m", "good", "meets_goal"});
  for (const bool hard_only : {false, true}) {
    if (hard_only && hard.empty()) break;
    if (hard_only)
      md << "\nThe same over the " << hard.size() << " fields whose query is hard (the straight line is not good "
            "there): where a survey has something to find.\n\n";
    MarkdownTable stops({"kernel", "strategy", "fields", "stopped", "distance at stop: median [quartiles]", "good",
                         "safe", "unsafe", "margin", "no plan", "median regret of safe plans",
                         "good within " + core::fixed(100 * kDistanceGoal, 0) + " %"});
    for (const auto& k : s.kernels)
      for (const auto& st : s.strategies) {
        std::size_t n = 0, stopped = 0, good = 0, safe = 0, unsafe = 0, margin = 0, none = 0, goal = 0;
        std::vector<double> share, regret;
        for (const auto& f : s.fields) {
          if (hard_only && !is_hard(f)) continue;
          const Outcome o = outcome(s, k, st, f, headline);
          if (!o.row) continue;
          ++n;
          const SurveyRow& r = *o.row;
          stopped += o.stopped;
          if (o.stopped) share.push_back(r.fraction);
          good += good_plan(r), goal += o.meets_goal();
          if (r.safety == "safe") ++safe, regret.push_back(r.relative_regret);
          else if (r.safety == "unsafe") ++unsafe;
          else if (r.safety == "margin") ++margin;
          else ++none;
          if (!hard_only)
            fields_csv.row(k, st, s.scenario_of.at(f), f, o.stopped ? 1 : 0, r.legs, r.fraction, r.safety,
                           r.relative_regret, r.unsafe_m, good_plan(r) ? 1 : 0, o.meets_goal() ? 1 : 0);
        }
        if (!n) continue;
        const bool no_survey = st == schema::survey_study::kStraight;
        stops.row({k, st, std::to_string(n), no_survey ? std::string("– (no survey)") : std::to_string(stopped),
                   no_survey ? std::string("0 %")
                             : as_percent(quantile(share, 0.5), 0) + " [" + as_percent(quantile(share, 0.25), 0) +
                                   "–" + as_percent(quantile(share, 0.75), 0) + "]",
                   percent_of(good, n), percent_of(safe, n), percent_of(unsafe, n), percent_of(margin, n),
                   percent_of(none, n), as_percent(quantile(regret, 0.5), 2),
                   std::to_string(goal) + " of " + std::to_string(n)});
      }
    md << stops.str();
  }
  fields_csv.commit();
  return md.str();
}

// The goal, over every field and over the fields where it can be met.
std::string SurveyTables::goal() const {
  std::ostringstream md;
  const std::vector<std::string> sub_bin = scenario::sub_bin_families();
  md << "\n### The goal: a good plan within " << core::fixed(100 * kDistanceGoal, 0) << " % of the lawnmower's distance on "
     << core::fixed(100 * kFieldGoal, 0) << " % of fields\n\n"
     << "Over every field; over the fields where the full lawnmower's own final plan is good (what a survey of the "
        "whole field achieves with this GP: the rest fail for the model, not the survey); and without the families "
        "whose features are smaller than the bins (" << core::join(sub_bin) << "); and over the fields whose query is "
        "hard, where the straight line is not good (the `straight` row meets the goal where it is good: no survey "
        "needed).\n\n";
  MarkdownTable goals({"kernel", "strategy", "every field (95 % interval, by cluster)", "goal met?",
                       "where the full lawnmower's plan is good", "without the sub-bin families",
                       "where the query is hard", "goal met on the hard ones?"});
  for (const auto& k : s.kernels)
    for (const auto& st : s.strategies) {
      // Fields counted by cluster (their family, or their raster): scenario::cluster_of.
      ClusterTally all, where_lm, resolvable, hard_fields;
      for (const auto& f : s.fields) {
        const Outcome o = outcome(s, k, st, f, headline);
        if (!o.row) continue;
        const std::string& scenario = s.scenario_of.at(f);
        const std::string cluster = scenario::cluster_of(scenario);
        all.add(cluster, o.meets_goal());
        if (is_hard(f)) hard_fields.add(cluster, o.meets_goal());
        const Trace* lm = s.trace(k, "lawnmower", f);
        if (lm && !lm->rows.empty() && good_plan(lm->rows.back())) where_lm.add(cluster, o.meets_goal());
        if (std::find(sub_bin.begin(), sub_bin.end(), scenario) == sub_bin.end()) resolvable.add(cluster, o.meets_goal());
      }
      if (!all.n()) continue;
      // The one boundary rule of the verdicts over fields: strictly above (field_verdicts.hpp).
      const auto verdict_of = [](const Rate& r) -> std::string {
        if (!r.n) return "–";
        return r.ci.lower > kFieldGoal                                ? "yes, with confidence"
               : static_cast<double>(r.k) / r.n >= kFieldGoal          ? "yes (point estimate only)"
               : r.ci.upper < kFieldGoal                              ? "no"
               : !decidable(r, kFieldGoal)                            ? "cannot be decided with these fields"
                                                                      : "no (point estimate; the interval reaches it)";
      };
      const auto cell = [](const ClusterTally& t) { return t.n() ? format_rate(t.rate()) : std::string("–"); };
      goals.row({k, st, cell(all), verdict_of(all.rate()), cell(where_lm), cell(resolvable), cell(hard_fields),
                 hard_fields.n() ? verdict_of(hard_fields.rate()) : std::string("–")});
    }
  md << goals.str();
  return md.str();
}

// The comparisons the paired table makes: each stopping strategy against the
// lawnmower (truncated, under the rule, full) and the straight line, and
// path_aware against variance.
std::vector<SurveyTables::Pair> SurveyTables::comparison_pairs() const {
  std::vector<Pair> pairs;
  const auto has = [&](const std::string& st) { return std::find(s.strategies.begin(), s.strategies.end(), st) != s.strategies.end(); };
  const std::string straight = schema::survey_study::kStraight;
  if (has("path_aware") && has("variance")) {
    pairs.push_back({"path_aware", "variance (equal distance)", "variance", Pair::EqualDistance});
    pairs.push_back({"path_aware", "variance (own stop)", "variance", Pair::OwnStop});
  }
  for (const auto& st : s.strategies) {
    if (st == "lawnmower" || st == straight || !strategy_stops(st)) continue;
    if (st != "lawnmower_stop")  // lawnmower_stop is the truncated lawnmower
      pairs.push_back({st, "lawnmower (truncated, equal distance)", "lawnmower", Pair::EqualDistance});
    if (st != "lawnmower_stop" && has("lawnmower"))  // the paper's legs under the same rule
      pairs.push_back({st, "lawnmower_stop (own stop)", "lawnmower_stop", Pair::OwnStop});
    pairs.push_back({st, "lawnmower (full)", "lawnmower", Pair::Last});
    if (has(straight)) pairs.push_back({st, "straight line (no survey)", straight, Pair::Last});
  }
  return pairs;
}

// Paired over fields: at equal distance, at each one's own stop, and against the straight line.
std::string SurveyTables::paired() const {
  std::ostringstream md;
  md << "\n### Each strategy against the lawnmower, the straight line and each other, field by field\n\n"
     << "At a strategy's stop (its last leg if it never stops), the other's plan: *at equal distance*, once it has "
        "flown the same distance (`variance` flown past its own stop; the lawnmower truncated there, a weak baseline "
        "that at a short distance plans much as with no data); *at its own stop*, where its rule first held; or the "
        "full lawnmower's final plan, or the straight line's (no survey). Outcomes compare safety first (safe by "
        "regret, then margin, unsafe and no plan; against the straight line, safe and good before safe, then margin, "
        "unsafe, no plan, since its regret is in another form); p is the one-sided sign test that the strategy wins more often than "
        "it loses; beside it, the fields where exactly one of the two plans is good. A field where the other survey has "
        "no row (it had flown no leg by then; a trace from leg 0 always has one) is counted under *no comparator*, "
        "never as a win. Fields of one family are not independent trials (docs/design.md §4.7): *p by cluster* is "
        "the same test with each cluster (a family's fields, or a real raster's) one vote, by the sign of its "
        "fields' wins minus losses; the p to read where fields cluster.\n\n";
  MarkdownTable paired({"kernel", "strategy", "against", "fields", "better", "equal", "worse", "no comparator", "p",
                        "p by cluster (better / worse of clusters)", "only it good", "only the other good"});
  const std::string straight = schema::survey_study::kStraight;
  const std::vector<Pair> pairs = comparison_pairs();
  for (const auto& k : s.kernels)
    for (const Pair& pr : pairs) {
      std::size_t n = 0, better = 0, equal = 0, worse = 0, missing = 0, only_mine = 0, only_other = 0;
      std::map<std::string, int> net;  // per cluster (scenario::cluster_of): fields better minus fields worse
      for (const auto& f : s.fields) {
        const Outcome mine = outcome(s, k, pr.strategy, f, headline);
        const Trace* other = trace_for(s, k, pr.other, f);
        if (!mine.row || !other || other->rows.empty()) continue;
        const SurveyRow* o = pr.at == Pair::Last          ? &other->rows.back()
                             : pr.at == Pair::OwnStop     ? outcome(s, k, pr.other, f, headline).row
                                                          : at_distance(other->rows, mine.row->distance_m);
        ++n;
        // Against the straight line, safety tier and good or not only: its
        // regret is in the polyline form (problem/queries.hpp), the surveys' in
        // A*'s grid form, so their regrets do not compare.
        if (o && pr.other == straight) {
          const int a = safety_tier(*mine.row) * 2 + (good_plan(*mine.row) ? 0 : 1),
                    b = safety_tier(*o) * 2 + (good_plan(*o) ? 0 : 1);
          (a < b ? better : a > b ? worse : equal)++;
          net[scenario::cluster_of(s.scenario_of.at(f))] += (a < b) - (a > b);
          only_mine += good_plan(*mine.row) && !good_plan(*o), only_other += good_plan(*o) && !good_plan(*mine.row);
          continue;
        }
        int& cluster = net[scenario::cluster_of(s.scenario_of.at(f))];
        switch (paired_outcome(*mine.row, o)) {
          case PairOutcome::Better: ++better, ++cluster; break;
          case PairOutcome::Equal: ++equal; break;
          case PairOutcome::Worse: ++worse, --cluster; break;
          case PairOutcome::Missing: ++missing; break;
        }
        if (o) {
          const bool a = good_plan(*mine.row), b = good_plan(*o);
          only_mine += a && !b, only_other += b && !a;
        }
      }
      if (!n) continue;
      // Fields of one family are not independent: each cluster votes by its fields' net, the sign test over clusters.
      std::size_t up = 0, down = 0;
      for (const auto& [cluster, d] : net) up += d > 0, down += d < 0;
      paired.row({k, pr.strategy, pr.against, std::to_string(n), std::to_string(better), std::to_string(equal),
                  std::to_string(worse), std::to_string(missing),
                  better + worse ? core::fixed(sign_test_p(better, better + worse), 4) : std::string("–"),
                  up + down ? core::fixed(sign_test_p(up, up + down), 4) + " (" + std::to_string(up) + " / " +
                                  std::to_string(down) + " of " + std::to_string(net.size()) + ")"
                            : std::string("–"),
                  std::to_string(only_mine), std::to_string(only_other)});
    }
  md << paired.str();
  return md.str();
}

// Calibration: the stated probability against what the plans did on the truth (and survey_calibration.csv).
std::string SurveyTables::calibration_tables() const {
  std::ostringstream md;
  {
    // At the stops under the headline rule, under the rule before its corridor clause, and at every leg.
    StopReading before = headline;
    before.rule.sensed = 0;
    const auto stops_under = [&](const StopReading& reading) {
      std::vector<const SurveyRow*> rows;
      for (const auto& k : s.kernels)
        for (const auto& st : s.strategies) {
          if (!strategy_stops(st)) continue;
          for (const auto& f : s.fields) {
            const Outcome o = outcome(s, k, st, f, reading);
            if (o.stopped && o.row) rows.push_back(o.row);
          }
        }
      return rows;
    };
    std::vector<const SurveyRow*> every_leg;
    for (const auto& [name, t] : s.traces)
      for (const SurveyRow& r : t.rows) every_leg.push_back(&r);
    md << "\n### Is the stated crossing probability calibrated?\n\n"
       << "The rule stops when the plan's posterior probability of entering an obstacle within the dilation is below "
          "ε = " << io::format_number(options.rule.epsilon) << ". Binned by that stated probability: how many plans "
          "entered the dilated truth's obstacles (margin or unsafe) and how many crossed the truth's own (unsafe). At "
          "the stops under the headline rule (" << rule_text(headline) << "), at the stops under the rule before its "
          "corridor clause (the GP's prior mean calls unseen ground free, so a plan over ground no leg has seen "
          "states a probability near 0 there), and at every leg of every trace (strongly correlated along a trace). "
          "A calibrated rule's observed share is near its stated one.\n\n";
    MarkdownTable cal({"stated probability", "stops", "mean stated", "entered", "unsafe", "stops, no corridor clause",
                       "mean stated ", "entered ", "unsafe ", "every leg", "mean stated  ", "entered  ", "unsafe  "});
    io::CsvWriter cal_csv(out_dir + "/survey_calibration.csv",
                          {"reading", "bin_lo", "bin_hi", "n", "mean_stated", "entered_share", "unsafe_share"});
    const std::vector<CalibrationBin> a = calibration(stops_under(headline)), b = calibration(stops_under(before)),
                                      c = calibration(every_leg);
    const auto share = [](int k, int n) { return n ? static_cast<double>(k) / n : kNaN; };
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto cells = [&](const CalibrationBin& bin) -> std::vector<std::string> {
        return {std::to_string(bin.n), bin.n ? core::fixed(bin.mean_stated, 3) : std::string("–"),
                percent_of(bin.entered, bin.n), percent_of(bin.unsafe, bin.n)};
      };
      std::vector<std::string> row{"[" + io::format_number(a[i].lo) + ", " + io::format_number(a[i].hi) +
                                   (i + 1 == a.size() ? "]" : ")")};
      for (const auto& cs : {cells(a[i]), cells(b[i]), cells(c[i])}) row.insert(row.end(), cs.begin(), cs.end());
      cal.row(row);
      for (const auto& [reading, bin] : {std::pair{"stops", a[i]}, std::pair{"stops_no_corridor", b[i]},
                                         std::pair{"every_leg", c[i]}})
        if (bin.n)
          cal_csv.row(reading, bin.lo, bin.hi, bin.n, bin.mean_stated, share(bin.entered, bin.n),
                      share(bin.unsafe, bin.n));
    }
    cal_csv.commit();
    md << cal.str();
    // The goal's safety clause: stops whose plan enters the dilated truth, per strategy, against epsilon.
    md << "\nStops whose plan enters an obstacle of the dilated truth, against ε, over every field and over the "
          "fields whose query is hard:\n\n";
    MarkdownTable entering({"kernel", "strategy", "rule", "stops", "entering", "stops (hard)", "entering (hard)",
                            "≤ ε on the hard?"});
    for (const auto& k : s.kernels)
      for (const auto& st : s.strategies)
        for (const StopReading* reading : std::initializer_list<const StopReading*>{&headline, &before}) {
          if (!strategy_stops(st)) continue;
          int n = 0, in = 0, n_hard = 0, in_hard = 0;
          for (const auto& f : s.fields) {
            const Outcome o = outcome(s, k, st, f, *reading);
            if (!o.stopped || !o.row) continue;
            const bool enters = o.row->margin_m > 0 || o.row->safety == "unsolved";
            ++n, in += enters;
            if (is_hard(f)) ++n_hard, in_hard += enters;
          }
          if (!n) continue;
          entering.row({k, st, reading == &headline ? "headline" : "no corridor clause", std::to_string(n),
                        percent_of(in, n), std::to_string(n_hard), percent_of(in_hard, n_hard),
                        n_hard ? (in_hard <= options.rule.epsilon * n_hard ? "yes" : "no") : "–"});
        }
    md << entering.str();
  }
  return md.str();
}

// The stopping rule's sensitivity.
std::string SurveyTables::rule_sensitivity() const {
  std::ostringstream md;
  md << "\n### How the verdict depends on the stopping rule\n\n"
     << "The same traces read with other rules (none of the strategies' choices depends on the rule): fields meeting "
        "the goal / median distance at the stop / share of stops whose plan is unsafe.\n\n";
  std::vector<std::string> stoppers;
  for (const auto& st : s.strategies)
    if (strategy_stops(st)) stoppers.push_back(st);
  std::vector<std::string> rule_header{"rule"};
  rule_header.insert(rule_header.end(), stoppers.begin(), stoppers.end());
  MarkdownTable rules(rule_header);
  std::vector<StopReading> readings;
  for (double e : {0.01, 0.05, 0.1})
    for (double d : {0.01, 0.02, 0.05}) readings.push_back({{e, d, options.rule.sensed}, 1, false});
  for (double sensed : {0.0, 0.8, 1.0})  // 0: the rule before the corridor clause
    if (sensed != options.rule.sensed) readings.push_back({{options.rule.epsilon, options.rule.delta, sensed}, 1, false});
  readings.push_back({options.rule, 2, false});
  readings.push_back({options.rule, 3, false});
  readings.push_back({options.rule, 1, true});
  const std::string kernel = s.kernels.empty() ? "" : s.kernels.front();
  for (const StopReading& reading : readings) {
    const bool is_headline = reading.rule.epsilon == options.rule.epsilon && reading.rule.delta == options.rule.delta &&
                             reading.rule.sensed == options.rule.sensed && reading.persistence == 1 &&
                             !reading.centre_line;
    std::vector<std::string> cells{rule_text(reading) + (is_headline ? " (headline)" : "")};
    for (const auto& st : stoppers) {
      std::size_t n = 0, goal = 0, stops = 0, unsafe = 0;
      std::vector<double> share;
      for (const auto& f : s.fields) {
        const Outcome o = outcome(s, kernel, st, f, reading);
        if (!o.row) continue;
        ++n, goal += o.meets_goal();
        if (o.stopped) ++stops, share.push_back(o.row->fraction), unsafe += o.row->safety == "unsafe";
      }
      cells.push_back(std::to_string(goal) + " of " + std::to_string(n) + " / " + as_percent(quantile(share, 0.5), 0) +
                      " / " + percent_of(unsafe, stops));
    }
    rules.row(cells);
  }
  md << rules.str();
  if (s.kernels.size() > 1) md << "\n(Sensitivity for kernel " << kernel << ".)\n";
  return md.str();
}

// path_aware per scenario.
std::string SurveyTables::per_scenario() const {
  std::ostringstream md;
  md << "\n### path_aware per scenario\n\n";
  MarkdownTable per_scenario({"kernel", "scenario", "fields", "meeting the goal", "median distance at stop"});
  for (const auto& k : s.kernels) {
    std::vector<std::string> scenarios;
    for (const auto& f : s.fields) core::append_unique(scenarios, s.scenario_of.at(f));
    for (const auto& scn : scenarios) {
      std::size_t n = 0, goal = 0;
      std::vector<double> share;
      for (const auto& f : s.fields) {
        if (s.scenario_of.at(f) != scn) continue;
        const Outcome o = outcome(s, k, "path_aware", f, headline);
        if (!o.row) continue;
        ++n, goal += o.meets_goal();
        if (o.stopped) share.push_back(o.row->fraction);
      }
      if (n)
        per_scenario.row({k, scn, std::to_string(n), std::to_string(goal), as_percent(quantile(share, 0.5), 0)});
    }
  }
  md << per_scenario.str();
  return md.str();
}

// What the study cost, from the units' own timing (the same whatever a rerun reused): apart
// from survey_study.md, which stays byte-identical per seed.
void SurveyTables::cost() const {
  const std::string timing_csv = out_dir + "/survey_study_timing.csv";
  if (std::ifstream(timing_csv).good()) {
    namespace col = schema::survey_study_timing;
    const io::SchemaTable t = io::read_schema_csv(timing_csv, col::schema());
    std::map<std::string, double> by_strategy;
    double total = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double v = t.number(i, col::step_s);
      by_strategy[t.text(i, col::strategy)] += v, total += v;
    }
    std::ostringstream cost;
    cost << "Computation: the legs' GP updates, plans and posteriors took " << core::fixed(total / 60, 1)
       << " min of one core in all (";
    bool first = true;
    for (const auto& [st, v] : by_strategy) cost << (first ? "" : ", ") << st << " " << core::fixed(v / 60, 1) << " min", first = false;
    cost << "; `survey_study_timing.csv`), the strategies' choices of legs not counted.\n";
    core::write_file_atomically(tables_dir + "/survey_study_cost.md", cost.str());
  }
}

// The figures' data: curves over distance (survey_curves.csv).
void SurveyTables::curves() const {
  io::CsvWriter curves(out_dir + "/survey_curves.csv",
                       {"kernel", "strategy", "fraction", "fields", "regret_q25", "regret_median", "regret_q75",
                        "good_rate", "unsafe_rate"});
  for (const auto& k : s.kernels)
    for (const auto& st : s.strategies) {
      if (st == "lawnmower_stop" || st == schema::survey_study::kStraight) continue;  // the lawnmower's; no survey
      for (int step = 1; step <= 50; ++step) {
        const double share = step / 50.0;
        std::vector<double> regret;
        std::size_t n = 0, good = 0, unsafe = 0;
        for (const auto& f : s.fields) {
          const Trace* t = s.trace(k, st, f);
          if (!t || t->rows.empty() || !(t->rows.back().fraction > 0)) continue;  // leg 0 alone: nothing flown
          const double full = t->rows.back().distance_m / t->rows.back().fraction;
          if (t->rows.back().fraction + 1e-9 < share) continue;  // this trace ended before
          const SurveyRow* r = at_distance(t->rows, share * full);
          ++n;
          // Safety first: a plan that is not safe (or none) has no finite regret.
          regret.push_back(r && r->safety == "safe" ? r->relative_regret : kInf);
          good += r && good_plan(*r), unsafe += r && r->safety == "unsafe";
        }
        if (!n) continue;
        // Plotted capped at 1 (100 %): a failed plan draws at the top.
        const auto cap = [](double v) { return std::min(v, 1.0); };
        curves.row(k, st, share, static_cast<unsigned long>(n), cap(quantile(regret, 0.25)), cap(quantile(regret, 0.5)),
                   cap(quantile(regret, 0.75)), static_cast<double>(good) / n, static_cast<double>(unsafe) / n);
      }
    }
  curves.commit();
}

// The figures' data: the distance saved per field (survey_saved.csv).
void SurveyTables::saved() const {
  io::CsvWriter saved(out_dir + "/survey_saved.csv",
                      {"kernel", "field", "index", "strategy", "fraction_at_stop", "stopped", "good"});
  for (const auto& k : s.kernels)
    for (std::size_t i = 0; i < s.fields.size(); ++i)
      for (const auto& st : s.strategies) {
        if (st == "lawnmower" || st == schema::survey_study::kStraight) continue;
        const Outcome o = outcome(s, k, st, s.fields[i], headline);
        if (!o.row) continue;
        saved.row(k, s.fields[i], static_cast<unsigned long>(i), st, o.row->fraction, o.stopped ? 1 : 0,
                  good_plan(*o.row) ? 1 : 0);
      }
  saved.commit();
}

}  // namespace

void write_survey_tables(const std::string& out_dir, const std::string& tables_dir, const SurveySummaryOptions& options) {
  const SurveyTables t(out_dir, tables_dir, options);
  const std::string md = t.preamble() + t.stops() + t.goal() + t.paired() + t.calibration_tables() + t.rule_sensitivity() +
                         t.per_scenario() + risk_tables(out_dir + "/survey_risk.csv", t.hard_queries());
  core::write_file_atomically(tables_dir + "/survey_study.md", md);
  t.cost();
  t.curves();
  t.saved();
}

}  // namespace safepath::study
