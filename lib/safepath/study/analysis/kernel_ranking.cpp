#include "safepath/study/analysis/kernel_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "safepath/core/math.hpp"
#include "safepath/core/atomic_file.hpp"
#include "safepath/io/csv.hpp"
#include "safepath/core/error.hpp"
#include "safepath/core/text.hpp"
#include "safepath/scenario/family.hpp"
#include "safepath/scenario/generator.hpp"
#include "safepath/study/analysis/verdict_robustness.hpp"
#include "safepath/study/paper.hpp"
#include "safepath/study/schema/kernel_rmse.hpp"

namespace safepath::study {

namespace {

template <class T>
bool contains(const std::vector<T>& v, const T& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

using core::fixed;
using core::join;
// One data set's scores (the means over seeds, or one seed's) by scenario.
struct ByScenario {
  std::vector<std::string> order;
  std::map<std::string, std::vector<KernelScore>> scores;
  int early_turn = kK4EarlyTurn;  // the turn the scores' early_drop runs to
};

ByScenario group(const std::vector<KernelScore>& scores, int early_turn = kK4EarlyTurn) {
  ByScenario g;
  g.early_turn = early_turn;
  for (const auto& s : scores) {
    if (!g.scores.count(s.scenario)) g.order.push_back(s.scenario);
    g.scores[s.scenario].push_back(s);
  }
  return g;
}

const KernelScore* find(const std::vector<KernelScore>& v, const std::string& kernel) {
  for (const auto& s : v)
    if (s.kernel == kernel) return &s;
  return nullptr;
}

}  // namespace

std::vector<ScenarioRanking> rank_by_scenario(const std::vector<KernelScore>& scores) {
  const ByScenario g = group(scores);
  std::vector<ScenarioRanking> out;
  for (const auto& sc : g.order) {
    ScenarioRanking r{sc, g.scores.at(sc)};
    std::stable_sort(r.ranked.begin(), r.ranked.end(),
                     [](const KernelScore& a, const KernelScore& b) { return a.mean_rmse < b.mean_rmse; });
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<std::string> kernels_of(const std::vector<KernelScore>& scores) {
  std::vector<std::string> kernels;
  for (const auto& s : scores)
    if (!contains(kernels, s.kernel)) kernels.push_back(s.kernel);
  return kernels;
}

std::vector<RmseRecord> read_kernel_rmse(const std::string& csv_path) {
  namespace col = schema::kernel_rmse;
  const io::SchemaTable t = io::read_schema_csv(csv_path, col::schema());
  std::vector<RmseRecord> out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    RmseRecord rec;
    rec.scenario = t.text(i, col::scenario);
    rec.kernel = t.text(i, col::kernel);
    try {
      rec.seed = std::stoull(t.text(i, col::seed));
      rec.turn = std::stoi(t.text(i, col::turn));
      rec.rmse = std::stod(t.text(i, col::rmse));
    } catch (const std::exception&) {
      throw core::InputError(csv_path, "line " + std::to_string(t.line(i)), "numbers in seed, turn and rmse");
    }
    out.push_back(rec);
  }
  return out;
}

std::vector<KernelScore> score_kernels(const std::vector<RmseRecord>& records, int early_turn) {
  // Mean over seeds per (scenario, kernel, turn) first, then over turns; beside
  // it each seed's own curve, for the spread over seeds.
  using Key = std::pair<std::string, std::string>;
  std::vector<Key> order;
  std::map<Key, std::map<int, std::pair<double, int>>> curves;
  std::map<Key, std::map<std::uint64_t, std::map<int, double>>> seed_curves;
  for (const auto& r : records) {
    const auto key = std::make_pair(r.scenario, r.kernel);
    if (!curves.count(key)) order.push_back(key);
    auto& point = curves[key][r.turn];
    point.first += r.rmse;
    ++point.second;
    seed_curves[key][r.seed][r.turn] = r.rmse;
  }
  std::vector<KernelScore> scores;
  for (const auto& key : order) {
    const auto& curve = curves[key];
    KernelScore s{key.first, key.second};
    double sum = 0;
    for (const auto& [turn, p] : curve) sum += p.first / p.second;
    s.mean_rmse = sum / curve.size();
    s.final_rmse = curve.rbegin()->second.first / curve.rbegin()->second.second;
    const double first = curve.begin()->second.first / curve.begin()->second.second;
    auto early = curve.upper_bound(early_turn);
    if (early != curve.begin()) --early;
    const double at12 = early->second.first / early->second.second;
    s.early_drop = first > 0 ? (first - at12) / first : 0.0;
    std::vector<double> seed_means, seed_finals;
    for (const auto& [seed, c] : seed_curves[key]) {
      double total = 0;
      for (const auto& [turn, rmse] : c) total += rmse;
      seed_means.push_back(total / c.size());
      seed_finals.push_back(c.rbegin()->second);
    }
    s.n_seeds = static_cast<int>(seed_means.size());
    s.mean_rmse_sd = mean_sd(seed_means).sd;
    s.final_rmse_sd = mean_sd(seed_finals).sd;
    scores.push_back(s);
  }
  return scores;
}

namespace {

// K1–K4 each evaluate one data set: the means over seeds or one seed's scores.
// Their margins are relative, so that seeds and scenarios of different RMSE
// scale compare; each is positive exactly where the main part holds.

const std::vector<std::string> kPaperKernels = paper::names(paper::kKernels);
const std::vector<std::string> kScenarios = paper::names(paper::kScenarios);
// The scenarios K1 and K4 speak of: all but d, K1's stated exception.
const std::vector<std::string> kNotD = [] {
  std::vector<std::string> v = kScenarios;
  v.erase(std::find(v.begin(), v.end(), "d"));
  return v;
}();

// The paper's claims speak of its six scenarios and five kernels.
bool complete(const ByScenario& g) {
  for (const auto& sc : kScenarios) {
    if (!g.scores.count(sc)) return false;
    for (const auto& k : kPaperKernels)
      if (!find(g.scores.at(sc), k)) return false;
  }
  return true;
}
const char* const kNeeds = "needs scenarios a–f and the five paper kernels";

const KernelScore& best(const ByScenario& g, const std::string& sc) {
  const auto& v = g.scores.at(sc);
  return *std::min_element(v.begin(), v.end(), [](auto& a, auto& b) { return a.mean_rmse < b.mean_rmse; });
}
const KernelScore& worst(const ByScenario& g, const std::string& sc) {
  const auto& v = g.scores.at(sc);
  return *std::max_element(v.begin(), v.end(), [](auto& a, auto& b) { return a.mean_rmse < b.mean_rmse; });
}
double rmse(const ByScenario& g, const std::string& sc, const std::string& kernel) {
  return find(g.scores.at(sc), kernel)->mean_rmse;
}
// The lowest / highest mean RMSE among the kernels other than `kernel`.
double best_other(const ByScenario& g, const std::string& sc, const std::string& kernel) {
  double v = kInf;
  for (const auto& s : g.scores.at(sc))
    if (s.kernel != kernel) v = std::min(v, s.mean_rmse);
  return v;
}
double worst_other(const ByScenario& g, const std::string& sc, const std::string& kernel) {
  double v = -kInf;
  for (const auto& s : g.scores.at(sc))
    if (s.kernel != kernel) v = std::max(v, s.mean_rmse);
  return v;
}

// "a (matern3)": a scenario and the kernel that took it instead.
std::string with_kernel(const std::string& sc, const std::string& kernel) { return sc + " (" + kernel + ")"; }

// K1. Margin: min over a, b, c, e, f of (best other kernel − matern_add)/matern_add.
Evaluation k1(const ByScenario& g) {
  if (!complete(g)) return not_tested(kNeeds);
  Evaluation e;
  e.tested = true;
  std::vector<std::string> wins, others;
  for (const auto& sc : g.order) {
    const std::string& top = best(g, sc).kernel;
    if (top == paper::kAdditiveKernel) wins.push_back(sc);
    else others.push_back(with_kernel(sc, top));
  }
  e.margin = kInf;
  for (const auto& sc : kNotD) {
    const double add = rmse(g, sc, paper::kAdditiveKernel);
    e.margin = std::min(e.margin, (best_other(g, sc, paper::kAdditiveKernel) - add) / add);
  }
  e.holds = e.margin > 0;
  e.exception_as_stated = best(g, "d").kernel != paper::kAdditiveKernel;
  e.found = "lowest in " + join(wins) + " (" + count_of(wins.size(), g.order.size()) + "); best elsewhere: " + join(others);
  return e;
}

// "Matérn 3/2 and 5/2 both": the kernels of a reading of K2, as its finding names them.
std::string matern_phrase(MaternClass m) {
  if (!m.with_additive) return m.every ? "Matérn 3/2 and 5/2 both" : "Matérn 3/2 or 5/2";
  return m.every ? "Matérn 3/2, 5/2 and additive all" : "one of Matérn 3/2, 5/2 and additive";
}

// K2's rule in one scenario under reading m: (SE − the highest of the class,
// or the lowest when one member suffices)/SE, positive where the rule holds.
double k2_lead(const ByScenario& g, const std::string& sc, MaternClass m) {
  std::vector<std::string> members{"matern3", "matern5"};
  if (m.with_additive) members.push_back(paper::kAdditiveKernel);
  const double se = rmse(g, sc, "se");
  double decisive = m.every ? -kInf : kInf;
  for (const auto& k : members) decisive = m.every ? std::max(decisive, rmse(g, sc, k)) : std::min(decisive, rmse(g, sc, k));
  return (se - decisive) / se;
}

// K2 under reading m (headline: matern3 and matern5 both). Margin: min over a,
// b, c, e, f of (SE − the highest of the class, or the lowest when one member
// suffices)/SE.
Evaluation k2(const ByScenario& g, MaternClass m = kK2Reading) {
  if (!complete(g)) return not_tested(kNeeds);
  Evaluation e;
  e.tested = true;
  auto lead = [&](const std::string& sc) { return k2_lead(g, sc, m); };
  std::vector<std::string> beat;
  for (const auto& sc : g.order)
    if (lead(sc) > 0) beat.push_back(sc);
  e.margin = kInf;
  for (const auto& sc : kNotD) e.margin = std::min(e.margin, lead(sc));
  e.holds = e.margin > 0;
  e.exception_as_stated = lead("d") <= 0;
  e.found = matern_phrase(m) + " below SE in " + join(beat) + " (" + count_of(beat.size(), g.order.size()) + ")";
  return e;
}

// K3. Margin: min over a, c, e, f of (NN − the highest other kernel)/NN.
Evaluation k3(const ByScenario& g) {
  if (!complete(g)) return not_tested(kNeeds);
  Evaluation e;
  e.tested = true;
  std::vector<std::string> worst_in;
  for (const auto& sc : g.order)
    if (worst(g, sc).kernel == "nn") worst_in.push_back(sc);
  e.margin = kInf;
  for (const std::string sc : {"a", "c", "e", "f"}) {
    const double nn = rmse(g, sc, "nn");
    e.margin = std::min(e.margin, (nn - worst_other(g, sc, "nn")) / nn);
  }
  e.holds = e.margin > 0;
  e.exception_as_stated = worst(g, "b").kernel != "nn" && worst(g, "d").kernel != "nn";
  e.found = "NN worst in " + join(worst_in) + " (" + count_of(worst_in.size(), g.order.size()) + ")";
  return e;
}

// "1-12", "1-last": turns 1 to the end of an early window.
std::string turn_window(int early_turn) {
  return "1-" + (early_turn == kToLastTurn ? std::string("last") : std::to_string(early_turn));
}

// K4 over the early window g was scored with (score_kernels' early_turn; the
// headline's turns 1–12). Margin: min over a, b, c, e, f of matern_add's
// relative early fall minus the largest other kernel's (both fractions of the
// turn-1 RMSE).
Evaluation k4(const ByScenario& g) {
  if (!complete(g)) return not_tested(kNeeds);
  Evaluation e;
  e.tested = true;
  std::vector<std::string> fastest, other;
  e.margin = kInf;
  for (const auto& sc : kNotD) {
    const auto& v = g.scores.at(sc);
    const auto& top = *std::max_element(v.begin(), v.end(), [](auto& a, auto& b) { return a.early_drop < b.early_drop; });
    if (top.kernel == paper::kAdditiveKernel) fastest.push_back(sc);
    else other.push_back(with_kernel(sc, top.kernel));
    double rival = -kInf;
    for (const auto& s : v)
      if (s.kernel != paper::kAdditiveKernel) rival = std::max(rival, s.early_drop);
    e.margin = std::min(e.margin, find(v, paper::kAdditiveKernel)->early_drop - rival);
  }
  e.holds = e.margin > 0;
  e.found = "largest relative RMSE fall over turns " + turn_window(g.early_turn) + " in " + join(fastest) +
            "; fastest elsewhere: " + join(other);
  return e;
}

struct KernelClaim {
  Claim claim;
  Evaluation (*evaluate)(const ByScenario&);
};

const std::vector<KernelClaim>& kernel_claims() {
  static const std::vector<KernelClaim> claims{
      {{"K1", "additive Matérn has the lowest RMSE in every scenario but d (exception: d)",
        "smallest over a, b, c, e, f of (lowest other kernel's mean RMSE − additive Matérn's) / additive Matérn's"},
       k1},
      {{"K2", "the Matérn kernels beat SE in 5 of 6 scenarios, a, b, c, e, f (exception: d)",
        "smallest over a, b, c, e, f of (SE's mean RMSE − the higher of Matérn 3/2's and 5/2's) / SE's"},
       [](const ByScenario& g) { return k2(g); }},
      {{"K3", "NN is worst in every scenario but b and d (exceptions: b, d)",
        "smallest over a, c, e, f of (NN's mean RMSE − the highest other kernel's) / NN's"},
       k3},
      {{"K4",
        "on feature-rich scenarios additive Matérn's RMSE falls fastest in early turns (tested on a, b, c, e, f; no "
        "exception stated)",
        "smallest over a, b, c, e, f of additive Matérn's relative RMSE fall over turns 1–" +
            std::to_string(kK4EarlyTurn) + " minus the largest other kernel's"},
       k4},
  };
  return claims;
}

}  // namespace

std::vector<ClaimCheck> check_kernel_claims(const std::vector<RmseRecord>& records) {
  std::map<std::uint64_t, std::vector<RmseRecord>> by_seed;
  for (const auto& r : records) by_seed[r.seed].push_back(r);
  const ByScenario means = group(score_kernels(records));
  std::vector<ByScenario> seeds;
  for (const auto& [seed, rs] : by_seed) seeds.push_back(group(score_kernels(rs)));

  std::vector<ClaimCheck> out;
  for (const auto& kc : kernel_claims()) {
    std::vector<Evaluation> on_seeds;
    for (const auto& g : seeds) on_seeds.push_back(kc.evaluate(g));
    out.push_back(judge(kc.claim, kc.evaluate(means), on_seeds));
  }
  return out;
}

namespace {

// K4's rule in one scenario: matern_add's early fall the largest.
bool k4_holds_in(const ByScenario& g, const std::string& sc) {
  const auto& v = g.scores.at(sc);
  double rival = -kInf;
  for (const auto& s : v)
    if (s.kernel != paper::kAdditiveKernel) rival = std::max(rival, s.early_drop);
  return find(v, paper::kAdditiveKernel)->early_drop > rival;
}

// Whether a field's scores hold every paper kernel (kernel_field_outcomes judges only those).
bool has_paper_kernels(const ByScenario& g, const std::string& sc) {
  bool all = true;
  for (const auto& k : kPaperKernels) all = all && find(g.scores.at(sc), k);
  return all;
}

}  // namespace

std::vector<FieldOutcome> kernel_field_outcomes(const std::vector<RmseRecord>& records, scenario::FieldMode fields) {
  std::vector<FieldOutcome> out;
  for (const auto& [field, rows] : rows_by_field(records, fields)) {
    const ByScenario g = group(score_kernels(rows));  // one scenario: this field
    const std::string& sc = g.order.front();
    if (!has_paper_kernels(g, sc)) continue;
    auto add = [&](const char* claim, FieldRole role, bool holds) { out.push_back({claim, sc, field, role, holds}); };
    const FieldRole k1_role = sc == "d" ? FieldRole::Exception : FieldRole::Claimed;
    add("K1", k1_role, best(g, sc).kernel == paper::kAdditiveKernel);
    add("K2", k1_role, k2_lead(g, sc, kK2Reading) > 0);
    add("K3", sc == "b" || sc == "d" ? FieldRole::Exception : FieldRole::Claimed, worst(g, sc).kernel == "nn");
    if (sc != "d") add("K4", FieldRole::Claimed, k4_holds_in(g, sc));  // K4 is about the feature-rich scenarios
  }
  return out;
}

namespace {

// The readings K2 and K4 are judged under besides the headline (which is among
// them): the alternatives are listed in docs/design.md §4.7.
const MaternClass kK2Readings[] = {kK2Reading, {false, false}, {true, true}, {true, false}};
const int kK4Windows[] = {8, kK4EarlyTurn, 18, kToLastTurn};

std::string matern_class_label(MaternClass m) {
  const std::string members = m.with_additive ? "matern3 + matern5 + matern_add" : "matern3 + matern5";
  return members + (m.every ? ": each below SE" : ": the best below SE");
}

ReadingVerdict reading_verdict(const std::string& claim, const std::string& reading, bool headline, const Evaluation& e) {
  return {claim, reading, headline, verdict_of(e), e.found};
}

}  // namespace

std::vector<ReadingVerdict> kernel_robustness(const std::vector<RmseRecord>& records) {
  const ByScenario means = group(score_kernels(records));
  std::vector<ReadingVerdict> out;
  for (const MaternClass m : kK2Readings)
    out.push_back(reading_verdict("K2", matern_class_label(m), m == kK2Reading, k2(means, m)));
  for (const int turn : kK4Windows)
    out.push_back(reading_verdict("K4", "turns " + turn_window(turn),
                                  turn == kK4EarlyTurn, k4(group(score_kernels(records, turn), turn))));
  return out;
}

std::vector<ReadingVerdict> kernel_field_readings(const std::vector<RmseRecord>& records, scenario::FieldMode fields) {
  const auto by_field = rows_by_field(records, fields);
  std::vector<ReadingVerdict> out;
  for (const MaternClass m : kK2Readings) {
    std::vector<FieldOutcome> o;
    for (const auto& [field, rows] : by_field) {
      const ByScenario g = group(score_kernels(rows));
      const std::string& sc = g.order.front();
      if (has_paper_kernels(g, sc))
        o.push_back({"K2", sc, field, sc == "d" ? FieldRole::Exception : FieldRole::Claimed, k2_lead(g, sc, m) > 0});
    }
    out.push_back(field_reading("K2", matern_class_label(m), m == kK2Reading, o));
  }
  for (const int turn : kK4Windows) {
    std::vector<FieldOutcome> o;
    for (const auto& [field, rows] : by_field) {
      const ByScenario g = group(score_kernels(rows, turn), turn);
      const std::string& sc = g.order.front();
      if (sc != "d" && has_paper_kernels(g, sc)) o.push_back({"K4", sc, field, FieldRole::Claimed, k4_holds_in(g, sc)});
    }
    out.push_back(field_reading("K4", "turns " + turn_window(turn), turn == kK4EarlyTurn, o));
  }
  return out;
}

}  // namespace safepath::study
